// AxisAngle<S> and RotationVector<S>: the rotation by an angle about an axis, as 4 numbers
// (unit axis, angle) or as 3 (axis × angle), C23. Plain aggregates; the conversions live in
// convert.hpp. See conventions.hpp for the library's conventions.
#pragma once

#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

// The rotation by `angle` (radians, counter-clockwise by the right-hand rule) about the unit
// vector `axis`. Conversions produce a unit axis and an angle in [0, π]; for the angle 0 the
// axis is arbitrary and conversions return (1, 0, 0). Inputs may carry a non-unit axis:
// functions taking an AxisAngle normalize it (and reject a zero axis with a non-zero angle).
template <Scalar S>
struct AxisAngle {
  Vec3<S> axis{S(1), S(0), S(0)};
  S angle{};

  friend bool operator==(const AxisAngle&, const AxisAngle&) = default;
};

// The rotation vector v = angle · axis: its direction is the axis, its length the angle
// (the logarithm of the rotation, twice the vector part of log q). Conversions produce
// |v| ∈ [0, π].
template <Scalar S>
struct RotationVector {
  Vec3<S> v{};

  friend bool operator==(const RotationVector&, const RotationVector&) = default;
};

}  // namespace rot

// Broken rotations and conversions, each a realistic bug that a law of laws/rotation.hpp or
// laws/conversions.hpp must catch (law_power_test.cpp).
#pragma once

#include <rot/axis_angle.hpp>
#include <rot/convert.hpp>
#include <rot/distance.hpp>
#include <rot/orthonormalize.hpp>

#include <algorithm>
#include <cmath>

#include "lecture/forms.hpp"
#include "../support/impl.hpp"

namespace rot_props::broken {

using rot::Mat3;
using rot::Quaternion;
using rot::Vec3;

// ---- rotation.hpp laws --------------------------------------------------------------------------
// rotate_fast applying q* v q: the inverse rotation (the passive convention).
struct RotateFastInverse : RotImpl {
  template <class S>
  static Vec3<S> rotate_fast(const Quaternion<S>& q, const Vec3<S>& v) {
    return lecture::rotate_fast(rot::conjugate(q), v);
  }
};

// rotate(q, v) evaluated in plain arithmetic (rotate_fast, as Eigen's q * v): the right
// rotation, but up to 6u off near the half turn where the library promises ½ε.
struct RotateUncompensated : RotImpl {
  template <class S>
  static Vec3<S> rotate(const Quaternion<S>& q, const Vec3<S>& v) {
    return lecture::rotate_fast(q, v);
  }
  using RotImpl::rotate;
};

// rotate(AxisAngle, v) by the plain Rodrigues formula (the library's before compensation).
struct RotateAxisAnglePlain : RotImpl {
  template <class S>
  static Vec3<S> rotate(const rot::AxisAngle<S>& a, const Vec3<S>& v) {
    return rot::detail::rotate_rodrigues_plain(a, v);
  }
  using RotImpl::rotate;
};

// The rotation matrix through the angle 2·acos(w) and the axis V/|V| (glm's route): the
// same rotation for q and −q mathematically, but computed from different angles (θ and
// 2π − θ), so not the same matrix.
struct ToMatrixThroughAcosAngle : RotImpl {
  template <class S>
  static Mat3<S> to_matrix(const Quaternion<S>& q) {
    using std::acos;
    const Vec3<S> v = q.vec();
    const S n = rot::norm(v);
    if (n == S(0)) return Mat3<S>::identity();
    const S w = std::clamp(S(q.w / rot::norm(q)), S(-1), S(1));
    return rot::to_matrix(rot::AxisAngle<S>{v / n, S(S(2) * S(acos(w)))});
  }
  using RotImpl::to_matrix;
};

// from_axis_angle with the full angle in place of the half angle: (cos θ, sin θ n).
struct FromAxisAngleFullAngle : RotImpl {
  template <class S>
  static Quaternion<S> from_axis_angle_unit(const Vec3<S>& n, const S& angle) {
    using std::cos;
    using std::sin;
    const S s = sin(angle);
    return {S(cos(angle)), S(s * n.x), S(s * n.y), S(s * n.z)};
  }
};

// to_matrix assuming a unit quaternion (1 − 2(y² + z²), 2(xy − wz), ...): wrong for any other.
struct ToMatrixAssumesUnit : RotImpl {
  template <class S>
  static Mat3<S> to_matrix(const Quaternion<S>& q) {
    const S w = q.w, x = q.x, y = q.y, z = q.z;
    const S two(2);
    return {{{S(S(1) - two * S(y * y + z * z)), S(two * S(x * y - w * z)), S(two * S(x * z + w * y))},
             {S(two * S(x * y + w * z)), S(S(1) - two * S(x * x + z * z)), S(two * S(y * z - w * x))},
             {S(two * S(x * z - w * y)), S(two * S(y * z + w * x)), S(S(1) - two * S(x * x + y * y))}}};
  }
  using RotImpl::to_matrix;
};

// The unit form of the matrix written transposed: the matrix of q*, the inverse rotation
// (the active/passive confusion).
struct ToMatrixUnitTransposed : RotImpl {
  template <class S>
  static Mat3<S> to_matrix_unit(const Quaternion<S>& q) {
    return rot::to_matrix_unit(rot::conjugate(q));
  }
};

// The angular distance 2·acos(|a·b|): no relative accuracy for close rotations.
struct AngularDistanceByAcos : RotImpl {
  template <class S>
  static S angular_distance(const Quaternion<S>& a, const Quaternion<S>& b) {
    using std::abs;
    using std::acos;
    return S(S(2) * S(acos(std::min(S(abs(rot::dot(a, b))), S(1)))));
  }
  using RotImpl::angular_distance;
};

// nearest_rotation by Gram–Schmidt: a rotation, but it favours column 0 (not the nearest).
struct NearestRotationIsGramSchmidt : RotImpl {
  template <class S>
  static Mat3<S> nearest_rotation(const Mat3<S>& m) {
    return rot::gram_schmidt(m);
  }
};

// nearest_rotation returning the transpose of the polar factor (a row/column mix-up).
struct NearestRotationTransposed : RotImpl {
  template <class S>
  static Mat3<S> nearest_rotation(const Mat3<S>& m) {
    return rot::transpose(rot::nearest_rotation(m));
  }
};

// Gram–Schmidt with one projection pass only (classical, not "twice is enough") and the
// subtraction of the projection onto e1 forgotten for column 2.
struct GramSchmidtForgetsAProjection : RotImpl {
  template <class S>
  static Mat3<S> gram_schmidt(const Mat3<S>& m) {
    const Vec3<S> c0 = m.col(0), c1 = m.col(1), c2 = m.col(2);
    const Vec3<S> e0 = c0 / rot::norm(c0);
    const Vec3<S> r1 = c1 - S(rot::dot(e0, c1)) * e0;
    const Vec3<S> e1 = r1 / rot::norm(r1);
    const Vec3<S> r2 = c2 - S(rot::dot(e0, c2)) * e0;
    return Mat3<S>::from_columns(e0, e1, r2 / rot::norm(r2));
  }
};

// Gram–Schmidt orthonormalizing the rows instead of the columns.
struct GramSchmidtOfTheRows : RotImpl {
  template <class S>
  static Mat3<S> gram_schmidt(const Mat3<S>& m) {
    return rot::transpose(rot::gram_schmidt(rot::transpose(m)));
  }
};

// ---- conversions.hpp laws -----------------------------------------------------------------------
// Matrix → quaternion from the trace alone (graphene#287, rbdl#107): w = √(1 + tr)/2 and
// V = (R32 − R23, ...)/(4w), which loses all accuracy near half turns (tr → −1).
struct ToQuaternionTraceOnly : RotImpl {
  template <class S>
  static Quaternion<S> to_quaternion(const Mat3<S>& r) {
    using std::sqrt;
    const S w = S(sqrt(std::max(S(S(1) + r.m[0][0] + r.m[1][1] + r.m[2][2]), S(0))) / S(2));
    const S k = S(S(1) / S(S(4) * w));
    return {w, S(S(r.m[2][1] - r.m[1][2]) * k), S(S(r.m[0][2] - r.m[2][0]) * k), S(S(r.m[1][0] - r.m[0][1]) * k)};
  }
  using RotImpl::to_quaternion;
};

// to_matrix returning the transpose (the passive convention, or a row-major/column-major
// mix-up).
struct ToMatrixTransposed : RotImpl {
  template <class S>
  static Mat3<S> to_matrix(const Quaternion<S>& q) {
    return rot::transpose(rot::to_matrix(q));
  }
  using RotImpl::to_matrix;
};

// to_axis_angle by θ = 2·acos(|w|) (glm#638): no relative accuracy for small angles.
struct ToAxisAngleByAcos : RotImpl {
  template <class S>
  static rot::AxisAngle<S> to_axis_angle(const Quaternion<S>& q) {
    using std::abs;
    using std::acos;
    const S n = rot::norm(q);
    const Vec3<S> v = q.vec();
    const S nv = rot::norm(v);
    if (nv == S(0)) return {Vec3<S>{S(1), S(0), S(0)}, S(0)};
    const S sign = q.w < S(0) ? S(-1) : S(1);
    return {Vec3<S>{S(sign * v.x / nv), S(sign * v.y / nv), S(sign * v.z / nv)}, S(S(2) * S(acos(std::min(S(abs(q.w) / n), S(1)))))};
  }
  using RotImpl::to_axis_angle;
};

// The rotation vector without the reduction to w ≥ 0 (ceres#66): θ = 2·atan2(|V|, w) up to
// 2π, so −q gives a vector of length 2π − θ.
struct RotationVectorNotReduced : RotImpl {
  template <class S>
  static rot::RotationVector<S> to_rotation_vector(const Quaternion<S>& q) {
    using std::atan2;
    const Vec3<S> v = q.vec();
    const S nv = rot::norm(v);
    if (nv == S(0)) return {Vec3<S>{}};
    const S k = S(S(S(2) * S(atan2(nv, q.w))) / nv);
    return {Vec3<S>{S(k * v.x), S(k * v.y), S(k * v.z)}};
  }
  using RotImpl::to_rotation_vector;
};

// Rodrigues' formula with the small-angle branch's sign wrong (ceres#135): R = I − θ[n]× for
// θ² < ε.
struct RodriguesSmallAngleSignFlipped : RotImpl {
  template <class S>
  static Mat3<S> to_matrix(const rot::AxisAngle<S>& a) {
    const S t = a.angle;
    if (!(S(t * t) < std::numeric_limits<S>::epsilon())) return rot::to_matrix(a);
    const Vec3<S> w{S(t * a.axis.x), S(t * a.axis.y), S(t * a.axis.z)};
    return {{{S(1), w.z, S(-w.y)}, {S(-w.z), S(1), w.x}, {w.y, S(-w.x), S(1)}}};
  }
  using RotImpl::to_matrix;
};

}  // namespace rot_props::broken

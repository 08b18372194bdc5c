// Quaternion<S>: the full quaternion algebra (not only unit quaternions), after the
// lecture's definitions C10–C15. See conventions.hpp for the library's conventions.
#pragma once

#include <cmath>
#include <string>

#include "error.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

template <Scalar S>
struct Quaternion {
  S w{1}, x{}, y{}, z{};

  static Quaternion identity() { return {S(1), S(0), S(0), S(0)}; }
  // The quaternion a + V, with scalar part a and vector part V (C10).
  static Quaternion from_parts(const S& a, const Vec3<S>& v) { return {a, v.x, v.y, v.z}; }
  Vec3<S> vec() const { return {x, y, z}; }

  // Exact, component-wise equality: the algebra's equality, not the rotation's (for that,
  // compare up to sign, see same_rotation in distance.hpp).
  friend bool operator==(const Quaternion&, const Quaternion&) = default;
};

template <Scalar S> inline Quaternion<S> operator+(const Quaternion<S>& a, const Quaternion<S>& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
template <Scalar S> inline Quaternion<S> operator-(const Quaternion<S>& a, const Quaternion<S>& b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
template <Scalar S> inline Quaternion<S> operator-(const Quaternion<S>& a) { return {-a.w, -a.x, -a.y, -a.z}; }
template <Scalar S> inline Quaternion<S> operator*(const S& s, const Quaternion<S>& a) { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
template <Scalar S> inline Quaternion<S> operator*(const Quaternion<S>& a, const S& s) { return {a.w * s, a.x * s, a.y * s, a.z * s}; }
template <Scalar S> inline Quaternion<S> operator/(const Quaternion<S>& a, const S& s) { return {a.w / s, a.x / s, a.y / s, a.z / s}; }

// Hamilton product (C12): for Q = a + V, Q' = a' + V',
//   QQ' = aa' − V·V' + aV' + a'V + V×V'.
// Written out component by component: 16 multiplications and 12 additions (C24).
template <Scalar S>
inline Quaternion<S> operator*(const Quaternion<S>& p, const Quaternion<S>& q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
          p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
          p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}

// compose(a, b): b first, then a (C17) — the product a·b.
template <Scalar S>
inline Quaternion<S> compose(const Quaternion<S>& a, const Quaternion<S>& b) {
  return a * b;
}

// Q* = a − V (C13).
template <Scalar S>
inline Quaternion<S> conjugate(const Quaternion<S>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}

// 4D dot product, the cos θ of SLERP (C19).
template <Scalar S>
inline S dot(const Quaternion<S>& a, const Quaternion<S>& b) {
  return S(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
}

// ‖Q‖² = QQ* = a² + V² (C13).
template <Scalar S>
inline S squared_norm(const Quaternion<S>& q) {
  return dot(q, q);
}

namespace detail {
template <Scalar S>
inline S max_abs(const Quaternion<S>& q) {
  using std::abs;
  S m = abs(q.w);
  if (abs(q.x) > m) m = abs(q.x);
  if (abs(q.y) > m) m = abs(q.y);
  if (abs(q.z) > m) m = abs(q.z);
  return m;
}

template <Scalar S>
inline void require_finite_nonzero(const Quaternion<S>& q, const char* where) {
  if (!is_finite(q.w) || !is_finite(q.x) || !is_finite(q.y) || !is_finite(q.z))
    throw invalid_rotation(std::string(where) + ": quaternion has a non-finite component");
  if (q.w == S(0) && q.x == S(0) && q.y == S(0) && q.z == S(0))
    throw invalid_rotation(std::string(where) + ": quaternion is zero");
}
}  // namespace detail

// ‖Q‖, scaled by the largest component so that neither overflow nor underflow occurs for
// any finite quaternion (|q|² of 1e200 overflows; of 1e-200 underflows to 0).
template <Scalar S>
inline S norm(const Quaternion<S>& q) {
  using std::sqrt;
  const S m = detail::max_abs(q);
  if (m == S(0) || !is_finite(m)) return m;
  const Quaternion<S> s = q / m;
  return S(m * S(sqrt(squared_norm(s))));
}

// Q⁻¹ = Q*/‖Q‖² (C14). Throws invalid_rotation for a zero or non-finite quaternion.
// Scaled first by the largest component so that tiny and huge quaternions invert without
// overflow: Q⁻¹ = (Q/m)* / (‖Q/m‖² m).
template <Scalar S>
inline Quaternion<S> inverse(const Quaternion<S>& q) {
  detail::require_finite_nonzero(q, "inverse");
  const S m = detail::max_abs(q);
  const Quaternion<S> s = q / m;
  return conjugate(s) / S(squared_norm(s) * m);
}

// Q/‖Q‖: the exact renormalization. Throws invalid_rotation for a zero or non-finite
// quaternion. The scaling by the largest component keeps it overflow-free (Mascarenhas,
// "Fast and accurate normalization of vectors and quaternions", 2016, discusses the issue).
template <Scalar S>
inline Quaternion<S> normalize(const Quaternion<S>& q) {
  using std::sqrt;
  detail::require_finite_nonzero(q, "normalize");
  // Kept as is although q/|q| without the scaling is 2× faster for ordinary magnitudes
  // (studies/bench, normalize): measured over 2e5 quaternions against MPFR it is not more
  // accurate in every type (float: max component error 1.35u against 1.26u), and it changes
  // the drift study's renormalized chains and the report's accuracy baseline
  // (studies/bench/README.md).
  const S m = detail::max_abs(q);
  const Quaternion<S> s = q / m;
  return s / S(sqrt(squared_norm(s)));
}

// First-order renormalization without a square root, for a quaternion already close to
// unit norm: q · 2/(1 + |q|²) (the Padé form used by Sophus; with |q|² = 1 + ε the result
// has norm 1 − ε²/8 + O(ε³), against 1 − 3ε²/8 for the Taylor form (3 − |q|²)/2).
template <Scalar S>
inline Quaternion<S> rescale_first_order(const Quaternion<S>& q) {
  return q * S(S(2) / S(S(1) + squared_norm(q)));
}

// Unit quaternion for the rotation by `angle` about the unit vector `axis` (C16):
// (cos(angle/2), sin(angle/2) axis). The axis is not renormalized here.
template <Scalar S>
inline Quaternion<S> from_axis_angle_unit(const Vec3<S>& axis, const S& angle) {
  using std::cos;
  using std::sin;
  const S half = angle / S(2);
  const S s = sin(half);
  return {S(cos(half)), s * axis.x, s * axis.y, s * axis.z};
}

// Rotate v by the unit quaternion q exactly as the lecture writes it (C16):
// v' = q (0 + v) q*, two Hamilton products. See rotate_fast for the cheaper form.
template <Scalar S>
inline Vec3<S> rotate_sandwich(const Quaternion<S>& q, const Vec3<S>& v) {
  const Quaternion<S> r = q * Quaternion<S>::from_parts(S(0), v) * conjugate(q);
  return r.vec();
}

// Rotate v by the unit quaternion q with the cheaper form (Giesen, "Rotating a single
// vector using a quaternion", 2019): t = 2 (u × v), v' = v + w t + u × t, with u the
// vector part of q. Algebraically equal to the sandwich for |q| = 1.
template <Scalar S>
inline Vec3<S> rotate_fast(const Quaternion<S>& q, const Vec3<S>& v) {
  const Vec3<S> u = q.vec();
  const Vec3<S> t = S(2) * cross(u, v);
  return v + q.w * t + cross(u, t);
}

// The library's default vector rotation by a quaternion.
template <Scalar S>
inline Vec3<S> rotate(const Quaternion<S>& q, const Vec3<S>& v) {
  return rotate_fast(q, v);
}

}  // namespace rot

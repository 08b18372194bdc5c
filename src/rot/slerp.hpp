// Interpolation of rotations: SLERP in the library's accurate form and in both of the
// lecture's forms (C18, C19), NLERP, and the element-wise matrix blend kept as the lecture's
// counter-example (C5). See conventions.hpp for the library's conventions.
//
// Shortest path: q and −q are the same rotation, and the arc from q0 to q1 on S³ is the
// shorter one (rotation angle ≤ π) when q0·q1 ≥ 0, so every function here replaces q1 by
// −q1 when q0·q1 < 0 (Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985).
// At t = 1 the result is then −q1: the same rotation as q1.
#pragma once

#include <cmath>

#include "matrix.hpp"
#include "quaternion.hpp"
#include "quaternion_exp.hpp"
#include "scalar.hpp"

namespace rot {

namespace detail {
// q1 or −q1, whichever is closer to q0 on S³ (q0·q1 ≥ 0 after the choice).
template <Scalar S>
inline Quaternion<S> shortest_path_end(const Quaternion<S>& q0, const Quaternion<S>& q1) {
  return dot(q0, q1) < S(0) ? Quaternion<S>(-q1) : q1;
}

template <Scalar S>
inline void require_finite_t(const S& t, const char* where) {
  if (!is_finite(t)) throw invalid_rotation(std::string(where) + ": parameter t is not finite");
}
}  // namespace detail

// SLERP, the library's default (Shoemake 1985, with the angle by Kahan's formula):
//   s(t) = sin((1−t)Ω)/sin Ω · q0 + sin(tΩ)/sin Ω · q1,  Ω = 2·atan2(|q0 − q1|, |q0 + q1|),
// the angle between q0 and q1 on S³ (Ω ∈ [0, π/2] after the shortest-path choice). Kahan's
// form keeps Ω accurate relative to itself for tiny Ω (acos(q0·q1) cannot resolve Ω below
// √(2u): 1.5e-8 in double) and has no trouble anywhere else. The coefficients are written
// with sinc(x) = sin x/x as (1−t)·sinc((1−t)Ω)/sinc Ω and t·sinc(tΩ)/sinc Ω, which tend to
// the linear blend 1−t, t as Ω → 0 with no 0/0 and no loss of accuracy.
// Inputs are unit quaternions. Exact at the endpoints: s(0) = q0, s(1) = ±q1 (the sign of
// the shortest path), and s(t) = q0 for every t when q1 = ±q0 (C21). Any real t
// extrapolates along the same great circle. Throws invalid_rotation for a non-finite t or a
// zero or non-finite quaternion.
template <Scalar S>
inline Quaternion<S> slerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
  using std::atan2;
  detail::require_finite_nonzero(q0, "slerp");
  detail::require_finite_nonzero(q1, "slerp");
  detail::require_finite_t(t, "slerp");
  const Quaternion<S> r = detail::shortest_path_end(q0, q1);
  if (t == S(0)) return q0;  // exact endpoint
  if (t == S(1)) return r;   // exact endpoint (the shortest-path sign of q1)
  // The chords through the scaled norm: √|q|² unscaled was 12% faster here but less
  // accurate (max over 60 000 inputs, uniform regime: float 3.67u → 3.99u, long double
  // 4.07u → 4.47u; studies/accuracy), so it was not kept.
  const S omega = S(S(2) * S(atan2(norm(Quaternion<S>(q0 - r)), norm(Quaternion<S>(q0 + r)))));
  if (omega == S(0)) return q0;  // q1 = ±q0 exactly (|q0 − r| = 0): s(t) = q0 (C21)
  const S u = S(S(1) - t);
  const S sinc_omega = detail::sinc(omega);
  const S a = S(u * detail::sinc(S(u * omega)) / sinc_omega);
  const S b = S(t * detail::sinc(S(t * omega)) / sinc_omega);
  return {S(a * q0.w + b * r.w), S(a * q0.x + b * r.x), S(a * q0.y + b * r.y),
          S(a * q0.z + b * r.z)};
}

// SLERP in the lecture's power form (C18), written literally: s(t) = (r q⁻¹)^t q, with
// q = q0, r = ±q1 (the shortest path), and q^t = [cos tθ, u sin tθ] (pow in
// quaternion_exp.hpp, angle by atan2). C21 (q1 = ±q0, θ = 0) returns q0 exactly; a θ that
// is merely tiny needs no branch, pow of a near-real quaternion is accurate. Not exact at the
// endpoints (s(1) is r q⁻¹ q, rounded): kept to measure the lecture's formula against the
// library's slerp.
template <Scalar S>
inline Quaternion<S> slerp_power(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
  detail::require_finite_nonzero(q0, "slerp_power");
  detail::require_finite_nonzero(q1, "slerp_power");
  detail::require_finite_t(t, "slerp_power");
  const Quaternion<S> r = detail::shortest_path_end(q0, q1);
  if (r == q0) return q0;  // C21: q1 = ±q0 means θ = 0 and s(t) = q0 (r q⁻¹ would round to ≈ 1)
  return Quaternion<S>(pow(Quaternion<S>(r * inverse(q0)), t) * q0);
}

// SLERP in the lecture's sine form (C19), written literally:
//   s(t) = (sin((1−t)θ) q + sin(tθ) r) / sin θ,  cos θ = q·r,
// with r = ±q1 (shortest path). θ = acos(q·r) as the lecture says — with its √(2u) floor,
// which is the point of keeping this form. The 4D dot of two rounded unit quaternions can
// exceed 1 by a few u, where acos is NaN; it is clamped to 1. C21: for q1 = ±q0 (θ = 0)
// s(t) = q0 is returned exactly; when sin θ is 0 otherwise (q·r rounds to 1) the formula is
// 0/0 and its limit q0 is returned too.
template <Scalar S>
inline Quaternion<S> slerp_sine(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
  using std::acos;
  using std::sin;
  detail::require_finite_nonzero(q0, "slerp_sine");
  detail::require_finite_nonzero(q1, "slerp_sine");
  detail::require_finite_t(t, "slerp_sine");
  const Quaternion<S> r = detail::shortest_path_end(q0, q1);
  if (r == q0) return q0;  // C21: q1 = ±q0 means θ = 0 (q·q rounds to 1 − few u, not 1)
  S c = dot(q0, r);
  if (c > S(1)) c = S(1);  // rounding pushed q·r above 1: acos would be NaN
  const S theta = acos(c);
  const S st = sin(theta);
  if (st == S(0)) return q0;  // θ = 0: the 0/0 of C21, whose limit is q0
  const S a = S(S(sin(S(S(S(1) - t) * theta))) / st);
  const S b = S(S(sin(S(t * theta))) / st);
  return {S(a * q0.w + b * r.w), S(a * q0.x + b * r.x), S(a * q0.y + b * r.y),
          S(a * q0.z + b * r.z)};
}

// NLERP: the linear blend (1−t) q0 + t r, r = ±q1 (shortest path), normalized. Not constant
// speed, but the same path as slerp. The blend is never zero for t ∈ [0, 1] since q0·r ≥ 0;
// exact endpoints are returned as is (normalizing a unit quaternion would round it).
// Throws invalid_rotation if the blend is zero (only possible extrapolating, t ∉ [0, 1]).
template <Scalar S>
inline Quaternion<S> nlerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
  detail::require_finite_nonzero(q0, "nlerp");
  detail::require_finite_nonzero(q1, "nlerp");
  detail::require_finite_t(t, "nlerp");
  const Quaternion<S> r = detail::shortest_path_end(q0, q1);
  if (t == S(0)) return q0;  // exact endpoint
  if (t == S(1)) return r;   // exact endpoint
  const S u = S(S(1) - t);
  return normalize(Quaternion<S>{S(u * q0.w + t * r.w), S(u * q0.x + t * r.x),
                                 S(u * q0.y + t * r.y), S(u * q0.z + t * r.z)});
}

// Element-wise interpolation of two matrices, (1−t) M0 + t M1: the lecture's counter-example
// (C5) — the result is in general neither orthonormal nor of determinant 1 (the half-way
// blend of a half turn and the identity is singular). Kept to demonstrate it, not to use.
template <Scalar S>
inline Mat3<S> lerp_matrix(const Mat3<S>& m0, const Mat3<S>& m1, const S& t) {
  const S u = S(S(1) - t);
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = S(u * m0.m[i][j] + t * m1.m[i][j]);
  return r;
}

}  // namespace rot

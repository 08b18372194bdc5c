// The lecture's formulas, written as the lecture (docs/lecture-claims.md) writes them:
// the subjects of its claims' proofs by example (rotcheck prove, claims), of their laws
// (properties) and of their cost and accuracy (studies). They are not the library: rot's
// operations for the same jobs are rot::rotate(q, v) and rot::slerp, each held to the
// accuracy goal (within 2u of the correctly rounded floor in double, studies/accuracy).
// These are kept literally, with the error the formula has — which is what the claims are
// about — and so they live here, outside src/rot and namespace rot, as the naive forms of
// studies/accuracy/naive.hpp do (issue 19).
// Conventions: src/rot/conventions.hpp (Hamilton product, active rotations).
#pragma once

#include <cmath>

#include "rot/quaternion.hpp"
#include "rot/quaternion_exp.hpp"
#include "rot/scalar.hpp"
#include "rot/slerp.hpp"
#include "rot/vec3.hpp"

namespace lecture {

using rot::Quaternion;
using rot::Scalar;
using rot::Vec3;

// The Hamilton product as the lecture writes it (C12, counted in C24): 16 multiplications and
// 12 additions, each rounded (the peers' p * q, Eigen's and glm's). rot's operator* and
// rot::compose evaluate the same product compensated in double (quaternion.hpp); the forms
// below are built on this one, so that they keep the error the lecture's formulas have.
template <Scalar S>
inline Quaternion<S> hamilton(const Quaternion<S>& p, const Quaternion<S>& q) {
  return rot::detail::hamilton_plain(p, q);
}

// Rotate v by the unit quaternion q exactly as the lecture writes it (C16):
// v' = q (0 + v) q*, two Hamilton products. See rotate_fast for the cheaper form.
template <Scalar S>
inline Vec3<S> rotate_sandwich(const Quaternion<S>& q, const Vec3<S>& v) {
  const Quaternion<S> r = hamilton(hamilton(q, Quaternion<S>::from_parts(S(0), v)), conjugate(q));
  return r.vec();
}

// Rotate v by the unit quaternion q with the cheaper form (Giesen, "Rotating a single
// vector using a quaternion", 2019): t = 2 (u × v), v' = v + w t + u × t, with u the
// vector part of q. Algebraically equal to the sandwich for |q| = 1. The peers' q * v
// (Eigen's bit for bit), evaluated plainly: up to ~5u in double where rot::rotate, the value
// of the same formula rounded once per component, stays within 1u.
template <Scalar S>
inline Vec3<S> rotate_fast(const Quaternion<S>& q, const Vec3<S>& v) {
  return rot::detail::rotate_plain(q, v);
}

// SLERP in the lecture's power form (C18), written literally: s(t) = (r q⁻¹)^t q, with
// q = q0, r = ±q1 (the shortest path), and q^t = [cos tθ, u sin tθ] (rot::pow, angle by
// atan2). C21 (q1 = ±q0, θ = 0) returns q0 exactly; a θ that is merely tiny needs no branch,
// pow of a near-real quaternion is accurate. Not exact at the endpoints (s(1) is r q⁻¹ q,
// rounded): kept to measure the lecture's formula against the library's slerp.
template <Scalar S>
inline Quaternion<S> slerp_power(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
  rot::detail::require_finite_nonzero(q0, "slerp_power");
  rot::detail::require_finite_nonzero(q1, "slerp_power");
  rot::detail::require_finite_t(t, "slerp_power");
  const Quaternion<S> r = rot::detail::shortest_path_end(q0, q1);
  if (r == q0) return q0;  // C21: q1 = ±q0 means θ = 0 and s(t) = q0 (r q⁻¹ would round to ≈ 1)
  return hamilton(rot::pow(hamilton(r, rot::inverse(q0)), t), q0);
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
  rot::detail::require_finite_nonzero(q0, "slerp_sine");
  rot::detail::require_finite_nonzero(q1, "slerp_sine");
  rot::detail::require_finite_t(t, "slerp_sine");
  const Quaternion<S> r = rot::detail::shortest_path_end(q0, q1);
  if (r == q0) return q0;  // C21: q1 = ±q0 means θ = 0 (q·q rounds to 1 − few u, not 1)
  S c = dot(q0, r);
  if (c > S(1)) c = S(1);  // rounding pushed q·r above 1: acos would be NaN
  const S theta = acos(c);
  const S st = sin(theta);
  if (st == S(0)) return q0;  // θ = 0: the 0/0 of C21, whose limit is q0
  const S arg_a = S(S(S(1) - t) * theta), arg_b = S(t * theta);
  rot::detail::require_finite_arguments(arg_a, arg_b, "slerp_sine");
  const S a = S(S(sin(arg_a)) / st);
  const S b = S(S(sin(arg_b)) / st);
  return {S(a * q0.w + b * r.w), S(a * q0.x + b * r.x), S(a * q0.y + b * r.y),
          S(a * q0.z + b * r.z)};
}

}  // namespace lecture

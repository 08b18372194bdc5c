// exp, log and pow of general (not only unit) quaternions, the lecture's q^t (C18).
// See conventions.hpp for the library's conventions.
//
// For q = w + V with V = |V| N (N a unit vector):
//   exp(q)   = e^w (cos|V| + N sin|V|),
//   log(q)   = ln|q| + N φ,          φ = atan2(|V|, w) ∈ [0, π]  (the principal logarithm),
//   pow(q,t) = |q|^t (cos tφ + N sin tφ) = exp(t log q).
// The angle φ is always taken by atan2 of the vector norm and the scalar part, never by
// acos(w/|q|): acos cannot resolve angles below √(2u) and is ill-conditioned near 0 and π
// (Kahan, "How futile are mindless assessments of roundoff in floating-point computation?",
// 2006). The factors sin|V|/|V| and φ/|V| are formed as quotients of an accurately computed
// function value and the accurately computed |V| (vec3.hpp norm, overflow- and
// underflow-free), so they keep full relative accuracy for every |V| > 0 down to subnormals:
// sin x = x and atan2(x, w) = x/w exactly in floating point once x is tiny; only |V| = 0
// exactly needs its limit, given by a branch.
#pragma once

#include <cmath>

#include "quaternion.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

namespace detail {
// sin(x)/x for x ≥ 0, with the limit 1 at x = 0. For x > 0 the quotient of sin x (faithful)
// and x (exact) is accurate to ~2u for every x, tiny ones included (sin x rounds to x there),
// so no series is needed; only x = 0 is a 0/0.
template <Scalar S>
inline S sinc(const S& x) {
  using std::sin;
  if (x == S(0)) return S(1);  // the 0/0 limit
  return S(S(sin(x)) / x);
}
}  // namespace detail

// exp(q) = e^w (cos|V|, sin|V| · V/|V|). Throws invalid_rotation for a non-finite q.
template <Scalar S>
inline Quaternion<S> exp(const Quaternion<S>& q) {
  using std::cos;
  using std::exp;
  if (!is_finite(q.w) || !is_finite(q.x) || !is_finite(q.y) || !is_finite(q.z))
    throw invalid_rotation("exp: quaternion has a non-finite component");
  const Vec3<S> v = q.vec();
  const S theta = norm(v);
  const S ew = exp(q.w);
  const S k = S(ew * detail::sinc(theta));  // e^w sin|V|/|V|, e^w at |V| = 0
  return {S(ew * S(cos(theta))), S(k * v.x), S(k * v.y), S(k * v.z)};
}

// log(q) = ln|q| + φ V/|V| with φ = atan2(|V|, w) ∈ [0, π], the principal logarithm.
// Throws invalid_rotation for a zero or non-finite q (log 0 does not exist).
// For a real negative q (V = 0, w < 0) every ln|q| + π N with |N| = 1 is a logarithm; we
// return the one with N = i = (1, 0, 0), the convention of conversions for an arbitrary
// axis (axis_angle.hpp).
template <Scalar S>
inline Quaternion<S> log(const Quaternion<S>& q) {
  using std::atan2;
  using std::log;
  detail::require_finite_nonzero(q, "log");
  const Vec3<S> v = q.vec();
  const S n = norm(v);
  const S ln_norm = log(norm(q));
  if (n == S(0)) {  // real q: no axis; the angle is 0 (w > 0) or π (w < 0, axis i chosen)
    if (q.w > S(0)) return {ln_norm, S(0), S(0), S(0)};
    return {ln_norm, pi<S>(), S(0), S(0)};
  }
  const S k = S(S(atan2(n, q.w)) / n);  // φ/|V|; = 1/w to full accuracy for tiny |V|
  return {ln_norm, S(k * v.x), S(k * v.y), S(k * v.z)};
}

// pow(q, t) = |q|^t (cos tφ, sin tφ · V/|V|), φ = atan2(|V|, w): the lecture's
// q^t = [cos tθ, u sin tθ] for a unit q = [cos θ, u sin θ] (C18), for any real t.
// Equal to exp(t log q) but with one trigonometric pair less. pow(q, 0) is exactly 1.
// Throws invalid_rotation for a zero or non-finite q, or a non-finite t.
// For a real negative q the axis i is used, as in log.
template <Scalar S>
inline Quaternion<S> pow(const Quaternion<S>& q, const S& t) {
  using std::atan2;
  using std::cos;
  using std::pow;
  using std::sin;
  detail::require_finite_nonzero(q, "pow");
  if (!is_finite(t)) throw invalid_rotation("pow: exponent is not finite");
  const Vec3<S> v = q.vec();
  const S n = norm(v);
  const S r = pow(norm(q), t);
  if (n == S(0)) {  // real q: |q|^t for w > 0; for w < 0, (−1)^t = cos πt + i sin πt
    if (q.w > S(0)) return {r, S(0), S(0), S(0)};
    const S a = S(t * pi<S>());
    return {S(r * S(cos(a))), S(r * S(sin(a))), S(0), S(0)};
  }
  const S phi = atan2(n, q.w);
  const S a = S(t * phi);
  // sin(tφ)/|V|: the quotient of two accurately computed values, accurate for tiny |V|.
  const S k = S(r * S(S(sin(a)) / n));
  return {S(r * S(cos(a))), S(k * v.x), S(k * v.y), S(k * v.z)};
}

}  // namespace rot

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
#include <limits>
#include <type_traits>

#include "double_double.hpp"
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

// atan2(|V|, w)/|V| = k · k_scale, k a double-double (relative error ~2^-100), k_scale a
// power of two (1 but for a tiny |V| with w < 0, below), for a double quaternion
// (w, V), V ≠ 0; false where the double-double path does not apply (|w| or |V| beyond
// [2^-400, 2^400], or the quotient would overflow), and the caller takes the plain formula.
// The plain quotient S(atan2(n, w))/n has four roundings — |V| (~1.5u, vec3.hpp), atan2
// (≤ 1 ulp of φ, which is 2u absolute for φ ∈ [1, 2)), the division — ≈ 3.5u relative,
// measured (studies/accuracy: log 3.98u, floor 0.98u; the rotation vector 11.1u at |v| ≈ π,
// floor 2.78u). Here |V| is the double-double root of exact squares and φ the
// double-double atan2 (double_double.hpp), so the only rounding left is the caller's last.
//  * |V| < 2^-30 |w|, w > 0: atan(t)/t = 1 − t²/3 + … with t = |V|/w, and t²/3 < 2^-61,
//    so the quotient is 1/w (as a double-double, from the exact remainder 1 − (1/w)·w);
//    this covers tiny angles without squaring components that would underflow.
//  * otherwise |V| and |w| are within 2^30 of each other, and one power-of-two scaling of V
//    (exact) keeps every square and error term normal.
// S is double or a wrapper that gives its bits (dd::is_binary64_v), as for the helpers below.
template <class S>
inline bool atan2_over_norm_dd(const S& w, const S& x, const S& y, const S& z, dd::DDT<S>& k,
                               S& k_scale) {
  using std::abs;
  using DD = dd::DDT<S>;
  const S aw = abs(w);
  S m = abs(x);
  if (abs(y) > m) m = abs(y);
  if (abs(z) > m) m = abs(z);
  // A power of two that brings the largest component to [1, 2), exactly, only when needed
  // (an exponent read off m, not arithmetic).
  S scale = S(1);
  if (!dd::in_range(m)) {
    if (!(m > S(0)) || !(m <= std::numeric_limits<S>::max())) return false;
    scale = S(std::ldexp(1.0, -std::ilogb(static_cast<double>(m))));
  }
  const DD n2 = dd::sum_of_squares(S(x * scale), S(y * scale), S(z * scale));
  const DD ns = dd::sqrt(n2);
  const DD n{S(ns.hi / scale), S(ns.lo / scale)};  // |V|, exact rescaling (lo may go subnormal)
  k_scale = S(1);
  if (w > S(0) && n.hi < S(S(0x1p-30) * aw)) {
    if (!dd::in_range(aw)) return false;
    const S r = S(1) / aw;
    const DD p = dd::two_prod(r, aw);
    k = dd::fast_two_sum(r, S(S(S(S(1) - p.hi) - p.lo) / aw));
    return true;
  }
  const S big = n.hi > aw ? n.hi : aw;
  if (!dd::in_range(big) || !(n.hi >= S(0x1p-1000))) return false;
  if (n.hi < S(0x1p-400)) {
    // w < 0 and a tiny |V| (log of a rotation near 2π): the quotient ~π/|V| would overflow
    // the split of the products below (2^27 |k| > max for |k| > 2^996) and give NaN. The
    // quotient is formed for 2^600 |V| instead (exact), and the caller scales its products
    // back by 2^600 (exact: k v ~ π is far from overflow).
    k_scale = S(0x1p600);
    k = dd::div(dd::atan2(n, w), DD{S(n.hi * S(0x1p600)), S(n.lo * S(0x1p600))});
    return true;
  }
  k = dd::div(dd::atan2(n, w), n);
  return true;
}

// For a double vector v with λ|v| > ¼ (λ = ½ or 1): the double-doubles c = cos(λ|v|) and
// k = sin(λ|v|)/|v|, so that (c, k v) = exp(λ v) as a quaternion. false where |v|'s
// components leave [2^-400, 2^400] (the caller then takes the plain formula).
// Why: the plain |v| (vec3.hpp, ~1.5u) is an absolute error of up to ~5u in the angle
// λ|v| ≤ π/2·…, and c = cos(λ|v|) inherits it (measured: the rotation vector → quaternion
// 7.45u near π, floor 1.54u; exp 4.79u, floor 0.82u). Here |v| is the double-double root of
// exact squares, h = λ|v| = h₁ + h₂ exactly, and
//   cos h = cos h₁ − h₂ sin h₁,  sin h = sin h₁ + h₂ cos h₁   (+ O(h₂²), h₂² ≤ 2^-104 h²),
// so what is left is libm's rounding of cos h₁ and sin h₁ (≤ 1 ulp, glibc) and the
// caller's final rounding of each component.
template <class S>
inline bool cos_sinc_dd(const S& x, const S& y, const S& z, const S& lambda, dd::DDT<S>& c,
                        dd::DDT<S>& k) {
  using std::abs;
  using std::cos;
  using std::sin;
  S m = abs(x);
  if (abs(y) > m) m = abs(y);
  if (abs(z) > m) m = abs(z);
  if (!dd::in_range(m)) return false;
  const dd::DDT<S> n = dd::sqrt(dd::sum_of_squares(x, y, z));
  const S h1 = lambda * n.hi, h2 = lambda * n.lo;  // exact: λ is a power of two
  const S sh = sin(h1), ch = cos(h1);
  c = dd::two_sum(ch, S(-h2 * sh));  // c.hi: cos h rounded once (after libm's cos h₁)
  k = dd::div(dd::two_sum(sh, S(h2 * ch)), n);
  return true;
}

// k·v rounded once (k a double-double): the product's error term ≤ 2^-100 |k v|, then one
// rounding of the sum.
template <class S>
inline S mul_round(const dd::DDT<S>& k, const S& v) {
  if constexpr (dd::has_fast_fma) {
    using std::fma;
    return fma(k.hi, v, S(k.lo * v));
  } else {
    const dd::DDT<S> p = dd::two_prod(k.hi, v);
    return p.hi + S(p.lo + S(k.lo * v));
  }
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
  if constexpr (detail::dd::is_binary64_v<S>) {
    // The metric is relative to |exp q| = e^w; the plain formula's error (4.8u, from |V|
    // and the roundings of sin|V|/|V|, see cos_sinc_dd) scales with the angle |V|, so
    // below |V| = ¼ it is under ~0.8u and the double-double is paid for only above.
    detail::dd::DDT<S> c, k;
    if (theta > S(0.25) && detail::cos_sinc_dd(v.x, v.y, v.z, S(1), c, k)) {
      if (q.w == S(0))  // e^0 = 1: no rounding of the factor (the pure quaternion of a rotation)
        return {c.hi, detail::mul_round(k, v.x), detail::mul_round(k, v.y), detail::mul_round(k, v.z)};
      const S ew = exp(q.w);
      k = detail::dd::mul(k, ew);
      return {S(ew * c.hi), detail::mul_round(k, v.x), detail::mul_round(k, v.y), detail::mul_round(k, v.z)};
    }
  }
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
  S ln_norm;
  if constexpr (detail::dd::is_binary64_v<S>) {
    // ln|q| of a near-unit q is ≈ |q| − 1, a few u: the ~1.5u of the rounded |q| is all of
    // it, an absolute error that no final rounding explains (the floor is ≈ 0). From the
    // exact |q|² = s (double-double), ln|q| = ½ log1p(s − 1) with s − 1 exact (Sterbenz,
    // s.hi ∈ [½, 2]): log1p's ≤ 1 ulp of a ~u value is ~u².
    using std::log1p;
    const detail::dd::DDT<S> s3 = detail::dd::sum_of_squares(q.x, q.y, q.z);
    const detail::dd::DDT<S> ww = detail::dd::two_prod(q.w, q.w);
    const detail::dd::DDT<S> s = detail::dd::add(s3, ww);
    if (s.hi >= S(0.5) && s.hi <= S(2))
      ln_norm = S(0.5) * S(log1p(S(S(s.hi - S(1)) + s.lo)));
    else
      ln_norm = log(norm(q));
  } else {
    ln_norm = log(norm(q));
  }
  if (n == S(0)) {  // real q: no axis; the angle is 0 (w > 0) or π (w < 0, axis i chosen)
    if (q.w > S(0)) return {ln_norm, S(0), S(0), S(0)};
    return {ln_norm, pi<S>(), S(0), S(0)};
  }
  if constexpr (detail::dd::is_binary64_v<S>) {
    // The metric of log is relative (the vector part is half the rotation vector), so the
    // quotient's ≈ 3.5u of the plain formula counts in every regime: double-double always.
    detail::dd::DDT<S> kk;
    S ks;
    if (detail::atan2_over_norm_dd(q.w, v.x, v.y, v.z, kk, ks))
      return {ln_norm, S(detail::mul_round(kk, v.x) * ks), S(detail::mul_round(kk, v.y) * ks),
              S(detail::mul_round(kk, v.z) * ks)};
  } else if constexpr (std::is_same_v<S, float>) {
    // float: the plain formula in double (≈ 3.5 · 2^-53 relative), rounded once to float.
    const double nd = norm(Vec3<double>{v.x, v.y, v.z});
    const double kd = std::atan2(nd, double(q.w)) / nd;
    return {ln_norm, float(kd * double(v.x)), float(kd * double(v.y)), float(kd * double(v.z))};
  }
  const S k = S(S(atan2(n, q.w)) / n);  // φ/|V|; = 1/w to full accuracy for tiny |V|
  return {ln_norm, S(k * v.x), S(k * v.y), S(k * v.z)};
}

namespace detail {
// pow's angle tφ and modulus |q|^t: both finite for moderate t, but either overflows for a t
// large enough (|q| ≠ 1, or |t|·φ beyond the largest finite value), where cos and sin of ±∞
// or ∞·0 would turn the result into NaN without a word.
template <Scalar S>
inline void require_finite_power(const S& angle, const S& modulus) {
  if (!is_finite(angle)) throw invalid_rotation("pow: exponent t is too large: t times the angle of q overflows");
  if (!is_finite(modulus)) throw invalid_rotation("pow: exponent t is too large: |q|^t overflows");
}
}  // namespace detail

// pow(q, t) = |q|^t (cos tφ, sin tφ · V/|V|), φ = atan2(|V|, w): the lecture's
// q^t = [cos tθ, u sin tθ] for a unit q = [cos θ, u sin θ] (C18), for any real t.
// Equal to exp(t log q) but with one trigonometric pair less. pow(q, 0) is exactly 1.
// Throws invalid_rotation for a zero or non-finite q, a non-finite t, or a t so large that
// tφ or |q|^t overflows. For a real negative q the axis i is used, as in log.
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
    if (q.w > S(0)) {
      detail::require_finite_power(S(0), r);
      return {r, S(0), S(0), S(0)};
    }
    const S a = S(t * pi<S>());
    detail::require_finite_power(a, r);
    return {S(r * S(cos(a))), S(r * S(sin(a))), S(0), S(0)};
  }
  const S phi = atan2(n, q.w);
  const S a = S(t * phi);
  detail::require_finite_power(a, r);
  // sin(tφ)/|V|: the quotient of two accurately computed values, accurate for tiny |V|.
  const S k = S(r * S(S(sin(a)) / n));
  return {S(r * S(cos(a))), S(k * v.x), S(k * v.y), S(k * v.z)};
}

}  // namespace rot

// Interpolation of rotations: SLERP in the library's accurate form, NLERP, and the
// element-wise matrix blend kept as the lecture's counter-example (C5). The lecture's two
// SLERP formulas as written (C18, C19) are lecture::slerp_power and lecture::slerp_sine
// (src/lecture/forms.hpp), outside the library. See conventions.hpp for the library's conventions.
//
// Shortest path: q and −q are the same rotation, and the arc from q0 to q1 on S³ is the
// shorter one (rotation angle ≤ π) when q0·q1 ≥ 0, so every function here replaces q1 by
// −q1 when q0·q1 < 0 (Shoemake, "Animating rotation with quaternion curves", SIGGRAPH 1985).
// At t = 1 the result is then −q1: the same rotation as q1.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "compensated.hpp"
#include "double_double.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "quaternion_exp.hpp"
#include "scalar.hpp"

namespace rot {

namespace detail {
// q1 or −q1, whichever is closer to q0 on S³ (q0·q1 ≥ 0 after the choice). As q1 times
// ±1 (exact: the same bits as −q1, signed zeros included) chosen by detail::select, not by
// a jump: the sign is data-dependent, and the jump's mispredictions and the copy of q1 it
// stored and reloaded cost slerp ~10 ns (studies/bench).
template <Scalar S>
inline Quaternion<S> shortest_path_end(const Quaternion<S>& q0, const Quaternion<S>& q1) {
  const S sign = detail::select(dot(q0, q1) < S(0), S(-1), S(1));
  return {S(sign * q1.w), S(sign * q1.x), S(sign * q1.y), S(sign * q1.z)};
}

// −1 if x < 0, else +1 (also for −0), as an exact ±1; without a jump for the IEEE types
// (copysign of x + 0, which is +0 for x = −0): the sign is data-dependent, and a jump and
// the copy of q1 it stored and reloaded cost slerp ~10 ns (studies/bench).
template <Scalar S>
inline S sign_of(const S& x) {
  if constexpr (std::is_floating_point_v<S>) {
    return std::copysign(S(1), S(x + S(0)));
  } else {
    return x < S(0) ? S(-1) : S(1);
  }
}

template <Scalar S>
inline void require_finite_t(const S& t, const char* where) {
  if (!is_finite(t)) throw invalid_rotation(std::string(where) + ": parameter t is not finite");
}

// The arguments (1 − t)·Ω and t·Ω of the two sines: finite for every finite t but one so large
// (|t| near the largest finite value) that the product overflows, where sin(±∞) would turn the
// result into NaN without a word.
template <Scalar S>
inline void require_finite_arguments(const S& a, const S& b, const char* where) {
  if (!is_finite(a) || !is_finite(b))
    throw invalid_rotation(std::string(where) + ": parameter t is too large: t times the angle between the quaternions overflows");
}

// The weights of slerp from Ω by the sinc form, with the chords through the scaled norm
// (neither overflows nor underflows for any finite input). The rare path of slerp below:
// taken when |q0 − r|² or |q0 + r|² leaves the range where its rounding is relative
// (q1 = ±q0 exactly, or components so close that their squared differences underflow).
template <Scalar S>
[[gnu::noinline]] Quaternion<S> slerp_scaled(const Quaternion<S>& q0, const Quaternion<S>& r, const S& t) {
  using std::atan2;
  const S omega = S(S(2) * S(atan2(norm(Quaternion<S>(q0 - r)), norm(Quaternion<S>(q0 + r)))));
  if (omega == S(0)) return q0;  // q1 = ±q0 exactly (|q0 − r| = 0): s(t) = q0 (C21)
  const S u = S(S(1) - t);
  const S sinc_omega = detail::sinc(omega);
  const S ua = S(u * omega), ta = S(t * omega);
  detail::require_finite_arguments(ua, ta, "slerp");
  const S a = S(u * detail::sinc(ua) / sinc_omega);
  const S b = S(t * detail::sinc(ta) / sinc_omega);
  return {S(a * q0.w + b * r.w), S(a * q0.x + b * r.x), S(a * q0.y + b * r.y),
          S(a * q0.z + b * r.z)};
}
}  // namespace detail

// SLERP, the library's default (Shoemake 1985):
//   s(t) = sin((1−t)Ω)/sin Ω · q0 + sin(tΩ)/sin Ω · r,
// Ω ∈ [0, π/2] the angle between q0 and r = ±q1 on S³ (the shortest path, q0·r ≥ 0). Ω is
// taken where its formula is well-conditioned (Kahan, "How futile are mindless assessments
// of roundoff", 2006):
//  * near q0 (|q0·q1| ≥ 0.7, Ω ≤ 0.80), and always for long double, from the chords:
//    Ω = 2·atan(ρ/σ), ρ = |q0 − r|, σ = |q0 + r| (≤ 1 ulp-level relative error down to the
//    smallest Ω; acos(q0·q1) cannot resolve Ω below √(2u), 1.5e-8 in double), and
//    1/sin Ω = (1 + x²)/(2x) with x = ρ/σ = tan(Ω/2): no third sine and no 0/0 as Ω → 0;
//  * elsewhere, for float and double, Ω = acos(|q0·q1|) and 1/sin Ω = 1/√((1−d)(1+d)),
//    d = |q0·q1| < 0.7: there sin Ω > 0.71, so acos amplifies the dot's rounding (≤ 2u
//    absolute) at most 1.4×. This path is ~1.2× faster: the chords' division and square
//    root sit on the chain before the libm call (studies/bench, slerp: 1.10–1.16× Eigen's
//    time with the chords everywhere, 0.88–1.05× with this path).
// 1/sin Ω is a factor common to both weights: its rounding scales the result by a few u
// but does not rotate it. In double the products by it and the combination of q0 and q1 are
// compensated (detail::compensated::weighted_sum), which leaves libm's two sines and Ω; float
// and long double round them as written. The measured error of every scalar, against MPFR
// and against the peers' slerp on the same inputs, is in studies/accuracy (operation slerp);
// its history in studies/accuracy/HISTORY.md. long double takes the chords everywhere: its
// acos path measured 4.38u against the chords' 3.92u over 10⁵ uniform pairs.
// Inputs are unit quaternions. Exact at the endpoints: s(0) = q0, s(1) = ±q1 (the sign of
// the shortest path), and s(t) = q0 for every t when q1 = ±q0 (C21). Any real t
// extrapolates along the same great circle (the angle tΩ is rounded: far out, |t| ≫ 1/u, the
// two sines no longer belong to one angle and the result leaves the unit sphere). Throws
// invalid_rotation for a non-finite t, for a t so large that tΩ overflows, or for a zero or
// non-finite quaternion.
template <Scalar S>
inline Quaternion<S> slerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
  using std::abs;
  using std::acos;
  using std::atan;
  using std::sin;
  detail::require_finite_nonzero(q0, "slerp");
  detail::require_finite_nonzero(q1, "slerp");
  detail::require_finite_t(t, "slerp");
  const S d = dot(q0, q1);
  const S sign = detail::sign_of(d);  // −1 iff q0·q1 < 0: r = sign·q1, exactly
  const Quaternion<S> r{S(sign * q1.w), S(sign * q1.x), S(sign * q1.y), S(sign * q1.z)};
  if (t == S(0)) return q0;  // exact endpoint
  if (t == S(1)) return r;   // exact endpoint (the shortest-path sign of q1)
  if constexpr (!is_ieee_binary_v<S>) {
    return detail::slerp_scaled(q0, r, t);  // multiprecision: no fixed exponent range
  } else {
    constexpr bool acos_path = std::numeric_limits<S>::digits <= 53;  // float and double
    const S ad = abs(d);
    S omega, k;
    if (acos_path && ad < S(0.7)) {
      omega = S(acos(ad));
      k = S(S(1) / sqrt_no_errno(S(S(S(1) - ad) * S(S(1) + ad))));
    } else {
      const S dd = squared_norm(Quaternion<S>(q0 - r)), ss = squared_norm(Quaternion<S>(q0 + r));
      // ρ², σ² unscaled while their rounding is relative: ρ² ≥ min/ε (a subnormal square's
      // absolute error ≤ min·u is then below u·ε of ρ²) and σ² ≤ max/4 (no overflow).
      // Otherwise — q1 = ±q0 exactly (ρ = 0, where k would be ∞), near-equal inputs whose
      // differences underflow when squared, or inputs far from unit — the scaled path.
      // (For tiny Ω the coefficients hardly depend on x: sin(tΩ)·k → t whatever x is, so
      // even a subnormal ρ² of few bits would do; the threshold is the conservative one.)
      const S lo = std::numeric_limits<S>::min() / std::numeric_limits<S>::epsilon();
      const S hi = std::numeric_limits<S>::max() / S(4);
      if (!(dd >= lo && ss <= hi)) return detail::slerp_scaled(q0, r, t);
      const S x = sqrt_no_errno(S(dd / ss));  // tan(Ω/2) = ρ/σ ≤ 1 (to rounding)
      omega = S(S(2) * S(atan(x)));
      k = S(S(S(1) + S(x * x)) / S(S(2) * x));  // 1/sin Ω = (1 + tan²)/(2 tan)
    }
    const S arg_a = S(S(S(1) - t) * omega), arg_b = S(t * omega);
    detail::require_finite_arguments(arg_a, arg_b, "slerp");
    const S sin_a = S(sin(arg_a)), sin_b = S(sin(arg_b));
    if constexpr (detail::dd::is_binary64_v<S>) {
      // The weights' two products by k and the combination, compensated: with them rounded
      // separately, the weights' roundings were what kept slerp above its floor + 2u
      // (studies/accuracy/HISTORY.md).
      const S a0 = sin_a;
      const S b0 = S(sign * sin_b);  // b0·q1 = sin(tΩ)·r, exactly
      const S p[4] = {q0.w, q0.x, q0.y, q0.z}, q[4] = {q1.w, q1.x, q1.y, q1.z};
      S out[4];
#if defined(__x86_64__) && defined(__GNUC__)
      if constexpr (std::is_same_v<S, double>) {
        if (__builtin_expect(detail::compensated::avx2::available, 1)) {
          detail::compensated::avx2::weighted_sum(a0, b0, k, p, q, out);
          return {out[0], out[1], out[2], out[3]};
        }
      }
#endif
      detail::compensated::weighted_sum(a0, b0, k, p, q, out);
      return {out[0], out[1], out[2], out[3]};
    } else {
      const S a = S(sin_a * k);
      const S b = S(sin_b * S(sign * k));  // b·r = (±b)·q1, exactly
      return {S(a * q0.w + b * q1.w), S(a * q0.x + b * q1.x), S(a * q0.y + b * q1.y),
              S(a * q0.z + b * q1.z)};
    }
  }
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

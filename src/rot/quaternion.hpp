// Quaternion<S>: the full quaternion algebra (not only unit quaternions), after the
// lecture's definitions C10–C15. See conventions.hpp for the library's conventions.
#pragma once

#include <cfloat>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "compensated.hpp"
#include "double_double.hpp"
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

namespace detail {
// The Hamilton product (C12) evaluated plainly: for Q = a + V, Q' = a' + V',
//   QQ' = aa' − V·V' + aV' + a'V + V×V',
// written out component by component: 16 multiplications and 12 additions (C24), the peers'
// p * q (Eigen's and glm's). operator* takes it for the scalars and inputs that are not
// compensated (below); the lecture's product as written (lecture::hamilton, src/lecture/forms.hpp)
// names it.
template <Scalar S>
inline Quaternion<S> hamilton_plain(const Quaternion<S>& p, const Quaternion<S>& q) {
  return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z,
          p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
          p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x,
          p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}

template <Scalar S>
inline S max_abs(const Quaternion<S>& q) {
  using std::abs;
  S m = abs(q.w);
  if (abs(q.x) > m) m = abs(q.x);
  if (abs(q.y) > m) m = abs(q.y);
  if (abs(q.z) > m) m = abs(q.z);
  return m;
}
}  // namespace detail

// The library's Hamilton product (C12), the value of QQ' = aa' − V·V' + aV' + a'V + V×V'
// (for any quaternions, not only unit ones). In double it is evaluated with compensated
// arithmetic (compensated::hamilton: each component's four products split by FMA and summed
// by TwoSum), rounded once per component: within the correctly rounded floor (studies/accuracy,
// compose_quaternion), where the plain 16 multiplications and 12 additions (the peers' p * q)
// reach 4.3u near the half turn; the cost is in studies/bench (quat_mul). Components above
// 2^500, NaN, infinity and the other scalars take the plain form (detail::hamilton_plain).
template <Scalar S>
inline Quaternion<S> operator*(const Quaternion<S>& p, const Quaternion<S>& q) {
  if constexpr (detail::dd::is_binary64_v<S>) {
    namespace c = detail::compensated;
#if defined(__x86_64__) && defined(__GNUC__)
    if constexpr (std::is_same_v<S, double>) {
      if (__builtin_expect(c::avx2::available, 1)) {
        // The lanes read p and q where they are (w, x, y, z contiguous, asserted below).
        static_assert(std::is_standard_layout_v<Quaternion<double>> && sizeof(Quaternion<double>) == 4 * sizeof(double));
        Quaternion<double> r;
        if (__builtin_expect(c::avx2::product_in_range(&p.w, &q.w, &r.w), 1)) return r;
        return detail::hamilton_plain(p, q);
      }
    }
#endif
    if (c::in_product_range(detail::max_abs(p), detail::max_abs(q))) {
      const S pa[4] = {p.w, p.x, p.y, p.z}, qa[4] = {q.w, q.x, q.y, q.z};
      S r[4];
      c::hamilton(pa, qa, r);
      return {r[0], r[1], r[2], r[3]};
    }
  }
  return detail::hamilton_plain(p, q);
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
// The exact check of require_finite_nonzero, out of line: it throws naming what is wrong,
// or returns when q was fine after all (huge finite components whose sum overflowed).
template <Scalar S>
[[gnu::noinline, gnu::cold]] void check_finite_nonzero(const Quaternion<S>& q, const char* where) {
  if (!is_finite(q.w) || !is_finite(q.x) || !is_finite(q.y) || !is_finite(q.z))
    throw invalid_rotation(std::string(where) + ": quaternion has a non-finite component");
  if (q.w == S(0) && q.x == S(0) && q.y == S(0) && q.z == S(0))
    throw invalid_rotation(std::string(where) + ": quaternion is zero");
}

// Throws invalid_rotation, naming `where` and the problem, for a zero or non-finite q. For
// the IEEE types one test on |w| + |x| + |y| + |z| (NaN and ∞ propagate through the sum,
// and it is 0 only for q = 0) decides the common case; the eight tests and the message
// building inlined in every caller cost slerp 8 ns, 15% (studies/bench).
template <Scalar S>
inline void require_finite_nonzero(const Quaternion<S>& q, const char* where) {
  if constexpr (std::is_floating_point_v<S>) {
    using std::abs;
    const S sum = S(S(abs(q.w) + abs(q.x)) + S(abs(q.y) + abs(q.z)));
    if (sum > S(0) && sum <= std::numeric_limits<S>::max()) [[likely]]
      return;
  }
  check_finite_nonzero(q, where);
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
// quaternion.
//  * float: |Q|², 1/|Q| and the products in double, where the squares of floats are exact
//    and cannot overflow or underflow; one rounding to float at the end (≈ 0.5u per
//    component, the double roundings before it are 2^-29 of a float ulp).
//  * double, long double, near unit norm (||Q|² − 1| < √ε, every chain renormalized
//    after each product): Q·(1 + c) with c = 1/|Q| − 1 from t = |Q|² − 1 computed without
//    rounding error that matters (near_unit_normalize): each component is the correctly
//    rounded q_i/|Q| but within 2^-20 ulp of a tie. q_i / √|Q|² rounded |Q|² and √ to the
//    coarse grid of doubles around 1 (spacing u below 1, 2u above), so a product off unit
//    norm by a few u was scaled by one of a few factors 1 + k·u whose rounding is a smooth
//    function of q: its angle errors added up coherently along a renormalized chain and
//    doubled the chain's drift (studies/drift/README.md, "Renormalized quaternions"),
//    and it left |Q| ≈ 1 + u/2 on average.
//  * double, long double, elsewhere: q_i / √|Q|², as Eigen's normalized(), with the rounding
//    errors of the three additions of |Q|² added back (squared_norm_compensated). When |Q|² over- or
//    underflows, Q is first scaled by a power of two (exact), so the result is the one the
//    same formula gives without exponent limits (Mascarenhas, "Fast and accurate
//    normalization of vectors and quaternions", 2016, discusses the issue). The common case
//    costs one square root and four divisions: the earlier scaling by the largest component
//    (four more divisions, and not exact) made it 2.5× slower than the peers
//    (studies/bench, normalize).
//  * Other scalars (multiprecision, counted): scaled by the largest component, then q_i / |q|.
namespace detail {
// The rare paths of normalize, out of line: a call inside normalize made GCC spill the live
// registers around it, and the reload after the 8-byte spills stalled every call (store
// forwarding), which cost 2× Eigen's time (studies/bench, normalize).
template <Scalar S>
[[noreturn, gnu::noinline, gnu::cold]] void throw_cannot_normalize(const Quaternion<S>& q) {
  require_finite_nonzero(q, "normalize");  // throws, naming what is wrong
  throw invalid_rotation("normalize: quaternion has a non-finite component or is zero");
}

// |q|² for normalize's far-from-unit path: the four rounded squares summed in pairs,
// (w² + x²) + (y² + z²), with the rounding error of each of the three additions recovered
// exactly (TwoSum, Knuth) and added back. Bound (u the unit roundoff): the squares round
// with relative errors δ_i, |δ_i| ≤ u; the sum s + e of the TwoSums is Σ fl(q_i²) exactly,
// the e terms are ≤ u·|partial sums| and their own roundings O(u²), so the result is
// Σ q_i²(1 + δ_i)(1 + δ), |δ| ≤ u: relative error ≤ 2u + O(u²), against γ₃ ≈ 3u for the
// plain pairwise sum. Then q_i/√|q|² has ≤ u + u + u (half of |q|²'s, the square root's, the
// quotient's) + O(u²). Measured (studies/accuracy, peers_normalize, 10⁶ inputs per regime):
// the plain pairwise sum and Eigen's (x² + z²) + (y² + w²), the same bound, took turns being
// the larger of the two maxima (2.69u / 2.83u uniform, 2.93u / 2.78u near unit, 071208c);
// with the additions' errors recovered rot's maximum is below both in every regime (the
// table "Speed beside accuracy", studies/bench/README.md). Fifteen additions and subtractions
// where the plain sum has three (six of them in two SSE2 lanes, for the two pairs), off the
// divider that bounds the throughput (studies/bench, normalize).
template <Scalar S>
inline S squared_norm_compensated(const Quaternion<S>& q) {
#if defined(__SSE2__)
  if constexpr (std::is_same_v<S, double>) {  // the same operations, the two pairs in two lanes
    const __m128d a = _mm_set_pd(q.y * q.y, q.w * q.w), b = _mm_set_pd(q.z * q.z, q.x * q.x);
    const __m128d s12 = _mm_add_pd(a, b);
    const __m128d bb = _mm_sub_pd(s12, a);
    const __m128d e12 = _mm_add_pd(_mm_sub_pd(a, _mm_sub_pd(s12, bb)), _mm_sub_pd(b, bb));
    const double s1 = _mm_cvtsd_f64(s12), s2 = _mm_cvtsd_f64(_mm_unpackhi_pd(s12, s12));
    const double e1 = _mm_cvtsd_f64(e12), e2 = _mm_cvtsd_f64(_mm_unpackhi_pd(e12, e12));
    const double s = s1 + s2, b3 = s - s1, e3 = (s1 - (s - b3)) + (s2 - b3);
    return s + ((e1 + e2) + e3);
  }
#endif
  const S p0 = S(q.w * q.w), p1 = S(q.x * q.x), p2 = S(q.y * q.y), p3 = S(q.z * q.z);
  const S s1 = S(p0 + p1), b1 = S(s1 - p0), e1 = S(S(p0 - S(s1 - b1)) + S(p1 - b1));
  const S s2 = S(p2 + p3), b2 = S(s2 - p2), e2 = S(S(p2 - S(s2 - b2)) + S(p3 - b2));
  const S s = S(s1 + s2), b3 = S(s - s1), e3 = S(S(s1 - S(s - b3)) + S(s2 - b3));
  return S(s + S(S(e1 + e2) + e3));
}

// q / |q| for a finite, non-zero q whose |q|² over- or underflows: scaled first by a power of
// two (exact), so the result is the one of the same formula without exponent limits.
template <Scalar S>
[[gnu::noinline]] Quaternion<S> normalize_scaled(const Quaternion<S>& q) {
  using std::frexp;
  using std::ldexp;
  detail::require_finite_nonzero(q, "normalize");
  int e = 0;
  (void)frexp(detail::max_abs(q), &e);  // max_abs = f · 2^e, f in [1/2, 1)
  const Quaternion<S> s{S(ldexp(q.w, -e)), S(ldexp(q.x, -e)), S(ldexp(q.y, -e)), S(ldexp(q.z, -e))};
  const S n = sqrt_no_errno(squared_norm_compensated(s));
  return {S(s.w / n), S(s.x / n), S(s.y / n), S(s.z / n)};
}

// t = |q|² − 1 for an IEEE binary S (p significand bits) with an absolute error below
// 2^-(p+g−4) (2^-74 for double, g below) when every |q_i| ≤ 1 + 2^-g, as for any q with
// |t| < √ε — far below u —, and without FMA (a libm call on plain x86-64,
// whose register spills cost normalize 2×, see above). Each q_i is split exactly as
// a_i + b_i with a_i = (q_i + C) − C on the grid 2^-g, g = ⌊(p−3)/2⌋ (C = 1.5·2^(p−1−g);
// Veltkamp/Dekker's splitting with a fixed exponent): a_i has ≤ g + 1 bits, so a_i² and
// their sum A are exact (on the grid 2^-2g, ≤ 2g + 2 < p bits), and so is A − 1; |b_i| ≤ 2^-g−1
// is exact too (Sterbenz), and q_i² − a_i² = b_i(a_i + q_i) is a term ≤ 2^-g formed and summed
// with a few roundings of u·2^-g+2 each. A larger component makes t inexact but keeps it
// above 2^-g+1 − 2^-p+2 > √ε (or not finite), which the caller's test |t| < √ε refuses.
// Needs round-to-nearest evaluation in S itself (FLT_EVAL_METHOD 0 for double; x87 long
// double evaluates in long double).
// The sums pair (w, y) and (x, z), the lanes of the SSE2 form below, so that both give the
// same bits (Counted<double> takes the generic form).
template <Scalar S>
inline S squared_norm_minus_one(const Quaternion<S>& q) {
  constexpr int p = std::numeric_limits<S>::digits;
  constexpr int g = (p - 3) / 2;
#if defined(__SSE2__)
  if constexpr (std::is_same_v<S, double>) {  // the same operations, two lanes at a time
    const __m128d big = _mm_set1_pd(std::ldexp(1.5, p - 1 - g));
    const __m128d wx = _mm_set_pd(q.x, q.w), yz = _mm_set_pd(q.z, q.y);
    const __m128d a1 = _mm_sub_pd(_mm_add_pd(wx, big), big), a2 = _mm_sub_pd(_mm_add_pd(yz, big), big);
    const __m128d b1 = _mm_sub_pd(wx, a1), b2 = _mm_sub_pd(yz, a2);
    const __m128d hi = _mm_add_pd(_mm_mul_pd(a1, a1), _mm_mul_pd(a2, a2));  // (aw² + ay², ax² + az²)
    const __m128d lo = _mm_add_pd(_mm_mul_pd(b1, _mm_add_pd(a1, wx)), _mm_mul_pd(b2, _mm_add_pd(a2, yz)));
    const double high = (_mm_cvtsd_f64(hi) + _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi))) - 1.0;  // exact
    return high + (_mm_cvtsd_f64(lo) + _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo)));
  }
#endif
  const S big = S(std::ldexp(1.5, p - 1 - g));  // exact: a power of two times 3/2
  const S aw = S(S(q.w + big) - big), ax = S(S(q.x + big) - big), ay = S(S(q.y + big) - big),
          az = S(S(q.z + big) - big);
  const S bw = S(q.w - aw), bx = S(q.x - ax), by = S(q.y - ay), bz = S(q.z - az);
  const S high = S(S(S(aw * aw + ay * ay) + S(ax * ax + az * az)) - S(1));  // exact
  const S low = S(S(bw * S(aw + q.w) + by * S(ay + q.y)) + S(bx * S(ax + q.x) + bz * S(az + q.z)));
  return S(high + low);
}

// q/|q| for |q|² = 1 + t, |t| < √ε: q_i + q_i·c with c = (1 + t)^(-1/2) − 1 =
// −t/2 + 3t²/8 − 5t³/16 + …, truncated after t² (the rest ≤ (5/16)|t|³ < ε^(3/2)/3, 2^-p/2 of
// an ulp of a component ≥ 1/4). c carries a relative error of a few u, i.e. an absolute one
// of a few u·|t|, and with t's error (above) q_i(1 + c) is known to
// 2^-20 of an ulp of q_i before its one rounding: each component is the correctly rounded
// q_i/|q| unless that quotient lies within 2^-20 ulp of a tie.
template <Scalar S>
inline Quaternion<S> near_unit_normalize(const Quaternion<S>& q, const S& t) {
  const S c = S(t * S(S(S(3) / S(8)) * t - S(S(1) / S(2))));
#if defined(__SSE2__)
  if constexpr (std::is_same_v<S, double>) {  // the same operations, two lanes at a time
    const __m128d cc = _mm_set1_pd(c);
    const __m128d wx = _mm_set_pd(q.x, q.w), yz = _mm_set_pd(q.z, q.y);
    const __m128d rwx = _mm_add_pd(wx, _mm_mul_pd(wx, cc)), ryz = _mm_add_pd(yz, _mm_mul_pd(yz, cc));
    return {_mm_cvtsd_f64(rwx), _mm_cvtsd_f64(_mm_unpackhi_pd(rwx, rwx)), _mm_cvtsd_f64(ryz),
            _mm_cvtsd_f64(_mm_unpackhi_pd(ryz, ryz))};
  }
#endif
  return {S(q.w + q.w * c), S(q.x + q.x * c), S(q.y + q.y * c), S(q.z + q.z * c)};
}
}  // namespace detail

template <Scalar S>
inline Quaternion<S> normalize(const Quaternion<S>& q) {
  using std::sqrt;
  if constexpr (std::is_same_v<S, float>) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    const double n2 = w * w + x * x + y * y + z * z;
    // n2 is finite and > 0 exactly when every component is finite and one is not zero.
    if (!(n2 > 0.0 && n2 <= std::numeric_limits<double>::max())) detail::throw_cannot_normalize(q);
    const double inv = 1.0 / sqrt_no_errno(n2);  // relative error ≤ 2^-52: far below float's u
    return {float(w * inv), float(x * inv), float(y * inv), float(z * inv)};
  } else if constexpr (is_ieee_binary_v<S>) {
#if defined(FLT_EVAL_METHOD) && (FLT_EVAL_METHOD == 0 || FLT_EVAL_METHOD == 1)
    {
      // √ε: see near_unit_normalize for why this bound makes the truncated series exact
      // enough; a NaN t (non-finite q) fails the test and reaches the checks below.
      const S t = detail::squared_norm_minus_one(q);
      using std::abs;
      if (abs(t) < S(std::ldexp(1.0, -(std::numeric_limits<S>::digits - 1) / 2))) [[likely]]
        return detail::near_unit_normalize(q, t);
    }
#endif
    const S n2 = detail::squared_norm_compensated(q);
    // No square lost to underflow is worth ε² relative to n2 ≥ min/ε²; n2 finite means none
    // overflowed.
    const S lo = std::numeric_limits<S>::min() / (std::numeric_limits<S>::epsilon() *
                                                   std::numeric_limits<S>::epsilon());
    if (!(n2 >= lo && n2 <= std::numeric_limits<S>::max())) return detail::normalize_scaled(q);
    const S n = sqrt_no_errno(n2);
#if defined(__SSE2__)
    if constexpr (std::is_same_v<S, double>) {  // the same four quotients, two per divpd
      const __m128d d = _mm_set1_pd(n);
      const __m128d wx = _mm_div_pd(_mm_set_pd(q.x, q.w), d);
      const __m128d yz = _mm_div_pd(_mm_set_pd(q.z, q.y), d);
      return {_mm_cvtsd_f64(wx), _mm_cvtsd_f64(_mm_unpackhi_pd(wx, wx)), _mm_cvtsd_f64(yz),
              _mm_cvtsd_f64(_mm_unpackhi_pd(yz, yz))};
    }
#endif
    return {S(q.w / n), S(q.x / n), S(q.y / n), S(q.z / n)};
  } else {
    detail::require_finite_nonzero(q, "normalize");
    const S m = detail::max_abs(q);
    const Quaternion<S> s = q / m;
    return s / S(sqrt(squared_norm(s)));
  }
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

namespace detail {
// The plain evaluation of rotate's formula (Giesen, "Rotating a single vector using a
// quaternion", 2019): t = 2 (u × v), v' = v + w t + u × t, with u the vector part of q.
// rotate takes it for the scalars and inputs that are not compensated (below); it is also
// the peers' q * v, which the lecture's rotate_fast (src/lecture/forms.hpp) names.
template <Scalar S>
inline Vec3<S> rotate_plain(const Quaternion<S>& q, const Vec3<S>& v) {
  const Vec3<S> u = q.vec();
  const Vec3<S> t = S(2) * cross(u, v);
  return v + q.w * t + cross(u, t);
}
}  // namespace detail

// The library's vector rotation by a quaternion: the value of the formula t = 2 (u × v),
// v' = v + w t + u × t (for any non-zero q, as the plain form), rounded once per component.
// In double the formula is evaluated with compensated arithmetic (compensated.hpp): within
// 1u of the exact value (studies/accuracy, rotate_quaternion; the plain evaluation, the
// peers' q * v, reaches 5u near the half turn), at several times the plain form's cost
// (studies/bench, quat_rotate). float is evaluated in double, whose 29 extra bits leave only
// float's final rounding. Inputs out of the compensated range (|q| > 2^200, |v| > 2^600,
// NaN, infinity) and the other scalars take the plain form. To rotate many vectors by one
// quaternion, to_matrix once then rotate(Mat3, v) is cheaper and within 2u.
template <Scalar S>
inline Vec3<S> rotate(const Quaternion<S>& q, const Vec3<S>& v) {
  if constexpr (std::is_same_v<S, float>) {
    const Vec3<double> r = detail::rotate_plain(Quaternion<double>{q.w, q.x, q.y, q.z}, Vec3<double>{v.x, v.y, v.z});
    return {float(r.x), float(r.y), float(r.z)};
  } else if constexpr (detail::dd::is_binary64_v<S>) {
    namespace c = detail::compensated;
    if (c::in_range(detail::max_abs(q), detail::max_abs(v))) {
#if defined(__x86_64__) && defined(__GNUC__)
      if constexpr (std::is_same_v<S, double>) {
        if (__builtin_expect(c::avx2::available, 1)) return c::avx2::rotate_fast(q.w, q.vec(), v);
      }
#endif
      return c::rotate_fast(q.w, q.vec(), v);
    }
  }
  return detail::rotate_plain(q, v);
}

}  // namespace rot

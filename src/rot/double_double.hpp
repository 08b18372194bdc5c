// Error-free transformations and double-double arithmetic for the few places where a
// double result must be within a fraction of an ulp of correct: where a factor's relative
// error is amplified (the rotation vector's 2·atan2(|V|, w)/|V| times a vector of length
// up to π), or where the metric is relative and the plain formula's 3–4 roundings already
// exceed the budget (log's φ/|V|). Used by convert.hpp, quaternion_exp.hpp and euler.hpp for
// double, each behind a cheap test of the regime; every other scalar keeps the generic code.
// The operations are templates over the scalar T so that the wrappers of double that must
// give its bits (Counted<double>, counted.hpp) run — and count — the same operations: T is a
// 53-bit IEEE binary type (is_binary64_v below). Math is called unqualified after
// `using std::...` so that the wrapper's overloads are found by ADL.
//
// A double-double x = hi + lo with |lo| ≤ ½ ulp(hi) carries 106 bits. The operations below
// are the "sloppy" ones of Dekker (T. J. Dekker, "A floating-point technique for extending
// the available precision", Numer. Math. 18, 1971) and of Bailey's QD library (Hida, Li &
// Bailey, "Library for double-double and quad-double arithmetic", 2007): each has a relative
// error of a few 2^-104 — far below the u = 2^-53 of the final rounding, which is all that
// matters here. They assume no overflow or underflow in the error terms: callers take them
// only for magnitudes in [2^-450, 2^450] (checked where they are called).
#pragma once

#include <cmath>
#include <limits>

#include "scalar.hpp"

namespace rot::detail::dd {

// The scalars of the double-double paths: double, and the wrappers that take double's code
// paths (is_ieee_binary, scalar.hpp) with its 53-bit significand — the split constant
// 2^27 + 1, the thresholds and the 2^-104 error terms below are those of binary64.
template <class S>
inline constexpr bool is_binary64_v = is_ieee_binary_v<S> && std::numeric_limits<S>::digits == 53;

// std::fma is one instruction only where the target has FMA (-mfma, -march=haswell, ...);
// at the default -O2 for x86-64 it is a call to libm, which also makes GCC spill every live
// xmm register around it. Dekker's split product (17 flops, no call) is cheaper there.
#if defined(__FMA__) || defined(FP_FAST_FMA)
inline constexpr bool has_fast_fma = true;
#else
inline constexpr bool has_fast_fma = false;
#endif

template <class T>
struct DDT {
  T hi, lo;
};
using DD = DDT<double>;

// s + e = a + b exactly (Knuth's TwoSum, 6 flops, no ordering needed).
template <class T>
inline DDT<T> two_sum(const T& a, const T& b) {
  const T s = a + b;
  const T bb = s - a;
  return {s, T(T(a - T(s - bb)) + T(b - bb))};
}

// s + e = a + b exactly for |a| ≥ |b| (or a = 0) (Dekker's FastTwoSum, 3 flops).
template <class T>
inline DDT<T> fast_two_sum(const T& a, const T& b) {
  const T s = a + b;
  return {s, T(b - T(s - a))};
}

// Veltkamp's split: a = hi + lo with both halves of ≤ 26 bits, so that products of halves
// are exact. 2^27 + 1 times |a| must not overflow: |a| < 2^996.
template <class T>
inline DDT<T> split(const T& a) {
  const T c = T(134217729.0) * a;  // 2^27 + 1
  const T hi = c - T(c - a);
  return {hi, T(a - hi)};
}

// p + e = a·b exactly (with FMA: e = fma(a, b, −p); otherwise Dekker's TwoProduct).
template <class T>
inline DDT<T> two_prod(const T& a, const T& b) {
  const T p = a * b;
  if constexpr (has_fast_fma) {
    using std::fma;
    return {p, T(fma(a, b, T(-p)))};
  } else {
    const DDT<T> x = split(a), y = split(b);
    return {p, T(T(T(T(x.hi * y.hi - p) + T(x.hi * y.lo)) + T(x.lo * y.hi)) + T(x.lo * y.lo))};
  }
}

template <class T>
inline DDT<T> add(const DDT<T>& a, const DDT<T>& b) {
  const DDT<T> s = two_sum(a.hi, b.hi);
  return fast_two_sum(s.hi, T(T(s.lo + a.lo) + b.lo));
}

template <class T>
inline DDT<T> sub(const DDT<T>& a, const DDT<T>& b) {
  return add(a, DDT<T>{T(-b.hi), T(-b.lo)});
}

template <class T>
inline DDT<T> mul(const DDT<T>& a, const T& b) {
  const DDT<T> p = two_prod(a.hi, b);
  return fast_two_sum(p.hi, T(p.lo + T(a.lo * b)));
}

template <class T>
inline DDT<T> mul(const DDT<T>& a, const DDT<T>& b) {
  const DDT<T> p = two_prod(a.hi, b.hi);
  return fast_two_sum(p.hi, T(p.lo + T(T(a.hi * b.lo) + T(a.lo * b.hi))));
}

// a / b: the double quotient q, then the remainder a − q b (exact in its leading part,
// Sterbenz) divided once more.
template <class T>
inline DDT<T> div(const DDT<T>& a, const DDT<T>& b) {
  const T q = a.hi / b.hi;
  const DDT<T> p = two_prod(q, b.hi);
  const T r = T(T(T(a.hi - p.hi) - p.lo) + a.lo) - T(q * b.lo);
  return fast_two_sum(q, T(r / b.hi));
}

// √a for a > 0: the double root s, then one Newton step on the remainder a − s².
template <class T>
inline DDT<T> sqrt(const DDT<T>& a) {
  using std::sqrt;
  const T s = sqrt(a.hi);
  const DDT<T> p = two_prod(s, s);
  const T r = T(T(a.hi - p.hi) - p.lo) + a.lo;
  return fast_two_sum(s, T(r / T(T(2) * s)));
}

// x² + y² + z² to 2^-104 relative: exact squares, summed with TwoSum.
template <class T>
inline DDT<T> sum_of_squares(const T& x, const T& y, const T& z) {
  const DDT<T> a = two_prod(x, x), b = two_prod(y, y), c = two_prod(z, z);
  const DDT<T> s = two_sum(a.hi, b.hi);
  const DDT<T> t = two_sum(s.hi, c.hi);
  return fast_two_sum(t.hi, T(t.lo + T(s.lo + T(T(a.lo + b.lo) + c.lo))));
}

// |(x, y, z)| for double-double components, to a few 2^-104 relative: the squares of the
// hi parts exact, the cross terms 2·hi·lo at first order (the lo² terms are below 2^-106
// relative), a double-double root.
template <class T>
inline DDT<T> norm(const DDT<T>& x, const DDT<T>& y, const DDT<T>& z) {
  const DDT<T> sq = sum_of_squares(x.hi, y.hi, z.hi);
  const T cross_terms = T(T(2) * T(T(T(x.hi * x.lo) + T(y.hi * y.lo)) + T(z.hi * z.lo)));
  return dd::sqrt(fast_two_sum(sq.hi, T(sq.lo + cross_terms)));
}

inline constexpr DD pi_over_2_d{1.5707963267948966, 6.123233995736766e-17};
inline constexpr DD pi_d{3.141592653589793, 1.2246467991473532e-16};
// π/2 and π as double-doubles of T (data, not computation).
template <class T>
inline DDT<T> pi_over_2() {
  return {T(pi_over_2_d.hi), T(pi_over_2_d.lo)};
}
template <class T>
inline DDT<T> pi() {
  return {T(pi_d.hi), T(pi_d.lo)};
}

// atan(t) for 0 ≤ t ≤ 1 (t a double-double), to a relative error of ~2^-100 — for tiny t
// too (for j = 0 below the result is t + t³P, relative). The table method of libm atan
// (e.g. Gal & Bachelis, "An accurate elementary mathematical library for the IEEE floating
// point standard", TOMS 1991): with c = j/16 nearest to t,
//   atan t = atan c + atan r,   r = (t − c)/(1 + t c),   |r| ≤ 1/32,
// and atan r = r − r³/3 + r⁵/5 − … to r¹¹: the first term left out, r¹³/13 ≤ 2^-65/13, is
// below 2^-60 relative to r and to atan c (≥ 1/16 for j ≥ 1). Only r and atan c need the
// double-double; the tail r³(−1/3 + …) ≤ r/3072 is summed in double (its error ≤ 2^-63 r).
// t − c is exact (Sterbenz: t ∈ [c/2, 2c] for j ≥ 1).
template <class T>
inline DDT<T> atan(const DDT<T>& t) {
  // atan(j/16) to 106 bits (mpmath at 300 bits, rounded to nearest twice).
  static constexpr DD table[17] = {
      {0.0, 0.0},
      {0.06241880999595735, -1.5490756308295046e-18},
      {0.12435499454676144, -3.1253241424539383e-18},
      {0.18534794999569476, 4.180692268843079e-18},
      {0.24497866312686414, 1.0698755618734451e-17},
      {0.3028848683749714, -1.1010827903001369e-17},
      {0.35877067027057225, -2.4623815582638635e-17},
      {0.4124104415973873, -1.587652227770689e-17},
      {0.4636476090008061, 2.2698777452961687e-17},
      {0.5123894603107377, -2.5462781472855804e-17},
      {0.5585993153435624, -5.4556305485916264e-18},
      {0.6022873461349642, 2.950430737228402e-17},
      {0.6435011087932844, 1.5834785051444286e-17},
      {0.6823165548747481, 6.943223671560008e-18},
      {0.7188299996216245, -2.1478388444456983e-17},
      {0.7531512809621944, -2.4256934659182068e-17},
      {0.7853981633974483, 3.061616997868383e-17},
  };
  int j = static_cast<int>(static_cast<double>(T(t.hi * T(16)) + T(0.5)));
  if (j > 16) j = 16;  // t rounded just above 1
  const T c = T(static_cast<double>(j)) / T(16);
  const DDT<T> num = two_sum(T(t.hi - c), t.lo);
  const DDT<T> ct = two_prod(c, t.hi);
  const DDT<T> den = fast_two_sum(T(1), T(ct.hi + T(ct.lo + T(c * t.lo))));
  const DDT<T> r = j == 0 ? t : div(num, den);
  const T r2 = r.hi * r.hi;
  // The coefficients ±1/(2i+1) are literals (rounded once, as the double constants).
  const T tail =
      T(r.hi * r2) *
      T(T(-1) / T(3) +
        T(r2 * T(T(1) / T(5) +
                 T(r2 * T(T(-1) / T(7) + T(r2 * T(T(1) / T(9) + T(r2 * T(T(-1) / T(11))))))))));
  const DDT<T> a{T(table[j].hi), T(table[j].lo)};
  const DDT<T> s = two_sum(a.hi, r.hi);
  return fast_two_sum(s.hi, T(s.lo + T(a.lo + T(r.lo + tail))));
}

// atan2(n, w) ∈ [0, π] for n ≥ 0 (a double-double) and w (a double), not both 0: atan of
// the smaller over the larger, reflected about π/4 and π/2 (both reflections exact in
// double-double).
template <class T>
inline DDT<T> atan2(const DDT<T>& n, const T& w) {
  using std::abs;
  const T aw = abs(w);
  DDT<T> phi = n.hi <= aw ? atan(div(n, DDT<T>{aw, T(0)}))
                          : sub(pi_over_2<T>(), atan(div(DDT<T>{aw, T(0)}, n)));
  if (w < T(0)) phi = sub(pi<T>(), phi);
  return phi;
}

// Whether every error term of the operations above stays a normal number and no split
// overflows, for operands of magnitude ≤ m, down to 2^-450 (squares down to 2^-900, their
// error terms down to 2^-1006 > 2^-1022).
template <class T>
inline bool in_range(const T& m) {
  return m >= T(0x1p-450) && m <= T(0x1p450);
}

}  // namespace rot::detail::dd

// Error-free transformations and double-double arithmetic for the few places where a
// double result must be within a fraction of an ulp of correct: where a factor's relative
// error is amplified (the rotation vector's 2·atan2(|V|, w)/|V| times a vector of length
// up to π), or where the metric is relative and the plain formula's 3–4 roundings already
// exceed the budget (log's φ/|V|). Used by convert.hpp and quaternion_exp.hpp for double
// only, each behind a cheap test of the regime; every other scalar keeps the generic code.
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

namespace rot::detail::dd {

// std::fma is one instruction only where the target has FMA (-mfma, -march=haswell, ...);
// at the default -O2 for x86-64 it is a call to libm, which also makes GCC spill every live
// xmm register around it. Dekker's split product (17 flops, no call) is cheaper there.
#if defined(__FMA__) || defined(FP_FAST_FMA)
inline constexpr bool has_fast_fma = true;
#else
inline constexpr bool has_fast_fma = false;
#endif

struct DD {
  double hi, lo;
};

// s + e = a + b exactly (Knuth's TwoSum, 6 flops, no ordering needed).
inline DD two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

// s + e = a + b exactly for |a| ≥ |b| (or a = 0) (Dekker's FastTwoSum, 3 flops).
inline DD fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// Veltkamp's split: a = hi + lo with both halves of ≤ 26 bits, so that products of halves
// are exact. 2^27 + 1 times |a| must not overflow: |a| < 2^996.
inline DD split(double a) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double hi = c - (c - a);
  return {hi, a - hi};
}

// p + e = a·b exactly (with FMA: e = fma(a, b, −p); otherwise Dekker's TwoProduct).
inline DD two_prod(double a, double b) {
  const double p = a * b;
  if constexpr (has_fast_fma) {
    return {p, std::fma(a, b, -p)};
  } else {
    const DD x = split(a), y = split(b);
    return {p, ((x.hi * y.hi - p) + x.hi * y.lo + x.lo * y.hi) + x.lo * y.lo};
  }
}

inline DD add(const DD& a, const DD& b) {
  const DD s = two_sum(a.hi, b.hi);
  return fast_two_sum(s.hi, s.lo + a.lo + b.lo);
}

inline DD sub(const DD& a, const DD& b) { return add(a, DD{-b.hi, -b.lo}); }

inline DD mul(const DD& a, double b) {
  const DD p = two_prod(a.hi, b);
  return fast_two_sum(p.hi, p.lo + a.lo * b);
}

inline DD mul(const DD& a, const DD& b) {
  const DD p = two_prod(a.hi, b.hi);
  return fast_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

// a / b: the double quotient q, then the remainder a − q b (exact in its leading part,
// Sterbenz) divided once more.
inline DD div(const DD& a, const DD& b) {
  const double q = a.hi / b.hi;
  const DD p = two_prod(q, b.hi);
  const double r = ((a.hi - p.hi) - p.lo + a.lo) - q * b.lo;
  return fast_two_sum(q, r / b.hi);
}

// √a for a > 0: the double root s, then one Newton step on the remainder a − s².
inline DD sqrt(const DD& a) {
  const double s = std::sqrt(a.hi);
  const DD p = two_prod(s, s);
  const double r = ((a.hi - p.hi) - p.lo) + a.lo;
  return fast_two_sum(s, r / (2.0 * s));
}

// x² + y² + z² to 2^-104 relative: exact squares, summed with TwoSum.
inline DD sum_of_squares(double x, double y, double z) {
  const DD a = two_prod(x, x), b = two_prod(y, y), c = two_prod(z, z);
  const DD s = two_sum(a.hi, b.hi);
  const DD t = two_sum(s.hi, c.hi);
  return fast_two_sum(t.hi, t.lo + (s.lo + (a.lo + b.lo + c.lo)));
}

inline constexpr DD pi_over_2{1.5707963267948966, 6.123233995736766e-17};
inline constexpr DD pi{3.141592653589793, 1.2246467991473532e-16};

// atan(t) for 0 ≤ t ≤ 1 (t a double-double), to a relative error of ~2^-100 — for tiny t
// too (for j = 0 below the result is t + t³P, relative). The table method of libm atan
// (e.g. Gal & Bachelis, "An accurate elementary mathematical library for the IEEE floating
// point standard", TOMS 1991): with c = j/16 nearest to t,
//   atan t = atan c + atan r,   r = (t − c)/(1 + t c),   |r| ≤ 1/32,
// and atan r = r − r³/3 + r⁵/5 − … to r¹¹: the first term left out, r¹³/13 ≤ 2^-65/13, is
// below 2^-60 relative to r and to atan c (≥ 1/16 for j ≥ 1). Only r and atan c need the
// double-double; the tail r³(−1/3 + …) ≤ r/3072 is summed in double (its error ≤ 2^-63 r).
// t − c is exact (Sterbenz: t ∈ [c/2, 2c] for j ≥ 1).
inline DD atan(const DD& t) {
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
  int j = int(t.hi * 16.0 + 0.5);
  if (j > 16) j = 16;  // t rounded just above 1
  const double c = double(j) / 16.0;
  const DD num = two_sum(t.hi - c, t.lo);
  const DD ct = two_prod(c, t.hi);
  const DD den = fast_two_sum(1.0, ct.hi + (ct.lo + c * t.lo));
  const DD r = j == 0 ? t : div(num, den);
  const double r2 = r.hi * r.hi;
  const double tail =
      r.hi * r2 *
      (-1.0 / 3.0 + r2 * (1.0 / 5.0 + r2 * (-1.0 / 7.0 + r2 * (1.0 / 9.0 + r2 * (-1.0 / 11.0)))));
  const DD& a = table[j];
  const DD s = two_sum(a.hi, r.hi);
  return fast_two_sum(s.hi, s.lo + (a.lo + (r.lo + tail)));
}

// atan2(n, w) ∈ [0, π] for n ≥ 0 (a double-double) and w (a double), not both 0: atan of
// the smaller over the larger, reflected about π/4 and π/2 (both reflections exact in
// double-double).
inline DD atan2(const DD& n, double w) {
  const double aw = std::abs(w);
  DD phi = n.hi <= aw ? atan(div(n, DD{aw, 0.0})) : sub(pi_over_2, atan(div(DD{aw, 0.0}, n)));
  if (w < 0.0) phi = sub(pi, phi);
  return phi;
}

// Whether every error term of the operations above stays a normal number and no split
// overflows, for operands of magnitude ≤ m, down to 2^-450 (squares down to 2^-900, their
// error terms down to 2^-1006 > 2^-1022).
inline bool in_range(double m) { return m >= 0x1p-450 && m <= 0x1p450; }

}  // namespace rot::detail::dd

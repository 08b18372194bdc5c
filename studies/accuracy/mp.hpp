// The reference scalar of the accuracy and lecture studies: 256-bit MPFR (77 decimal digits,
// 259 bits), with stack storage (no heap allocation per temporary) and expression templates
// off, as everywhere in the project. It is its own type (allocate_stack), distinct from the
// tests' mpfr_256, so that the specialisation of rot::constants below belongs to these
// studies alone: the primary template derives π as 4·atan(1), a 10 µs MPFR call that the
// library makes on every to_euler, slerp, ... and that would dominate the reference cost.
#pragma once

#include <cmath>

#include <boost/multiprecision/mpfr.hpp>

#include "rot/scalar.hpp"

namespace rot_study {
using Mp = boost::multiprecision::number<
    boost::multiprecision::mpfr_float_backend<77, boost::multiprecision::allocate_stack>,
    boost::multiprecision::et_off>;

// π correctly rounded to Mp, computed once (mpfr_const_pi; MPFR caches it per thread).
inline const Mp& mp_pi() {
  static const Mp value = [] {
    Mp r;
    mpfr_const_pi(r.backend().data(), MPFR_RNDN);
    return r;
  }();
  return value;
}

// The exact value of a float, double or long double as an Mp (every such value is
// representable in 259 bits: the conversion is exact).
template <class S>
Mp promote(const S& x) {
  return Mp(x);
}

template <class T>
double to_double(const T& x) {
  return static_cast<double>(x);
}
}  // namespace rot_study

// atan2 for the reference type, found by argument-dependent lookup from the library's generic
// code (rot::to_euler, to_axis_angle, angular_distance, slerp, ...): a non-template overload
// in the type's namespace is preferred to Boost's template, which calls mpfr_atan2. That call
// costs ~15 µs at 259 bits (MPFR evaluates atan by binary splitting; sin_cos costs 2 µs),
// and was 80% of the reference cost of every operation with an angle output.
//
// The method: a seed θ0 = atan2 in double of the operands scaled by a common power of two
// (exact), then one correction. With (s0, c0) = sin_cos(θ0) in Mp, the exact angle is
// θ = θ0 + atan(t), t = (y c0 − x s0) / (x c0 + y s0) = tan(θ − θ0). glibc's atan2 is within
// 2 ulp, so |θ − θ0| ≤ 2^-50 (relatively, for small θ), and the series atan t = t − t³/3 +
// t⁵/5 truncated after t⁵ leaves |t|⁷/7 ≤ 2^-352 — far below the 2^-259 of Mp. The numerator
// is a cancellation of two nearly equal products, each rounded once at 259 bits (fmms): its
// absolute error is ~2^-259 r with r = hypot(x, y), so the result is within a few ulps of the
// correctly rounded atan2 (tests/accuracy_test.cpp checks it against mpfr_atan2). Zero,
// infinite and NaN operands, and a seed that underflows, go to mpfr_atan2 unchanged.
namespace boost::multiprecision {
inline rot_study::Mp atan2(const rot_study::Mp& y, const rot_study::Mp& x) {
  mpfr_srcptr yp = y.backend().data();
  mpfr_srcptr xp = x.backend().data();
  rot_study::Mp r;
  mpfr_ptr rp = r.backend().data();
  if (!mpfr_regular_p(yp) || !mpfr_regular_p(xp)) {
    mpfr_atan2(rp, yp, xp, MPFR_RNDN);
    return r;
  }
  // The significands rounded to double, in [1/2, 1], with their exponents (the exponent
  // of the rounded value: rounding may carry into the next power of two), both scaled by
  // 2^-e (exact) so the larger is in [1/2, 1]. The smaller may underflow in double only when
  // the exponents differ by more than ~1000; the seed is then 0 or ±π and t = y/x
  // (|t| < 2^-1000) is handled by the same correction.
  long ey = 0, ex = 0;
  const double my = mpfr_get_d_2exp(&ey, yp, MPFR_RNDN);
  const double mx = mpfr_get_d_2exp(&ex, xp, MPFR_RNDN);
  const long e = ey > ex ? ey : ex;
  const double ys = std::ldexp(my, static_cast<int>(ey - e));
  const double xs = std::ldexp(mx, static_cast<int>(ex - e));
  const double seed = std::atan2(ys, xs);
  rot_study::Mp t0, s0, c0, num, den, t, t2, acc;
  mpfr_set_d(t0.backend().data(), seed, MPFR_RNDN);
  mpfr_sin_cos(s0.backend().data(), c0.backend().data(), t0.backend().data(), MPFR_RNDN);
  mpfr_fmms(num.backend().data(), yp, c0.backend().data(), xp, s0.backend().data(), MPFR_RNDN);
  mpfr_fmma(den.backend().data(), xp, c0.backend().data(), yp, s0.backend().data(), MPFR_RNDN);
  if (!mpfr_regular_p(den.backend().data()) || mpfr_sgn(den.backend().data()) <= 0) {
    mpfr_atan2(rp, yp, xp, MPFR_RNDN);  // cannot happen for a seed within 2^-50; kept safe
    return r;
  }
  mpfr_div(t.backend().data(), num.backend().data(), den.backend().data(), MPFR_RNDN);
  // atan t ≈ t (1 − t²/3 + t⁴/5), by Horner in t²
  mpfr_sqr(t2.backend().data(), t.backend().data(), MPFR_RNDN);
  mpfr_div_ui(acc.backend().data(), t2.backend().data(), 5, MPFR_RNDN);
  static const rot_study::Mp third = rot_study::Mp(1) / rot_study::Mp(3);
  mpfr_sub(acc.backend().data(), acc.backend().data(), third.backend().data(), MPFR_RNDN);
  mpfr_mul(acc.backend().data(), acc.backend().data(), t2.backend().data(), MPFR_RNDN);
  mpfr_add_ui(acc.backend().data(), acc.backend().data(), 1, MPFR_RNDN);
  mpfr_mul(acc.backend().data(), acc.backend().data(), t.backend().data(), MPFR_RNDN);
  mpfr_add(rp, t0.backend().data(), acc.backend().data(), MPFR_RNDN);
  return r;
}

// cos and sin for the reference type, by ADL as atan2 above. The library evaluates both of
// the same angle one after the other (Euler angles → rotation: c = cos(θ/2), s = sin(θ/2));
// MPFR's sin_cos gives both, each correctly rounded, for about the price of one sin. cos
// computes the pair and keeps the sine in a one-entry per-thread cache; sin returns it when
// asked for the same operand (bit-for-bit equal), else calls mpfr_sin. The values are the
// correctly rounded ones either way: only the cost changes.
namespace detail_sincos {
struct Cache {
  rot_study::Mp x, sin;
  bool valid = false;
};
inline Cache& cache() {
  thread_local Cache c;
  return c;
}
}  // namespace detail_sincos

inline rot_study::Mp cos(const rot_study::Mp& x) {
  rot_study::Mp c;
  detail_sincos::Cache& k = detail_sincos::cache();
  mpfr_sin_cos(k.sin.backend().data(), c.backend().data(), x.backend().data(), MPFR_RNDN);
  mpfr_set(k.x.backend().data(), x.backend().data(), MPFR_RNDN);
  k.valid = true;
  return c;
}

inline rot_study::Mp sin(const rot_study::Mp& x) {
  detail_sincos::Cache& k = detail_sincos::cache();
  if (k.valid && mpfr_equal_p(k.x.backend().data(), x.backend().data()) &&
      mpfr_signbit(k.x.backend().data()) == mpfr_signbit(x.backend().data()))
    return k.sin;
  rot_study::Mp s;
  mpfr_sin(s.backend().data(), x.backend().data(), MPFR_RNDN);
  return s;
}
}  // namespace boost::multiprecision

template <>
struct rot::constants<rot_study::Mp> {
  static rot_study::Mp pi() { return rot_study::mp_pi(); }
};

// The reference scalar of the accuracy and lecture studies: 256-bit MPFR (77 decimal digits,
// 259 bits), with stack storage (no heap allocation per temporary) and expression templates
// off, as everywhere in the project. It is its own type (allocate_stack), distinct from the
// tests' mpfr_256, so that the specialisation of rot::constants below belongs to these
// studies alone: the primary template derives π as 4·atan(1), a 10 µs MPFR call that the
// library makes on every to_euler, slerp, ... and that would dominate the reference cost.
#pragma once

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

template <>
struct rot::constants<rot_study::Mp> {
  static rot_study::Mp pi() { return rot_study::mp_pi(); }
};

// The scalar types every property runs over, in one place, and the oracle type.
//
// Quick profile (make test): float, double, long double, cpp_bin_float_50.
// Thorough profile (make properties-thorough, or ROT_PROPERTY_THOROUGH=1): MPFR 256-bit as
// well. MPFR-256 is compiled into every suite and skipped unless the thorough profile is on,
// so that `ctest -L property` lists the same tests in both profiles.
//
// The oracle is MPFR with 160 decimal digits (~532 bits): more than twice the precision of
// the most precise type under test (MPFR-256), so that its own rounding (≤ 2^-530 relative
// per operation) is invisible in errors measured in units of the tested type's epsilon.
#pragma once

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace rot_props {

using mpfr_256 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<77>,
                                               boost::multiprecision::et_off>;
using bin_float_50 = boost::multiprecision::cpp_bin_float_50;
using Oracle = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<160>,
                                             boost::multiprecision::et_off>;

// The one list of scalar types under test.
using ScalarTypes = ::testing::Types<float, double, long double, bin_float_50, mpfr_256>;

template <class T>
std::string scalar_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  else if constexpr (std::is_same_v<T, double>) return "double";
  else if constexpr (std::is_same_v<T, long double>) return "long_double";
  else if constexpr (std::is_same_v<T, bin_float_50>) return "cpp_bin_float_50";
  else if constexpr (std::is_same_v<T, mpfr_256>) return "mpfr_256";
  else return "other";
}

// Readable GoogleTest names: QuaternionAlgebra/double.productIsAssociative.
struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    return scalar_name<T>();
  }
};

// The reproducible gate: CTest sets ROT_PROPERTY_DEFAULT_RC_PARAMS (seed=<fixed>, from
// cmake/RotHelpers.cmake) for every property test; it becomes RC_PARAMS unless the user set
// RC_PARAMS (then theirs wins, as it is). RapidCheck reads RC_PARAMS once, at its first check
// (rc::detail::configuration()), which comes after this.
inline void apply_default_rc_params() {
  static const bool applied = [] {
    if (std::getenv("RC_PARAMS")) return false;
    const char* d = std::getenv("ROT_PROPERTY_DEFAULT_RC_PARAMS");
    return d && ::setenv("RC_PARAMS", d, 1) == 0;
  }();
  (void)applied;
}

// The thorough profile: ROT_PROPERTY_THOROUGH=1, or RC_PARAMS asking for ≥ 10000 cases
// (what `make properties-thorough` sets).
inline bool thorough_profile() {
  apply_default_rc_params();
  if (const char* t = std::getenv("ROT_PROPERTY_THOROUGH"); t && std::strcmp(t, "0") != 0 && *t)
    return true;
  if (const char* p = std::getenv("RC_PARAMS")) {
    if (const char* m = std::strstr(p, "max_success=")) return std::atol(m + 12) >= 10000;
  }
  return false;
}

template <class T>
constexpr bool only_thorough = std::is_same_v<T, mpfr_256>;

// Promote a value of the type under test to the oracle exactly (all types under test have
// at most 256 significand bits and exponent ranges inside MPFR's).
template <class S>
Oracle promote(const S& s) {
  if constexpr (std::is_floating_point_v<S>) return Oracle(s);
  else return Oracle(s);
}

}  // namespace rot_props

// Skips the MPFR instantiation outside the thorough profile. Used first in every TYPED_TEST.
#define ROT_PROPERTY_PROFILE_GUARD(T)                                         \
  do {                                                                        \
    if (::rot_props::only_thorough<T> && !::rot_props::thorough_profile())    \
      GTEST_SKIP() << "MPFR-256 runs in the thorough profile only";           \
  } while (0)

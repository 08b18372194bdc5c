// The scalar types every known-answer test runs over, in one place.
#pragma once

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/mpfr.hpp>
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

namespace rot_test {
using mpfr_256 = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<77>,
                                               boost::multiprecision::et_off>;
using bin_float_50 = boost::multiprecision::cpp_bin_float_50;
using ScalarTypes = ::testing::Types<float, double, long double, bin_float_50, mpfr_256>;
}  // namespace rot_test

namespace rot_test {
// Readable test names: QuaternionAlgebra/double.hamiltonTableHoldsExactly.
struct ScalarNames {
  template <class T>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<T, float>) return "float";
    else if constexpr (std::is_same_v<T, double>) return "double";
    else if constexpr (std::is_same_v<T, long double>) return "long_double";
    else if constexpr (std::is_same_v<T, bin_float_50>) return "cpp_bin_float_50";
    else if constexpr (std::is_same_v<T, mpfr_256>) return "mpfr_256";
    else return "other";
  }
};
}  // namespace rot_test

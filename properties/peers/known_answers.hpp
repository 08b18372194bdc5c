// Known-answer tests of a peer's stated conventions (<lib>_known_answers_test.cpp): each
// expected value is exact (a quarter turn, cos/sin of a multiple of π/4, ...) and the
// tolerance is k units of the scalar's ε, with k derived beside each test.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

namespace rot_kat {

// |got − want| ≤ k·ε(S), printed with the error in units of ε when it fails.
template <class S>
::testing::AssertionResult near(S got, double want, double k) {
  const double eps = static_cast<double>(std::numeric_limits<S>::epsilon());
  const double err = std::abs(static_cast<double>(got) - want);
  if (err <= k * eps) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os.precision(std::numeric_limits<S>::max_digits10);
  os << "got " << got << ", want " << want << ": " << err / eps << " eps off (bound " << k << " eps)";
  return ::testing::AssertionFailure() << os.str();
}

// sqrt(1/2), cos(π/8), sin(π/8) in double (correctly rounded); rounded again to S where used.
constexpr double half_sqrt2 = 0.70710678118654752440;
constexpr double cos_pi_8 = 0.92387953251128675613;
constexpr double sin_pi_8 = 0.38268343236508977173;

}  // namespace rot_kat

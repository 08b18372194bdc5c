// 2D rotations by unit complex numbers, the lecture's warm-up (C6–C9): multiplying z by
// e^{iθ} (modulus 1) rotates the point P(z) by θ about the origin, counter-clockwise.
// See conventions.hpp for the library's conventions.
#pragma once

#include <cmath>
#include <complex>

#include "scalar.hpp"

namespace rot {

// e^{iθ} = cos θ + i sin θ (C8 with r = 1).
template <Scalar S>
std::complex<S> rotation2d(const S& theta) {
  using std::cos;
  using std::sin;
  return {S(cos(theta)), S(sin(theta))};
}

// rot · z, written out (C7: (a + ib)(c + id) = ac − bd + i(ad + bc)) so that it is the same
// four products and two sums for every scalar type (std::complex's operator* may take a
// slower NaN-checking path for built-in types).
template <Scalar S>
std::complex<S> rotate2d(const std::complex<S>& rot, const std::complex<S>& z) {
  const S a = rot.real(), b = rot.imag(), c = z.real(), d = z.imag();
  return {S(a * c - b * d), S(a * d + b * c)};
}

// compose2d(a, b): b first, then a; for complex numbers the order does not matter (C9).
template <Scalar S>
std::complex<S> compose2d(const std::complex<S>& a, const std::complex<S>& b) {
  return rotate2d(a, b);
}

// The angle of a 2D rotation in (−π, π]: atan2(Im, Re).
template <Scalar S>
S angle2d(const std::complex<S>& rot) {
  using std::atan2;
  return atan2(rot.imag(), rot.real());
}

}  // namespace rot

// Deliberately wrong operations shared by the tests that must see the laws (or the hints)
// catch them: law_power_test.cpp (one bug per law) and hints_test.cpp (one wrong convention
// per adapter). Double precision, rot's types.
#pragma once

#include <rot/rot.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace rot::check::broken {

// SLERP in the sine form on the raw dot product, with no shortest-path sign flip: q1 and −q1
// give different paths (the longer arc when q0·q1 < 0).
inline rot::Quaternion<double> slerp_without_sign_flip(const rot::Quaternion<double>& a, const rot::Quaternion<double>& b, double t) {
  const double d = std::clamp(rot::dot(a, b), -1.0, 1.0), th = std::acos(d), s = std::sin(th);
  if (s < 1e-12) return a;
  const double wa = std::sin((1 - t) * th) / s, wb = std::sin(t * th) / s;
  return rot::normalize(rot::Quaternion<double>{wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z});
}

// The transpose of a 3×3 m[row][col]: a matrix read in the other layout.
inline std::array<std::array<double, 3>, 3> transposed(std::array<std::array<double, 3>, 3> m) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) std::swap(m[i][j], m[j][i]);
  return m;
}

}  // namespace rot::check::broken

// Uniform random rotations (Shoemake 1992, random.hpp): the rotation angle θ of a Haar-uniform
// rotation has density (1 − cos θ)/π on [0, π], CDF F(θ) = (θ − sin θ)/π, and E|w| = 4/(3π).
#pragma once

#include <rot/random.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/require.hpp"

namespace rot_props::uniform {

struct SampleStats {
  double ks = 0;        // Kolmogorov–Smirnov statistic of the angles against F
  double mean_abs_w = 0;
  int n = 0;
};

template <class S, class Impl = RotImpl>
SampleStats sample(std::uint64_t seed, int n) {
  std::mt19937_64 rng(seed);
  std::vector<double> angles;
  angles.reserve(static_cast<std::size_t>(n));
  double sum_w = 0;
  for (int i = 0; i < n; ++i) {
    const rot::Quaternion<S> q = Impl::template random_rotation<S>(rng);
    const long double w = static_cast<long double>(q.w), x = static_cast<long double>(q.x), y = static_cast<long double>(q.y), z = static_cast<long double>(q.z);
    const long double nv = std::sqrt(x * x + y * y + z * z);
    angles.push_back(static_cast<double>(2 * std::atan2(nv, std::fabs(w))));
    sum_w += static_cast<double>(std::fabs(w / std::sqrt(w * w + nv * nv)));
  }
  std::sort(angles.begin(), angles.end());
  double d = 0;
  const double pi = std::numbers::pi;
  for (int i = 0; i < n; ++i) {
    const double th = angles[static_cast<std::size_t>(i)];
    const double f = (th - std::sin(th)) / pi;
    d = std::max({d, (i + 1.0) / n - f, f - static_cast<double>(i) / n});
  }
  return {d, sum_w / n, n};
}

// The KS critical value at level α (asymptotic Kolmogorov distribution, valid for n ≥ 35):
// D_crit = √(−ln(α/2)/2)/√n.
inline double ks_critical(double alpha, int n) { return std::sqrt(-std::log(alpha / 2) / 2) / std::sqrt(static_cast<double>(n)); }

// Var |w| = E w² − (E|w|)² = 1/4 − 16/(9π²).
inline double sd_abs_w() { return std::sqrt(0.25 - 16.0 / (9.0 * std::numbers::pi * std::numbers::pi)); }

// Each case: a fresh seed, n rotations; the angle sample passes KS at α = 1e-6 and the mean
// of |w| is within 5 standard errors of 4/(3π). (The per-case levels are small so that the
// quick and the thorough profile have false-alarm rates of 1e-4 and 1e-2 at most over all
// cases; the fixed-seed test with n = 200,000 at α = 0.001 in uniform_test.cpp is the sharp one.)
template <class S, class Impl = RotImpl>
void randomRotationsAreUniform() {
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const int n = std::is_floating_point_v<S> ? 2000 : 400;
  const SampleStats s = sample<S, Impl>(seed, n);
  const double crit = ks_critical(1e-6, n);
  std::ostringstream os;
  os << "seed " << seed << ", n = " << n << ": KS D = " << s.ks << " (critical " << crit << " at alpha = 1e-6), mean |w| = " << s.mean_abs_w
     << " (expected " << 4.0 / (3.0 * std::numbers::pi) << ")";
  require(s.ks <= crit, "angle distribution is not (theta - sin theta)/pi: " + os.str());
  require(std::fabs(s.mean_abs_w - 4.0 / (3.0 * std::numbers::pi)) <= 5 * sd_abs_w() / std::sqrt(static_cast<double>(n)), "E|w| != 4/(3 pi): " + os.str());
}

}  // namespace rot_props::uniform

// Deterministic random rotations from a seeded std::mt19937_64, with our own mapping of bits
// to reals: the standard distributions are implementation-defined and differ between
// standard libraries, so they are never used. See conventions.hpp for the conventions.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "quaternion.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

namespace detail {
// The number of random bits a uniform real of type S takes: its significand digits, capped
// at the 64 bits of one mt19937_64 draw (and at least 1).
template <Scalar S>
constexpr int uniform_bits() {
  constexpr int d = std::numeric_limits<S>::digits;
  return d < 1 ? 1 : (d > 64 ? 64 : d);
}

// 2^-k exactly, built by halving (exact in any binary type with k in its exponent range).
template <Scalar S>
S pow2_neg(int k) {
  S r(1);
  const S half = S(1) / S(2);
  for (int i = 0; i < k; ++i) r = S(r * half);
  return r;
}
}  // namespace detail

// A uniform real in [0, 1): the top b bits of ONE draw of the generator as an integer k
// (b = the digits of S, capped at 64: 24 for float, 53 for double, 64 for x87 long double
// and for every multiprecision type), and the result k · 2^-b, formed exactly (k < 2^b is
// representable in S; it is built from two 32-bit halves so that no conversion from a
// 64-bit integer type is needed). The result is the same real on every platform, and the
// values of different types from the same draw agree to the precision of the smaller one:
// the double is the 64-bit value truncated to 53 bits. Every type consumes exactly one draw.
template <Scalar S>
S uniform_01(std::mt19937_64& rng) {
  constexpr int b = detail::uniform_bits<S>();
  const std::uint64_t k = static_cast<std::uint64_t>(rng()) >> (64 - b);
  const auto hi = static_cast<std::uint32_t>(k >> 32);
  const auto lo = static_cast<std::uint32_t>(k & 0xffffffffu);
  // S(hi)·2^32 + S(lo) is exact: each half is < 2^32 (exact in any type with ≥ 32 digits;
  // for float b = 24, so hi = 0 and lo < 2^24), and the sum is k < 2^b.
  const S two32 = S(S(65536) * S(65536));
  const S ks = S(S(static_cast<unsigned long>(hi)) * two32 + S(static_cast<unsigned long>(lo)));
  return S(ks * detail::pow2_neg<S>(b));
}

// A uniform unit vector on S² by Archimedes' hat-box theorem: z uniform in [−1, 1),
// φ uniform in [0, 2π), (√(1 − z²) cos φ, √(1 − z²) sin φ, z), with 1 − z² formed as
// (1 − z)(1 + z) to avoid cancellation near the poles. Two draws.
template <Scalar S>
Vec3<S> random_unit_vector(std::mt19937_64& rng) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S z = S(S(2) * uniform_01<S>(rng) - S(1));
  const S phi = S(S(2) * pi<S>() * uniform_01<S>(rng));
  const S r = sqrt(S(S(S(1) - z) * S(S(1) + z)));
  return {S(r * S(cos(phi))), S(r * S(sin(phi))), z};
}

// A uniform random rotation (Haar measure on SO(3)) by Shoemake's method (K. Shoemake,
// "Uniform random rotations", Graphics Gems III, 1992, urot.c): three uniforms u1, u2, u3,
//   r1 = √(1 − u1), r2 = √u1, θ1 = 2π u2, θ2 = 2π u3,
//   (x, y, z, w) = (r1 sin θ1, r1 cos θ1, r2 sin θ2, r2 cos θ2)   (Shoemake's labels),
// a uniform point on S³. Three draws, in the order u1, u2, u3. The result is unit to a few
// u; its sign is left as drawn (both signs are equally likely, as the uniform measure on S³
// requires).
template <Scalar S>
Quaternion<S> random_rotation(std::mt19937_64& rng) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S u1 = uniform_01<S>(rng);
  const S u2 = uniform_01<S>(rng);
  const S u3 = uniform_01<S>(rng);
  const S r1 = sqrt(S(S(1) - u1)), r2 = sqrt(u1);
  const S t1 = S(S(2) * pi<S>() * u2), t2 = S(S(2) * pi<S>() * u3);
  return {S(r2 * S(cos(t2))), S(r1 * S(sin(t1))), S(r1 * S(cos(t1))), S(r2 * S(sin(t2)))};
}

// A random rotation about a uniform random axis by an angle uniform in [0, angle_scale):
// axis by random_unit_vector (two draws), then the angle (one draw). For the small-angle
// regimes of tests and studies (angle_scale = 1e-8, say); not uniform on SO(3).
template <Scalar S>
Quaternion<S> random_small_rotation(std::mt19937_64& rng, const S& angle_scale) {
  const Vec3<S> axis = random_unit_vector<S>(rng);
  const S angle = S(angle_scale * uniform_01<S>(rng));
  return from_axis_angle_unit(axis, angle);
}

}  // namespace rot

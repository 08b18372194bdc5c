// Known answers for the deterministic random rotations (random.hpp): the bits→real mapping
// on the standard's known mt19937_64 output, agreement between types, unit norm,
// determinism, and the first moments of the uniform distribution on S³.
#include <rot/rot.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "mp_oracle.hpp"
#include "scalar_types.hpp"

namespace {

using rot_test::mp;
using rot_test::to_mp;

namespace oracle = rot_test::oracle;

// |‖x‖ − 1| with the norm taken in the oracle (mp_oracle.hpp), in u of x's own type.
template <class S>
double norm_defect_u(const rot::Quaternion<S>& x) {
  return static_cast<double>(mp(abs(mp(oracle::qnorm(to_mp(x)) - mp(1))) / to_mp(rot_test::unit_roundoff<S>())));
}
template <class S>
double norm_defect_u(const rot::Vec3<S>& x) {
  return static_cast<double>(mp(abs(mp(oracle::norm(to_mp(x)) - mp(1))) / to_mp(rot_test::unit_roundoff<S>())));
}

// The uniform of one mt19937_64 draw with all its 64 bits, exactly: k / 2^64.
mp exact_uniform(std::mt19937_64& rng) { return mp(ldexp(mp(rng()), -64)); }

template <class S>
class Random : public ::testing::Test {};
TYPED_TEST_SUITE(Random, rot_test::ScalarTypes, rot_test::ScalarNames);

// The C++ standard ([rand.predef]) fixes the 10000th output of a default-constructed
// mt19937_64: 9981545732273789042 = 0x8a8592f5817ed872. uniform_01 takes its top b bits:
//   float (b = 24):  9078162 · 2^-24           = 0x1.150b24p-1
//   double (b = 53): 4873801627086811 · 2^-53  = 0x1.150b25eb02fdbp-1
//   64 bits (long double, cpp_bin_float_50, mpfr_256): 9981545732273789042 · 2^-64, exactly.
TYPED_TEST(Random, uniform01MapsTheStandardsKnownDrawExactly) {
  using S = TypeParam;
  std::mt19937_64 rng;
  rng.discard(9999);
  const S got = rot::uniform_01<S>(rng);
  const std::uint64_t known = 9981545732273789042ull;
  const int bits = std::numeric_limits<S>::digits < 64 ? std::numeric_limits<S>::digits : 64;
  const mp expected = mp(mp(static_cast<unsigned long long>(known >> (64 - bits))) / mp(pow(mp(2), bits)));
  EXPECT_EQ(to_mp(got), expected);
  if constexpr (std::is_same_v<S, double>) {
    EXPECT_EQ(got, 0x1.150b25eb02fdbp-1);
  }
  if constexpr (std::is_same_v<S, float>) {
    EXPECT_EQ(got, 0x1.150b24p-1f);
  }
}

// The same seed gives the same reals in every type, as far as its precision allows: each
// type's value is the 64-bit value truncated to its digits, and every type uses one draw.
TYPED_TEST(Random, uniform01AgreesAcrossTypesToTheirPrecision) {
  using S = TypeParam;
  std::mt19937_64 a(42), b(42);
  const int bits = std::numeric_limits<S>::digits < 64 ? std::numeric_limits<S>::digits : 64;
  const mp scale = pow(mp(2), bits);
  for (int i = 0; i < 1000; ++i) {
    const mp wide = exact_uniform(a);
    const S got = rot::uniform_01<S>(b);
    EXPECT_EQ(to_mp(got), mp(floor(mp(wide * scale)) / scale));
    EXPECT_GE(got, S(0));
    EXPECT_LT(got, S(1));
  }
}

TYPED_TEST(Random, rotationsAreUnitDeterministicAndTheSameAcrossTypes) {
  using S = TypeParam;
  std::mt19937_64 a(2026), b(2026), uniforms(2026);
  double worst_norm = 0;
  for (int i = 0; i < 500; ++i) {
    const rot::Quaternion<S> q = rot::random_rotation<S>(a);
    EXPECT_EQ(q, rot::random_rotation<S>(b));  // same seed, same bits
    // Unit to ≤ 6u: each r = √(1 − u) or √u carries ≤ 1.5u (a subtraction, a sqrt), each
    // sin/cos ≤ 1u, the product 1u: components ≤ 3.5u relative, and r1² + r2² = 1 exactly
    // in exact arithmetic, so |‖q‖ − 1| ≤ 3.5u + the norm's own 2u.
    const double nd = norm_defect_u(q);
    EXPECT_LE(nd, 6.0);
    worst_norm = std::max(worst_norm, nd);
    // Against the 256-bit rotation of the same seed: the uniforms differ by < 2^-b (the
    // truncation), so the components differ by at most 2^-b (1/(2 r1) + 1/(2 r2) + 2π)
    // (the derivatives of √(1 − u1), √u1 and of sin/cos(2π u)), plus the rounding of q (≤ 4u).
    // Shoemake's formula (random.hpp's labels) written out in the oracle from the three
    // 64-bit uniforms of the same seed.
    const mp u1 = exact_uniform(uniforms), u2 = exact_uniform(uniforms), u3 = exact_uniform(uniforms);
    const mp r1 = mp(sqrt(mp(1 - u1))), r2 = mp(sqrt(u1)), t1 = mp(2 * oracle::pi() * u2), t2 = mp(2 * oracle::pi() * u3);
    const rot::Quaternion<mp> wide{mp(r2 * cos(t2)), mp(r1 * sin(t1)), mp(r1 * cos(t1)), mp(r2 * sin(t2))};
    const int bits = std::numeric_limits<S>::digits < 64 ? std::numeric_limits<S>::digits : 64;
    const mp du = pow(mp(2), -bits);
    const mp bound = du * (mp(1) / (mp(2) * sqrt(mp(mp(1) - u1))) + mp(1) / (mp(2) * sqrt(u1)) + mp(2) * oracle::pi()) +
                     mp(4) * to_mp(rot_test::unit_roundoff<S>());
    EXPECT_LE(rot_test::abs_err_u(q, wide), static_cast<double>(mp(bound / to_mp(rot_test::unit_roundoff<S>()))));
  }
  rot_test::report_measured("random_rotation |norm - 1|, max", rot_test::scalar_name<S>(), worst_norm);
  // Unit vectors (≤ 4u: r = √((1−z)(1+z)) ≤ 2.5u, sin/cos 1u, the product 1u, relative, and
  // r² + z² = 1 exactly) and small rotations (angle below the scale).
  std::mt19937_64 g(5);
  for (int i = 0; i < 200; ++i) {
    EXPECT_LE(norm_defect_u(rot::random_unit_vector<S>(g)), 6.0);
    const S scale = S(S(1) / S(100000000));
    const rot::Quaternion<S> q = rot::random_small_rotation<S>(g, scale);
    EXPECT_LT(rot::rotation_angle(q), S(scale * S(S(1) + S(8) * rot::epsilon<S>())));
  }
}

// Moments of the uniform distribution on S³ (Shoemake 1992): E|w| = 4/(3π) ≈ 0.4244 and
// E w² = 1/4 for each component. With 20000 samples the standard errors are
// √(1/4 − 0.18)/√20000 ≈ 0.0019 and √(1/8 − 1/16)/√20000 ≈ 0.0018; we allow 5σ = 0.01.
// The seed is fixed, so the test is deterministic; 5σ keeps it meaningful for other seeds.
TEST(RandomMoments, shoemakeRotationsHaveTheUniformMoments) {
  std::mt19937_64 rng(1992);
  const int n = 20000;
  double abs_w = 0, w2 = 0, x2 = 0, z2 = 0;
  for (int i = 0; i < n; ++i) {
    const rot::Quaternion<double> q = rot::random_rotation<double>(rng);
    abs_w += std::abs(q.w);
    w2 += q.w * q.w;
    x2 += q.x * q.x;
    z2 += q.z * q.z;
  }
  EXPECT_NEAR(abs_w / n, 4.0 / (3.0 * std::acos(-1.0)), 0.01);
  EXPECT_NEAR(w2 / n, 0.25, 0.01);
  EXPECT_NEAR(x2 / n, 0.25, 0.01);
  EXPECT_NEAR(z2 / n, 0.25, 0.01);
}

}  // namespace

// UniformRotations: random_rotation is Haar-uniform — the rotation angle has CDF
// (θ − sin θ)/π and E|w| = 4/(3π) (Shoemake 1992; the lecture's C29 needs good samples).
#include "laws/uniform.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class UniformRotations : public ::testing::Test {};
TYPED_TEST_SUITE(UniformRotations, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::uniform;

TYPED_TEST(UniformRotations, randomRotationsAreUniform) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&randomRotationsAreUniform<TypeParam>);
}

// One large fixed-seed sample in double: KS at α = 0.001 with n = 200,000 (D_crit = 0.00436)
// and E|w| within 4 standard errors (0.0012). Deterministic: the same seed gives the same
// sample (random.hpp maps bits to reals itself).
TEST(UniformRotations, largeSampleMatchesTheHaarAngleDistribution) {
  const int n = 200000;
  const SampleStats s = sample<double>(20261214, n);
  std::cout << "n = " << n << ": KS D = " << s.ks << " (critical " << ks_critical(1e-3, n) << "), mean |w| = " << s.mean_abs_w << " (expected "
            << 4.0 / (3.0 * std::numbers::pi) << ")\n";
  EXPECT_LE(s.ks, ks_critical(1e-3, n));
  EXPECT_LE(std::fabs(s.mean_abs_w - 4.0 / (3.0 * std::numbers::pi)), 4 * sd_abs_w() / std::sqrt(double(n)));
}

}  // namespace

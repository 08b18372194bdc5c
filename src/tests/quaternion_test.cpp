// Known answers for the quaternion algebra: the Hamilton table (C10, C11) exactly and the
// lecture's product formula (C12).
#include <rot/quaternion.hpp>

#include "scalar_types.hpp"

namespace {

template <class S>
class QuaternionAlgebra : public ::testing::Test {};
TYPED_TEST_SUITE(QuaternionAlgebra, rot_test::ScalarTypes, rot_test::ScalarNames);

TYPED_TEST(QuaternionAlgebra, hamiltonTableHoldsExactly) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  const Q one{S(1), S(0), S(0), S(0)}, i{S(0), S(1), S(0), S(0)}, j{S(0), S(0), S(1), S(0)},
      k{S(0), S(0), S(0), S(1)};
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j * k, -one);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(k * j, -i);
  EXPECT_EQ(i * k, -j);
}

TYPED_TEST(QuaternionAlgebra, productMatchesLectureFormulaOnSmallIntegers) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  // (1 + 2i + 3j + 4k)(5 + 6i + 7j + 8k) = aa' − V·V' + aV' + a'V + V×V'
  //   = 5 − 70 + (6,7,8) + 5(2,3,4) + (−4, 8, −4) = (−60, 12, 30, 24).
  const Q p{S(1), S(2), S(3), S(4)}, q{S(5), S(6), S(7), S(8)};
  EXPECT_EQ(p * q, (Q{S(-60), S(12), S(30), S(24)}));
  EXPECT_EQ(rot::conjugate(p), (Q{S(1), S(-2), S(-3), S(-4)}));
  EXPECT_EQ(rot::squared_norm(p), S(30));
}

}  // namespace

// Known answers for 3×3 matrices: products and determinants of quarter turns.
#include <rot/matrix.hpp>

#include "scalar_types.hpp"

namespace {

template <class S>
class MatrixBasics : public ::testing::Test {};
TYPED_TEST_SUITE(MatrixBasics, rot_test::ScalarTypes, rot_test::ScalarNames);

TYPED_TEST(MatrixBasics, quarterTurnsComposeToHalfTurn) {
  using S = TypeParam;
  using M = rot::Mat3<S>;
  const M rz90{{{S(0), S(-1), S(0)}, {S(1), S(0), S(0)}, {S(0), S(0), S(1)}}};
  const M rz180{{{S(-1), S(0), S(0)}, {S(0), S(-1), S(0)}, {S(0), S(0), S(1)}}};
  EXPECT_EQ(rot::compose(rz90, rz90), rz180);
  EXPECT_EQ(rot::determinant(rz90), S(1));
  EXPECT_EQ(rot::compose(rot::inverse(rz90), rz90), M::identity());
  const rot::Vec3<S> ex{S(1), S(0), S(0)}, ey{S(0), S(1), S(0)};
  EXPECT_EQ(rz90 * ex, ey);
}

}  // namespace

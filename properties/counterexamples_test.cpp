// CounterExamples: the lecture's counter-examples, expected to be falsified (C2, C5, C11), over every scalar type.
#include "laws/counterexamples.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class CounterExamples : public ::testing::Test {};
TYPED_TEST_SUITE(CounterExamples, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::counterexamples;

// C11
TYPED_TEST(CounterExamples, multiplicationCommutes) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_EXPECT_FALSIFIED(&multiplicationCommutes<TypeParam>, "[C11 counterexample]");
}
// C5
TYPED_TEST(CounterExamples, elementwiseMatrixBlendStaysOrthonormal) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_EXPECT_FALSIFIED(&elementwiseMatrixBlendStaysOrthonormal<TypeParam>, "[C5 counterexample]");
}
// C2
TYPED_TEST(CounterExamples, linearEulerInterpolationIsTheGeodesic) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_EXPECT_FALSIFIED(&linearEulerInterpolationIsTheGeodesic<TypeParam>, "[C2 counterexample]");
}

}  // namespace

// Conversions: round trips between representations (laws/conversions.hpp), over every scalar type.
#include "laws/conversions.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class Conversions : public ::testing::Test {};
TYPED_TEST_SUITE(Conversions, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::conversions;

// C16, C4
TYPED_TEST(Conversions, quaternionToMatrixToQuaternionIsIdentity) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&quaternionToMatrixToQuaternionIsIdentity<TypeParam>);
}
// C4
TYPED_TEST(Conversions, matrixToQuaternionToMatrixIsIdentity) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&matrixToQuaternionToMatrixIsIdentity<TypeParam>);
}
// C15, C16
TYPED_TEST(Conversions, axisAngleRoundTripReturnsTheRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&axisAngleRoundTripReturnsTheRotation<TypeParam>);
}
// C23
TYPED_TEST(Conversions, rotationVectorRoundTripReturnsTheRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&rotationVectorRoundTripReturnsTheRotation<TypeParam>);
}
// C16, C25
TYPED_TEST(Conversions, rodriguesMatchesTheRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&rodriguesMatchesTheRotation<TypeParam>);
}

}  // namespace

// Rotation: the rotation laws of laws/rotation.hpp (C15–C17), over every scalar type.
#include "laws/rotation.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class Rotation : public ::testing::Test {};
TYPED_TEST_SUITE(Rotation, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::rotation;

// C16
TYPED_TEST(Rotation, rotationFormsAgreeAndPreserveNorm) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&rotationFormsAgreeAndPreserveNorm<TypeParam>);
}
// C17
TYPED_TEST(Rotation, compositionAppliesTheRightFactorFirst) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&compositionAppliesTheRightFactorFirst<TypeParam>);
}
// C16
TYPED_TEST(Rotation, negatedQuaternionIsTheSameRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&negatedQuaternionIsTheSameRotation<TypeParam>);
}
// C15, C16
TYPED_TEST(Rotation, quaternionOfHalfAngleRotatesByTheAngle) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&quaternionOfHalfAngleRotatesByTheAngle<TypeParam>);
}
// C16, C4
TYPED_TEST(Rotation, matrixIsOrthonormalWithDeterminantOne) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&matrixIsOrthonormalWithDeterminantOne<TypeParam>);
}
// C16
TYPED_TEST(Rotation, unitMatrixFormIsAccurate) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&unitMatrixFormIsAccurate<TypeParam>);
}
// C20, C29
TYPED_TEST(Rotation, angularDistanceIsAccurateRelativeToTheAngle) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&angularDistanceIsAccurateRelativeToTheAngle<TypeParam>);
}

// C16: the nearest rotation to a drifted matrix
TYPED_TEST(Rotation, nearestRotationIsTheClosestRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&nearestRotationIsTheClosestRotation<TypeParam>);
}
// C16: Gram-Schmidt re-orthonormalization
TYPED_TEST(Rotation, gramSchmidtOrthonormalizesTheColumnsInOrder) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&gramSchmidtOrthonormalizesTheColumnsInOrder<TypeParam>);
}

}  // namespace

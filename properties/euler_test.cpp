// EulerAngles: Euler angles and gimbal lock (laws/euler.hpp, C1, C3, C28), over every scalar type.
#include "laws/euler.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class EulerAngles : public ::testing::Test {};
TYPED_TEST_SUITE(EulerAngles, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::euler;

// C1
TYPED_TEST(EulerAngles, eulerAnglesComposeTheThreeRotations) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&eulerAnglesComposeTheThreeRotations<TypeParam>);
}
// C1
TYPED_TEST(EulerAngles, eulerMatrixEulerReturnsTheAngles) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&eulerMatrixEulerReturnsTheAngles<TypeParam>);
}
// C1, C4
TYPED_TEST(EulerAngles, eulerAnglesAreInRangeAndReproduceTheRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&eulerAnglesAreInRangeAndReproduceTheRotation<TypeParam>);
}

// C2: the blend of the angles itself (that it is not the geodesic is CounterExamples')
TYPED_TEST(EulerAngles, lerpEulerBlendsEachAngle) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&lerpEulerBlendsEachAngle<TypeParam>);
}

template <class S>
class GimbalLock : public ::testing::Test {};
TYPED_TEST_SUITE(GimbalLock, rot_props::ScalarTypes, rot_props::ScalarNames);

// C3
TYPED_TEST(GimbalLock, atGimbalLockOnlyTheCombinationMatters) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&atGimbalLockOnlyTheCombinationMatters<TypeParam>);
}
// C3, C28
TYPED_TEST(GimbalLock, eulerJacobianLosesRankOnlyAtLock) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&eulerJacobianLosesRankOnlyAtLock<TypeParam>);
}
// C3, C28
TYPED_TEST(GimbalLock, matrixToEulerAtLockIsFlaggedAndReproducesTheRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&matrixToEulerAtLockIsFlaggedAndReproducesTheRotation<TypeParam>);
}

}  // namespace

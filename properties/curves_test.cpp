// VectorAlignment, RotationMean, RotationCurves (laws/curves.hpp): rotations from vectors,
// means of rotations, squad and the C² rotation spline, over every scalar type.
#include "laws/curves.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class VectorAlignment : public ::testing::Test {};
TYPED_TEST_SUITE(VectorAlignment, rot_props::ScalarTypes, rot_props::ScalarNames);
template <class S>
class RotationMean : public ::testing::Test {};
TYPED_TEST_SUITE(RotationMean, rot_props::ScalarTypes, rot_props::ScalarNames);
template <class S>
class RotationCurves : public ::testing::Test {};
TYPED_TEST_SUITE(RotationCurves, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::curves;

TYPED_TEST(VectorAlignment, rotationBetweenIsAccurateAndFlagsAntiparallel) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&rotationBetweenIsAccurateAndFlagsAntiparallel<TypeParam>);
}
TYPED_TEST(VectorAlignment, alignVectorsRecoversAKnownRotation) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&alignVectorsRecoversAKnownRotation<TypeParam>);
}
TYPED_TEST(RotationMean, chordalMeanIsTheTopEigenvector) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&chordalMeanIsTheTopEigenvector<TypeParam>);
}
TYPED_TEST(RotationMean, chordalMeanIsInvariantAndOptimal) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&chordalMeanIsInvariantAndOptimal<TypeParam>);
}
TYPED_TEST(RotationMean, geodesicMeanSatisfiesTheFirstOrderCondition) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&geodesicMeanSatisfiesTheFirstOrderCondition<TypeParam>);
}
TYPED_TEST(RotationCurves, squadPassesThroughItsKeysAndIsC1) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&squadPassesThroughItsKeysAndIsC1<TypeParam>);
}
TYPED_TEST(RotationCurves, squadReducesToSlerpOnAGeodesic) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&squadReducesToSlerpOnAGeodesic<TypeParam>);
}
TYPED_TEST(RotationCurves, splinePassesThroughItsKeysAndIsC2) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&splinePassesThroughItsKeysAndIsC2<TypeParam>);
}
TYPED_TEST(RotationCurves, splineReducesToSlerpOnAGeodesic) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&splineReducesToSlerpOnAGeodesic<TypeParam>);
}

}  // namespace

// QuaternionAlgebra: the laws of laws/algebra.hpp over every scalar type (C10–C14).
#include "laws/algebra.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class QuaternionAlgebra : public ::testing::Test {};
TYPED_TEST_SUITE(QuaternionAlgebra, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::algebra;

// C10, C11
TYPED_TEST(QuaternionAlgebra, hamiltonTableHolds) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&hamiltonTableHolds<TypeParam>);
}
// C12
TYPED_TEST(QuaternionAlgebra, productMatchesLectureFormula) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&productMatchesLectureFormula<TypeParam>);
}
// C12
TYPED_TEST(QuaternionAlgebra, productIsAssociative) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&productIsAssociative<TypeParam>);
}
// C12
TYPED_TEST(QuaternionAlgebra, productDistributesOverSum) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&productDistributesOverSum<TypeParam>);
}
// C13
TYPED_TEST(QuaternionAlgebra, normIsMultiplicative) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&normIsMultiplicative<TypeParam>);
}
// C13
TYPED_TEST(QuaternionAlgebra, normNeitherOverflowsNorUnderflows) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&normNeitherOverflowsNorUnderflows<TypeParam>);
}
// C13, C14
TYPED_TEST(QuaternionAlgebra, conjugateLawsHold) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&conjugateLawsHold<TypeParam>);
}
// C14
TYPED_TEST(QuaternionAlgebra, inverseLawsHold) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&inverseLawsHold<TypeParam>);
}
// C11
TYPED_TEST(QuaternionAlgebra, commutatorIsTwiceTheCrossProduct) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&commutatorIsTwiceTheCrossProduct<TypeParam>);
}
// C13
TYPED_TEST(QuaternionAlgebra, normalizeGivesTheUnitQuaternion) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&normalizeGivesTheUnitQuaternion<TypeParam>);
}
// C11, C12
TYPED_TEST(QuaternionAlgebra, accurateCrossIsAccurateForNearlyParallelVectors) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&accurateCrossIsAccurateForNearlyParallelVectors<TypeParam>);
}
// C13
TYPED_TEST(QuaternionAlgebra, rescaleFirstOrderRestoresTheNormToSecondOrder) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&rescaleFirstOrderRestoresTheNormToSecondOrder<TypeParam>);
}

}  // namespace

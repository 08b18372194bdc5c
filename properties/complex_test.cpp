// ComplexNumbers: the 2D warm-up of laws/complex.hpp over every scalar type (C6–C9).
#include "laws/complex.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class ComplexNumbers : public ::testing::Test {};
TYPED_TEST_SUITE(ComplexNumbers, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::complex2d;

// C6, C7
TYPED_TEST(ComplexNumbers, productMatchesTheFormula) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&productMatchesTheFormula<TypeParam>);
}
// C9
TYPED_TEST(ComplexNumbers, multiplicationByUnitComplexRotates) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&multiplicationByUnitComplexRotates<TypeParam>);
}
// C9
TYPED_TEST(ComplexNumbers, rotationAnglesAdd) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&rotationAnglesAdd<TypeParam>);
}
// C8
TYPED_TEST(ComplexNumbers, polarFormReconstructsZ) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&polarFormReconstructsZ<TypeParam>);
}

}  // namespace

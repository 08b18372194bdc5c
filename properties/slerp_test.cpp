// Slerp: SLERP (laws/slerp.hpp, C18–C21), over every scalar type.
#include "laws/slerp.hpp"

#include "support/check.hpp"
#include "support/scalars.hpp"

namespace {

template <class S>
class Slerp : public ::testing::Test {};
TYPED_TEST_SUITE(Slerp, rot_props::ScalarTypes, rot_props::ScalarNames);

using namespace rot_props::slerp;

// C18, C20, C21
TYPED_TEST(Slerp, slerpMatchesTheGeodesic) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&slerpMatchesTheGeodesic<TypeParam>);
}
// C18, C21
TYPED_TEST(Slerp, slerpHasExactEndpoints) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&slerpHasExactEndpoints<TypeParam>);
}
// C20, C29
TYPED_TEST(Slerp, slerpTurnsAboutAFixedAxisAtConstantSpeed) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&slerpTurnsAboutAFixedAxisAtConstantSpeed<TypeParam>);
}
// C18
TYPED_TEST(Slerp, slerpIsSymmetric) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&slerpIsSymmetric<TypeParam>);
}
// C18, C19
TYPED_TEST(Slerp, powerAndSineFormsAgree) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&powerAndSineFormsAgree<TypeParam>);
}
// NLERP
TYPED_TEST(Slerp, nlerpIsTheNormalizedChordOnTheShorterArc) {
  ROT_PROPERTY_PROFILE_GUARD(TypeParam);
  ROT_CHECK_PROPERTY(&nlerpIsTheNormalizedChordOnTheShorterArc<TypeParam>);
}

}  // namespace

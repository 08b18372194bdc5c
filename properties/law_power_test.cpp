// LawPower: every law is seen to fail (label `law-power`). Each test runs one law of laws/ in
// double against one broken implementation of broken/ (a realistic bug, hiding one function
// of RotImpl) and expects RapidCheck to falsify it for the law's own reason: the failing
// assertion's message must contain the law's message for that quantity, so that a law
// failing on an exception or on a NaN somewhere else does not count. For the lecture's
// counter-examples (CounterExamples) the broken variants are falsifiers that throw, return
// NaN or are not false at all: each must NOT be accepted as the counterexample.
//
// Fixed seed (RC_PARAMS="seed=..." overrides it), up to 2000 cases (20000 for one rare
// regime), no shrinking: the first failing case is printed as found.
#include "broken/algebra.hpp"
#include "broken/counterexamples.hpp"
#include "broken/curves.hpp"
#include "broken/euler.hpp"
#include "broken/rotation.hpp"
#include "broken/slerp.hpp"
#include "broken/uniform.hpp"
#include "laws/algebra.hpp"
#include "laws/complex.hpp"
#include "laws/conversions.hpp"
#include "laws/counterexamples.hpp"
#include "laws/curves.hpp"
#include "laws/euler.hpp"
#include "laws/rotation.hpp"
#include "laws/slerp.hpp"
#include "laws/uniform.hpp"
#include "support/check.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace {

using namespace rot_props;

rc::detail::TestParams law_power_params(int max_cases = 2000) {
  rc::detail::TestParams p = rc::detail::configuration().testParams;
  const char* env = std::getenv("RC_PARAMS");
  if (!(env && std::strstr(env, "seed="))) p.seed = 20261216;  // deterministic unless asked
  p.maxSuccess = max_cases;
  p.disableShrinking = true;
  return p;
}

std::string test_id() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

// The law, run with a broken implementation, is falsified for one of `reasons`: the messages
// of the law's assertions that this bug breaks (which of them fires first depends on the
// case drawn; any other failure does not count).
template <class Fn>
void expect_caught(Fn law, const std::vector<std::string>& reasons, int max_cases = 2000) {
  const Outcome out = run_property(test_id(), law, law_power_params(max_cases));
  std::cout << (out.falsified ? "caught after " + std::to_string(out.cases) + " passing cases: " + out.failure : "NOT caught:\n" + out.message) << std::endl;
  EXPECT_TRUE(out.falsified) << "the broken variant passed the law:\n" << out.message;
  const bool for_its_reason = std::any_of(reasons.begin(), reasons.end(), [&](const std::string& r) { return falsified_for(out, r); });
  EXPECT_TRUE(for_its_reason) << "falsified, but not for the law's reason \"" << reasons.front() << "\"" << (reasons.size() > 1 ? " (or the others listed)" : "") << ":\n"
                              << out.failure;
}
template <class Fn>
void expect_caught(Fn law, const char* reason, int max_cases = 2000) {
  expect_caught(law, std::vector<std::string>{std::string(reason)}, max_cases);
}

// An expected-falsified law (a lecture counter-example) run with a bad falsifier: its
// outcome must not pass for the counterexample tagged `reason`.
template <class Fn>
void expect_not_accepted(Fn law, const std::string& reason) {
  const Outcome out = run_property(test_id(), law, law_power_params());
  std::cout << (out.falsified ? "falsified after " + std::to_string(out.cases) + " cases: " + out.failure : "not falsified:\n" + out.message) << std::endl;
  EXPECT_FALSE(falsified_for(out, reason)) << "a bad falsifier was accepted as the counterexample:\n" << out.failure;
}

// ---- Slerp (laws/slerp.hpp) -------------------------------------------------------------------
TEST(LawPower, slerpMatchesTheGeodesic_longWay) {
  expect_caught(&slerp::slerpMatchesTheGeodesic<double, broken::SlerpLongWay>, "slerp against the oracle");
}
TEST(LawPower, slerpMatchesTheGeodesic_canonicalEnd) {
  expect_caught(&slerp::slerpMatchesTheGeodesic<double, broken::SlerpCanonicalEnd>, "slerp against the oracle");
}
TEST(LawPower, slerpHasExactEndpoints_powerForm) {
  expect_caught(&slerp::slerpHasExactEndpoints<double, broken::SlerpWithoutExactEndpoints>, "slerp(q0, q1, 1) != +-q1");
}
TEST(LawPower, slerpTurnsAboutAFixedAxisAtConstantSpeed_nlerp) {
  expect_caught(&slerp::slerpTurnsAboutAFixedAxisAtConstantSpeed<double, broken::SlerpIsNlerp>, "constant speed");
}
TEST(LawPower, slerpTurnsAboutAFixedAxisAtConstantSpeed_longWay) {
  expect_caught(&slerp::slerpTurnsAboutAFixedAxisAtConstantSpeed<double, broken::SlerpLongWay>, {"constant speed", "slerp left the shorter arc"});
}
TEST(LawPower, slerpIsSymmetric_canonicalEnd) {
  expect_caught(&slerp::slerpIsSymmetric<double, broken::SlerpCanonicalEnd>, "slerp(a,b,t) vs slerp(b,a,1-t)");
}
TEST(LawPower, powerAndSineFormsAgree_sineReturnsQ0) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::SineFormReturnsQ0>, "slerp_sine (C19) against the oracle");
}
TEST(LawPower, powerAndSineFormsAgree_sineEarlyFallback) {
  // Only arcs with 1 − q·r < 1e-3 above the acos floor expose it; the SLERP generator draws
  // them about once in 400 cases (its tiny rotations are mostly far below √ε), hence 20000.
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::SineFormEarlyFallback>, "slerp_sine (C19) against the oracle", 20000);
}
TEST(LawPower, powerAndSineFormsAgree_sineSwappedWeights) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::SineFormSwappedWeights>, "slerp_sine (C19) against the oracle");
}
TEST(LawPower, powerAndSineFormsAgree_sineLongWay) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::SineFormLongWay>, "slerp_sine (C19) against the oracle");
}
TEST(LawPower, powerAndSineFormsAgree_powerReturnsQ0) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::PowerFormReturnsQ0>, "slerp_power (C18) against the oracle");
}
TEST(LawPower, powerAndSineFormsAgree_powerLongWay) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::PowerFormLongWay>, "slerp_power (C18) against the oracle");
}
TEST(LawPower, powerAndSineFormsAgree_powerWrongOrder) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::PowerFormWrongOrder>, "slerp_power (C18) against the oracle");
}
TEST(LawPower, nlerpIsTheNormalizedChordOnTheShorterArc_unnormalized) {
  expect_caught(&slerp::nlerpIsTheNormalizedChordOnTheShorterArc<double, broken::NlerpWithoutNormalization>, "nlerp against the oracle's normalized chord");
}
TEST(LawPower, nlerpIsTheNormalizedChordOnTheShorterArc_longWay) {
  expect_caught(&slerp::nlerpIsTheNormalizedChordOnTheShorterArc<double, broken::NlerpLongWay>, "nlerp against the oracle's normalized chord");
}

// ---- QuaternionAlgebra (laws/algebra.hpp) ------------------------------------------------------
TEST(LawPower, hamiltonTableHolds_crossTermSignLost) {
  expect_caught(&algebra::hamiltonTableHolds<double, broken::ProductCrossTermSignLost>, {"e_a e_b differs from Hamilton's table", "ijk != -1"});
}
TEST(LawPower, productMatchesLectureFormula_composeWrongOrder) {
  expect_caught(&algebra::productMatchesLectureFormula<double, broken::ComposeWrongOrder>, "compose(a, b) != a*b");
}
TEST(LawPower, productMatchesLectureFormula_crossTermSignLost) {
  expect_caught(&algebra::productMatchesLectureFormula<double, broken::ProductCrossTermSignLost>, {"integer product differs from C12", "Hamilton product"});
}
TEST(LawPower, productIsAssociative_withoutCrossTerm) {
  expect_caught(&algebra::productIsAssociative<double, broken::ProductWithoutCrossTerm>, {"(pq)r != p(qr) on integers", "(pq)r: error", "p(qr): error"});
}
TEST(LawPower, productDistributesOverSum_normalized) {
  expect_caught(&algebra::productDistributesOverSum<double, broken::ProductNormalized>, "p(q+r) != pq+pr");
}
TEST(LawPower, normIsMultiplicative_squaredNorm) {
  expect_caught(&algebra::normIsMultiplicative<double, broken::NormIsSquaredNorm>, "norm(pq)");
}
TEST(LawPower, normNeitherOverflowsNorUnderflows_naive) {
  expect_caught(&algebra::normNeitherOverflowsNorUnderflows<double, broken::NormNaive>, "norm(q)");
}
TEST(LawPower, conjugateLawsHold_negatesTheRealPart) {
  expect_caught(&algebra::conjugateLawsHold<double, broken::ConjugateNegatesTheRealPart>, {"(QQ')* != Q'*Q*", "Q* != a - V"});
}
TEST(LawPower, inverseLawsHold_conjugate) {
  expect_caught(&algebra::inverseLawsHold<double, broken::InverseIsConjugate>, {"inverse(q)", "q inverse(q) - 1", "inverse(QQ')", "inverse(0) did not throw invalid_rotation"});
}
TEST(LawPower, commutatorIsTwiceTheCrossProduct_crossTermSignLost) {
  expect_caught(&algebra::commutatorIsTwiceTheCrossProduct<double, broken::ProductCrossTermSignLost>, "pq - qp != 2 V x V'");
}
TEST(LawPower, normalizeGivesTheUnitQuaternion_naive) {
  expect_caught(&algebra::normalizeGivesTheUnitQuaternion<double, broken::NormalizeNaive>, {"normalize(q)", "normalize accepted a zero or non-finite quaternion"});
}
TEST(LawPower, accurateCrossIsAccurateForNearlyParallelVectors_plain) {
  expect_caught(&algebra::accurateCrossIsAccurateForNearlyParallelVectors<double, broken::AccurateCrossIsPlain>, "accurate_cross component, relative");
}
TEST(LawPower, rescaleFirstOrderRestoresTheNormToSecondOrder_taylorForm) {
  expect_caught(&algebra::rescaleFirstOrderRestoresTheNormToSecondOrder<double, broken::RescaleTaylorForm>, "rescale_first_order(q)");
}
TEST(LawPower, rescaleFirstOrderRestoresTheNormToSecondOrder_bySquaredNorm) {
  expect_caught(&algebra::rescaleFirstOrderRestoresTheNormToSecondOrder<double, broken::RescaleBySquaredNorm>, "rescale_first_order(q)");
}

// ---- ComplexNumbers (laws/complex.hpp) ----------------------------------------------------------
TEST(LawPower, productMatchesTheFormula_lostSign) {
  expect_caught(&complex2d::productMatchesTheFormula<double, broken::Rotate2dLostSign>, {"zw differs from C7", "i^2 != -1"});
}
TEST(LawPower, multiplicationByUnitComplexRotates_clockwise) {
  expect_caught(&complex2d::multiplicationByUnitComplexRotates<double, broken::Rotation2dClockwise>, "sin of rotation2d");
}
TEST(LawPower, rotationAnglesAdd_atan2SwappedArguments) {
  expect_caught(&complex2d::rotationAnglesAdd<double, broken::Angle2dSwappedArguments>, "angle2d(rotation2d(");
}
TEST(LawPower, polarFormReconstructsZ_atanWithoutQuadrant) {
  expect_caught(&complex2d::polarFormReconstructsZ<double, broken::Angle2dWithoutQuadrant>, "|z| e^{i arg z}");
}

// ---- Rotation (laws/rotation.hpp) ---------------------------------------------------------------
TEST(LawPower, rotationFormsAgreeAndPreserveNorm_inverseRotation) {
  expect_caught(&rotation::rotationFormsAgreeAndPreserveNorm<double, broken::RotateFastInverse>, "rotate_fast");
}

TEST(LawPower, rotationFormsAgreeAndPreserveNorm_uncompensatedRotate) {
  expect_caught(&rotation::rotationFormsAgreeAndPreserveNorm<double, broken::RotateUncompensated>, "rotate(q, v)");
}

TEST(LawPower, rodriguesMatchesTheRotation_plainRodrigues) {
  expect_caught(&conversions::rodriguesMatchesTheRotation<double, broken::RotateAxisAnglePlain>, "rotate(AxisAngle, v)");
}
TEST(LawPower, compositionAppliesTheRightFactorFirst_wrongOrder) {
  expect_caught(&rotation::compositionAppliesTheRightFactorFirst<double, broken::ComposeWrongOrder>, "to_matrix(compose(q2, q1))");
}
TEST(LawPower, negatedQuaternionIsTheSameRotation_throughAcosAngle) {
  expect_caught(&rotation::negatedQuaternionIsTheSameRotation<double, broken::ToMatrixThroughAcosAngle>, "to_matrix(-q) != to_matrix(q)");
}
TEST(LawPower, quaternionOfHalfAngleRotatesByTheAngle_fullAngle) {
  expect_caught(&rotation::quaternionOfHalfAngleRotatesByTheAngle<double, broken::FromAxisAngleFullAngle>, "from_axis_angle_unit");
}
TEST(LawPower, matrixIsOrthonormalWithDeterminantOne_assumesUnit) {
  expect_caught(&rotation::matrixIsOrthonormalWithDeterminantOne<double, broken::ToMatrixAssumesUnit>, "to_matrix(q)");
}
TEST(LawPower, unitMatrixFormIsAccurate_transposed) {
  expect_caught(&rotation::unitMatrixFormIsAccurate<double, broken::ToMatrixUnitTransposed>, "to_matrix_unit(q)");
}
TEST(LawPower, angularDistanceIsAccurateRelativeToTheAngle_acos) {
  expect_caught(&rotation::angularDistanceIsAccurateRelativeToTheAngle<double, broken::AngularDistanceByAcos>, "angular_distance relative");
}
TEST(LawPower, nearestRotationIsTheClosestRotation_gramSchmidt) {
  expect_caught(&rotation::nearestRotationIsTheClosestRotation<double, broken::NearestRotationIsGramSchmidt>, {"nearest_rotation(M): a nearby rotation is closer to M", "nearest_rotation(M) against the oracle's polar factor"});
}
TEST(LawPower, nearestRotationIsTheClosestRotation_transposed) {
  expect_caught(&rotation::nearestRotationIsTheClosestRotation<double, broken::NearestRotationTransposed>, {"nearest_rotation(M): a nearby rotation is closer to M", "nearest_rotation(M) against the oracle's polar factor"});
}
TEST(LawPower, gramSchmidtOrthonormalizesTheColumnsInOrder_forgetsAProjection) {
  expect_caught(&rotation::gramSchmidtOrthonormalizesTheColumnsInOrder<double, broken::GramSchmidtForgetsAProjection>, "gram_schmidt(M): ||Q^T Q - I||_F");
}
TEST(LawPower, gramSchmidtOrthonormalizesTheColumnsInOrder_rows) {
  expect_caught(&rotation::gramSchmidtOrthonormalizesTheColumnsInOrder<double, broken::GramSchmidtOfTheRows>, {"gram_schmidt(M): column 0 against c0/|c0|", "against the exact Gram-Schmidt"});
}

// ---- Conversions (laws/conversions.hpp) ---------------------------------------------------------
TEST(LawPower, quaternionToMatrixToQuaternionIsIdentity_traceOnly) {
  expect_caught(&conversions::quaternionToMatrixToQuaternionIsIdentity<double, broken::ToQuaternionTraceOnly>, "to_quaternion(to_matrix(q))");
}
TEST(LawPower, matrixToQuaternionToMatrixIsIdentity_transposed) {
  expect_caught(&conversions::matrixToQuaternionToMatrixIsIdentity<double, broken::ToMatrixTransposed>, "to_matrix(to_quaternion(R))");
}
TEST(LawPower, axisAngleRoundTripReturnsTheRotation_acos) {
  expect_caught(&conversions::axisAngleRoundTripReturnsTheRotation<double, broken::ToAxisAngleByAcos>, "to_axis_angle angle");
}
TEST(LawPower, rotationVectorRoundTripReturnsTheRotation_notReduced) {
  expect_caught(&conversions::rotationVectorRoundTripReturnsTheRotation<double, broken::RotationVectorNotReduced>, "to_rotation_vector relative");
}
TEST(LawPower, rodriguesMatchesTheRotation_smallAngleSignFlipped) {
  expect_caught(&conversions::rodriguesMatchesTheRotation<double, broken::RodriguesSmallAngleSignFlipped>, "Rodrigues off-diagonal relative to min(theta, 1)");
}

// ---- EulerAngles, GimbalLock (laws/euler.hpp) ---------------------------------------------------
TEST(LawPower, eulerAnglesComposeTheThreeRotations_intrinsicReadAsExtrinsic) {
  expect_caught(&euler::eulerAnglesComposeTheThreeRotations<double, broken::EulerIntrinsicReadAsExtrinsic>, "to_matrix(EulerAngles)");
}
TEST(LawPower, eulerMatrixEulerReturnsTheAngles_reversedOrder) {
  expect_caught(&euler::eulerMatrixEulerReturnsTheAngles<double, broken::ToEulerReversedOrder>, "to_euler(to_matrix(e)) first angle");
}
TEST(LawPower, eulerAnglesAreInRangeAndReproduceTheRotation_eigenRange) {
  expect_caught(&euler::eulerAnglesAreInRangeAndReproduceTheRotation<double, broken::ToEulerEigenRange>, "middle angle outside");
}
TEST(LawPower, atGimbalLockOnlyTheCombinationMatters_middleSignLost) {
  expect_caught(&euler::atGimbalLockOnlyTheCombinationMatters<double, broken::EulerMiddleSignLost>, "R(a + d, lock, c -+ d) vs R(a, lock, c)");
}
TEST(LawPower, eulerJacobianLosesRankOnlyAtLock_middleHalved) {
  expect_caught(&euler::eulerJacobianLosesRankOnlyAtLock<double, broken::EulerMiddleHalved>, {"Jacobian is not rank-deficient at lock", "Jacobian lost more than one rank at lock"});
}
TEST(LawPower, matrixToEulerAtLockIsFlaggedAndReproducesTheRotation_lockSignWrong) {
  expect_caught(&euler::matrixToEulerAtLockIsFlaggedAndReproducesTheRotation<double, broken::ToEulerLockSignWrong>, "to_matrix(to_euler(R)) at lock");
}
TEST(LawPower, lerpEulerBlendsEachAngle_swappedWeights) {
  expect_caught(&euler::lerpEulerBlendsEachAngle<double, broken::LerpEulerSwappedWeights>, {"lerp_euler: angle against (1 - t) a0 + t a1", "lerp_euler: angle blend of zeros is not 0", "lerp_euler(e0, e1, 0) != e0", "lerp_euler(e0, e1, 1) != e1"});
}
TEST(LawPower, lerpEulerBlendsEachAngle_ignoresTheSequence) {
  expect_caught(&euler::lerpEulerBlendsEachAngle<double, broken::LerpEulerIgnoresTheSequence>, "lerp_euler accepted two different sequences");
}

// ---- UniformRotations (laws/uniform.hpp) --------------------------------------------------------
TEST(LawPower, randomRotationsAreUniform_withoutSquareRoots) {
  expect_caught(&uniform::randomRotationsAreUniform<double, broken::RandomRotationWithoutSquareRoots>, "is not (theta - sin theta)/pi");
}
TEST(LawPower, randomRotationsAreUniform_fromTheCube) {
  expect_caught(&uniform::randomRotationsAreUniform<double, broken::RandomRotationFromTheCube>, "is not (theta - sin theta)/pi");
}

// The fixed-seed large sample of uniform_test.cpp (not a RapidCheck law): the cube method's
// angle distribution fails its KS test at n = 200,000, α = 0.001.
TEST(LawPower, largeSampleMatchesTheHaarAngleDistribution_fromTheCube) {
  const int n = 200000;
  const uniform::SampleStats s = uniform::sample<double, broken::RandomRotationFromTheCube>(20261214, n);
  std::cout << "cube method, n = " << n << ": KS D = " << s.ks << " (critical " << uniform::ks_critical(1e-3, n) << ")" << std::endl;
  EXPECT_GT(s.ks, uniform::ks_critical(1e-3, n));
}

// ---- CounterExamples (laws/counterexamples.hpp): bad falsifiers are not accepted ----------------
TEST(LawPower, multiplicationCommutes_productThrows) {
  expect_not_accepted(&counterexamples::multiplicationCommutes<double, broken::ProductThrows>, "[C11 counterexample]");
}
TEST(LawPower, multiplicationCommutes_productReturnsNaN) {
  expect_not_accepted(&counterexamples::multiplicationCommutes<double, broken::ProductReturnsNaN>, "[C11 counterexample]");
}
TEST(LawPower, multiplicationCommutes_commutativeProduct) {
  expect_not_accepted(&counterexamples::multiplicationCommutes<double, broken::ProductWithoutCrossTerm>, "[C11 counterexample]");
}
TEST(LawPower, elementwiseMatrixBlendStaysOrthonormal_blendThrows) {
  expect_not_accepted(&counterexamples::elementwiseMatrixBlendStaysOrthonormal<double, broken::LerpMatrixThrows>, "[C5 counterexample]");
}
TEST(LawPower, elementwiseMatrixBlendStaysOrthonormal_blendReturnsNaN) {
  expect_not_accepted(&counterexamples::elementwiseMatrixBlendStaysOrthonormal<double, broken::LerpMatrixReturnsNaN>, "[C5 counterexample]");
}
TEST(LawPower, elementwiseMatrixBlendStaysOrthonormal_blendThroughQuaternions) {
  expect_not_accepted(&counterexamples::elementwiseMatrixBlendStaysOrthonormal<double, broken::LerpMatrixThroughQuaternions>, "[C5 counterexample]");
}
TEST(LawPower, linearEulerInterpolationIsTheGeodesic_lerpThrows) {
  expect_not_accepted(&counterexamples::linearEulerInterpolationIsTheGeodesic<double, broken::LerpEulerThrows>, "[C2 counterexample]");
}
TEST(LawPower, linearEulerInterpolationIsTheGeodesic_lerpReturnsNaN) {
  expect_not_accepted(&counterexamples::linearEulerInterpolationIsTheGeodesic<double, broken::LerpEulerReturnsNaN>, "[C2 counterexample]");
}
TEST(LawPower, linearEulerInterpolationIsTheGeodesic_alongTheGeodesic) {
  expect_not_accepted(&counterexamples::linearEulerInterpolationIsTheGeodesic<double, broken::LerpEulerAlongTheGeodesic>, "[C2 counterexample]");
}
// ... and with the library itself each is accepted (as CounterExamples checks in every type).
TEST(LawPower, counterExamplesAreAcceptedWithTheLibrary) {
  EXPECT_TRUE(falsified_for(run_property(test_id(), &counterexamples::multiplicationCommutes<double>, law_power_params()), "[C11 counterexample]"));
  EXPECT_TRUE(falsified_for(run_property(test_id(), &counterexamples::elementwiseMatrixBlendStaysOrthonormal<double>, law_power_params()), "[C5 counterexample]"));
  EXPECT_TRUE(falsified_for(run_property(test_id(), &counterexamples::linearEulerInterpolationIsTheGeodesic<double>, law_power_params()), "[C2 counterexample]"));
}

// ---- VectorAlignment, RotationMean, RotationCurves (laws/curves.hpp) ----------------------------
TEST(LawPower, rotationBetweenIsAccurateAndFlagsAntiparallel_textbook) {
  expect_caught(&curves::rotationBetweenIsAccurateAndFlagsAntiparallel<double, broken::RotationBetweenTextbook>,
                {"rotation_between against the oracle", "rotation_between returned NaN/inf"});
}
TEST(LawPower, rotationBetweenIsAccurateAndFlagsAntiparallel_antiparallelIdentity) {
  expect_caught(&curves::rotationBetweenIsAccurateAndFlagsAntiparallel<double, broken::RotationBetweenAntiparallelIdentity>,
                "exactly antiparallel vectors not flagged");
}
TEST(LawPower, alignVectorsRecoversAKnownRotation_wrongCrossSign) {
  expect_caught(&curves::alignVectorsRecoversAKnownRotation<double, broken::AlignWrongCrossSign>,
                {"align_vectors against the known rotation", "degenerate set, b0 not taken to a0"});
}
TEST(LawPower, alignVectorsRecoversAKnownRotation_firstPairOnly) {
  expect_caught(&curves::alignVectorsRecoversAKnownRotation<double, broken::AlignFirstPairOnly>,
                {"align_vectors against the known rotation", "align_vectors: collinear set flagged as none"});
}
TEST(LawPower, chordalMeanIsTheTopEigenvector_naiveSum) {
  expect_caught(&curves::chordalMeanIsTheTopEigenvector<double, broken::MeanNaiveSum>, "chordal_mean against the oracle");
}
TEST(LawPower, chordalMeanIsTheTopEigenvector_alignedSum) {
  expect_caught(&curves::chordalMeanIsTheTopEigenvector<double, broken::MeanAlignedSum>, "chordal_mean against the oracle");
}
TEST(LawPower, chordalMeanIsTheTopEigenvector_ignoresWeights) {
  expect_caught(&curves::chordalMeanIsTheTopEigenvector<double, broken::MeanIgnoresWeights>, "chordal_mean against the oracle");
}
TEST(LawPower, chordalMeanIsInvariantAndOptimal_naiveSum) {
  // The plain sum is invariant under both (g Σ q = Σ g q), but with mixed signs not optimal.
  expect_caught(&curves::chordalMeanIsInvariantAndOptimal<double, broken::MeanNaiveSum>, "chordal cost of the mean above that of an input");
}
TEST(LawPower, chordalMeanIsInvariantAndOptimal_firstInput) {
  expect_caught(&curves::chordalMeanIsInvariantAndOptimal<double, broken::MeanIsFirstInput>,
                {"chordal_mean of permuted inputs", "chordal cost of the mean above that of an input"});
}
TEST(LawPower, geodesicMeanSatisfiesTheFirstOrderCondition_oneStep) {
  expect_caught(&curves::geodesicMeanSatisfiesTheFirstOrderCondition<double, broken::GeodesicMeanOneStep>, "geodesic_mean: first-order condition");
}
TEST(LawPower, geodesicMeanSatisfiesTheFirstOrderCondition_chordal) {
  expect_caught(&curves::geodesicMeanSatisfiesTheFirstOrderCondition<double, broken::GeodesicMeanIsChordal>, "geodesic_mean: first-order condition");
}
TEST(LawPower, squadPassesThroughItsKeysAndIsC1_withoutTangents) {
  expect_caught(&curves::squadPassesThroughItsKeysAndIsC1<double, broken::SquadWithoutTangents>, "squad: velocity jump at a key");
}
TEST(LawPower, squadPassesThroughItsKeysAndIsC1_controlSign) {
  expect_caught(&curves::squadPassesThroughItsKeysAndIsC1<double, broken::SquadControlSign>, "squad: velocity jump at a key");
}
TEST(LawPower, squadPassesThroughItsKeysAndIsC1_withoutSignContinuity) {
  expect_caught(&curves::squadPassesThroughItsKeysAndIsC1<double, broken::SquadWithoutSignContinuity>, "squad: velocity jump at a key");
}
TEST(LawPower, squadReducesToSlerpOnAGeodesic_previousLogReversed) {
  expect_caught(&curves::squadReducesToSlerpOnAGeodesic<double, broken::SquadPreviousLogReversed>, "squad against slerp on the geodesic");
}
TEST(LawPower, splinePassesThroughItsKeysAndIsC2_catmullRomRates) {
  expect_caught(&curves::splinePassesThroughItsKeysAndIsC2<double, broken::SplineCatmullRomRates>, "spline: acceleration jump at a key");
}
TEST(LawPower, splinePassesThroughItsKeysAndIsC2_withoutInverseJacobian) {
  expect_caught(&curves::splinePassesThroughItsKeysAndIsC2<double, broken::SplineWithoutInverseJacobian>, "spline: velocity jump at a key");
}
TEST(LawPower, splinePassesThroughItsKeysAndIsC2_oneIteration) {
  expect_caught(&curves::splinePassesThroughItsKeysAndIsC2<double, broken::SplineOneIteration>, "spline: acceleration jump at a key");
}
TEST(LawPower, splinePassesThroughItsKeysAndIsC2_worldFrame) {
  expect_caught(&curves::splinePassesThroughItsKeysAndIsC2<double, broken::SplineWorldFrameEvaluation>, "spline: evaluation against the oracle's");
}
TEST(LawPower, splineReducesToSlerpOnAGeodesic_worldFrame) {
  expect_caught(&curves::splineReducesToSlerpOnAGeodesic<double, broken::SplineWorldFrameEvaluation>, "spline against slerp on the geodesic");
}

}  // namespace

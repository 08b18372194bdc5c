// LawPower: every law is seen to fail (label `law-power`). Each test runs one law of laws/ in
// double against one broken implementation of broken/ (a realistic bug, hiding one function
// of RotImpl) and expects RapidCheck to falsify it for the law's own reason: the failing
// assertion's message must contain the law's message for that quantity, so that a law
// failing on an exception or on a NaN somewhere else does not count. For the lecture's
// counter-examples (CounterExamples) the broken variants are falsifiers that throw, return
// NaN or are not false at all: each must NOT be accepted as the counterexample.
//
// Fixed seed (RC_PARAMS="seed=..." overrides it), up to 2000 cases, no shrinking: the first
// failing case is printed as found.
#include "broken/slerp.hpp"
#include "laws/slerp.hpp"
#include "support/check.hpp"

namespace {

using namespace rot_props;

rc::detail::TestParams law_power_params() {
  rc::detail::TestParams p = rc::detail::configuration().testParams;
  const char* env = std::getenv("RC_PARAMS");
  if (!(env && std::strstr(env, "seed="))) p.seed = 20261216;  // deterministic unless asked
  p.maxSuccess = 2000;
  p.disableShrinking = true;
  return p;
}

std::string test_id() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

// The law, run with a broken implementation, is falsified for `reason`.
template <class Fn>
void expect_caught(Fn law, const std::string& reason) {
  const Outcome out = run_property(test_id(), law, law_power_params());
  std::cout << (out.falsified ? "caught after " + std::to_string(out.cases) + " passing cases: " + out.failure : "NOT caught:\n" + out.message) << std::endl;
  EXPECT_TRUE(out.falsified) << "the broken variant passed the law:\n" << out.message;
  EXPECT_TRUE(falsified_for(out, reason)) << "falsified, but not for the law's reason \"" << reason << "\":\n" << out.failure;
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
  expect_caught(&slerp::slerpTurnsAboutAFixedAxisAtConstantSpeed<double, broken::SlerpLongWay>, "constant speed");
}
TEST(LawPower, slerpIsSymmetric_canonicalEnd) {
  expect_caught(&slerp::slerpIsSymmetric<double, broken::SlerpCanonicalEnd>, "slerp(a,b,t) vs slerp(b,a,1-t)");
}
TEST(LawPower, powerAndSineFormsAgree_sineReturnsQ0) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::SineFormReturnsQ0>, "slerp_sine (C19) against the oracle");
}
TEST(LawPower, powerAndSineFormsAgree_sineEarlyFallback) {
  expect_caught(&slerp::powerAndSineFormsAgree<double, broken::SineFormEarlyFallback>, "slerp_sine (C19) against the oracle");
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

}  // namespace

// Running a property through RapidCheck from GoogleTest (and from `rotcheck prove`).
//
// Debian's RapidCheck has no typed RC_GTEST_PROP, so every property is a function template
// with no arguments that draws its inputs with `*gen` (rc::gen), and a TYPED_TEST runs it
// through rc::detail::checkTestable. The test id is "Suite/scalar.property", so RC_PARAMS
// (seed=..., max_success=..., reproduce=...) works as RapidCheck documents.
#pragma once

#include <rapidcheck.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

namespace rot_props {

struct Outcome {
  bool passed = false;      // every case passed
  bool falsified = false;   // a counterexample was found
  int cases = 0;            // successful cases before the verdict
  std::string message;      // RapidCheck's report (counterexample, distribution, ...)
  rc::detail::Example counterexample;
  std::string failure;      // the description of the failing assertion
};

inline Outcome outcome_of(const rc::detail::TestResult& result) {
  Outcome out;
  std::ostringstream ss;
  rc::detail::printResultMessage(result, ss);
  out.message = ss.str();
  if (result.template is<rc::detail::SuccessResult>()) {
    out.passed = true;
    out.cases = result.template get<rc::detail::SuccessResult>().numSuccess;
  } else if (result.template is<rc::detail::FailureResult>()) {
    const auto& f = result.template get<rc::detail::FailureResult>();
    out.falsified = true;
    out.cases = f.numSuccess;
    out.counterexample = f.counterExample;
    out.failure = f.description;
  }
  return out;
}

template <class Fn>
Outcome run_property(const std::string& id, Fn&& fn) {
  rc::detail::TestMetadata metadata;
  metadata.id = id;
  metadata.description = id;
  return outcome_of(rc::detail::checkTestable(std::forward<Fn>(fn), metadata));
}

// With explicit parameters (the law-power tests: a fixed seed, more cases, no shrinking).
template <class Fn>
Outcome run_property(const std::string& id, Fn&& fn, const rc::detail::TestParams& params) {
  rc::detail::TestMetadata metadata;
  metadata.id = id;
  metadata.description = id;
  return outcome_of(rc::detail::checkTestable(std::forward<Fn>(fn), metadata, params));
}

// The falsification is the law's own: RapidCheck found a counterexample and the failing
// assertion is the one whose message contains `reason` — not an exception, and not another
// assertion (a NaN caught elsewhere, a broken precondition).
inline bool falsified_for(const Outcome& out, const std::string& reason) {
  return out.falsified && out.failure.find(reason) != std::string::npos;
}

}  // namespace rot_props

// In a TYPED_TEST: the property must hold for every case.
#define ROT_CHECK_PROPERTY(fn)                                                              \
  do {                                                                                      \
    const auto* info_ = ::testing::UnitTest::GetInstance()->current_test_info();           \
    const auto out_ = ::rot_props::run_property(                                            \
        std::string(info_->test_suite_name()) + "." + info_->name(), fn);                  \
    std::cout << out_.message << std::endl;                                                 \
    EXPECT_TRUE(out_.passed) << out_.message;                                               \
  } while (0)

// In a TYPED_TEST: a lecture counter-example — the test passes only when RapidCheck finds
// a counterexample for the stated reason: the failing assertion's message contains `reason`
// (the law's tag for a finite result breaking the claim by its stated margin), so that an
// exception or a NaN does not count as the counterexample. The shrunk one is printed.
#define ROT_EXPECT_FALSIFIED(fn, reason)                                                    \
  do {                                                                                      \
    const auto* info_ = ::testing::UnitTest::GetInstance()->current_test_info();           \
    const auto out_ = ::rot_props::run_property(                                            \
        std::string(info_->test_suite_name()) + "." + info_->name(), fn);                  \
    std::cout << "expected to be falsified; RapidCheck says:\n" << out_.message << std::endl; \
    EXPECT_TRUE(out_.falsified) << "no counterexample found:\n" << out_.message;           \
    EXPECT_TRUE(::rot_props::falsified_for(out_, reason))                                   \
        << "falsified, but not for the stated reason \"" << (reason) << "\":\n" << out_.failure; \
  } while (0)

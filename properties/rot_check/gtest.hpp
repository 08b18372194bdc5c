// The adapter laws as GoogleTest tests: one test "Suite.property" per law of laws.hpp, each
// running the law through RapidCheck (RC_PARAMS works as usual: seed=, max_success=,
// reproduce=). A failing law prints RapidCheck's "Falsifiable after N tests" with the shrunk
// counterexample and the failing bound.
//
//   #include <rot_check/gtest.hpp>
//   template <> struct rot::check::adapter<MyQuat> { ... };     // adapter.hpp
//   ROT_CHECK_GTEST_SUITE(MyQuat, MyQuat);                      // link rot::check, GTest::gtest_main
//
// Known findings: register_gtest_suite<Q>(suite, known_failures) asserts, for each named
// law, that it IS falsified (a peer's documented behaviour), so that a change in the
// peer's behaviour — the law starting to hold — fails the test and is noticed.
//
// Convention hints: after a suite in which a law failed, a listener prints what the pattern
// of failures suggests (hints.hpp: "composition order? ...", "the sign of q? ..."), for the
// laws that ran in this process.
#pragma once

#include <gtest/gtest.h>

#include <deque>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../support/check.hpp"
#include "hints.hpp"
#include "laws.hpp"

namespace rot::check {

struct known_failure {
  std::string property;
  std::string why;  // the finding, one line
};

namespace detail {
// Each suite's outcomes in this process, for the hints (filled by LawTest, read by HintPrinter).
inline std::map<std::string, std::vector<law_outcome>>& suite_outcomes() {
  static std::map<std::string, std::vector<law_outcome>> m;
  return m;
}

class HintPrinter : public ::testing::EmptyTestEventListener {
 public:
  void OnTestSuiteEnd(const ::testing::TestSuite& suite) override {
    const auto it = suite_outcomes().find(suite.name());
    if (it == suite_outcomes().end()) return;
    const std::vector<std::string> hints = convention_hints(it->second);
    if (hints.empty()) return;
    std::cout << "[ hints    ] " << suite.name() << ": what the failing laws suggest about the adapter's conventions\n";
    for (const std::string& h : hints) std::cout << "[ hints    ]   - " << h << "\n";
    std::cout << std::flush;
  }
};

inline void install_hint_printer() {
  static const bool installed = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new HintPrinter);  // owned by GoogleTest
    return true;
  }();
  (void)installed;
}

class LawTest : public ::testing::Test {
 public:
  LawTest(std::string suite, std::string law, void (*body)(), const known_failure* known)
      : suite_(std::move(suite)), law_(std::move(law)), id_(suite_ + "." + law_), body_(body), known_(known) {}
  void TestBody() override {
    if (!body_) GTEST_SKIP() << "the adapter does not declare this operation";
    const rot_props::Outcome out = rot_props::run_property(id_, body_);
    std::cout << out.message << std::endl;
    suite_outcomes()[suite_].push_back({law_, true, out.passed, out.failure, rot_props::counterexample_text(out.counterexample)});
    if (known_) {
      std::cout << "known finding: " << known_->why << std::endl;
      EXPECT_TRUE(out.falsified) << "the known finding '" << known_->why << "' no longer reproduces: the law now holds ("
                                 << out.cases << " cases). The peer's behaviour changed; update the expectation.";
    } else {
      EXPECT_TRUE(out.passed) << id_ << ": falsified, RapidCheck's report with the shrunk counterexample is above";
    }
  }

 private:
  std::string suite_, law_, id_;
  void (*body_)();
  const known_failure* known_;
};
}  // namespace detail

template <adapted Q>
bool register_gtest_suite(const std::string& suite, const std::vector<known_failure>& known = {}) {
  // Owned for the program's lifetime (the tests point into it).
  detail::install_hint_printer();
  static std::deque<std::vector<known_failure>> keep;
  keep.push_back(known);
  const std::vector<known_failure>& k = keep.back();
  for (const property& p : properties<Q>()) {
    const known_failure* f = nullptr;
    for (const known_failure& x : k)
      if (x.property == p.name) f = &x;
    ::testing::RegisterTest(suite.c_str(), p.name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [suite, name = p.name, body = p.body, f]() -> detail::LawTest* { return new detail::LawTest(suite, name, body, f); });
  }
  return true;
}

}  // namespace rot::check

#define ROT_CHECK_GTEST_SUITE(Suite, Q) \
  [[maybe_unused]] static const bool rot_check_registered_##Suite = ::rot::check::register_gtest_suite<Q>(#Suite)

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
#pragma once

#include <gtest/gtest.h>

#include <deque>
#include <iostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../support/check.hpp"
#include "laws.hpp"

namespace rot::check {

struct known_failure {
  std::string property;
  std::string why;  // the finding, one line
};

namespace detail {
class LawTest : public ::testing::Test {
 public:
  LawTest(std::string id, void (*body)(), const known_failure* known) : id_(std::move(id)), body_(body), known_(known) {}
  void TestBody() override {
    if (!body_) GTEST_SKIP() << "the adapter does not declare this operation";
    const rot_props::Outcome out = rot_props::run_property(id_, body_);
    std::cout << out.message << std::endl;
    if (known_) {
      std::cout << "known finding: " << known_->why << std::endl;
      EXPECT_TRUE(out.falsified) << "the known finding '" << known_->why << "' no longer reproduces: the law now holds ("
                                 << out.cases << " cases). The peer's behaviour changed; update the expectation.";
    } else {
      EXPECT_TRUE(out.passed) << id_ << ": falsified, RapidCheck's report with the shrunk counterexample is above";
    }
  }

 private:
  std::string id_;
  void (*body_)();
  const known_failure* known_;
};
}  // namespace detail

template <adapted Q>
bool register_gtest_suite(const std::string& suite, const std::vector<known_failure>& known = {}) {
  // Owned for the program's lifetime (the tests point into it).
  static std::deque<std::vector<known_failure>> keep;
  keep.push_back(known);
  const std::vector<known_failure>& k = keep.back();
  for (const property& p : properties<Q>()) {
    const known_failure* f = nullptr;
    for (const known_failure& x : k)
      if (x.property == p.name) f = &x;
    const std::string id = suite + "." + p.name;
    ::testing::RegisterTest(suite.c_str(), p.name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                            [id, body = p.body, f]() -> detail::LawTest* { return new detail::LawTest(id, body, f); });
  }
  return true;
}

}  // namespace rot::check

#define ROT_CHECK_GTEST_SUITE(Suite, Q) \
  [[maybe_unused]] static const bool rot_check_registered_##Suite = ::rot::check::register_gtest_suite<Q>(#Suite)

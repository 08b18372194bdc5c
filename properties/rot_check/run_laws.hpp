// Every law of properties<Q>() run once through RapidCheck (a fixed seed unless RC_PARAMS
// names one, shrinking on, as the gate runs them), with the outcomes the convention hints
// read (hints.hpp). Used by the hints' tests (hints_test.cpp, properties/peers'
// osg_naive_adapter_test.cpp).
#pragma once

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "../support/check.hpp"
#include "hints.hpp"
#include "laws.hpp"

namespace rot::check {

template <adapted Q>
std::vector<law_outcome> run_laws(const std::string& suite, int cases = 200, std::uint64_t seed = 20260001) {
  rc::detail::TestParams p = rc::detail::configuration().testParams;
  const char* env = std::getenv("RC_PARAMS");
  if (!(env && std::strstr(env, "seed="))) p.seed = seed;
  p.maxSuccess = cases;
  std::vector<law_outcome> results;
  for (const property& law : properties<Q>()) {
    if (!law.body) {
      results.push_back({law.name, false, true, "", ""});
      continue;
    }
    const rot_props::Outcome o = rot_props::run_property(suite + "." + law.name, law.body, p);
    results.push_back({law.name, true, o.passed, o.failure, rot_props::counterexample_text(o.counterexample)});
    if (!o.passed) std::cout << "  fails: " << law.name << ": " << o.failure << "\n";
  }
  return results;
}

}  // namespace rot::check

// rot_peers: the adapter laws over rot, Eigen and glm, and the differential comparison.
//   rot_peers [gtest flags]     the tests (make test): each law holds, or fails as known
//   rot_peers --json            every law run once, the differential table; JSON on stdout
//                               (what `rotcheck peers` writes to peers.json, API.md)
// RC_PARAMS (seed=, max_success=) applies in both modes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "differential.hpp"
#include "registry.hpp"

#ifndef ROT_PEERS_GIT_REVISION
#define ROT_PEERS_GIT_REVISION "unknown"
#endif

namespace {

int run_json(const char* exe) {
  nlohmann::json out;
  out["git"] = ROT_PEERS_GIT_REVISION;
  out["peers"] = nlohmann::json::array();
  for (const rot_peers::PeerSuite& s : rot_peers::suites()) {
    nlohmann::json p{{"peer", s.peer}, {"version", s.version}, {"type", s.type}, {"scalar", s.scalar}, {"conventions", s.conventions}};
    p["properties"] = nlohmann::json::array();
    for (const rot_peers::Law& law : s.laws) {
      bool known = false;
      for (const auto& k : s.known) known = known || k.first == law.name;
      nlohmann::json r{{"property", law.name}, {"expected", law.body ? (known ? "fails" : "holds") : "not-declared"},
                       {"cases", 0}, {"failure", ""}, {"counterexample", ""}, {"replay", ""}};
      if (!law.body) {
        r["verdict"] = "not-declared";
      } else {
        const std::string id = s.suite + "." + law.name;
        const rot_peers::LawResult o = rot_peers::run_law(id, law.body);
        r["verdict"] = o.passed ? "holds" : "fails";
        r["cases"] = o.cases;
        if (!o.passed) {
          r["failure"] = o.failure;
          r["counterexample"] = o.counterexample;
          r["replay"] = std::string("RC_PARAMS=\"") + (std::getenv("RC_PARAMS") ? std::getenv("RC_PARAMS") : "") + "\" " + exe +
                        " --gtest_filter='" + id + "'";
        }
      }
      p["properties"].push_back(r);
    }
    out["peers"].push_back(p);
  }
  out["differential"] = rot_peers::differential_json(20260001ULL, 2000);
  std::cout << out.dump(1) << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Deterministic by default: the tests assert which laws each peer fails, so the cases
  // must not change from run to run. RC_PARAMS given by the user wins.
  if (!std::getenv("RC_PARAMS")) setenv("RC_PARAMS", "seed=20260001", 1);
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--json") == 0) return run_json(argv[0]);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

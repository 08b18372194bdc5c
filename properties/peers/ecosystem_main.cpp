// rot_peers_ecosystem: the adapter laws and the known-answer tests over the ecosystem's
// rotation libraries (Bullet, tf2, Assimp, OpenSceneGraph, OGRE, Irrlicht, KDL, Ceres,
// Boost.QVM), each compiled in only when CMake found it (ROT_ECOSYSTEM_PEERS, README.md).
//   rot_peers_ecosystem [gtest flags]   each law holds, or fails as known; each KAT holds
//   rot_peers_ecosystem --json          every law run once, JSON on stdout in rot_peers'
//                                       format without the differential table (what
//                                       `rotcheck peers --ecosystem` adds to peers.json)
// RC_PARAMS (seed=, max_success=) applies as in rot_peers.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "registry.hpp"
#include "run_law.hpp"

namespace rot_peers {
LawResult run_law(const std::string& id, void (*body)()) { return run_law_through_rapidcheck(id, body); }
}  // namespace rot_peers

namespace {

// The same rows as rot_peers --json (peers_main.cpp), one per registered suite.
int run_json(const char* exe) {
  nlohmann::json out;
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
      for (const auto& k : s.known)
        if (k.first == law.name) r["finding"] = k.second;
      p["properties"].push_back(r);
    }
    out["peers"].push_back(p);
  }
  std::cout << out.dump(1) << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Deterministic by default, as rot_peers (peers_main.cpp): the known failures are asserted,
  // so the cases must not change from run to run. RC_PARAMS given by the user wins.
  if (!std::getenv("RC_PARAMS")) setenv("RC_PARAMS", "seed=20260001", 1);
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--json") == 0) return run_json(argv[0]);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

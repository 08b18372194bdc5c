// rot_peers_ecosystem: the adapter laws and the known-answer tests over the ecosystem's
// rotation libraries (Bullet, tf2, Assimp, OpenSceneGraph, OGRE, Irrlicht, KDL, Ceres,
// Boost.QVM), each compiled in only when CMake found it (ROT_ECOSYSTEM_PEERS, README.md).
//   rot_peers_ecosystem [gtest flags]   each law holds, or fails as known; each KAT holds
//   rot_peers_ecosystem --json          every law run once and the double types' differential
//                                       rows against rot, JSON on stdout in rot_peers' format
//                                       (what `rotcheck peers --ecosystem` adds to peers.json),
//                                       and the libraries not installed
// RC_PARAMS (seed=, max_success=) applies as in rot_peers.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>

#include "differential.hpp"
#include "peer_json.hpp"
#include "registry.hpp"
#include "run_law.hpp"

#ifndef ROT_ECO_NOT_INSTALLED
#define ROT_ECO_NOT_INSTALLED ""
#endif

namespace rot_peers {
LawResult run_law(const std::string& id, void (*body)()) { return run_law_through_rapidcheck(id, body); }
}  // namespace rot_peers

namespace {

// The same rows as rot_peers --json (peer_json.hpp), one per registered suite, and the
// libraries this build does not have.
int run_json(const char* exe) {
  nlohmann::json out;
  out["peers"] = nlohmann::json::array();
  for (const rot_peers::PeerSuite& s : rot_peers::suites()) out["peers"].push_back(rot_peers::suite_json(s, exe));
  // The libraries CMake did not find (ecosystem.cmake): listed with their Debian package, not dropped.
  out["not_installed"] = nlohmann::json::array();
  const std::string missing = ROT_ECO_NOT_INSTALLED;
  for (std::size_t a = 0, b; a < missing.size(); a = b + 1) {
    b = missing.find(',', a);
    if (b == std::string::npos) b = missing.size();
    const std::string item = missing.substr(a, b - a);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) continue;
    out["not_installed"].push_back({{"peer", item.substr(0, eq)}, {"install", "apt-get install " + item.substr(eq + 1)}});
  }
  out["differential"] = rot_peers::differential_json(20260001ULL, 2000);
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

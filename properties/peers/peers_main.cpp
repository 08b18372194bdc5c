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
#include "peer_json.hpp"
#include "registry.hpp"

#ifndef ROT_PEERS_GIT_REVISION
#define ROT_PEERS_GIT_REVISION "unknown"
#endif

namespace {

int run_json(const char* exe) {
  nlohmann::json out;
  out["git"] = ROT_PEERS_GIT_REVISION;
  out["peers"] = nlohmann::json::array();
  for (const rot_peers::PeerSuite& s : rot_peers::suites()) out["peers"].push_back(rot_peers::suite_json(s, exe));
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

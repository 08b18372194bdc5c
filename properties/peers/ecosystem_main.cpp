// rot_peers_ecosystem: the adapter laws and the known-answer tests over the ecosystem's
// rotation libraries (Bullet, tf2, Assimp, OpenSceneGraph, OGRE, Irrlicht, KDL, Ceres,
// Boost.QVM), each compiled in only when CMake found it (ROT_ECOSYSTEM_PEERS, README.md).
//   rot_peers_ecosystem [gtest flags]   each law holds, or fails as known; each KAT holds
// RC_PARAMS (seed=, max_success=) applies as in rot_peers.
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char** argv) {
  // Deterministic by default, as rot_peers (peers_main.cpp): the known failures are asserted,
  // so the cases must not change from run to run. RC_PARAMS given by the user wins.
  if (!std::getenv("RC_PARAMS")) setenv("RC_PARAMS", "seed=20260001", 1);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// The peers under test: one entry per (implementation, scalar type), with its version, its
// conventions, its laws and the findings the project's tests assert (known failures).
// Each peer_*.cpp adds its entries at static-initialisation time (add_peer.hpp);
// peers_main.cpp runs them as GoogleTest tests or, with --json, for `rotcheck peers`.
// This header is light on purpose (no RapidCheck, no MPFR): peers_main.cpp compiles fast.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rot_peers {

struct Law {
  std::string name;
  void (*body)();  // null: the peer does not declare the operation
};

struct PeerSuite {
  std::string peer, version, type, scalar, suite;
  std::vector<std::string> conventions;
  std::vector<Law> laws;
  std::vector<std::pair<std::string, std::string>> known;  // property, the finding
};

inline std::vector<PeerSuite>& suites() {
  static std::vector<PeerSuite> s;
  return s;
}

struct LawResult {
  bool passed = false;
  int cases = 0;
  std::string failure, counterexample;
};
// Runs one law through RapidCheck under the id "suite.property" (peer_rot.cpp).
LawResult run_law(const std::string& id, void (*body)());

}  // namespace rot_peers

// The differential comparison's bookkeeping, for every peer this executable registers
// (rot_peers: Eigen, glm; rot_peers_ecosystem: the ecosystem's double types): each input is
// counted once, as agreement, double cover, convention or inaccuracy, and each inaccuracy
// is judged by MPFR for one side.
#include <gtest/gtest.h>

#include <set>

#include "differential.hpp"
#include "differential_peer.hpp"

namespace {

TEST(Differential, everyInputIsClassified) {
  const std::vector<rot_peers::DiffRow> rows = rot_peers::differential(20260001ULL, 2000);
  ASSERT_FALSE(rows.empty());
  std::set<std::string> seen;
  for (const auto& r : rows) {
    seen.insert(r.peer);
    EXPECT_EQ(r.inputs, 2000) << r.operation << " " << r.peer;
    EXPECT_EQ(r.inputs, r.agree + r.double_cover + r.convention + r.inaccuracy) << r.operation << " " << r.peer;
    EXPECT_EQ(r.inaccuracy, r.peer_closer + r.rot_closer) << r.operation << " " << r.peer;
  }
  // Every double peer registered has its rows (the seven operations, to_euler ZYX only where declared).
  EXPECT_EQ(seen.size(), rot_peers::differential_peers().size());
}

}  // namespace

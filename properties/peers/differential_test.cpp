// The differential comparison as tests: every disagreement is classified, and the
// classification is the one measured (README.md), so that a change in a peer is noticed.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "differential.hpp"

namespace {

const std::vector<rot_peers::DiffRow>& rows() {
  static const std::vector<rot_peers::DiffRow> r = rot_peers::differential(20260001ULL, 2000);
  return r;
}

const rot_peers::DiffRow& row(const std::string& op, const std::string& peer) {
  for (const auto& r : rows())
    if (r.operation == op && r.peer == peer) return r;
  throw std::runtime_error("no differential row " + op + " " + peer);
}

// Measured (seed 20260001, 2000 inputs): Eigen 3.4.0 and glm 0.9.9.8 agree with rot within
// the bounds for the algebra, rotation, matrix and SLERP on every input, near 0 and π too.
TEST(Differential, peersAgreeWithRotOnTheAlgebraRotationMatrixAndSlerp) {
  for (const char* peer : {"Eigen", "glm"})
    for (const char* op : {"compose", "rotate", "inverse", "to_matrix", "slerp"}) {
      const auto& r = row(op, peer);
      EXPECT_EQ(r.agree, r.inputs) << op << " " << peer;
    }
}

// Matrix → quaternion: rot returns w ≥ 0; Eigen and glm return either sign — every
// disagreement is the double cover, none is an inaccuracy.
TEST(Differential, fromMatrixDisagreementsAreTheDoubleCover) {
  for (const char* peer : {"Eigen", "glm"}) {
    const auto& r = row("from_matrix", peer);
    EXPECT_GT(r.double_cover, 0) << peer;
    EXPECT_EQ(r.inaccuracy + r.convention, 0) << peer;
  }
}

// Euler ZYX: Eigen's first angle in [0, π] gives another triple of the same rotation
// (convention) where rot's is negative; glm's eulerAngles is inaccurate near gimbal lock,
// and the MPFR reference says rot is closer on every such input.
TEST(Differential, eulerDisagreementsAreEigensRangeAndGlmsInaccuracy) {
  const auto& e = row("to_euler ZYX", "Eigen");
  EXPECT_GT(e.convention, 0);
  EXPECT_EQ(e.inaccuracy, 0);
  const auto& g = row("to_euler ZYX", "glm");
  EXPECT_GT(g.inaccuracy, 0);
  EXPECT_EQ(g.rot_closer, g.inaccuracy);
  EXPECT_GT(g.peer_max_u, 1e6);
}

}  // namespace

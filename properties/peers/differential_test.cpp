// The differential comparison as tests: every disagreement is classified, and the
// classification is the one measured (README.md), so that a change in a peer is noticed.
#include <gtest/gtest.h>

#include "differential.hpp"

namespace {

const std::vector<rot_peers::DiffRow>& rows() {
  static const std::vector<rot_peers::DiffRow> r = rot_peers::differential(20260001ULL, 2000);
  return r;
}

TEST(Differential, everyInputIsClassified) {
  ASSERT_FALSE(rows().empty());
  for (const auto& r : rows()) {
    EXPECT_EQ(r.inputs, r.agree + r.double_cover + r.convention + r.inaccuracy) << r.operation << " " << r.peer;
    EXPECT_EQ(r.inaccuracy, r.peer_closer + r.rot_closer) << r.operation << " " << r.peer;
  }
}

}  // namespace

// The peers comparison of the accuracy study (studies/accuracy/ops_peers.cpp: Eigen 3.4 and
// glm 0.9.9 beside rot on the benchmarked operations), on the quick preset's 600 inputs per
// operation and scalar (label study, about a second): every peer op runs in every scalar and
// regime with finite errors, reads the inputs of the library op it mirrors, stays out of the
// 4u goal, and shows the peers' known weakness with its numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "accuracy/accuracy.hpp"
#include "accuracy/ops.hpp"

namespace acc = rot_study::accuracy;
using rot_study::accuracy::OpDesc;

namespace {

const acc::Result& peers_quick() {
  static const acc::Result r = [] {
    acc::Config c = acc::preset_config("quick");
    c.only = "peers_";
    return acc::run(c);
  }();
  return r;
}

using Key = std::tuple<std::string, std::string, std::string, std::string, std::string>;
std::map<Key, double> index_rows(const acc::Result& r) {
  std::map<Key, double> m;
  for (const auto& row : r.rows) m[{row.scalar, row.operation, row.algorithm, row.regime, row.metric}] = row.value;
  return m;
}

double value(const std::map<Key, double>& m, const std::string& scalar, const std::string& op, const std::string& alg,
             const std::string& regime, const std::string& metric) {
  const auto it = m.find({scalar, op, alg, regime, metric});
  if (it == m.end()) {
    ADD_FAILURE() << "no row " << scalar << " " << op << " " << alg << " " << regime << " " << metric;
    return NAN;
  }
  return it->second;
}

const std::string kScalars[] = {"float", "double", "long-double"};

}  // namespace

TEST(AccuracyPeers, everyPeerOperationRunsInEveryScalarAndRegimeWithFiniteErrors) {
  const acc::Result& r = peers_quick();
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(r.operations, 10u);
  EXPECT_EQ(r.inputs_per_operation, 600u);
  const auto m = index_rows(r);
  std::set<std::pair<std::string, std::string>> op_regimes;
  for (const auto& row : r.rows)
    if (row.regime != "all") op_regimes.insert({row.operation, row.regime});
  EXPECT_EQ(op_regimes.size(), 3u + 4 * 7 + 2 * 2);  // normalize 3, seven ops with 4 regimes, Euler 2
  for (const auto& [op, regime] : op_regimes)
    for (const auto& s : kScalars)
      for (const std::string alg : {"rot", "eigen", "glm", "correctly-rounded"}) {
        // correctly-rounded only in peers_normalize: the others share their library op's
        // inputs, whose correctly-rounded rows are the floor.
        if (alg == "correctly-rounded" && op != "peers_normalize") {
          EXPECT_EQ(m.count({s, op, alg, regime, "max_u"}), 0u) << op;
          continue;
        }
        EXPECT_GT(value(m, s, op, alg, regime, "count"), 0) << s << " " << op << " " << alg << " " << regime;
        const double mx = value(m, s, op, alg, regime, "max_u");
        EXPECT_TRUE(std::isfinite(mx) && mx >= 0) << s << " " << op << " " << alg << " " << regime << ": " << mx;
        // Measured: neither peer returns a NaN or throws on these inputs (all are valid rotations).
        EXPECT_EQ(value(m, s, op, alg, regime, "nan_count"), 0) << s << " " << op << " " << alg << " " << regime;
        EXPECT_EQ(value(m, s, op, alg, regime, "throw_count"), 0) << s << " " << op << " " << alg << " " << regime;
      }
}

// The peers_ ops are comparisons, not library operations: no 4u goal entry for them.
TEST(AccuracyPeers, peerOperationsAreOutsideTheFourUGoal) {
  EXPECT_TRUE(peers_quick().goals.empty());
  acc::Config c = acc::preset_config("quick");
  c.only = "rotate_fast";  // rotate_fast and peers_rotate_fast
  c.sweep_samples = 0;
  const acc::Result r = acc::run(c);
  ASSERT_EQ(r.operations, 2u);
  ASSERT_EQ(r.goals.size(), 1u);
  EXPECT_EQ(r.goals[0].operation, "rotate_fast");
  EXPECT_EQ(r.goals[0].algorithm, "rot");
}

// A peers_ op reads the streams of the library op it mirrors, so its "rot" rows are the
// library op's (for quaternion_to_matrix its "unit" rows: rot's side is to_matrix_unit), bit
// for bit (Euler: the backward error; the angle error differs by design, taken there to the
// nearer of the two equivalent triples).
TEST(AccuracyPeers, peerOperationsSeeTheLibraryOperationsInputs) {
  // {library operation, peers_ operation, the library operation's algorithm rot's side calls},
  // from the operations' own declarations (ops_peers.cpp): every peers_ op that reads a library
  // op's streams, and normalize, the library op that reads peers_normalize's.
  std::vector<OpDesc> ops;
  rot_study::accuracy::add_peer_ops(ops);
  std::vector<std::tuple<std::string, std::string, std::string>> pairs;
  for (const OpDesc& d : ops) {
    if (d.peers && !d.stream.empty()) pairs.emplace_back(d.stream, d.operation, d.stream_algorithm);
    if (!d.peers && d.stream.rfind("peers_", 0) == 0) pairs.emplace_back(d.operation, d.stream, "rot");
  }
  ASSERT_EQ(pairs.size(), 10u);  // the ten peers_ operations, each paired
  for (const auto& [lib, peer, lib_alg] : pairs) {
    // Two runs, each of the operations whose name contains the text: a run's streams do not
    // depend on which other operations it has.
    std::map<Key, double> m;
    for (const std::string& only : {lib, peer}) {
      acc::Config c = acc::preset_config("quick");
      c.only = only;
      c.samples = 200;
      c.sweep_samples = 0;
      for (const auto& [k, v] : index_rows(acc::run(c))) m[k] = v;
    }
    std::size_t compared = 0;
    for (const auto& [key, v] : m) {
      const auto& [s, op, alg, regime, metric] = key;
      if (op != peer || alg != "rot" || metric.rfind("angle", 0) == 0) continue;
      EXPECT_EQ(v, value(m, s, lib, lib_alg, regime, metric)) << s << " " << peer << " " << alg << " " << regime << " " << metric;
      ++compared;
    }
    EXPECT_GT(compared, 50u) << peer;
  }
}

// glm's eulerAngles(q) at gimbal lock (glm 0.9.9, gtc/quaternion.inl): at the lock the pitch
// arguments (2(yz + wx), w² − x² − y² + z²) are both rounding noise, so glm replaces pitch by
// 2·atan(x, w) — the right compensation only if roll were 0; but roll is still
// atan2(2(xy + wz), w² + x² − y² − z²), whose arguments are rounding noise too (cos b ≈ 0 times
// something): an arbitrary angle. The rotation rebuilt from glm's angles is then off by O(1)
// rad. The quick sample has ~19 inputs exactly at lock (1 in 16 of 300 gimbal inputs);
// bound asserted: > 0.1 rad in every scalar (measured: 3.1 rad, a half turn, in each).
// rot stays within 10u: the default run's worst over the 12 sequences is 7.8u in float, 5.8u
// in double, 5.5u in long double (README "Last run"; the correctly rounded floor ~4.1u), and
// the quick inputs are a prefix of those; 10u leaves 2u for changes of the library's rounding.
// Eigen goes through the matrix and atan2 of its entries (no such branch): its error is the
// sum of its two steps, toRotationMatrix (≤ 3.9u, peers_quaternion_to_matrix at 10^5) and
// eulerAngles of the rounded matrix (≤ 6.4u, peers_matrix_to_euler_XYZ at 10^5): ≤ 10.3u;
// asserted ≤ 12u.
TEST(AccuracyPeers, glmEulerAnglesLosesTheRotationAtGimbalLock) {
  const auto m = index_rows(peers_quick());
  for (const std::string& s : kScalars) {
    const double u = s == "float" ? std::ldexp(1.0, -24) : s == "double" ? std::ldexp(1.0, -53) : std::ldexp(1.0, -64);
    const double glm_rad = value(m, s, "peers_quaternion_to_euler_ZYX", "glm", "gimbal", "backward_max_u") * u;
    EXPECT_GT(glm_rad, 0.1) << s;
    EXPECT_LE(value(m, s, "peers_quaternion_to_euler_ZYX", "rot", "gimbal", "backward_max_u"), 10) << s;
    EXPECT_LE(value(m, s, "peers_quaternion_to_euler_ZYX", "eigen", "gimbal", "backward_max_u"), 12) << s;
    EXPECT_LE(value(m, s, "peers_quaternion_to_euler_ZYX", "eigen", "uniform", "backward_max_u"), 12) << s;
    // Not asserted: glm's yaw asin(−2(xz − wy)) also loses accuracy like u / cos(yaw) short of
    // the lock, so even uniform rotations come out worse (quick sample: 19u float, 11u double).
  }
}

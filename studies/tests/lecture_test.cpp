// The lecture study's invariants (label study, well under a second): SLERP's angular speed
// is constant and Euler-angle interpolation's is not (C20), the two paths share their ends
// but not their middle (C2), the element-wise matrix blend of a half turn reaches det 0
// (C5), and the smallest singular value of the Euler-angle Jacobian vanishes at gimbal lock
// in proportion to the distance (C3), matching its closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "lecture/lecture.hpp"

namespace lec = rot_study::lecture;

namespace {
const lec::Result& result() {
  static const lec::Result r = lec::run(lec::Config{});
  return r;
}

std::map<double, double> series(const std::string& figure, const std::string& method, const std::string& metric) {
  std::map<double, double> out;
  for (const auto& row : result().lecture)
    if (row.figure == figure && row.method == method && row.metric == metric) out[row.t] = row.value;
  return out;
}
}  // namespace

TEST(LectureStudy, slerpSpeedIsConstantAndEulerLerpSpeedIsNot) {
  for (const char* m : {"slerp", "euler-lerp", "nlerp"}) EXPECT_EQ(series("c20-speed", m, "angular_speed").size(), 101u);
  double lo = INFINITY, hi = 0;
  for (const auto& [t, w] : series("c20-speed", "slerp", "angular_speed")) {
    lo = std::min(lo, w);
    hi = std::max(hi, w);
  }
  // Constant up to the finite-difference error: O(h²) truncation with h = 2^-20 and ~u_ld/h
  // rounding, both below 1e-10 relative.
  EXPECT_LT(hi / lo - 1, 1e-9);
  lo = INFINITY;
  hi = 0;
  for (const auto& [t, w] : series("c20-speed", "euler-lerp", "angular_speed")) {
    lo = std::min(lo, w);
    hi = std::max(hi, w);
  }
  EXPECT_GT(hi / lo, 1.2);  // visibly not constant
}

TEST(LectureStudy, pathsShareTheirEndsButNotTheirMiddle) {
  const auto ex = series("c2-path", "euler-lerp", "x"), sx = series("c2-path", "slerp", "x");
  const auto ey = series("c2-path", "euler-lerp", "y"), sy = series("c2-path", "slerp", "y");
  const auto ez = series("c2-path", "euler-lerp", "z"), sz = series("c2-path", "slerp", "z");
  for (double t : {0.0, 1.0}) {
    EXPECT_NEAR(ex.at(t), sx.at(t), 1e-15);
    EXPECT_NEAR(ey.at(t), sy.at(t), 1e-15);
    EXPECT_NEAR(ez.at(t), sz.at(t), 1e-15);
  }
  for (const auto& [t, x] : ex) EXPECT_NEAR(x * x + ey.at(t) * ey.at(t) + ez.at(t) * ez.at(t), 1.0, 1e-14);
  EXPECT_GT(result().summary["c2_max_axis_separation_rad"].get<double>(), 0.3);
}

TEST(LectureStudy, elementwiseBlendOfAHalfTurnIsSingularHalfWay) {
  const auto det = series("c5-matrix-lerp", "matrix-lerp-half-turn", "det");
  EXPECT_EQ(det.at(0.5), 0.0);  // diag(0, 0, 1): exactly singular
  EXPECT_EQ(det.at(0.0), 1.0);
  for (const auto& [t, d] : det) EXPECT_NEAR(d, (1 - 2 * t) * (1 - 2 * t), 1e-15);  // det = (1 − 2t)²
  const auto ortho = series("c5-matrix-lerp", "matrix-lerp-half-turn", "ortho_defect");
  EXPECT_GT(ortho.at(0.5), 1.0);  // ‖diag(0,0,1) − I‖_F = √2
  const auto qdet = series("c5-matrix-lerp", "matrix-lerp-quarter-turn", "det");
  EXPECT_NEAR(qdet.at(0.5), 0.5, 1e-15);  // (1 − t)² + t²
}

TEST(LectureStudy, jacobianSigmaMinVanishesAtLockInProportionToTheDistance) {
  // Closed forms: ZXZ, JᵀJ has eigenvalues 1, 1 ± cos b, so σ_min = √(1 − |cos b|),
  // σ_max = √(1 + |cos b|); ZYX the same with sin b. Near lock σ_min ≈ d/√2.
  for (const std::string seq : {"ZXZ", "ZYX"}) {
    std::map<double, std::map<std::string, double>> at;
    for (const auto& row : result().gimbal)
      if (row.sequence == seq) at[row.middle_angle][row.metric] = row.value;
    ASSERT_GT(at.size(), 100u);
    for (const auto& [b, m] : at) {
      const double c = seq == "ZXZ" ? std::fabs(std::cos(b)) : std::fabs(std::sin(b));
      const double d = m.at("lock_distance");
      // σ_min² = 1 − |cos b| = 2 sin²(d/2) exactly (d the distance to the nearer lock), which
      // keeps its relative accuracy for tiny d (1 − |cos b| in double would not).
      const double expect_min = std::sqrt(2.0) * std::sin(d / 2);
      EXPECT_NEAR(m.at("sigma_min"), expect_min, 1e-12 * std::max(expect_min, 1e-300) + 1e-300) << seq << " b=" << b;
      EXPECT_NEAR(m.at("sigma_max"), std::sqrt(1 + c), 1e-12) << seq << " b=" << b;
      if (d == 0) {
        EXPECT_EQ(m.at("sigma_min"), 0.0) << seq << " b=" << b;  // b = 0 exactly: rank 2
      }
      if (d > 0 && d < 1e-6) {
        EXPECT_NEAR(m.at("sigma_min") / d, 1 / std::sqrt(2.0), 1e-6) << seq << " d=" << d;
      }
    }
  }
}

TEST(LectureStudy, summaryGivesTheRatioAtTheSmallestDistance) {
  for (const char* seq : {"ZXZ", "ZYX"}) {
    const auto& g = result().summary["c3_gimbal"][seq];
    EXPECT_NEAR(g["sigma_min_over_distance_at_smallest_distance"].get<double>(), 1 / std::sqrt(2.0), 1e-9) << seq;
    EXPECT_LT(g["smallest_distance"].get<double>(), 1.1e-12) << seq;
  }
}

TEST(LectureStudy, jacobianDoesNotDependOnFirstAndThirdAngle) {
  const rot::EulerSequence seq = rot::parse_euler_sequence("ZYX");
  const auto a = lec::euler_jacobian_singular_values(seq, 0.3L, 0.7L, 0.2L);
  const auto b = lec::euler_jacobian_singular_values(seq, -2.0L, 0.7L, 1.9L);
  EXPECT_NEAR(a[0], b[0], 1e-15);
  EXPECT_NEAR(a[1], b[1], 1e-15);
}

TEST(LectureStudy, sameRunGivesTheSameBytes) {
  const lec::Result again = lec::run(lec::Config{});
  EXPECT_EQ(lec::lecture_csv(result()), lec::lecture_csv(again));
  EXPECT_EQ(lec::gimbal_csv(result()), lec::gimbal_csv(again));
}

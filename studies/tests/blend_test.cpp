// The blending study (studies/blend) on one pair at one weight: the files and their headers,
// the invariants of the measures, agreement between the summary and the per-frame rows,
// determinism, and the refusal of bad configurations. Skips if the CMU clips are absent.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "blend/blend.hpp"
#include "common/study_io.hpp"

namespace fs = std::filesystem;
namespace sb = rot::studies::blend;
using rot::studies::parse_value;
using rot::studies::read_file;
using rot::studies::split_csv_line;
using rot::studies::split_lines;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("rot_blend_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  return p;
}

sb::Config quick(const fs::path& out) {
  sb::Config c = sb::default_config();
  c.pairs = {{"131_01", "131_03"}};  // a walk and the hop whose Hips angles pass ±180°
  c.weights = {0.5};
  c.out = out;
  return c;
}

bool have_clips() {
  const sb::Config c = sb::default_config();
  return fs::exists(c.mocap_dir / "131_01.bvh") && fs::exists(c.mocap_dir / "131_03.bvh");
}

#define REQUIRE_CLIPS() \
  if (!have_clips()) FAIL() << "CMU clips absent from " << sb::default_mocap_dir() << " (data/mocap in the repository): blend study not run"

const fs::path& quick_run() {
  static const fs::path dir = [] {
    const fs::path d = scratch("quick");
    sb::run(quick(d));
    return d;
  }();
  return dir;
}

TEST(BlendStudy, writesTheFourFilesWithTheirHeaders) {
  REQUIRE_CLIPS();
  const fs::path& d = quick_run();
  EXPECT_EQ(split_lines(read_file(d / "blend.csv")).at(0), "study,pair,weight,method,joint,frame,metric,value");
  EXPECT_EQ(split_lines(read_file(d / "blend_summary.csv")).at(0), "study,pair,weight,method,joint,metric,value");
  EXPECT_EQ(split_lines(read_file(d / "blend_pose.csv")).at(0), "study,pose,joint,parent,x,y,z");
  const auto j = nlohmann::json::parse(read_file(d / "blend.json"));
  EXPECT_EQ(j.at("study"), "blend");
  EXPECT_TRUE(j.contains("git_revision") || j.contains("version") || j.size() > 5);
  EXPECT_EQ(j.at("largest_euler_artefact_at_weight_0_5").size(), 1u);
  for (const char* f : {"blend.csv", "blend_summary.csv", "blend_pose.csv", "blend.json"})
    EXPECT_LT(fs::file_size(d / f), 20u * 1000 * 1000) << f;
}

// Summary rows: key "method,joint,metric" → value.
std::map<std::string, double> summary(const fs::path& d) {
  std::map<std::string, double> out;
  const auto lines = split_lines(read_file(d / "blend_summary.csv"));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = split_csv_line(lines[i]);
    EXPECT_EQ(f.size(), 7u);
    out[std::string(f[3]) + "," + std::string(f[4]) + "," + std::string(f[5])] = std::stod(std::string(f[6]));
  }
  return out;
}

TEST(BlendStudy, measuresHaveTheirInvariants) {
  REQUIRE_CLIPS();
  const auto s = summary(quick_run());
  ASSERT_FALSE(s.empty());
  std::size_t joints = 0;
  for (const auto& [k, v] : s) {
    if (k.rfind("euler,", 0) == 0 && k.find(",deviation_max_deg") != std::string::npos) {
      ++joints;
      EXPECT_GE(v, 0.0) << k;
      EXPECT_LE(v, 180.0 + 1e-9) << k;
    }
    // The Euler blend is never shorter than the geodesic (triangle inequality): the excess is
    // ≥ 0 up to the rounding of three distances (a few u·π rad ≈ 1e-13 deg; data at 7 digits).
    if (k.find(",path_excess_max_deg") != std::string::npos) {
      EXPECT_GE(v, -1e-9) << k;
    }
    // NLERP lies on the same great circle as SLERP at a different parameter: at w = 0.5 the
    // two coincide by symmetry (up to rounding, ≤ 1e-6 deg at 7 printed digits).
    if (k.rfind("nlerp,", 0) == 0 && k.find(",deviation_max_deg") != std::string::npos) {
      EXPECT_LT(v, 1e-5) << k;
    }
  }
  EXPECT_EQ(joints, 31u);
  // The artefact is real on these clips: the hop's Hips angles pass ±180°, so some joint
  // deviates by tens of degrees.
  double worst = 0;
  for (const auto& [k, v] : s)
    if (k.rfind("euler,", 0) == 0 && k.find(",deviation_max_deg") != std::string::npos) worst = std::max(worst, v);
  EXPECT_GT(worst, 10.0);
  // The worst joint is ranked 1.
  for (const auto& [k, v] : s)
    if (k.find(",deviation_rank") != std::string::npos && v == 1.0) {
      const std::string joint = k.substr(6, k.find(",deviation_rank") - 6);
      EXPECT_EQ(s.at("euler," + joint + ",deviation_max_deg"), worst);
    }
}

TEST(BlendStudy, perFrameRowsAgreeWithTheSummary) {
  REQUIRE_CLIPS();
  const fs::path& d = quick_run();
  const auto s = summary(d);
  std::map<std::string, double> frame_max;
  const auto lines = split_lines(read_file(d / "blend.csv"));
  ASSERT_GT(lines.size(), 1000u);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = split_csv_line(lines[i]);
    ASSERT_EQ(f.size(), 8u);
    if (f[6] == "deviation_deg") {
      const std::string key = std::string(f[4]);
      frame_max[key] = std::max(frame_max[key], std::stod(std::string(f[7])));
    }
  }
  ASSERT_FALSE(frame_max.empty());
  for (const auto& [joint, m] : frame_max) EXPECT_EQ(m, s.at("euler," + joint + ",deviation_max_deg")) << joint;
}

TEST(BlendStudy, poseFileHasFourPosesOfEveryJoint) {
  REQUIRE_CLIPS();
  const auto lines = split_lines(read_file(quick_run() / "blend_pose.csv"));
  std::map<std::string, int> count;
  for (std::size_t i = 1; i < lines.size(); ++i) count[std::string(split_csv_line(lines[i]).at(1))] += 1;
  EXPECT_EQ(count.size(), 4u);
  for (const char* p : {"source-a", "source-b", "euler", "slerp"}) EXPECT_EQ(count[p], 38) << p;
}

TEST(BlendStudy, sameConfigurationSameBytes) {
  REQUIRE_CLIPS();
  const fs::path d = scratch("again");
  sb::run(quick(d));
  for (const char* f : {"blend.csv", "blend_summary.csv", "blend_pose.csv"})
    EXPECT_EQ(read_file(d / f), read_file(quick_run() / f)) << f;
}

TEST(BlendStudy, refusesBadConfigurations) {
  EXPECT_THROW(sb::parse_pairs("131_01"), sb::config_error);
  EXPECT_THROW(sb::parse_pairs("131_01+"), sb::config_error);
  EXPECT_THROW(sb::parse_weights("0.5,1.5"), sb::config_error);
  EXPECT_THROW(sb::parse_weights("half"), sb::config_error);
  sb::Config c = quick(scratch("bad"));
  c.pairs = {{"131_01", "no_such_clip"}};
  EXPECT_THROW(sb::validate(c), sb::config_error);
  EXPECT_EQ(sb::parse_pairs("a+b,c+d").size(), 2u);
  EXPECT_EQ(sb::parse_weights("0.25,0.5,0.75").size(), 3u);
}

}  // namespace

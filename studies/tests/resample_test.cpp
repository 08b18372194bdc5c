// The resampling study (studies/resample) on one clip at k = 4 and 8: the files and their
// headers, one value per row, the curves pass through their keys, the C² spline has no
// angular-velocity jump at keys (squad none at most keys) while SLERP and Euler lerp do, the spline's
// p95 error is below SLERP's on this clip, the sidecar's winners follow its stated rule,
// determinism, and the refusal of bad configurations.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "common/study_io.hpp"
#include "resample/resample.hpp"

namespace fs = std::filesystem;
namespace sr = rot::studies::resample;
using rot::studies::parse_value;
using rot::studies::read_file;
using rot::studies::split_csv_line;
using rot::studies::split_lines;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("rot_resample_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  return p;
}

sr::Config quick(const fs::path& out) {
  sr::Config c = sr::default_config();
  c.clips = {sr::default_mocap_dir() / "131_01.bvh"};
  c.keep_every = {4, 8};
  c.out = out;
  return c;
}

const fs::path& quick_run() {
  static const fs::path dir = [] {
    const fs::path d = scratch("quick");
    sr::run(quick(d));
    return d;
  }();
  return dir;
}

// (clip, joint, k, method, metric) → value
using Key = std::tuple<std::string, std::string, std::string, std::string, std::string>;
std::map<Key, double> rows(const fs::path& d) {
  std::map<Key, double> m;
  const auto lines = split_lines(read_file(d / "resample.csv"));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const auto f = split_csv_line(lines[i]);
    EXPECT_EQ(f.size(), 7u) << lines[i];
    if (f.size() != 7) continue;
    const Key k{std::string(f[1]), std::string(f[2]), std::string(f[3]), std::string(f[4]), std::string(f[5])};
    EXPECT_TRUE(m.emplace(k, parse_value(f[6])).second) << "two rows for " << lines[i];
  }
  return m;
}

#define REQUIRE_CLIPS() \
  if (!fs::exists(sr::default_mocap_dir() / "131_01.bvh")) FAIL() << "CMU clip 131_01 absent from " << sr::default_mocap_dir()

TEST(ResampleStudy, writesItsFilesWithTheirHeaders) {
  REQUIRE_CLIPS();
  const fs::path& d = quick_run();
  EXPECT_EQ(split_lines(read_file(d / "resample.csv")).at(0), "study,clip,joint,k,method,metric,value");
  EXPECT_EQ(split_lines(read_file(d / "resample_pose.csv")).at(0), "study,clip,k,frame,pose,joint,parent,x,y,z");
  const auto j = nlohmann::json::parse(read_file(d / "resample.json"));
  EXPECT_EQ(j.at("study"), "resample");
  EXPECT_TRUE(j.contains("git_revision") || j.contains("build")) << "no provenance";
  EXPECT_EQ(j.at("configuration").at("keep_every"), nlohmann::json::array({4, 8}));
  EXPECT_TRUE(j.at("winner_rule").is_string());
  EXPECT_TRUE(j.at("definitions").contains("angvel_jump_deg_s"));
  for (const char* k : {"4", "8"}) EXPECT_TRUE(j.at("winners").contains(k)) << k;
  // Every (joint with rotation, k, method) has its eight metrics, plus the pooled rows.
  const auto m = rows(d);
  std::set<std::string> joints;
  for (const auto& [key, v] : m) joints.insert(std::get<1>(key));
  EXPECT_TRUE(joints.count("all"));
  EXPECT_GE(joints.size(), 20u);  // 31 joints in the CMU skeleton, some without rotation channels
  for (const auto& joint : joints)
    for (const char* k : {"4", "8"})
      for (const char* meth : {"euler", "slerp", "squad", "spline"})
        for (const char* metric : {"error_median_deg", "error_p95_deg", "error_max_deg", "angvel_jump_p95_deg_s"})
          EXPECT_TRUE(m.count({"131_01", joint, k, meth, metric})) << joint << " " << k << " " << meth << " " << metric;
}

TEST(ResampleStudy, theCurvesPassThroughTheirKeys) {
  REQUIRE_CLIPS();
  for (const auto& [key, v] : rows(quick_run()))
    if (std::get<4>(key) == "key_error_max_deg") {
      EXPECT_LE(v, 1e-9) << std::get<1>(key) << " " << std::get<2>(key) << " " << std::get<3>(key);
    }
}

TEST(ResampleStudy, errorsAreOrderedAndGrowWithK) {
  REQUIRE_CLIPS();
  const auto m = rows(quick_run());
  for (const auto& [key, v] : m) {
    if (std::get<4>(key) != "error_p95_deg") continue;
    auto other = key;
    std::get<4>(other) = "error_median_deg";
    EXPECT_LE(m.at(other), v);
    std::get<4>(other) = "error_max_deg";
    EXPECT_LE(v, m.at(other));
  }
  for (const char* meth : {"euler", "slerp", "squad", "spline"})
    EXPECT_LT(m.at({"all", "all", "4", meth, "error_p95_deg"}), m.at({"all", "all", "8", meth, "error_p95_deg"})) << meth;
}

TEST(ResampleStudy, theSplineHasNoVelocityJumpAtKeysSlerpAndEulerDo) {
  REQUIRE_CLIPS();
  const auto m = rows(quick_run());
  for (const char* k : {"4", "8"}) {
    // The spline's jumps are the one-sided differences' floor (≤ ~1e-4 deg/s in the recorded
    // run, its largest where the data turn fastest); a real velocity jump on walking data is
    // tens of deg/s. Squad is at that floor at most keys (its p95), not at all of them: its
    // largest jumps are tens of deg/s in the recorded run, so only its p95 is asserted.
    EXPECT_LT(m.at({"all", "all", k, "spline", "angvel_jump_max_deg_s"}), 1e-3) << k;
    EXPECT_LT(m.at({"all", "all", k, "squad", "angvel_jump_p95_deg_s"}), 1e-3) << k;
    EXPECT_GT(m.at({"all", "all", k, "slerp", "angvel_jump_median_deg_s"}), 1.0) << k;
    EXPECT_GT(m.at({"all", "all", k, "euler", "angvel_jump_median_deg_s"}), 1.0) << k;
  }
}

TEST(ResampleStudy, theSplineBeatsSlerpAtP95AndTheWinnerFollowsTheRule) {
  REQUIRE_CLIPS();
  const auto m = rows(quick_run());
  // On 131_01 at k = 4 the recorded p95 are about 0.25° (spline) and 0.98° (slerp).
  EXPECT_LT(m.at({"131_01", "all", "4", "spline", "error_p95_deg"}), m.at({"131_01", "all", "4", "slerp", "error_p95_deg"}));
  const auto j = nlohmann::json::parse(read_file(quick_run() / "resample.json"));
  for (const char* k : {"4", "8"}) {
    const std::string w = j.at("winners").at(k).at("method");
    for (const char* meth : {"euler", "slerp", "squad", "spline"})
      EXPECT_LE(m.at({"all", "all", k, w, "error_p95_deg"}), m.at({"all", "all", k, meth, "error_p95_deg"})) << k << " " << meth;
  }
}

TEST(ResampleStudy, theSameConfigurationGivesTheSameBytes) {
  REQUIRE_CLIPS();
  const fs::path d = scratch("again");
  sr::run(quick(d));
  EXPECT_EQ(read_file(d / "resample.csv"), read_file(quick_run() / "resample.csv"));
  EXPECT_EQ(read_file(d / "resample_pose.csv"), read_file(quick_run() / "resample_pose.csv"));
}

TEST(ResampleStudy, refusesBadConfigurations) {
  EXPECT_THROW(sr::parse_keep_every("1"), sr::config_error);
  EXPECT_THROW(sr::parse_keep_every("2,x"), sr::config_error);
  EXPECT_THROW(sr::parse_keep_every("4,4"), sr::config_error);
  EXPECT_THROW(sr::parse_keep_every("-2"), sr::config_error);
  EXPECT_THROW(sr::parse_keep_every(""), sr::config_error);
  EXPECT_EQ(sr::parse_keep_every("16,2"), (std::vector<std::size_t>{2, 16}));
  EXPECT_THROW(sr::parse_methods("slerp,nlerp"), sr::config_error);
  EXPECT_THROW(sr::parse_methods("slerp,slerp"), sr::config_error);
  sr::Config c = quick(scratch("bad"));
  c.clips = {"/nonexistent/clip.bvh"};
  EXPECT_THROW(sr::validate(c), sr::config_error);
  c = quick(scratch("bad"));
  c.clips.push_back(c.clips.front());
  EXPECT_THROW(sr::validate(c), sr::config_error);
  c = quick(fs::path());
  EXPECT_THROW(sr::validate(c), sr::config_error);
}

TEST(ResampleStudy, quantileIsTypeSeven) {
  std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(sr::quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(sr::quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(sr::quantile(v, 0.95), 3.85);
}

}  // namespace

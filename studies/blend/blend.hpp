// The blending study (`rotcheck study blend`, issue 9, the lecture's claim C22): blend pairs
// of the CMU clips with the Euler-angle, NLERP and SLERP methods (rot/blend.hpp) and measure,
// per joint and frame, how far the Euler blend leaves the shortest path, and the angular
// velocity of every joint along each blended clip. See studies/blend/README.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rot::studies::blend {

class config_error : public std::runtime_error {
 public:
  explicit config_error(const std::string& what) : std::runtime_error(what) {}
};

struct Config {
  std::filesystem::path mocap_dir;  // folder of the .bvh files
  // Clip pairs by file stem ("131_01"): the first gives the frame count (weight 0).
  std::vector<std::pair<std::string, std::string>> pairs;
  std::vector<double> weights;
  std::size_t worst_joints = 3;  // per (pair, weight): per-frame rows for this many worst joints
  std::filesystem::path out;
};

// The default: the three pairs of the three clips at weights 0.25, 0.5, 0.75; mocap_dir is
// the build's ROT_MOCAP_DIR (data/mocap in the repository).
Config default_config();
std::filesystem::path default_mocap_dir();
// "131_01+131_02,131_01+131_03" → pairs; throws config_error naming the bad text.
std::vector<std::pair<std::string, std::string>> parse_pairs(const std::string& text);
// "0.25,0.5" → weights in [0, 1]; throws config_error.
std::vector<double> parse_weights(const std::string& text);
// Throws config_error for an empty pair or weight list, a missing clip file, no output folder.
void validate(const Config& c);

struct Worst {
  std::string pair, joint;
  double weight = 0;
  std::size_t frame = 0;
  double value = 0;  // degrees (deviation) or CMU length units (position gap)
};

struct RunSummary {
  double seconds = 0;
  std::vector<Worst> worst_deviation;  // per (pair, weight): the largest Euler deviation from SLERP
  std::vector<Worst> worst_gap;        // per (pair, weight): the largest position gap
  std::vector<Worst> worst_smooth;     // per (pair, weight): the largest deviation at a joint whose
                                       // sources never turn by more than 90° in one frame
  Worst pose;                          // the frame drawn in blend_pose.csv
};

// Writes blend.csv, blend_summary.csv, blend_pose.csv, blend_artefact_pose.csv and blend.json
// into c.out.
RunSummary run(const Config& c);

}  // namespace rot::studies::blend

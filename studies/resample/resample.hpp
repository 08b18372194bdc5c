// The resampling study (`rotcheck study resample`, issue 20 item 3): keep every k-th frame of
// the CMU clips, rebuild the dropped frames per joint with Euler lerp, SLERP, squad and the C²
// rotation spline (reconstruct.hpp), and measure the angular error against the true frames and
// the jump of the rebuilt angular velocity at the keys. See studies/resample/README.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "resample/reconstruct.hpp"

namespace rot::studies::resample {

class config_error : public std::runtime_error {
 public:
  explicit config_error(const std::string& what) : std::runtime_error(what) {}
};

struct Config {
  std::vector<std::filesystem::path> clips;  // .bvh files; named in the outputs by file stem
  std::vector<std::size_t> keep_every;       // k ≥ 2, increasing
  std::vector<Method> methods;
  std::filesystem::path out;
};

// The three CMU clips of data/mocap (the build's ROT_MOCAP_DIR), k = 2, 4, 8, 16, all methods.
Config default_config();
std::filesystem::path default_mocap_dir();
// "2,4,8,16" → {2, 4, 8, 16}: integers ≥ 2, no repeats (sorted); throws config_error naming the bad text.
std::vector<std::size_t> parse_keep_every(const std::string& text);
// "euler,slerp" → methods, no repeats, in the given order; throws config_error.
std::vector<Method> parse_methods(const std::string& text);
// Throws config_error for no clips / k / methods, a missing clip file, two clips with one
// stem, no output folder.
void validate(const Config& c);

struct Winner {
  std::size_t k = 0;
  std::string method;
  double p95_deg = 0;
};

struct RunSummary {
  double seconds = 0;
  std::vector<Winner> winners;  // per k: the lowest pooled p95 error
  // per (k, method): pooled over all clips and joints
  struct Pooled {
    std::size_t k = 0;
    std::string method;
    double median_deg = 0, p95_deg = 0, max_deg = 0, jump_p95_deg_s = 0;
  };
  std::vector<Pooled> pooled;
};

// Writes resample.csv, resample_pose.csv and resample.json into c.out (each atomically).
RunSummary run(const Config& c);

// The p-quantile (p in [0, 1]) of the values by linear interpolation between order statistics
// (Hyndman–Fan type 7, R's default: h = (n − 1)p); 0 for no values. Sorts `v`.
double quantile(std::vector<double>& v, double p);

}  // namespace rot::studies::resample

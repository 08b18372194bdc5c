// `rotcheck study accuracy`: the error of every conversion, distance, vector rotation and
// SLERP of the library in float, double and long double, against the same operation in
// 256-bit MPFR on the same (exactly promoted) input; per regime (uniform, near 0, tiny,
// near π, gimbal lock, near-identical and near-antipodal pairs) and as a sweep toward each
// singularity, for the library's algorithm and the naive one it replaces (naive.hpp).
// See README.md in this folder for the question, the metrics and the last results.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rot_study::accuracy {

struct Config {
  std::string preset = "default";
  std::uint64_t samples = 100000;      // inputs per operation and scalar, split over its regimes
  std::uint64_t sweep_samples = 64;    // inputs per sweep point
  int sweep_points_per_decade = 4;     // log-spaced distances from 1e-1 down to 4u
  std::uint64_t seed = 1;
  unsigned threads = 0;                // 0: all hardware threads
  std::vector<std::string> scalars{"float", "double", "long-double"};
  std::vector<std::string> sweep_sequences{"ZXZ", "ZYX"};  // Euler sequences swept to lock
  std::string only;                    // if non-empty: only operations whose name contains it
};

// The presets: "quick" (seconds: 600 inputs per operation, 6 per sweep point, 2 points per
// decade) and "default" (the report's configuration). Throws std::invalid_argument naming
// an unknown preset.
Config preset_config(const std::string& preset);

// One line of accuracy.csv / accuracy_sweep.csv (without the constant `study` column).
struct Row {
  std::string scalar, operation, algorithm, regime, metric;
  double value;
};
struct SweepRow {
  std::string scalar, operation, algorithm, singularity;
  double distance;
  std::string metric;
  double value;
};

// The goal (issue 19), per library operation (algorithm not naive), in double: the worst
// max_u over the regimes within this many u of the floor (floor_u below).
inline constexpr double kGoalAboveFloorU = 2.0;
struct Goal {
  std::string operation, algorithm;
  double worst_u;          // max over regimes of max_u (the backward error for Euler outputs)
  std::string worst_regime;
  std::uint64_t nan_count, throw_count;
  bool met;                // worst_u ≤ floor_u + kGoalAboveFloorU, no NaN, nothing thrown
  double floor_u;          // the same worst case for the correctly rounded reference
  // Non-empty for a formula as written (OpDesc::as_written, outside the library): why. Such a goal is
  // reported, its met computed as for any other, but it is not counted in Result::held.
  std::string as_written;
};

struct Result {
  std::vector<Row> rows;
  std::vector<SweepRow> sweep;
  std::vector<Goal> goals;
  // The goals the library is held to: those not as written (src/lecture), and how many of them are met.
  std::size_t held = 0, held_met = 0;
  std::uint64_t inputs_per_operation = 0;  // per scalar
  std::size_t operations = 0;
  double seconds = 0;
  bool interrupted = false;
};

// Names of the operations the study measures (after Config::only).
std::vector<std::string> operation_names(const Config& config);

// Runs the study. progress(done, total, what) is called after each finished task, from any
// thread (serialised). Throws std::invalid_argument for a bad configuration before any work.
Result run(const Config& config,
           const std::function<void(std::size_t, std::size_t, const std::string&)>& progress = {});

// Writes accuracy.csv, accuracy_sweep.csv and accuracy.json into dir (created if missing),
// each atomically (temporary file, then rename). start_time is an ISO-8601 UTC string.
void write(const Result& result, const Config& config, const std::string& dir,
           const std::string& start_time);

// The CSV texts alone (what write() puts in the files), for tests of determinism.
std::string accuracy_csv(const Result& result);
std::string sweep_csv(const Result& result);
nlohmann::ordered_json sidecar(const Result& result, const Config& config, const std::string& start_time);

}  // namespace rot_study::accuracy

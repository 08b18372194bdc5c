// rot_reports: renders what the studies wrote (reports/README.md). A report is always
// read -> render: it never recomputes a number the studies measured; it selects, sorts,
// tabulates and plots them. Every problem with the input (a missing study, a truncated CSV,
// a sidecar from another schema) becomes a Diagnostic naming the file, shown in the page and
// on stderr, and the rest of the report still renders.
#pragma once

#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rot::reports {

// The sidecar schema this renderer reads (the "schema_version" field of <study>.json, when
// the study writes one). A sidecar declaring another schema is refused with a diagnostic.
inline constexpr int kSidecarSchemaVersion = 1;

struct Diagnostic {
  enum class Level { warning, error };
  Level level = Level::error;
  std::string file;     // the input file concerned (name relative to the study dir)
  std::string message;  // what was wrong, in one sentence
};
std::string to_string(const Diagnostic& d);  // "error: drift.csv: line 12 has 5 fields, ..."

// The value at a dotted path ("reference.self_check.passed") in a JSON object, or nullptr.
const nlohmann::json* json_path(const nlohmann::json& j, const std::string& dotted);

// ---- the data the studies wrote (API.md, "Data contracts") ---------------------------
struct DriftRow {
  std::string scalar, representation, policy, generator, metric;
  long long seed = 0;
  double step = 0, value = 0;
  std::size_t line = 0;  // the line of the CSV file it was read from (1 = the header)
};
struct DriftFitRow {
  std::string scalar, representation, policy, generator, metric;
  double seeds = 0, exponent = 0, exponent_min = 0, exponent_max = 0;
  double c_sqrtN = 0, c_sqrtN_min = 0, c_sqrtN_max = 0;
  std::size_t line = 0;  // the line of the CSV file it was read from (1 = the header)
};
struct AccuracyRow {
  std::string scalar, operation, algorithm, regime, metric;
  double value = 0;
  std::size_t line = 0;  // the line of the CSV file it was read from (1 = the header)
};
struct SweepRow {
  std::string scalar, operation, algorithm, singularity, metric;
  double distance = 0, value = 0;
};
struct LectureRow {
  std::string figure, method, metric;
  double t = 0, value = 0;
  std::size_t line = 0;  // the line of the CSV file it was read from (1 = the header)
};
struct GimbalRow {
  std::string sequence, metric;
  double middle_angle = 0, value = 0;
  std::size_t line = 0;  // the line of the CSV file it was read from (1 = the header)
};

// blend_summary.csv (study blend): per (pair, weight, method, joint) summaries.
struct BlendSummaryRow {
  std::string pair, method, joint, metric;
  double weight = 0, value = 0;
  std::size_t line = 0;  // the line of the CSV file it was read from (1 = the header)
};
// blend_artefact_pose.csv (study blend): joint positions, front view, of the poses source-a,
// source-b, euler, slerp at the frame of the largest artefact of each (pair, weight).
struct BlendPoseRow {
  std::string pair, artefact_joint, pose, joint, parent;
  double weight = 0, frame = 0, x = 0, y = 0, z = 0;
};
// resample_pose.csv (study resample): joint positions, front view, of the true pose and each
// method's rebuilt pose at the worst frame (resample.json's worst_frame).
struct ResamplePoseRow {
  std::string clip, pose, joint, parent;
  double k = 0, frame = 0, x = 0, y = 0, z = 0;
};
// reynolds_compare.csv (study reynolds): per compared pair of series and level x, his published
// value and our maximum and RMS over the same trial schedule (studies/reynolds/README.md).
struct ReynoldsRow {
  std::string ours, his, metric;  // metric: angle (degrees) or norm_error
  bool same_arithmetic = false;   // his trace was built without FMA contraction, as rot
  double x = 0, products = 0, his_value = 0, our_max = 0;
  double our_rms = std::numeric_limits<double>::quiet_NaN();  // angles only
};

struct Dataset {
  std::filesystem::path dir;
  std::vector<DriftRow> drift;
  std::vector<DriftFitRow> drift_fits;
  std::vector<AccuracyRow> accuracy;
  std::vector<SweepRow> accuracy_sweep;
  std::vector<LectureRow> lecture;
  std::vector<GimbalRow> gimbal;
  std::vector<BlendSummaryRow> blend_summary;
  std::vector<BlendPoseRow> blend_poses;
  std::vector<ResamplePoseRow> resample_poses;
  std::vector<ReynoldsRow> reynolds_compare;
  // drift-sweep/ (optional): a recorded long drift sweep, one folder per generator with its
  // merged drift_fits.csv and drift.json (studies/drift/last-run/drift-sweep, SWEEP.md), and
  // sweep.json (tools/drift-sweep-on-local-slurm.sh: how it ran).
  std::vector<DriftFitRow> sweep_fits;
  // drift-sweep/<generator>/drift_angle_u.csv (optional): the merged drift.csv's angle_u rows,
  // every seed at every checkpoint, for the growth per decade (where √N starts and stops).
  std::vector<DriftRow> sweep_points;
  std::map<std::string, nlohmann::json> sweep_runs;  // generator folder name → its drift.json
  std::optional<nlohmann::json> sweep;
  // Which inputs were found and read (file name -> true), for the "what was run" header.
  std::map<std::string, bool> present;
  // Sidecars by study name ("drift", "accuracy", "lecture", "blend"), when readable.
  std::map<std::string, nlohmann::json> sidecars;
  // bench.json (-O2) and bench_native.json (-O3 -march=native): Google Benchmark JSON, both
  // optional; peers.json: `rotcheck peers` (API.md), optional; peers-ecosystem.json: the
  // recorded `make peers` run (properties/peers/last-run/peers.json, copied by make report),
  // optional: its suites not in peers.json are shown beside this run's.
  std::optional<nlohmann::json> opcount, claims, bench, bench_native, peers, peers_ecosystem;
  // properties-thorough.json: the summary `make properties-thorough` writes (schema
  // "rotcheck-property-summary/1", tools/property-summary.sh), optional.
  std::optional<nlohmann::json> thorough;
  std::vector<Diagnostic> diagnostics;
};

// Reads every input the report knows from `dir`. Never throws for bad data: each problem
// is a Diagnostic, and what could be read is kept.
Dataset load_dataset(const std::filesystem::path& dir);

// ---- the regression gate (reports/README.md, "The regression gate") ------------------
// A key figure: lower is always better (errors, defects, growth exponents, NaN counts).
// `value` is worse than the baseline `base` when value > base + allowed(base), where
// allowed(base) = max(margin_rel * |base|, margin_abs).
struct KeyFigure {
  std::string key;  // e.g. "accuracy.max_u/double/quaternion->matrix"
  double value = 0;
  double margin_rel = 0, margin_abs = 0;
  std::string unit;  // "u", "1" (exponent), "count", or the metric's own unit
  std::string why;   // which margin rule applies (printed in the README and the page)
  // Two-sided: a value below baseline − allowed fails too (status "changed"), for figures
  // where a large move either way means the numerics changed (the drift fits).
  bool two_sided = false;
};
std::vector<KeyFigure> key_figures(const Dataset& data);

struct BaselineCheck {
  struct Line {
    std::string key;
    double base = 0, value = 0, allowed = 0;
    std::string status;  // "worse", "better", "same", "missing", "new", "changed" (two-sided, lower)
  };
  std::vector<Line> lines;
  std::vector<std::string> problems;  // the baseline file itself unreadable, config mismatch
  bool failed() const;                // a worse, changed or missing figure, or a problem
};
nlohmann::json baseline_json(const Dataset& data);
BaselineCheck check_baseline(const Dataset& data, const std::filesystem::path& baseline_file);

// ---- rendering -----------------------------------------------------------------------
struct ReportOptions {
  std::filesystem::path in, out;
  std::string gnuplot = "gnuplot";  // the gnuplot executable
  std::optional<BaselineCheck> baseline;  // shown in the page when given
};
struct ReportResult {
  std::vector<Diagnostic> diagnostics;  // input problems and figure failures
  int figures_ok = 0, figures_failed = 0;
  std::filesystem::path index_html, summary_md;
};
// Renders index.html, summary.md, figures/*.svg and data/*.csv into options.out (created).
// Writes each file atomically (temp + rename).
ReportResult render_report(const Dataset& data, const ReportOptions& options);

// Writes `content` to `path` through a temporary file in the same folder and a rename.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace rot::reports

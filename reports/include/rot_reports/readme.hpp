// Numbers in the study READMEs come from study outputs, never from typing (reports/README.md,
// "Generated README text"). A README names its data folder once,
//     <!-- readme data: studies/accuracy/last-run -->
// (relative to the repository root) and then uses
// - generated blocks, rewritten whole from the data:
//     <!-- generated: accuracy-table -->
//     ...
//     <!-- end generated -->
// - inline values, one number in a sentence:
//     the goal is met by <!--=json:accuracy:goal.met-->37<!--/--> algorithms
//   keys: acc:METRIC:SCALAR:OP:ALG[:REGIME] (no regime: the worst over the regimes),
//   accregime:SCALAR:OP:ALG (the name of that worst regime), json:STUDY:dotted.path,
//   fit:SCALAR:REP:POLICY:METRIC:FIELD, blend:METHOD:JOINT:METRIC:WEIGHT (the largest over the
//   clip pairs); a suffix |FMT is an fmt format spec (default .3g).
// In a section whose heading says "last run" (or "last measured"), a digit outside those, a
// code span or a fenced block is an error: a typed number there would go stale.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rot_reports/report.hpp"

namespace rot::reports {

struct ReadmeCheck {
  std::string text;                   // the README with every block and value regenerated
  std::vector<std::string> stale;     // "README.md:12: ..." — a block or value that the data change, both side by side
  std::vector<std::string> problems;  // typed numbers in a last-run section, unknown keys, unreadable data
  bool changed = false;               // text differs from the input
};

// Regenerates the README `text` (its path `file`, for messages) from the data folder it names,
// read relative to `root`. Never throws for bad data: unknown keys and missing rows are problems.
ReadmeCheck regenerate_readme(const std::string& text, const std::string& file, const std::filesystem::path& root);

// One generated block's markdown (names: accuracy-summary, accuracy-table, accuracy-euler-table,
// accuracy-peers-table, blend-table, lecture-summary, peers-table, peers-findings,
// peers-differential, ...); throws std::invalid_argument for an
// unknown name.
std::string render_readme_block(const std::string& name, const Dataset& data);

}  // namespace rot::reports

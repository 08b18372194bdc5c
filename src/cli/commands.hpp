// The rotcheck subcommands. Each lives in its own file (convert.cpp, opcount.cpp, ...) and
// registers itself on the app through one add_*_command function declared here; main.cpp
// calls them all. A command's callback sets ctx.exit_code; errors are thrown as
// rotcheck::cli::usage_error (bad arguments, exit 2) or any std::exception (exit 1) and
// printed as one line by main.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace rotcheck::cli {

struct Context {
  int exit_code = 0;
};

class usage_error : public std::runtime_error {
 public:
  explicit usage_error(const std::string& what) : std::runtime_error(what) {}
};

// One line per command below; keep the list in the order of `rotcheck --help`.
void add_convert_command(CLI::App& app, Context& ctx);
void add_opcount_command(CLI::App& app, Context& ctx);
void add_mean_command(CLI::App& app, Context& ctx);   // fit.cpp
void add_align_command(CLI::App& app, Context& ctx);  // fit.cpp
void add_blend_command(CLI::App& app, Context& ctx);  // blend.cpp
void add_resample_command(CLI::App& app, Context& ctx);  // resample.cpp
void add_study_blend_command(CLI::App& study, Context& ctx);  // study_blend.cpp
void add_study_resample_command(CLI::App& study, Context& ctx);  // study_resample.cpp
void add_study_drift_command(CLI::App& study, Context& ctx);  // study_drift.cpp
void add_study_merge_command(CLI::App& study, Context& ctx);  // study_drift.cpp
void add_study_accuracy_command(CLI::App& study, Context& ctx);  // study_accuracy.cpp
void add_study_lecture_command(CLI::App& study, Context& ctx);
void add_study_reynolds_command(CLI::App& study, Context& ctx);  // study_reynolds.cpp  // study_lecture.cpp
void add_report_command(CLI::App& app, Context& ctx);
void add_prove_command(CLI::App& app, Context& ctx);  // prove.cpp
void add_peers_command(CLI::App& app, Context& ctx);  // peers.cpp
void add_readme_command(CLI::App& app, Context& ctx);  // readme.cpp
}  // namespace rotcheck::cli

// rotcheck: the command-line tool, the one place that wires the stages (library,
// properties, studies, reports) together for a user. Each subcommand is in its own file.
//
// Exit status, the same for every subcommand: 0 ok; 1 a failing check or bad values (a law
// that fails, a gate that finds a worse figure, an unreadable input); 2 a usage error (an
// unknown command or option, a missing or malformed argument); 130 interrupted (Ctrl-C);
// 143 stopped by SIGTERM (scancel, a Slurm preemption or requeue: study drift keeps its
// checkpoint, and the same command resumes).
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "commands.hpp"
#include "common/study_io.hpp"

namespace {

// "rotcheck 0.1.0 (git 437a81e, GNU 12.2.0, RelWithDebInfo -O2 -g -DNDEBUG)", from the
// provenance every study sidecar carries.
std::string version_text() {
  const auto b = rot::studies::build_info_json();
  const auto str = [&](const char* k) { return b.contains(k) && b[k].is_string() ? b[k].get<std::string>() : std::string("?"); };
  return "rotcheck " + str("version") + " (git " + str("git_revision") + ", " + str("compiler") + ", " + str("build_type") + " " +
         str("flags") + ")";
}

// The name of the first positional word that is not a subcommand of `app`, if any: CLI11
// would only say "A subcommand is required".
const char* unknown_subcommand(CLI::App& app, int argc, char** argv, int from) {
  for (int i = from; i < argc; ++i) {
    if (argv[i][0] == '-') return nullptr;
    CLI::App* sub = nullptr;
    try {
      sub = app.get_subcommand(argv[i]);
    } catch (const CLI::OptionNotFound&) {
      return argv[i];
    }
    if (sub->get_subcommands({}).empty()) return nullptr;  // a leaf: its own arguments follow
    return unknown_subcommand(*sub, argc, argv, i + 1);
  }
  return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rotcheck: a reference library for 3D rotations and the machinery that proves it right"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "print the version, git revision, compiler and build type");
  rotcheck::cli::Context ctx;
  // `rotcheck study NAME`: the study engines register under this parent.
  CLI::App* study = app.add_subcommand("study", "Run a study (drift, accuracy, lecture, ...) and write tidy CSV + JSON");
  study->require_subcommand(1);
  (void)study;
  // add_*_command(app, ctx) / add_study_*_command(*study, ctx) calls, one per subcommand:
  rotcheck::cli::add_convert_command(app, ctx);
  rotcheck::cli::add_opcount_command(app, ctx);
  rotcheck::cli::add_mean_command(app, ctx);
  rotcheck::cli::add_align_command(app, ctx);
  rotcheck::cli::add_blend_command(app, ctx);
  rotcheck::cli::add_resample_command(app, ctx);
  rotcheck::cli::add_study_blend_command(*study, ctx);
  rotcheck::cli::add_study_resample_command(*study, ctx);
  rotcheck::cli::add_study_drift_command(*study, ctx);
  rotcheck::cli::add_study_merge_command(*study, ctx);
  rotcheck::cli::add_study_accuracy_command(*study, ctx);
  rotcheck::cli::add_study_lecture_command(*study, ctx);
  rotcheck::cli::add_study_reynolds_command(*study, ctx);
  rotcheck::cli::add_report_command(app, ctx);
  rotcheck::cli::add_prove_command(app, ctx);
  rotcheck::cli::add_peers_command(app, ctx);
  rotcheck::cli::add_readme_command(app, ctx);

  if (const char* bad = unknown_subcommand(app, argc, argv, 1)) {
    std::fprintf(stderr, "rotcheck: unknown command '%s' (rotcheck --help lists the commands)\n", bad);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints CLI11's message and the usage hint
    return 2;
  } catch (const rotcheck::cli::usage_error& e) {
    std::fprintf(stderr, "rotcheck: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotcheck: error: %s\n", e.what());
    return 1;
  }
  return ctx.exit_code;
}

// rotcheck: the command-line tool, the one place that wires the stages (library,
// properties, studies, reports) together for a user. Each subcommand is in its own file.
#include <cstdio>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rotcheck: a reference library for 3D rotations and the machinery that proves it right"};
  app.require_subcommand(1);
  rotcheck::cli::Context ctx;
  // `rotcheck study NAME`: the study engines register under this parent.
  CLI::App* study = app.add_subcommand("study", "Run a study (drift, accuracy, lecture, ...) and write tidy CSV + JSON");
  study->require_subcommand(1);
  (void)study;
  // add_*_command(app, ctx) / add_study_*_command(*study, ctx) calls, one per subcommand:
  rotcheck::cli::add_convert_command(app, ctx);
  rotcheck::cli::add_opcount_command(app, ctx);
  rotcheck::cli::add_blend_command(app, ctx);
  rotcheck::cli::add_study_blend_command(*study, ctx);
  rotcheck::cli::add_study_drift_command(*study, ctx);
  rotcheck::cli::add_study_merge_command(*study, ctx);
  rotcheck::cli::add_study_accuracy_command(*study, ctx);
  rotcheck::cli::add_study_lecture_command(*study, ctx);
  rotcheck::cli::add_report_command(app, ctx);
  rotcheck::cli::add_prove_command(app, ctx);
  rotcheck::cli::add_peers_command(app, ctx);
  rotcheck::cli::add_readme_command(app, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const rotcheck::cli::usage_error& e) {
    std::fprintf(stderr, "rotcheck: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotcheck: error: %s\n", e.what());
    return 1;
  }
  return ctx.exit_code;
}

// `rotcheck study reynolds`: the CLI side of the Reynolds 2020 reproduction (studies/reynolds/).
// Every option is checked before any work starts; bad options are usage errors (exit 2) naming
// what was wrong. Ctrl-C / SIGTERM: nothing is written, the previous outputs stay, exit 130 / 143.
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "reynolds/reynolds.hpp"
#include "staged_output.hpp"

namespace rotcheck::cli {

void add_study_reynolds_command(CLI::App& study, Context& ctx) {
  struct Options {
    std::string preset = "default", out, series, generator, published;
    int max_power = 0, budget_log2 = 0, extension = 0;
    std::uint64_t seed = 1;
    unsigned threads = 0;
  };
  auto o = std::make_shared<Options>();
  namespace sr = rot::studies::reynolds;
  const sr::Config d = sr::preset_config("default"), q = sr::preset_config("quick");
  auto both = [](auto a, auto b) { return std::to_string(a) + " (quick: " + std::to_string(b) + ")"; };
  std::string all;
  for (const auto& s : sr::all_series()) all += (all.empty() ? "" : ",") + s;
  CLI::App* cmd = study.add_subcommand(
      "reynolds", "Reynolds 2020 reproduced: his palindromic chains of uniform rotations, his measures and trial schedule, "
                  "his published figures beside ours");
  cmd->add_option("--out", o->out, "output folder for reynolds.csv, reynolds_compare.csv, reynolds.json")->required();
  cmd->add_option("--preset", o->preset, "default (his schedule; `make reynolds` records it) or quick (seconds, for tests)")
      ->default_str("default");
  cmd->add_option("--max-power", o->max_power, "levels x = 1..X, n = 2^x rotations per trial")
      ->default_str(both(d.max_power, q.max_power));
  cmd->add_option("--budget-log2", o->budget_log2, "(2^B - 1) >> x trials at level x before extensions")
      ->default_str(both(d.budget_log2, q.budget_log2));
  cmd->add_option("--extension", o->extension, "trials added at each new record")->default_str(both(d.extension, q.extension));
  cmd->add_option("--series", o->series, "series to run")->default_str(all);
  cmd->add_option("--generator", o->generator, "uniform rotations: shoemake (rot::random_rotation) or marsaglia")
      ->default_str(d.generator);
  cmd->add_option("--seed", o->seed, "seed of the trial streams")->default_str("1");
  cmd->add_option("--threads", o->threads, "worker threads (0: all cores)")->default_str("0");
  cmd->add_option("--published", o->published, "his published arrays")->default_str(d.published.string());
  cmd->callback([o, cmd, &ctx] {
    sr::Config c;
    try {
      c = sr::preset_config(o->preset);
      if (cmd->get_option("--max-power")->count() > 0) c.max_power = o->max_power;
      if (cmd->get_option("--budget-log2")->count() > 0) c.budget_log2 = o->budget_log2;
      if (cmd->get_option("--extension")->count() > 0) c.extension = o->extension;
      if (cmd->get_option("--series")->count() > 0) c.series = sr::parse_series(o->series);
      if (cmd->get_option("--generator")->count() > 0) c.generator = o->generator;
      if (cmd->get_option("--published")->count() > 0) c.published = o->published;
      c.seed = o->seed;
      c.threads = o->threads;
      c.out = o->out;
      sr::validate(c);
    } catch (const sr::config_error& e) {
      throw usage_error(std::string("study reynolds: ") + e.what());
    }
    // Ctrl-C handled from before the staging folder exists: a signal between the two left the
    // folder behind (the default action ended the process), seen in a clean-clone run.
    rot::studies::InterruptScope interrupt;
    StagedOutput staged(o->out, "reynolds");
    c.out = staged.dir();
    const sr::RunSummary s = sr::run(c);
    if (!s.complete) {
      staged.keep_partial("interrupted");
      std::fprintf(stderr, "rotcheck: study reynolds: interrupted: %s keeps its previous results\n", o->out.c_str());
      ctx.exit_code = rot::studies::interrupt_signal() == SIGTERM ? 143 : 130;
      return;
    }
    staged.commit();
    for (const auto& h : s.headline) std::printf("study reynolds: %s\n", h.c_str());
    std::printf("study reynolds: done in %s, written to %s\n", rot::studies::format_duration(s.seconds).c_str(), o->out.c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

// `rotcheck study accuracy`: the CLI side of the accuracy study (studies/accuracy/). Every
// option is checked before any work starts; bad options are usage errors (exit 2).
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "accuracy/accuracy.hpp"
#include <fmt/format.h>

#include "commands.hpp"
#include "common/interrupt.hpp"
#include "common/progress.hpp"
#include "common/study_io.hpp"
#include "staged_output.hpp"

namespace rotcheck::cli {

namespace {

struct AccuracyOptions {
  std::string preset = "default";
  std::uint64_t samples = 0, sweep_samples = 0, seed = 1;
  unsigned threads = 0;
  std::string scalars, only, out;
  bool no_progress = false, list = false;
};

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

namespace acc = rot_study::accuracy;

acc::Config build_config(const AccuracyOptions& o, const CLI::App& cmd) {
  auto given = [&](const char* name) { return cmd.get_option(name)->count() > 0; };
  acc::Config c;
  try {
    c = acc::preset_config(o.preset);
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("study accuracy: ") + e.what());
  }
  if (given("--samples")) {
    if (o.samples == 0) throw usage_error("study accuracy: --samples must be at least 1");
    c.samples = o.samples;
  }
  if (given("--sweep-samples")) c.sweep_samples = o.sweep_samples;
  if (given("--seed")) c.seed = o.seed;
  if (given("--scalars")) {
    c.scalars = split_commas(o.scalars);
    for (const auto& s : c.scalars)
      if (s != "float" && s != "double" && s != "long-double")
        throw usage_error("study accuracy: unknown scalar \"" + s + "\" in --scalars (expected float, double, long-double)");
    if (c.scalars.empty()) throw usage_error("study accuracy: --scalars is empty");
  }
  if (given("--only")) c.only = o.only;
  if (given("--samples") || given("--sweep-samples") || given("--seed") || given("--scalars") || given("--only"))
    c.preset = "custom (from " + o.preset + ")";
  c.threads = o.threads;
  if (acc::operation_names(c).empty())
    throw usage_error("study accuracy: no operation name contains \"" + c.only + "\" (see --list)");
  return c;
}

}  // namespace

namespace {
// An option's default, which is its preset's, read from the presets themselves.
template <class Show>
std::string per_preset(Show show) {
  std::string out = "from --preset:";
  const char* sep = " ";
  for (const char* name : {"default", "quick"}) {
    out += fmt::format("{}{} {}", sep, name, show(acc::preset_config(name)));
    sep = "; ";
  }
  return out;
}
}  // namespace

void add_study_accuracy_command(CLI::App& study, Context& ctx) {
  auto opts = std::make_shared<AccuracyOptions>();
  CLI::App* cmd = study.add_subcommand(
      "accuracy",
      "Error in u of every conversion, distance, vector rotation and SLERP (float, double, long double) against "
      "256-bit MPFR, per regime, and sweeps toward each singularity (library vs naive algorithms)");
  cmd->add_option("--preset", opts->preset, "default (what `make report` runs) or quick (seconds, for tests)")
      ->default_str("default");
  cmd->add_option("--samples", opts->samples, "inputs per operation and scalar, split over its regimes")
      ->default_str(per_preset([](const acc::Config& c) { return std::to_string(c.samples); }));
  cmd->add_option("--sweep-samples", opts->sweep_samples, "inputs per point of the singularity sweeps (0: no sweeps)")
      ->default_str(per_preset([](const acc::Config& c) { return std::to_string(c.sweep_samples); }));
  cmd->add_option("--seed", opts->seed, "seed of every input stream")->default_str("1");
  cmd->add_option("--scalars", opts->scalars, "scalars: float,double,long-double")
      ->default_str(per_preset([](const acc::Config& c) {
        std::string out;
        for (const auto& x : c.scalars) out += (out.empty() ? "" : ",") + x;
        return out;
      }));
  cmd->add_option("--only", opts->only, "only the operations whose name contains this text")->default_str("(every operation)");
  cmd->add_option("--threads", opts->threads, "worker threads (0: all cores)")->default_str("0");
  cmd->add_option("--out", opts->out, "output folder for accuracy.csv, accuracy_sweep.csv, accuracy.json")
      ->default_str("(none: required unless --list)");
  cmd->add_flag("--list", opts->list, "list the operations and exit");
  cmd->add_flag("--no-progress", opts->no_progress, "no progress bar (it is drawn only on a terminal anyway)");
  cmd->callback([opts, cmd, &ctx] {
    const acc::Config config = build_config(*opts, *cmd);
    if (opts->list) {
      for (const auto& n : acc::operation_names(config)) std::printf("%s\n", n.c_str());
      ctx.exit_code = 0;
      return;
    }
    if (opts->out.empty()) throw usage_error("study accuracy: --out DIR is required");
    const std::string start = rot::studies::utc_now_iso8601();
    // Ctrl-C handled from before the staging folder exists: a signal between the two left the
    // folder behind (the default action ended the process), seen in a clean-clone run.
    rot::studies::InterruptScope interrupt;
    StagedOutput staged(opts->out, "accuracy");
    std::unique_ptr<rot::studies::Progress> bar;
    std::size_t last = 0;
    const acc::Result r = acc::run(config, [&](std::size_t done, std::size_t total, const std::string&) {
      if (!bar) bar = std::make_unique<rot::studies::Progress>("accuracy", total, !opts->no_progress);
      bar->add(done - last);
      last = done;
    });
    if (bar) bar->finish();
    acc::write(r, config, staged.dir(), start);
    if (r.interrupted) {
      const auto partial = staged.keep_partial("interrupted");
      std::fprintf(stderr,
                   "rotcheck: study accuracy: interrupted: %s keeps the previous results; the finished tasks are in %s "
                   "(accuracy.json says interrupted: true)\n",
                   opts->out.c_str(), partial.c_str());
      ctx.exit_code = 130;
      return;
    }
    staged.commit();
    std::printf("study accuracy: %zu operations x %zu scalars, %llu inputs each, in %s; goal (double, within 2u of the floor) met by %zu of %zu library operations (%zu formulas as written, outside the library, listed apart); written to %s\n",
                r.operations, config.scalars.size(), static_cast<unsigned long long>(r.inputs_per_operation),
                rot::studies::format_duration(r.seconds).c_str(), r.held_met, r.held, r.goals.size() - r.held, opts->out.c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

// `rotcheck report --in DIR --out DIR [--check-baseline [--baseline FILE]] [--update-baseline]`
// Renders the study outputs in DIR into OUT/index.html and OUT/summary.md (reports/README.md).
// Input problems are printed on stderr, one line each naming the file, and shown in the page;
// they do not change the exit status (the rest of the report still renders). The exit status
// is 1 when --check-baseline finds a key figure worse than the baseline beyond its margin.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <rot_reports/report.hpp>

#include "commands.hpp"

namespace rotcheck::cli {

void add_report_command(CLI::App& app, Context& ctx) {
  struct Options {
    std::string in = "build/studies", out = "reports/latest", baseline = "reports/baseline.json";
    std::string gnuplot = "gnuplot";
    bool check = false, update = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("report", "Render the studies' outputs as index.html + summary.md (reports/README.md)");
  cmd->add_option("--in", opt->in, "Folder the studies wrote into")->capture_default_str();
  cmd->add_option("--out", opt->out, "Folder to write the report into (created)")->capture_default_str();
  cmd->add_flag("--check-baseline", opt->check,
                "Exit 1, listing each key figure worse than the baseline beyond its margin");
  cmd->add_option("--baseline", opt->baseline, "The baseline file")->capture_default_str();
  cmd->add_flag("--update-baseline", opt->update, "Rewrite the baseline from this run's key figures");
  cmd->add_option("--gnuplot", opt->gnuplot, "The gnuplot executable")->capture_default_str();
  cmd->callback([opt, &ctx] {
    if (opt->check && opt->update)
      throw usage_error("report: --check-baseline and --update-baseline exclude each other: "
                        "check first, then update explicitly");
    namespace rr = rot::reports;
    // No study folder: nothing to render, and no empty report left behind.
    if (!std::filesystem::is_directory(opt->in))
      throw usage_error("report: the study folder --in " + opt->in + " does not exist (make report writes build/studies)");
    const rr::Dataset data = rr::load_dataset(opt->in);
    rr::ReportOptions ro{opt->in, opt->out, opt->gnuplot, std::nullopt};
    if (opt->check) ro.baseline = rr::check_baseline(data, opt->baseline);
    const rr::ReportResult result = rr::render_report(data, ro);
    for (const auto& d : result.diagnostics) std::fprintf(stderr, "rotcheck report: %s\n", rr::to_string(d).c_str());
    std::printf("report: %s and %s (%d figures drawn, %d failed, %zu input problems)\n",
                result.index_html.string().c_str(), result.summary_md.string().c_str(), result.figures_ok,
                result.figures_failed, data.diagnostics.size());
    if (opt->check) {
      const rr::BaselineCheck& c = *ro.baseline;
      int same = 0, worse = 0, better = 0;
      for (const auto& p : c.problems) std::fprintf(stderr, "baseline: %s\n", p.c_str());
      for (const auto& l : c.lines) {
        if (l.status == "same") {
          ++same;
          continue;
        }
        worse += l.status == "worse" || l.status == "changed" || l.status == "missing";
        better += l.status == "better";
        std::printf("baseline: %-6s %s: baseline %.4g, now %.4g (allowed ±%.3g)\n", l.status.c_str(), l.key.c_str(),
                    l.base, l.value, l.allowed);
      }
      std::printf("baseline %s: %d worse, changed or missing, %d better, %d within margin (%s)\n",
                  c.failed() ? "FAILED" : "passed", worse, better, same, opt->baseline.c_str());
      if (c.failed()) ctx.exit_code = 1;
    }
    if (opt->update) {
      if (data.drift.empty() && data.accuracy.empty())
        throw std::runtime_error("report --update-baseline: no drift or accuracy data in " + opt->in +
                                 "; refusing to write an empty baseline");
      rr::write_file_atomically(opt->baseline, rr::baseline_json(data).dump(1) + "\n");
      std::printf("baseline: wrote %zu key figures to %s\n", rr::key_figures(data).size(), opt->baseline.c_str());
    }
  });
}

}  // namespace rotcheck::cli

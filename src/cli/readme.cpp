// rotcheck readme [--update] [--root DIR] README...
//
// The numbers of a study README come from study outputs (rot_reports/readme.hpp): its generated
// blocks and inline values are recomputed from the data folder it names. Without --update it
// only checks, and exits 1 with each stale value beside the one the data give, or with each
// number typed in a last-run section; with --update it rewrites the README (atomically) and
// exits 1 only for what regeneration cannot fix.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "rot_reports/readme.hpp"

namespace rotcheck::cli {

void add_readme_command(CLI::App& app, Context& ctx) {
  struct Options {
    std::vector<std::string> files;
    std::string root = ".";
    bool update = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("readme", "Check (or --update) the numbers of study READMEs against the study outputs they name");
  cmd->add_option("readme", o->files, "the README files, e.g. studies/accuracy/README.md")->required();
  cmd->add_option("--root", o->root, "the repository root the READMEs' data folders are relative to")->capture_default_str();
  cmd->add_flag("--update", o->update, "rewrite the generated blocks and values from the data instead of only checking");
  cmd->callback([o, &ctx] {
    int bad = 0;
    for (const auto& f : o->files) {
      std::ifstream in(f, std::ios::binary);
      if (!in) throw usage_error("readme: cannot read " + f);
      std::stringstream text;
      text << in.rdbuf();
      const auto r = rot::reports::regenerate_readme(text.str(), f, o->root);
      if (o->update) {
        if (r.changed) {
          rot::reports::write_file_atomically(f, r.text);
          fmt::print("readme: {}: {} stale block(s) or value(s) rewritten\n", f, r.stale.size());
        }
      } else {
        for (const auto& s : r.stale) fmt::print(stderr, "{}\n", s);
        bad += static_cast<int>(r.stale.size());
        if (r.stale.empty() && r.problems.empty()) fmt::print("readme: {}: every generated number matches its data\n", f);
      }
      for (const auto& p : r.problems) fmt::print(stderr, "{}\n", p);
      bad += static_cast<int>(r.problems.size());
    }
    if (bad && !o->update) fmt::print(stderr, "readme: {} problem(s); `rotcheck readme --update FILE` rewrites the generated numbers from the data\n", bad);
    ctx.exit_code = bad ? 1 : 0;
  });
}

}  // namespace rotcheck::cli

// `rotcheck study resample`: the CLI side of the resampling study (studies/resample/). Every
// option is checked before any work starts; bad options are usage errors (exit 2) naming what
// was wrong.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common/progress.hpp"
#include "resample/resample.hpp"
#include "staged_output.hpp"

namespace rotcheck::cli {

void add_study_resample_command(CLI::App& study, Context& ctx) {
  struct Options {
    std::string out, keep, methods;
    std::vector<std::string> clips;
  };
  auto o = std::make_shared<Options>();
  namespace sr = rot::studies::resample;
  CLI::App* cmd = study.add_subcommand(
      "resample", "Keep every k-th frame of the CMU clips, rebuild the others (euler, slerp, squad, spline): angular error, "
                  "angular-velocity jumps at keys");
  cmd->add_option("--out", o->out, "output folder for resample.csv, resample_pose.csv, resample.json")->required();
  cmd->add_option("--clips", o->clips, "BVH clips (named by file stem)")
      ->default_str((sr::default_mocap_dir() / "131_01.bvh").string() + " 131_02.bvh 131_03.bvh");
  cmd->add_option("--keep-every,-k", o->keep, "values of k (integers >= 2): keys are frames 0, k, 2k, ... and the last")
      ->default_str("2,4,8,16");
  cmd->add_option("--methods,-m", o->methods, "reconstructions: euler, slerp, squad, spline")->default_str("euler,slerp,squad,spline");
  cmd->callback([o, cmd, &ctx] {
    sr::Config c = sr::default_config();
    try {
      if (cmd->get_option("--clips")->count() > 0) c.clips.assign(o->clips.begin(), o->clips.end());
      if (cmd->get_option("--keep-every")->count() > 0) c.keep_every = sr::parse_keep_every(o->keep);
      if (cmd->get_option("--methods")->count() > 0) c.methods = sr::parse_methods(o->methods);
      c.out = o->out;
      sr::validate(c);
    } catch (const sr::config_error& e) {
      throw usage_error(std::string("study resample: ") + e.what());
    }
    StagedOutput staged(o->out, "resample");
    c.out = staged.dir();
    sr::RunSummary s;
    try {
      s = sr::run(c);
    } catch (const sr::config_error& e) {  // found on reading a clip (too few frames)
      throw usage_error(std::string("study resample: ") + e.what());
    }
    staged.commit();
    for (const auto& p : s.pooled)
      std::printf("study resample: k=%zu %-6s error median %.4g deg, p95 %.4g deg, max %.4g deg; angular-velocity jump at keys p95 %.4g deg/s\n",
                  p.k, p.method.c_str(), p.median_deg, p.p95_deg, p.max_deg, p.jump_p95_deg_s);
    for (const auto& w : s.winners)
      std::printf("study resample: k=%zu: lowest p95 error %s (%.4g deg)\n", w.k, w.method.c_str(), w.p95_deg);
    std::printf("study resample: done in %s, written to %s\n", rot::studies::format_duration(s.seconds).c_str(), o->out.c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

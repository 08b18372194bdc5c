// `rotcheck study blend`: the CLI side of the blending study (studies/blend/). Every option is
// checked before any work starts; bad options are usage errors (exit 2) naming what was wrong.
#include <cstdio>
#include <memory>
#include <string>

#include "blend/blend.hpp"
#include "commands.hpp"
#include "common/progress.hpp"
#include "staged_output.hpp"

namespace rotcheck::cli {

void add_study_blend_command(CLI::App& study, Context& ctx) {
  struct Options {
    std::string out, mocap, pairs, weights;
    std::size_t worst = 3;
  };
  auto o = std::make_shared<Options>();
  namespace sb = rot::studies::blend;
  CLI::App* cmd = study.add_subcommand(
      "blend", "Euler-angle vs NLERP vs SLERP blending of the CMU clips: deviation from the shortest path, angular velocity");
  cmd->add_option("--out", o->out, "output folder for blend.csv, blend_summary.csv, blend_pose.csv, blend_artefact_pose.csv, blend.json")->required();
  cmd->add_option("--mocap", o->mocap, "folder of the .bvh clips")->default_str(sb::default_mocap_dir().string());
  cmd->add_option("--pairs", o->pairs, "clip pairs A+B,... (file stems)")->default_str("131_01+131_02,131_01+131_03,131_02+131_03");
  cmd->add_option("--weights", o->weights, "blend weights in [0, 1]")->default_str("0.25,0.5,0.75");
  cmd->add_option("--worst", o->worst, "per (pair, weight), per-frame rows for this many worst joints")->default_str("3");
  cmd->callback([o, cmd, &ctx] {
    sb::Config c = sb::default_config();
    try {
      if (cmd->get_option("--mocap")->count() > 0) c.mocap_dir = o->mocap;
      if (cmd->get_option("--pairs")->count() > 0) c.pairs = sb::parse_pairs(o->pairs);
      if (cmd->get_option("--weights")->count() > 0) c.weights = sb::parse_weights(o->weights);
      if (cmd->get_option("--worst")->count() > 0) c.worst_joints = o->worst;
      c.out = o->out;
      sb::validate(c);
    } catch (const sb::config_error& e) {
      throw usage_error(std::string("study blend: ") + e.what());
    }
    StagedOutput staged(o->out, "blend");
    c.out = staged.dir();
    const sb::RunSummary s = sb::run(c);
    staged.commit();
    for (const auto& w : s.worst_deviation)
      std::printf("study blend: %s weight %g: largest Euler deviation from SLERP %.3f deg at %s, frame %zu\n",
                  w.pair.c_str(), w.weight, w.value, w.joint.c_str(), w.frame);
    for (const auto& w : s.worst_smooth)
      std::printf("study blend: %s weight %g: among joints with smooth sources: %.3f deg at %s, frame %zu\n",
                  w.pair.c_str(), w.weight, w.value, w.joint.c_str(), w.frame);
    std::printf("study blend: done in %s, written to %s\n", rot::studies::format_duration(s.seconds).c_str(), o->out.c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

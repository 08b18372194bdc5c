// rotcheck resample IN.bvh --keep-every K --method euler|slerp|squad|spline --out OUT.bvh:
// keep every K-th frame of a clip (and the last one) as keys and reconstruct the frames in
// between from them, per joint (rot/spline.hpp, rot/slerp.hpp), writing a clip with the same
// frame count, frame time and skeleton (rot/bvh.hpp), atomically.
//
// Between key frames kᵢ < kᵢ₊₁, frame f is at t = (f − kᵢ)/(kᵢ₊₁ − kᵢ):
//   * euler:  each rotation channel's angle (degrees, as read) linearly;
//   * slerp:  slerp(qᵢ, qᵢ₊₁, t);
//   * squad:  Shoemake's squad through all the keys at u = i + t (uniform in the key index);
//   * spline: the C² rotation spline through the keys at their frame times, at f.
// Key frames are copied as read. Position channels (the root's translation) are linear
// between keys for every method. The quaternion methods write the rotation back as the
// joint's Euler angles (its channel order; degrees in (−180, 180]), as `rotcheck blend` does.
// The reconstruction is studies/resample/reconstruct.hpp, shared with `rotcheck study resample`.
#include <cstdio>
#include <memory>
#include <string>

#include <rot/bvh.hpp>

#include "commands.hpp"
#include "common/study_io.hpp"
#include "resample/reconstruct.hpp"

namespace rotcheck::cli {

void add_resample_command(CLI::App& app, Context& ctx) {
  struct Options {
    std::string in, out, method = "spline";
    long keep = 2;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "resample", "Keep every K-th frame of a BVH clip and reconstruct the others (euler, slerp, squad or spline); write a BVH");
  cmd->add_option("in", o->in, "input BVH clip")->required();
  cmd->add_option("--keep-every,-k", o->keep, "keep frames 0, K, 2K, ... and the last one as keys")->default_str("2");
  cmd->add_option("--method,-m", o->method, "euler (angles linearly), slerp, squad, spline (C2 cubic through the keys)")->default_str("spline");
  cmd->add_option("--out,-o", o->out, "output BVH file (written atomically)")->required();
  cmd->callback([o, &ctx] {
    const auto m = rot::studies::resample::parse_method(o->method);
    if (!m) throw usage_error("resample: unknown --method \"" + o->method + "\": expected euler, slerp, squad or spline");
    if (o->keep < 1) throw usage_error("resample: --keep-every must be at least 1, got " + std::to_string(o->keep));
    const rot::Clip in = rot::read_bvh(o->in);
    const rot::Clip out = rot::studies::resample::resample_clip(in, static_cast<std::size_t>(o->keep), *m);
    rot::studies::write_file_atomically(o->out, rot::format_bvh(out));
    std::printf("resample: %zu frames of %s, every %ld-th kept, the others by %s, written to %s\n", out.frame_count, o->in.c_str(), o->keep,
                o->method.c_str(), o->out.c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

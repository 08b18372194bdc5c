// rotcheck blend A.bvh B.bvh --weight W --method euler|nlerp|slerp --out C.bvh: blend two
// motion clips of one skeleton frame by frame (rot/blend.hpp states the time alignment and the
// three methods) and write the result as a BVH file (rot/bvh.hpp), atomically.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <rot/blend.hpp>
#include <rot/bvh.hpp>

#include "commands.hpp"
#include "common/study_io.hpp"

namespace rotcheck::cli {

void add_blend_command(CLI::App& app, Context& ctx) {
  struct Options {
    std::string a, b, method = "slerp", out;
    double weight = 0.5;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "blend",
      "Blend two BVH clips of one skeleton frame by frame (normalized time; root translation linear) and write a BVH");
  cmd->add_option("a", o->a, "first clip (weight 0); the output has its frame count and frame time")->required();
  cmd->add_option("b", o->b, "second clip (weight 1), sampled at the same normalized time")->required();
  cmd->add_option("--weight,-w", o->weight, "blend weight W in [0, 1]")->default_str("0.5");
  cmd->add_option("--method,-m", o->method,
                  "euler (linear blend of the angles as read), nlerp, slerp (shortest path)")
      ->default_str("slerp");
  cmd->add_option("--out,-o", o->out, "output BVH file (written atomically)")->required();
  cmd->callback([o, &ctx] {
    rot::BlendMethod method;
    try {
      method = rot::parse_blend_method(o->method);
    } catch (const std::invalid_argument& e) {
      throw usage_error(std::string("blend: ") + e.what());
    }
    if (!std::isfinite(o->weight) || o->weight < 0.0 || o->weight > 1.0)
      throw usage_error("blend: --weight must be a number in [0, 1], got " + std::to_string(o->weight));
    const rot::Clip a = rot::read_bvh(o->a);
    const rot::Clip b = rot::read_bvh(o->b);
    const rot::Clip c = rot::blend(a, b, o->weight, method);
    rot::studies::write_file_atomically(o->out, rot::format_bvh(c));
    std::printf("blend: %zu frames (%s, weight %g) of %s and %s written to %s\n", c.frame_count, rot::to_string(method),
                o->weight, o->a.c_str(), o->b.c_str(), o->out.c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

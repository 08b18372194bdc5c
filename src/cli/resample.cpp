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
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <rot/bvh.hpp>
#include <rot/euler.hpp>
#include <rot/skeleton.hpp>
#include <rot/slerp.hpp>
#include <rot/spline.hpp>

#include "commands.hpp"
#include "common/study_io.hpp"

namespace rotcheck::cli {
namespace {

enum class Method { euler, slerp, squad, spline };

Method parse_method(const std::string& m) {
  if (m == "euler") return Method::euler;
  if (m == "slerp") return Method::slerp;
  if (m == "squad") return Method::squad;
  if (m == "spline") return Method::spline;
  throw usage_error("resample: unknown --method \"" + m + "\": expected euler, slerp, squad or spline");
}

// The reconstructed clip (see the header comment). keep ≥ 1; clips of fewer than 2 frames
// are returned as they are.
rot::Clip resample(const rot::Clip& in, std::size_t keep, Method method) {
  rot::Clip out = in;
  const std::size_t n = in.frame_count;
  if (n < 2 || keep < 2) return out;
  std::vector<std::size_t> keys;
  for (std::size_t f = 0; f < n; f += keep) keys.push_back(f);
  if (keys.back() != n - 1) keys.push_back(n - 1);
  std::vector<double> key_times;
  for (const std::size_t k : keys) key_times.push_back(static_cast<double>(k));
  const double to_deg = 180.0 / rot::pi<double>();
  for (const rot::Joint& j : in.skeleton.joints) {
    if (j.channels.empty()) continue;
    const rot::ChannelLayout l = rot::channel_layout(j);
    const bool rotates = rot::has_rotation(j);
    std::vector<rot::Quaternion<double>> q;
    if (rotates)
      for (const std::size_t k : keys) q.push_back(rot::local_rotation<double>(j, in.frame(k)));
    rot::Squad<double> sq;
    rot::RotationSpline<double> sp;
    if (rotates && method == Method::squad) sq = rot::make_squad<double>(q);
    if (rotates && method == Method::spline) sp = rot::make_rotation_spline<double>(key_times, q);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      const std::size_t k0 = keys[i], k1 = keys[i + 1];
      const auto f0 = in.frame(k0), f1 = in.frame(k1);
      for (std::size_t f = k0 + 1; f < k1; ++f) {
        const double t = static_cast<double>(f - k0) / static_cast<double>(k1 - k0);
        auto frame = out.frame(f);
        for (std::size_t ax = 0; ax < 3; ++ax)
          if (l.position[ax] >= 0) {
            const std::size_t c = j.first_channel + static_cast<std::size_t>(l.position[ax]);
            frame[c] = (1 - t) * f0[c] + t * f1[c];
          }
        if (!rotates) continue;
        if (method == Method::euler) {
          for (std::size_t r = 0; r < 3; ++r) {
            const std::size_t c = j.first_channel + static_cast<std::size_t>(l.rotation[r]);
            frame[c] = (1 - t) * f0[c] + t * f1[c];
          }
          continue;
        }
        rot::Quaternion<double> r;
        if (method == Method::slerp) r = rot::slerp(q[i], q[i + 1], t);
        else if (method == Method::squad) r = rot::evaluate(sq, static_cast<double>(i) + t);
        else r = rot::evaluate(sp, static_cast<double>(f)).q;
        const rot::EulerAngles<double> e = rot::to_euler(r, rot::rotation_sequence(j));
        const double deg[3] = {e.a * to_deg, e.b * to_deg, e.c * to_deg};
        for (std::size_t k = 0; k < 3; ++k) frame[j.first_channel + static_cast<std::size_t>(l.rotation[k])] = deg[k];
      }
    }
  }
  return out;
}

}  // namespace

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
    const Method m = parse_method(o->method);
    if (o->keep < 1) throw usage_error("resample: --keep-every must be at least 1, got " + std::to_string(o->keep));
    const rot::Clip in = rot::read_bvh(o->in);
    const rot::Clip out = resample(in, static_cast<std::size_t>(o->keep), m);
    rot::studies::write_file_atomically(o->out, rot::format_bvh(out));
    std::printf("resample: %zu frames of %s, every %ld-th kept, the others by %s, written to %s\n", out.frame_count, o->in.c_str(), o->keep,
                o->method.c_str(), o->out.c_str());
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

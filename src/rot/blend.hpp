// Blending two motion clips of one skeleton (skeleton.hpp) frame by frame: the lecture's
// character-animation demo (C22). See conventions.hpp for the library's conventions.
//
// Time alignment by normalized time. The output has the first clip's frame count n_a and
// frame time. Output frame i is at normalized time τ = i / (n_a − 1); the second clip (n_b
// frames) is sampled there, at the fractional frame f = τ (n_b − 1) = j + α, computed as the
// exact rational i (n_b − 1) / (n_a − 1) so that α = 0 exactly when f is a whole frame:
//   * rotations: slerp(q_b[j], q_b[j+1], α) (shortest path) for the nlerp and slerp methods;
//     for the euler method the angles of frames j and j+1 as read, blended linearly
//     ((1 − α) e_j + α e_{j+1}: the Euler method is Euler angles all the way);
//   * translation channels (the root's position): linearly.
// Then, with weight w (0 → first clip, 1 → second), per joint:
//   * euler: (1 − w) e_a + w e_b on the three angles as read from the file (degrees, in the
//     joint's own channel order) — the lecture's counter-example;
//   * nlerp: normalize((1 − w) q_a + w q_b) on the shortest path (slerp.hpp);
//   * slerp: slerp(q_a, q_b, w), shortest path (slerp.hpp);
//   * translations: (1 − w) t_a + w t_b.
// The quaternion methods write the blended rotation back as the joint's Euler angles
// (to_euler in the joint's sequence, degrees in (−180, 180]).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "euler.hpp"
#include "quaternion.hpp"
#include "skeleton.hpp"
#include "slerp.hpp"

namespace rot {

enum class BlendMethod { euler, nlerp, slerp };

inline const char* to_string(BlendMethod m) {
  switch (m) {
    case BlendMethod::euler: return "euler";
    case BlendMethod::nlerp: return "nlerp";
    case BlendMethod::slerp: return "slerp";
  }
  return "?";
}

// "euler", "nlerp" or "slerp"; throws std::invalid_argument naming the text otherwise.
inline BlendMethod parse_blend_method(std::string_view text) {
  if (text == "euler") return BlendMethod::euler;
  if (text == "nlerp") return BlendMethod::nlerp;
  if (text == "slerp") return BlendMethod::slerp;
  throw std::invalid_argument("unknown blend method \"" + std::string(text) + "\": expected euler, nlerp or slerp");
}

// Throws std::invalid_argument naming the first difference unless the two skeletons have the
// same joints (names, parents, end sites) with the same channels in the same order. Offsets
// may differ (the output uses the first clip's).
inline void require_same_hierarchy(const Skeleton& a, const Skeleton& b) {
  if (a.joints.size() != b.joints.size())
    throw std::invalid_argument("blend: the clips have different skeletons (" + std::to_string(a.joints.size()) +
                                " and " + std::to_string(b.joints.size()) + " joints)");
  for (std::size_t i = 0; i < a.joints.size(); ++i) {
    const Joint& x = a.joints[i];
    const Joint& y = b.joints[i];
    if (x.name != y.name || x.parent != y.parent || x.end_site != y.end_site || x.channels != y.channels)
      throw std::invalid_argument("blend: the clips have different skeletons at joint " + std::to_string(i) + " (\"" +
                                  x.name + "\" and \"" + y.name + "\": names, parents or channels differ)");
  }
}

// Where output frame i of n_out falls in a clip of n_src frames: frame j plus fraction α.
struct SamplePoint {
  std::size_t j = 0;
  double alpha = 0.0;
};

inline SamplePoint sample_point(std::size_t i, std::size_t n_out, std::size_t n_src) {
  if (n_out < 2 || n_src < 2) return {0, 0.0};
  const unsigned long long num = static_cast<unsigned long long>(i) * (n_src - 1);
  const unsigned long long den = n_out - 1;
  SamplePoint p;
  p.j = static_cast<std::size_t>(num / den);
  p.alpha = static_cast<double>(num % den) / static_cast<double>(den);
  if (p.j >= n_src - 1) {  // the last frame (α = 0)
    p.j = n_src - 1;
    p.alpha = 0.0;
  }
  return p;
}

// A clip sampled at a fractional frame: per joint, the rotation (slerp between neighbours),
// the Euler angles in degrees blended linearly between neighbours (the euler method's view),
// and the translation (linear).
struct ClipSample {
  std::vector<Quaternion<double>> rotation;
  std::vector<std::array<double, 3>> euler_deg;  // in the joint's channel order
  std::vector<Vec3<double>> translation;
};

namespace detail {
inline std::array<double, 3> raw_angles(const Joint& j, std::span<const double> frame) {
  const ChannelLayout l = channel_layout(j);
  std::array<double, 3> e{0.0, 0.0, 0.0};
  if (has_rotation(j))
    for (std::size_t n = 0; n < 3; ++n) e[n] = frame[j.first_channel + static_cast<std::size_t>(l.rotation[n])];
  return e;
}
}  // namespace detail

inline ClipSample sample_clip(const Clip& c, SamplePoint p) {
  const Skeleton& sk = c.skeleton;
  const auto f0 = c.frame(p.j);
  const auto f1 = c.frame(p.alpha > 0.0 ? p.j + 1 : p.j);
  const double a = p.alpha, u = 1.0 - p.alpha;
  ClipSample s;
  s.rotation.reserve(sk.joints.size());
  for (const Joint& j : sk.joints) {
    const Quaternion<double> q0 = local_rotation<double>(j, f0);
    s.rotation.push_back(a > 0.0 ? slerp(q0, local_rotation<double>(j, f1), a) : q0);
    const auto e0 = detail::raw_angles(j, f0), e1 = detail::raw_angles(j, f1);
    s.euler_deg.push_back(a > 0.0 ? std::array<double, 3>{u * e0[0] + a * e1[0], u * e0[1] + a * e1[1], u * e0[2] + a * e1[2]} : e0);
    const Vec3<double> t0 = local_translation<double>(j, f0), t1 = local_translation<double>(j, f1);
    s.translation.push_back(a > 0.0 ? Vec3<double>{u * t0.x + a * t1.x, u * t0.y + a * t1.y, u * t0.z + a * t1.z} : t0);
  }
  return s;
}

// One blended frame: the channel values to write, and each joint's blended local rotation
// (for the euler method, the rotation of the blended angles) and translation.
struct BlendedFrame {
  std::vector<double> values;
  std::vector<Quaternion<double>> rotation;
  std::vector<Vec3<double>> translation;
};

inline BlendedFrame blend_samples(const Skeleton& sk, const ClipSample& a, const ClipSample& b, double w,
                                  BlendMethod method) {
  const double u = 1.0 - w;
  BlendedFrame out;
  out.values.assign(sk.channel_count, 0.0);
  for (std::size_t i = 0; i < sk.joints.size(); ++i) {
    const Joint& j = sk.joints[i];
    const ChannelLayout l = channel_layout(j);
    const Vec3<double> t{u * a.translation[i].x + w * b.translation[i].x, u * a.translation[i].y + w * b.translation[i].y,
                         u * a.translation[i].z + w * b.translation[i].z};
    out.translation.push_back(t);
    const double tv[3] = {t.x, t.y, t.z};
    for (std::size_t ax = 0; ax < 3; ++ax)
      if (l.position[ax] >= 0) out.values[j.first_channel + static_cast<std::size_t>(l.position[ax])] = tv[ax];
    if (!has_rotation(j)) {
      out.rotation.push_back(Quaternion<double>::identity());
      continue;
    }
    std::array<double, 3> deg{};
    Quaternion<double> q;
    if (method == BlendMethod::euler) {
      for (std::size_t n = 0; n < 3; ++n) deg[n] = u * a.euler_deg[i][n] + w * b.euler_deg[i][n];
      EulerAngles<double> e;
      e.seq = rotation_sequence(j);
      const double to_rad = pi<double>() / 180.0;
      e.a = deg[0] * to_rad;
      e.b = deg[1] * to_rad;
      e.c = deg[2] * to_rad;
      q = to_quaternion(e);
    } else {
      q = method == BlendMethod::slerp ? slerp(a.rotation[i], b.rotation[i], w) : nlerp(a.rotation[i], b.rotation[i], w);
      const EulerAngles<double> e = to_euler(q, rotation_sequence(j));
      const double to_deg = 180.0 / pi<double>();
      deg = {e.a * to_deg, e.b * to_deg, e.c * to_deg};
    }
    out.rotation.push_back(q);
    for (std::size_t n = 0; n < 3; ++n) out.values[j.first_channel + static_cast<std::size_t>(l.rotation[n])] = deg[n];
  }
  return out;
}

// The blended clip (see the header comment). Throws std::invalid_argument for different
// skeletons, an empty clip, or a weight that is not in [0, 1].
inline Clip blend(const Clip& a, const Clip& b, double w, BlendMethod method) {
  require_same_hierarchy(a.skeleton, b.skeleton);
  if (!(w >= 0.0 && w <= 1.0)) throw std::invalid_argument("blend: the weight must be in [0, 1], got " + std::to_string(w));
  if (a.frame_count == 0 || b.frame_count == 0) throw std::invalid_argument("blend: a clip has no frames");
  Clip out;
  out.skeleton = a.skeleton;
  out.frame_time = a.frame_time;
  out.frame_count = a.frame_count;
  out.values.reserve(a.values.size());
  for (std::size_t i = 0; i < a.frame_count; ++i) {
    const ClipSample sa = sample_clip(a, {i, 0.0});
    const ClipSample sb = sample_clip(b, sample_point(i, a.frame_count, b.frame_count));
    const BlendedFrame f = blend_samples(a.skeleton, sa, sb, w, method);
    out.values.insert(out.values.end(), f.values.begin(), f.values.end());
  }
  return out;
}

}  // namespace rot

// The reconstruction of dropped frames (reconstruct.hpp): moved here from src/cli/resample.cpp
// so that `rotcheck resample` and `rotcheck study resample` rebuild frames with the same code.
#include "resample/reconstruct.hpp"

#include <algorithm>
#include <stdexcept>

#include <rot/euler.hpp>
#include <rot/slerp.hpp>

namespace rot::studies::resample {

std::string method_name(Method m) {
  switch (m) {
    case Method::euler: return "euler";
    case Method::slerp: return "slerp";
    case Method::squad: return "squad";
    case Method::spline: return "spline";
  }
  return "?";
}

std::optional<Method> parse_method(const std::string& name) {
  for (const Method m : all_methods())
    if (method_name(m) == name) return m;
  return std::nullopt;
}

std::vector<std::size_t> key_frames(std::size_t frame_count, std::size_t keep) {
  if (frame_count == 0 || keep == 0) throw std::invalid_argument("key_frames: no frames or keep = 0");
  std::vector<std::size_t> keys;
  for (std::size_t f = 0; f < frame_count; f += keep) keys.push_back(f);
  if (keys.back() != frame_count - 1) keys.push_back(frame_count - 1);
  return keys;
}

JointCurve::JointCurve(const rot::Clip& clip, const rot::Joint& joint, const std::vector<std::size_t>& keys, Method method)
    : clip_(&clip), joint_(&joint), keys_(&keys), method_(method), seq_(rot::rotation_sequence(joint)),
      layout_(rot::channel_layout(joint)) {
  if (keys.size() < 2) throw std::invalid_argument("JointCurve: at least two keys are needed");
  for (const std::size_t k : keys) q_.push_back(rot::local_rotation<double>(joint, clip.frame(k)));
  if (method == Method::squad) squad_ = rot::make_squad<double>(q_);
  if (method == Method::spline) {
    std::vector<double> times;
    for (const std::size_t k : keys) times.push_back(static_cast<double>(k));
    spline_ = rot::make_rotation_spline<double>(times, q_);
  }
}

std::pair<std::size_t, double> JointCurve::segment(double frame) const {
  const auto& k = *keys_;
  // The first key after `frame`, clamped so that the last key ends the last segment.
  auto it = std::upper_bound(k.begin(), k.end(), frame, [](double f, std::size_t key) { return f < static_cast<double>(key); });
  std::size_t i = it == k.begin() ? 0 : static_cast<std::size_t>(it - k.begin()) - 1;
  if (i + 1 >= k.size()) i = k.size() - 2;
  const double k0 = static_cast<double>(k[i]), k1 = static_cast<double>(k[i + 1]);
  return {i, (frame - k0) / (k1 - k0)};
}

rot::Quaternion<double> JointCurve::at(double frame) const {
  const auto [i, t] = segment(frame);
  switch (method_) {
    case Method::euler: {
      const auto f0 = clip_->frame((*keys_)[i]), f1 = clip_->frame((*keys_)[i + 1]);
      // The same conversion as rot::local_rotation (degrees × π/180, then the sequence).
      const double to_rad = rot::pi<double>() / 180.0;
      auto angle = [&](std::size_t r) {
        const std::size_t c = joint_->first_channel + static_cast<std::size_t>(layout_.rotation[r]);
        return lerp_channel(f0[c], f1[c], t) * to_rad;
      };
      rot::EulerAngles<double> e;
      e.seq = seq_;
      e.a = angle(0);
      e.b = angle(1);
      e.c = angle(2);
      return rot::to_quaternion(e);
    }
    case Method::slerp: return rot::slerp(q_[i], q_[i + 1], t);
    case Method::squad: return rot::evaluate(squad_, static_cast<double>(i) + t);
    case Method::spline: return rot::evaluate(spline_, frame).q;
  }
  return q_[i];
}

rot::Clip resample_clip(const rot::Clip& in, std::size_t keep, Method method) {
  rot::Clip out = in;
  const std::size_t n = in.frame_count;
  if (n < 2 || keep < 2) return out;
  const std::vector<std::size_t> keys = key_frames(n, keep);
  const double to_deg = 180.0 / rot::pi<double>();
  for (const rot::Joint& j : in.skeleton.joints) {
    if (j.channels.empty()) continue;
    const rot::ChannelLayout l = rot::channel_layout(j);
    const bool rotates = rot::has_rotation(j);
    std::optional<JointCurve> curve;
    if (rotates && method != Method::euler) curve.emplace(in, j, keys, method);
    const rot::EulerSequence seq = rotates ? rot::rotation_sequence(j) : rot::EulerSequence{};
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
      const std::size_t k0 = keys[i], k1 = keys[i + 1];
      const auto f0 = in.frame(k0), f1 = in.frame(k1);
      for (std::size_t f = k0 + 1; f < k1; ++f) {
        const double t = static_cast<double>(f - k0) / static_cast<double>(k1 - k0);
        auto frame = out.frame(f);
        for (std::size_t ax = 0; ax < 3; ++ax)
          if (l.position[ax] >= 0) {
            const std::size_t c = j.first_channel + static_cast<std::size_t>(l.position[ax]);
            frame[c] = lerp_channel(f0[c], f1[c], t);
          }
        if (!rotates) continue;
        if (method == Method::euler) {
          for (std::size_t r = 0; r < 3; ++r) {
            const std::size_t c = j.first_channel + static_cast<std::size_t>(l.rotation[r]);
            frame[c] = lerp_channel(f0[c], f1[c], t);
          }
          continue;
        }
        const rot::EulerAngles<double> e = rot::to_euler(curve->at(static_cast<double>(f)), seq);
        const double deg[3] = {e.a * to_deg, e.b * to_deg, e.c * to_deg};
        for (std::size_t k = 0; k < 3; ++k) frame[j.first_channel + static_cast<std::size_t>(l.rotation[k])] = deg[k];
      }
    }
  }
  return out;
}

}  // namespace rot::studies::resample

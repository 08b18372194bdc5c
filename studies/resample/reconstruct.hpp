// Rebuilding the dropped frames of a clip from its key frames, per joint: the one
// implementation behind `rotcheck resample` (src/cli/resample.cpp) and `rotcheck study
// resample` (resample.cpp here).
//
// Keys: frames 0, K, 2K, ... and the last frame. Between keys kᵢ < kᵢ₊₁, the (possibly
// fractional) frame f is at t = (f − kᵢ)/(kᵢ₊₁ − kᵢ):
//   * euler:  each rotation channel's angle (degrees, as read) linearly;
//   * slerp:  slerp(qᵢ, qᵢ₊₁, t);
//   * squad:  Shoemake's squad through all the keys at u = i + t (uniform in the key index);
//   * spline: the C² rotation spline through the keys at their frame numbers, at f.
// Position channels are linear between keys for every method.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <rot/skeleton.hpp>
#include <rot/spline.hpp>

namespace rot::studies::resample {

enum class Method { euler, slerp, squad, spline };

inline const std::vector<Method>& all_methods() {
  static const std::vector<Method> m = {Method::euler, Method::slerp, Method::squad, Method::spline};
  return m;
}
std::string method_name(Method m);
// "euler", "slerp", "squad", "spline"; nullopt for anything else.
std::optional<Method> parse_method(const std::string& name);

// Frames 0, keep, 2·keep, ... and frame_count − 1 (keep ≥ 1, frame_count ≥ 1).
std::vector<std::size_t> key_frames(std::size_t frame_count, std::size_t keep);

// The reconstructed local rotation of one joint (with rotation channels) at any frame time in
// [0, frame_count − 1], from the clip's values at the key frames only.
class JointCurve {
 public:
  JointCurve(const rot::Clip& clip, const rot::Joint& joint, const std::vector<std::size_t>& keys, Method method);
  rot::Quaternion<double> at(double frame) const;
  Method method() const { return method_; }

 private:
  // The segment i with keys[i] ≤ frame ≤ keys[i + 1] and t in [0, 1] along it.
  std::pair<std::size_t, double> segment(double frame) const;
  const rot::Clip* clip_;
  const rot::Joint* joint_;
  const std::vector<std::size_t>* keys_;
  Method method_;
  rot::EulerSequence seq_;
  rot::ChannelLayout layout_;
  std::vector<rot::Quaternion<double>> q_;  // the keys' local rotations
  rot::Squad<double> squad_;
  rot::RotationSpline<double> spline_;
};

// A channel's value between keys (position channels, and rotation channels for euler).
inline double lerp_channel(double v0, double v1, double t) { return (1 - t) * v0 + t * v1; }

// The whole clip rebuilt (`rotcheck resample`): key frames copied as read; the frames between
// them rebuilt as above, the quaternion methods' rotations written back as the joint's Euler
// angles (its channel order; degrees in (−180, 180]). keep < 2 or fewer than 2 frames: the
// clip as it is.
rot::Clip resample_clip(const rot::Clip& in, std::size_t keep, Method method);

}  // namespace rot::studies::resample

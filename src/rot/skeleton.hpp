// An articulated skeleton with per-frame channel values (the data model of a motion clip, as
// read from a BVH file by bvh.hpp), and forward kinematics: the world position and
// orientation of every joint for one frame. See conventions.hpp for the library's conventions.
//
// Channel convention (the BVH one, Meredith & Maddock, "Motion capture file formats
// explained", 2001; the same in Blender's and bvh11's readers): a joint's rotation channels
// are angles in DEGREES of intrinsic rotations applied in the order listed, i.e. the local
// rotation of a joint whose CHANNELS line lists "Zrotation Xrotation Yrotation" with values
// (z, x, y) is
//     R_local = R_z(z) · R_x(x) · R_y(y)
// which is rot's intrinsic EulerSequence "ZXY" with angles (a, b, c) = (z, x, y) in radians
// (conventions.hpp: intrinsic ABC (a, b, c) is R_A(a) R_B(b) R_C(c)). The letters of the
// sequence are the rotation channels in file order; rotation_sequence(joint) gives it.
// Position channels (Xposition, ...) are a translation added to the joint's offset.
//
// Forward kinematics, with the joints in hierarchy order (every parent before its children):
//     q_world[j]   = q_world[parent] · q_local[j]
//     p_world[j]   = p_world[parent] + rotate(q_world[parent], offset[j] + translation[j])
// and for the root q_world = q_local, p_world = offset + translation. Rotations are active
// (they move the child's offset vector into the parent's frame), right-handed.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "error.hpp"
#include "euler.hpp"
#include "quaternion.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

// The six BVH channel kinds; axis() is 0 = x, 1 = y, 2 = z.
enum class Channel { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

inline bool is_rotation(Channel c) { return c == Channel::Xrotation || c == Channel::Yrotation || c == Channel::Zrotation; }
inline int axis(Channel c) { return static_cast<int>(c) % 3; }

inline const char* to_string(Channel c) {
  switch (c) {
    case Channel::Xposition: return "Xposition";
    case Channel::Yposition: return "Yposition";
    case Channel::Zposition: return "Zposition";
    case Channel::Xrotation: return "Xrotation";
    case Channel::Yrotation: return "Yrotation";
    case Channel::Zrotation: return "Zrotation";
  }
  return "?";
}

// One joint of the hierarchy. An End Site is a joint with end_site = true, no channels and
// the name "<parent>_End" (BVH gives end sites no name); it carries the offset of the tip.
struct Joint {
  std::string name;
  int parent = -1;  // index into Skeleton::joints, −1 for the root
  Vec3<double> offset{0.0, 0.0, 0.0};
  std::vector<Channel> channels;  // in file order
  std::size_t first_channel = 0;  // index of channels[0] in a frame's values
  bool end_site = false;
};

// Joints in hierarchy (depth-first, file) order: parent index < child index.
struct Skeleton {
  std::vector<Joint> joints;
  std::size_t channel_count = 0;  // values per frame
};

// A motion clip: a skeleton and frame_count frames of channel_count values each, stored
// frame after frame; frame_time in seconds.
struct Clip {
  Skeleton skeleton;
  double frame_time = 0.0;
  std::size_t frame_count = 0;
  std::vector<double> values;

  std::span<const double> frame(std::size_t f) const {
    return {values.data() + f * skeleton.channel_count, skeleton.channel_count};
  }
  std::span<double> frame(std::size_t f) { return {values.data() + f * skeleton.channel_count, skeleton.channel_count}; }
};

// Whether the joint has rotation channels (none or exactly three distinct axes; the BVH
// reader refuses anything else).
inline bool has_rotation(const Joint& j) {
  for (const Channel c : j.channels)
    if (is_rotation(c)) return true;
  return false;
}

// The rot EulerSequence of a joint's rotation channels: intrinsic, the axes in file order
// (see the header comment). Throws invalid_rotation if the joint has not exactly three
// rotation channels about distinct axes.
inline EulerSequence rotation_sequence(const Joint& j) {
  EulerSequence seq;
  seq.intrinsic = true;
  int n = 0;
  for (const Channel c : j.channels)
    if (is_rotation(c)) {
      if (n == 3) break;
      seq.axes[static_cast<std::size_t>(n++)] = axis(c);
    }
  if (n != 3 || seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2] || seq.axes[0] == seq.axes[2])
    throw invalid_rotation("joint \"" + j.name + "\": rotation channels are not three distinct axes");
  return seq;
}

// The indices (within the joint's channels) of its three rotation channels in file order,
// and of its position channels per axis (−1 where absent).
struct ChannelLayout {
  std::array<int, 3> rotation{-1, -1, -1};
  std::array<int, 3> position{-1, -1, -1};
};

inline ChannelLayout channel_layout(const Joint& j) {
  ChannelLayout l;
  int n = 0;
  for (std::size_t k = 0; k < j.channels.size(); ++k) {
    const Channel c = j.channels[k];
    if (is_rotation(c)) {
      if (n < 3) l.rotation[static_cast<std::size_t>(n)] = static_cast<int>(k);
      ++n;
    } else {
      l.position[static_cast<std::size_t>(axis(c))] = static_cast<int>(k);
    }
  }
  return l;
}

// The joint's Euler angles for a frame, in radians, in rot's convention (rotation_sequence).
template <Scalar S>
EulerAngles<S> joint_euler(const Joint& j, std::span<const double> frame) {
  const EulerSequence seq = rotation_sequence(j);
  const ChannelLayout l = channel_layout(j);
  const S to_rad = S(pi<S>() / S(180));
  auto angle = [&](int n) {
    return S(S(frame[j.first_channel + static_cast<std::size_t>(l.rotation[static_cast<std::size_t>(n)])]) * to_rad);
  };
  EulerAngles<S> e;
  e.seq = seq;
  e.a = angle(0);
  e.b = angle(1);
  e.c = angle(2);
  return e;
}

// The joint's local rotation for a frame (identity if it has no rotation channels).
template <Scalar S>
Quaternion<S> local_rotation(const Joint& j, std::span<const double> frame) {
  if (!has_rotation(j)) return Quaternion<S>::identity();
  return to_quaternion(joint_euler<S>(j, frame));
}

// The joint's translation channels for a frame (zero where absent).
template <Scalar S>
Vec3<S> local_translation(const Joint& j, std::span<const double> frame) {
  const ChannelLayout l = channel_layout(j);
  S t[3] = {S(0), S(0), S(0)};
  for (std::size_t a = 0; a < 3; ++a)
    if (l.position[a] >= 0) t[a] = S(frame[j.first_channel + static_cast<std::size_t>(l.position[a])]);
  return {t[0], t[1], t[2]};
}

template <Scalar S>
Vec3<S> offset_as(const Joint& j) {
  return {S(j.offset.x), S(j.offset.y), S(j.offset.z)};
}

// World positions and orientations of every joint (end sites included), indexed as
// Skeleton::joints.
template <Scalar S>
struct Pose {
  std::vector<Vec3<S>> position;
  std::vector<Quaternion<S>> orientation;
};

// Forward kinematics from given local rotations and root-and-joint translations (one per
// joint, identity / zero where the joint has no channel): the formulas of the header comment.
template <Scalar S>
Pose<S> forward_kinematics(const Skeleton& sk, const std::vector<Quaternion<S>>& local,
                           const std::vector<Vec3<S>>& translation) {
  const std::size_t n = sk.joints.size();
  if (local.size() != n || translation.size() != n)
    throw invalid_rotation("forward_kinematics: " + std::to_string(local.size()) + " rotations and " +
                           std::to_string(translation.size()) + " translations for " + std::to_string(n) +
                           " joints");
  Pose<S> pose;
  pose.position.resize(n);
  pose.orientation.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& j = sk.joints[i];
    const Vec3<S> offset = Vec3<S>(offset_as<S>(j) + translation[i]);
    if (j.parent < 0) {
      pose.orientation[i] = local[i];
      pose.position[i] = offset;
    } else {
      const std::size_t p = static_cast<std::size_t>(j.parent);
      pose.orientation[i] = Quaternion<S>(pose.orientation[p] * local[i]);
      pose.position[i] = Vec3<S>(pose.position[p] + rotate(pose.orientation[p], offset));
    }
  }
  return pose;
}

// Forward kinematics of one frame of channel values (frame.size() == channel_count).
template <Scalar S>
Pose<S> forward_kinematics(const Skeleton& sk, std::span<const double> frame) {
  if (frame.size() != sk.channel_count)
    throw invalid_rotation("forward_kinematics: a frame of " + std::to_string(frame.size()) +
                           " values for a skeleton of " + std::to_string(sk.channel_count) + " channels");
  std::vector<Quaternion<S>> local;
  std::vector<Vec3<S>> translation;
  local.reserve(sk.joints.size());
  translation.reserve(sk.joints.size());
  for (const Joint& j : sk.joints) {
    local.push_back(local_rotation<S>(j, frame));
    translation.push_back(local_translation<S>(j, frame));
  }
  return forward_kinematics<S>(sk, local, translation);
}

// Index of the joint with this name (end sites are "<parent>_End"), −1 if none.
inline int find_joint(const Skeleton& sk, const std::string& name) {
  for (std::size_t i = 0; i < sk.joints.size(); ++i)
    if (sk.joints[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace rot

// The blending study: generate (the clip pairs and weights) → run (rot::blend's three
// methods, frame by frame) → measure (deviation, path excess, position gap, angular velocity)
// → write (tidy CSV + JSON sidecar, atomically). Definitions in README.md and below.
#include "blend/blend.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rot/blend.hpp>
#include <rot/bvh.hpp>
#include <rot/distance.hpp>
#include <rot/skeleton.hpp>

#include "common/study_io.hpp"

#ifndef ROT_MOCAP_DIR
#define ROT_MOCAP_DIR "data/mocap"
#endif

namespace rot::studies::blend {

namespace {

using json = nlohmann::ordered_json;
using Q = rot::Quaternion<double>;
using V = rot::Vec3<double>;

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr double kGlitchDegPerS = 10800.0;  // 90° per frame at 120 fps

// 7 significant digits: the quantities are angles in degrees and lengths in CMU units
// measured from data given to 5–6 digits; 7 keeps the files small (< 20 MB) and loses nothing.
std::string num(double v) {
  if (v == 0.0) return "0";
  return fmt::format("{:.7g}", v);
}

double dist_deg(const Q& a, const Q& b) { return rot::angular_distance(a, b) * kDeg; }

double gap(const V& a, const V& b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }

// Joint positions seen from the front of the character: relative to each pose's root
// horizontally (x, z), y up as in the file, turned about the vertical by the heading of the
// SLERP blend's root (the direction its local +z, the skeleton's forward at rest, points to in
// the ground plane) so that this heading is +z in every pose of the set. The front view is
// then the x-y plane, the character's left (+x) on the viewer's right. One rotation for the
// whole set, so a root the Euler blend turned the wrong way shows turned.
std::vector<V> front_view(const std::vector<V>& pos, const Q& slerp_root) {
  const V forward = rot::rotate(slerp_root, V{0, 0, 1});
  const double h = std::hypot(forward.x, forward.z);
  // A root pointing straight up or down has no heading: keep the file's axes.
  const double c = h > 1e-9 ? forward.z / h : 1.0, s = h > 1e-9 ? forward.x / h : 0.0;
  std::vector<V> out(pos.size());
  const V root = pos.empty() ? V{0, 0, 0} : pos[0];
  for (std::size_t j = 0; j < pos.size(); ++j) {
    const double x = pos[j].x - root.x, z = pos[j].z - root.z;
    out[j] = {x * c - z * s, pos[j].y, x * s + z * c};
  }
  return out;
}

// Everything measured for one (pair, weight).
struct Measured {
  std::size_t frames = 0;
  double frame_time = 0;
  // [joint][frame]
  std::vector<std::vector<double>> deviation, excess, nlerp_deviation, position_gap;
  // method → [joint][step]: angular velocity in deg/s of the local rotation from frame i to i+1
  std::map<std::string, std::vector<std::vector<double>>> angvel;
  // poses for blend_pose.csv: method → [frame] positions
  std::map<std::string, std::vector<std::vector<V>>> positions;
  // [frame] the SLERP blend's root rotation: its heading orients the front view of the poses
  std::vector<Q> slerp_root;
};

const std::vector<std::string> kVelocityMethods = {"euler", "nlerp", "slerp", "source-a", "source-b"};

Measured measure(const rot::Clip& a, const rot::Clip& b, double w) {
  const rot::Skeleton& sk = a.skeleton;
  const std::size_t n = a.frame_count, nj = sk.joints.size();
  Measured m;
  m.frames = n;
  m.frame_time = a.frame_time;
  auto grid = [&](std::size_t cols) { return std::vector<std::vector<double>>(nj, std::vector<double>(cols, 0.0)); };
  m.deviation = grid(n);
  m.excess = grid(n);
  m.nlerp_deviation = grid(n);
  m.position_gap = grid(n);
  for (const auto& k : kVelocityMethods) m.angvel[k] = grid(n > 0 ? n - 1 : 0);
  std::map<std::string, std::vector<Q>> previous;
  for (const char* k : {"source-a", "source-b", "euler", "slerp"}) m.positions[k].resize(n);
  m.slerp_root.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const rot::ClipSample sa = rot::sample_clip(a, {i, 0.0});
    const rot::ClipSample sb = rot::sample_clip(b, rot::sample_point(i, n, b.frame_count));
    const rot::BlendedFrame e = rot::blend_samples(sk, sa, sb, w, rot::BlendMethod::euler);
    const rot::BlendedFrame nl = rot::blend_samples(sk, sa, sb, w, rot::BlendMethod::nlerp);
    const rot::BlendedFrame s = rot::blend_samples(sk, sa, sb, w, rot::BlendMethod::slerp);
    const auto pe = rot::forward_kinematics<double>(sk, e.rotation, e.translation);
    const auto ps = rot::forward_kinematics<double>(sk, s.rotation, s.translation);
    m.positions["source-a"][i] = rot::forward_kinematics<double>(sk, sa.rotation, sa.translation).position;
    m.positions["source-b"][i] = rot::forward_kinematics<double>(sk, sb.rotation, sb.translation).position;
    m.positions["euler"][i] = pe.position;
    m.positions["slerp"][i] = ps.position;
    m.slerp_root[i] = s.rotation[0];
    const std::map<std::string, const std::vector<Q>*> now = {
        {"euler", &e.rotation}, {"nlerp", &nl.rotation}, {"slerp", &s.rotation},
        {"source-a", &sa.rotation}, {"source-b", &sb.rotation}};
    for (std::size_t j = 0; j < nj; ++j) {
      m.position_gap[j][i] = gap(pe.position[j], ps.position[j]);
      if (!rot::has_rotation(sk.joints[j])) continue;
      const Q& q0 = sa.rotation[j];
      const Q& q1 = sb.rotation[j];
      m.deviation[j][i] = dist_deg(e.rotation[j], s.rotation[j]);
      m.excess[j][i] = dist_deg(q0, e.rotation[j]) + dist_deg(e.rotation[j], q1) - dist_deg(q0, q1);
      m.nlerp_deviation[j][i] = dist_deg(nl.rotation[j], s.rotation[j]);
      if (i > 0)
        for (const auto& [k, r] : now) m.angvel[k][j][i - 1] = dist_deg(previous[k][j], (*r)[j]) / a.frame_time;
    }
    for (const auto& [k, r] : now) previous[k] = *r;
  }
  return m;
}

std::size_t argmax(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
}
double maxv(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::string stem_path(const Config& c, const std::string& stem) { return (c.mocap_dir / (stem + ".bvh")).string(); }

std::string weight_text(double w) { return num(w); }

}  // namespace

std::filesystem::path default_mocap_dir() { return ROT_MOCAP_DIR; }

Config default_config() {
  Config c;
  c.mocap_dir = default_mocap_dir();
  c.pairs = {{"131_01", "131_02"}, {"131_01", "131_03"}, {"131_02", "131_03"}};
  c.weights = {0.25, 0.5, 0.75};
  return c;
}

std::vector<std::pair<std::string, std::string>> parse_pairs(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto plus = item.find('+');
    if (plus == std::string::npos || plus == 0 || plus + 1 == item.size() || item.find('+', plus + 1) != std::string::npos)
      throw config_error("invalid clip pair \"" + item + "\": expected A+B, e.g. 131_01+131_02 (file stems in the mocap folder)");
    out.emplace_back(item.substr(0, plus), item.substr(plus + 1));
  }
  if (out.empty()) throw config_error("no clip pairs given: expected A+B[,C+D...]");
  return out;
}

std::vector<double> parse_weights(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double w = 0;
    try {
      w = rot::studies::parse_value(item);
    } catch (const std::exception&) {
      throw config_error("invalid weight \"" + item + "\": expected a number in [0, 1]");
    }
    if (!(w >= 0.0 && w <= 1.0)) throw config_error("invalid weight \"" + item + "\": expected a number in [0, 1]");
    out.push_back(w);
  }
  if (out.empty()) throw config_error("no weights given: expected e.g. 0.25,0.5,0.75");
  return out;
}

void validate(const Config& c) {
  if (c.pairs.empty()) throw config_error("no clip pairs");
  if (c.weights.empty()) throw config_error("no weights");
  if (c.out.empty()) throw config_error("no output folder (--out)");
  for (const auto& [x, y] : c.pairs)
    for (const auto& s : {x, y})
      if (!std::filesystem::exists(stem_path(c, s)))
        throw config_error("clip " + stem_path(c, s) + " does not exist (--mocap names the folder of the .bvh files)");
  for (double w : c.weights)
    if (!(w >= 0.0 && w <= 1.0)) throw config_error("weight " + num(w) + " is not in [0, 1]");
}

RunSummary run(const Config& c) {
  validate(c);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started = utc_now_iso8601();
  RunSummary summary;

  std::map<std::string, rot::Clip> clips;
  for (const auto& [x, y] : c.pairs)
    for (const auto& s : {x, y})
      if (!clips.count(s)) clips.emplace(s, rot::read_bvh(stem_path(c, s)));

  std::string frames_csv = csv_line({"study", "pair", "weight", "method", "joint", "frame", "metric", "value"});
  std::string summary_csv = csv_line({"study", "pair", "weight", "method", "joint", "metric", "value"});
  // The four poses at the frame of the largest artefact of each (pair, weight), front view.
  std::string artefact_csv =
      csv_line({"study", "pair", "weight", "frame", "artefact_joint", "pose", "joint", "parent", "x", "y", "z"});
  json artefact_poses = json::array();
  json results = json::array();
  Worst pose_choice;
  pose_choice.value = -1;
  std::vector<std::vector<V>> pose_positions;  // source-a, source-b, euler, slerp at the chosen frame
  const rot::Skeleton* pose_skeleton = nullptr;

  for (const auto& [an, bn] : c.pairs) {
    const rot::Clip& a = clips.at(an);
    const rot::Clip& b = clips.at(bn);
    rot::require_same_hierarchy(a.skeleton, b.skeleton);
    const rot::Skeleton& sk = a.skeleton;
    const std::string pair = an + "+" + bn;
    for (const double w : c.weights) {
      const Measured m = measure(a, b, w);
      const std::string wt = weight_text(w);
      // Per-joint summaries.
      std::vector<std::size_t> rot_joints;
      for (std::size_t j = 0; j < sk.joints.size(); ++j)
        if (rot::has_rotation(sk.joints[j])) rot_joints.push_back(j);
      std::vector<std::size_t> by_dev = rot_joints;
      std::stable_sort(by_dev.begin(), by_dev.end(),
                       [&](std::size_t x, std::size_t y) { return maxv(m.deviation[x]) > maxv(m.deviation[y]); });
      std::vector<std::size_t> all(sk.joints.size());
      std::iota(all.begin(), all.end(), std::size_t{0});
      std::vector<std::size_t> by_gap = all;
      std::stable_sort(by_gap.begin(), by_gap.end(),
                       [&](std::size_t x, std::size_t y) { return maxv(m.position_gap[x]) > maxv(m.position_gap[y]); });
      auto srow = [&](const std::string& method, const std::string& joint, const std::string& metric, double v) {
        summary_csv += csv_line({"blend", pair, wt, method, joint, metric, num(v)});
      };
      for (std::size_t rank = 0; rank < by_dev.size(); ++rank) {
        const std::size_t j = by_dev[rank];
        const std::string& name = sk.joints[j].name;
        std::size_t over1 = 0;
        for (double d : m.deviation[j]) over1 += d > 1.0 ? 1 : 0;
        srow("euler", name, "deviation_rank", static_cast<double>(rank + 1));
        srow("euler", name, "deviation_max_deg", maxv(m.deviation[j]));
        srow("euler", name, "deviation_mean_deg", mean(m.deviation[j]));
        srow("euler", name, "deviation_argmax_frame", static_cast<double>(argmax(m.deviation[j])));
        srow("euler", name, "deviation_frames_over_1deg", static_cast<double>(over1));
        srow("euler", name, "path_excess_max_deg", maxv(m.excess[j]));
        srow("euler", name, "path_excess_argmax_frame", static_cast<double>(argmax(m.excess[j])));
        srow("euler", name, "path_excess_mean_deg", mean(m.excess[j]));
        srow("nlerp", name, "deviation_max_deg", maxv(m.nlerp_deviation[j]));
        double source_max = 0;
        for (const char* k : {"source-a", "source-b"}) source_max = std::max(source_max, maxv(m.angvel.at(k)[j]));
        for (const auto& k : kVelocityMethods) {
          const auto& v = m.angvel.at(k)[j];
          srow(k, name, "angvel_max_deg_s", maxv(v));
          srow(k, name, "angvel_mean_deg_s", mean(v));
          if (k == "euler" || k == "nlerp" || k == "slerp") {
            std::size_t faster = 0;
            for (double x : v) faster += x > source_max ? 1 : 0;
            srow(k, name, "angvel_steps_over_source_max", static_cast<double>(faster));
          }
        }
        // 1 when both sources move this joint smoothly (the rule of worst_smooth below), 0 when
        // a source turns it by more than 90° in one frame (a capture glitch).
        srow("source", name, "smooth_sources", source_max > kGlitchDegPerS ? 0.0 : 1.0);
      }
      for (const std::size_t j : all) {
        srow("euler", sk.joints[j].name, "position_gap_max", maxv(m.position_gap[j]));
        srow("euler", sk.joints[j].name, "position_gap_argmax_frame", static_cast<double>(argmax(m.position_gap[j])));
      }
      // Per-frame rows for the worst joints (by deviation, plus the largest position gap).
      std::vector<std::size_t> detail(by_dev.begin(), by_dev.begin() + static_cast<std::ptrdiff_t>(std::min(c.worst_joints, by_dev.size())));
      if (!by_gap.empty() && std::find(detail.begin(), detail.end(), by_gap[0]) == detail.end()) detail.push_back(by_gap[0]);
      for (const std::size_t j : detail) {
        const std::string& name = sk.joints[j].name;
        const bool has_rot = rot::has_rotation(sk.joints[j]);
        for (std::size_t i = 0; i < m.frames; ++i) {
          const std::string fr = std::to_string(i);
          if (has_rot) {
            frames_csv += csv_line({"blend", pair, wt, "euler", name, fr, "deviation_deg", num(m.deviation[j][i])});
            frames_csv += csv_line({"blend", pair, wt, "euler", name, fr, "path_excess_deg", num(m.excess[j][i])});
          }
          frames_csv += csv_line({"blend", pair, wt, "euler", name, fr, "position_gap", num(m.position_gap[j][i])});
          if (has_rot && i + 1 < m.frames)
            for (const char* k : {"euler", "slerp", "source-a", "source-b"})
              frames_csv += csv_line({"blend", pair, wt, k, name, fr, "angvel_deg_s", num(m.angvel.at(k)[j][i])});
        }
      }
      // The worst cases.
      Worst wd{pair, sk.joints[by_dev[0]].name, w, argmax(m.deviation[by_dev[0]]), maxv(m.deviation[by_dev[0]])};
      Worst wg{pair, sk.joints[by_gap[0]].name, w, argmax(m.position_gap[by_gap[0]]), maxv(m.position_gap[by_gap[0]])};
      summary.worst_deviation.push_back(wd);
      // The same among joints whose sources move smoothly: a source that turns a joint by more
      // than 90° in one frame (10800 deg/s at 120 fps) is a capture glitch, not motion (the
      // uncaptured thumbs of these clips jump by ~179° between frames, README of the data).
      for (const std::size_t j : by_dev) {
        if (std::max(maxv(m.angvel.at("source-a")[j]), maxv(m.angvel.at("source-b")[j])) > kGlitchDegPerS) continue;
        summary.worst_smooth.push_back({pair, sk.joints[j].name, w, argmax(m.deviation[j]), maxv(m.deviation[j])});
        break;
      }
      summary.worst_gap.push_back(wg);
      // The skeleton at the frame of the largest artefact among joints with smooth sources
      // (all joints if none is smooth): the two sources, the Euler blend and the SLERP blend.
      {
        const Worst art = summary.worst_smooth.empty() || summary.worst_smooth.back().pair != pair ||
                                  summary.worst_smooth.back().weight != w
                              ? wd
                              : summary.worst_smooth.back();
        std::size_t j_art = 0;
        while (j_art < sk.joints.size() && sk.joints[j_art].name != art.joint) ++j_art;
        for (const char* k : {"source-a", "source-b", "euler", "slerp"}) {
          const std::vector<V> pos = front_view(m.positions.at(k)[art.frame], m.slerp_root[art.frame]);
          for (std::size_t j = 0; j < sk.joints.size(); ++j) {
            const auto& jt = sk.joints[j];
            const std::string parent = jt.parent < 0 ? "" : sk.joints[static_cast<std::size_t>(jt.parent)].name;
            artefact_csv += csv_line({"blend", pair, wt, std::to_string(art.frame), art.joint, k, jt.name, parent,
                                      num(pos[j].x), num(pos[j].y), num(pos[j].z)});
          }
        }
        artefact_poses.push_back({{"pair", pair},
                                  {"weight", w},
                                  {"frame", art.frame},
                                  {"joint", art.joint},
                                  {"deviation_deg", m.deviation[j_art][art.frame]},
                                  {"path_excess_deg", m.excess[j_art][art.frame]},
                                  {"position_gap_max_at_frame",
                                   [&] {
                                     double g = 0;
                                     for (std::size_t j = 0; j < sk.joints.size(); ++j)
                                       g = std::max(g, m.position_gap[j][art.frame]);
                                     return g;
                                   }()}});
      }
      if (w == 0.5 && wg.value > pose_choice.value) {
        pose_choice = wg;
        pose_skeleton = &sk;
        pose_positions.clear();
        for (const char* k : {"source-a", "source-b", "euler", "slerp"}) pose_positions.push_back(m.positions.at(k)[wg.frame]);
      }
      json top = json::array();
      for (std::size_t r = 0; r < std::min<std::size_t>(10, by_dev.size()); ++r) {
        const std::size_t j = by_dev[r];
        const std::size_t f = argmax(m.deviation[j]);
        top.push_back({{"joint", sk.joints[j].name},
                       {"frame", f},
                       {"deviation_deg", m.deviation[j][f]},
                       {"path_excess_deg", m.excess[j][f]},
                       {"angvel_max_deg_s", {{"euler", maxv(m.angvel.at("euler")[j])},
                                             {"slerp", maxv(m.angvel.at("slerp")[j])},
                                             {"source-a", maxv(m.angvel.at("source-a")[j])},
                                             {"source-b", maxv(m.angvel.at("source-b")[j])}}}});
      }
      json gaps = json::array();
      for (std::size_t r = 0; r < std::min<std::size_t>(5, by_gap.size()); ++r) {
        const std::size_t j = by_gap[r];
        gaps.push_back({{"joint", sk.joints[j].name}, {"frame", argmax(m.position_gap[j])}, {"position_gap", maxv(m.position_gap[j])}});
      }
      results.push_back({{"pair", pair}, {"weight", w}, {"frames", m.frames}, {"worst_deviation", top}, {"worst_position_gap", gaps}});
    }
  }
  summary.pose = pose_choice;

  // blend_pose.csv: the four poses at the chosen frame, root-relative horizontally.
  std::string pose_csv = csv_line({"study", "pose", "joint", "parent", "x", "y", "z"});
  if (pose_skeleton) {
    const char* names[4] = {"source-a", "source-b", "euler", "slerp"};
    for (std::size_t p = 0; p < 4; ++p) {
      const auto& pos = pose_positions[p];
      const V root = pos[0];
      for (std::size_t j = 0; j < pose_skeleton->joints.size(); ++j) {
        const auto& jt = pose_skeleton->joints[j];
        const std::string parent = jt.parent < 0 ? "" : pose_skeleton->joints[static_cast<std::size_t>(jt.parent)].name;
        pose_csv += csv_line({"blend", names[p], jt.name, parent, num(pos[j].x - root.x), num(pos[j].y), num(pos[j].z - root.z)});
      }
    }
  }

  json j;
  j["study"] = "blend";
  const json build = build_info_json();
  for (const auto& [k, v] : build.items()) j[k] = v;
  json files = json::array();
  for (const auto& [stem, clip] : clips)
    files.push_back({{"file", stem_path(c, stem)}, {"frames", clip.frame_count}, {"frame_time_s", clip.frame_time},
                     {"joints", clip.skeleton.joints.size()}, {"channels", clip.skeleton.channel_count}});
  json pairs = json::array();
  for (const auto& [x, y] : c.pairs) pairs.push_back(x + "+" + y);
  j["configuration"] = {{"mocap_dir", c.mocap_dir.string()}, {"clips", files}, {"pairs", pairs},
                        {"weights", c.weights}, {"worst_joints_per_frame_rows", c.worst_joints}, {"seeds", "none (no randomness)"}};
  j["definitions"] = {
      {"alignment", "output frame i of the first clip's n_a frames is at normalized time i/(n_a-1); the second clip "
                    "is sampled at fractional frame i(n_b-1)/(n_a-1) = j + alpha: rotations by slerp between frames j and "
                    "j+1 (source-b, nlerp, slerp), Euler angles linearly between them (euler method), translations linearly"},
      {"rotations", "local joint rotations (relative to the parent), BVH channels as intrinsic rotations in the listed "
                    "order (rot EulerSequence ZYX or ZXY), degrees"},
      {"deviation_deg", "geodesic distance between the Euler-blend rotation and the SLERP rotation at the same weight"},
      {"path_excess_deg", "d(q_a, e) + d(e, q_b) - d(q_a, q_b): how far the Euler blend e leaves the shortest path from "
                          "q_a to q_b (0 on the path; SLERP and NLERP have 0 up to rounding)"},
      {"position_gap", "distance between a joint's world position in the Euler blend and in the SLERP blend (CMU length "
                       "units; 1 unit = 0.056444 m)"},
      {"angvel_deg_s", "geodesic distance between a joint's local rotation at frames i and i+1, divided by the frame time"},
      {"angvel_steps_over_source_max", "frame steps at which the blend turns a joint faster than either source ever does"},
      {"pose", "blend_pose.csv: world joint positions at the frame with the largest position gap at weight 0.5 (over all "
               "pairs), x and z relative to each pose's root; front view = the x-y plane (y up)"}};
  j["results"] = results;
  json headline = json::array();
  for (const Worst& w : summary.worst_deviation)
    if (w.weight == 0.5) headline.push_back({{"pair", w.pair}, {"joint", w.joint}, {"frame", w.frame}, {"deviation_deg", w.value}});
  j["largest_euler_artefact_at_weight_0_5"] = headline;
  json smooth = json::array();
  for (const Worst& w : summary.worst_smooth)
    if (w.weight == 0.5) smooth.push_back({{"pair", w.pair}, {"joint", w.joint}, {"frame", w.frame}, {"deviation_deg", w.value}});
  j["largest_euler_artefact_at_weight_0_5_smooth_sources"] = smooth;
  j["smooth_sources_rule"] = "joints whose two sources never turn faster than 10800 deg/s (90 deg per frame at 120 fps)";
  j["artefact_poses"] = artefact_poses;
  j["artefact_poses_rule"] =
      "blend_artefact_pose.csv: per (pair, weight), the frame of the largest Euler deviation from SLERP among joints "
      "with smooth sources (all joints if none); poses source-a, source-b, euler, slerp; front view: x and z relative "
      "to each pose's root, turned about the vertical so that the SLERP root's heading (its local +z in the ground "
      "plane) is +z; the x-y plane is the view from the front, the character's left (+x) on the viewer's right";
  j["pose"] = {{"pair", pose_choice.pair}, {"weight", pose_choice.weight}, {"frame", pose_choice.frame},
               {"joint", pose_choice.joint}, {"position_gap", pose_choice.value}};
  j["acknowledgment"] = "The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with "
                        "funding from NSF EIA-0196217.";
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j["run"] = {{"started_utc", started}, {"seconds", summary.seconds}};

  write_file_atomically(c.out / "blend.csv", frames_csv);
  write_file_atomically(c.out / "blend_summary.csv", summary_csv);
  write_file_atomically(c.out / "blend_pose.csv", pose_csv);
  write_file_atomically(c.out / "blend_artefact_pose.csv", artefact_csv);
  write_file_atomically(c.out / "blend.json", j.dump(2) + "\n");
  return summary;
}

}  // namespace rot::studies::blend

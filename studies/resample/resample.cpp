// The resampling study: generate (the key frames of each clip at each k) → run (the four
// reconstructions of reconstruct.hpp, per joint) → measure (angular error at the dropped
// frames, angular-velocity jump at the keys, the pose at the worst frame) → write (tidy CSV +
// JSON sidecar, atomically). Definitions in README.md and in the sidecar's "definitions".
#include "resample/resample.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include <rot/bvh.hpp>
#include <rot/convert.hpp>
#include <rot/distance.hpp>
#include <rot/skeleton.hpp>

#include "common/study_io.hpp"

#ifndef ROT_MOCAP_DIR
#define ROT_MOCAP_DIR "data/mocap"
#endif

namespace rot::studies::resample {

namespace {

using json = nlohmann::ordered_json;
using Q = rot::Quaternion<double>;
using V = rot::Vec3<double>;

const double kDeg = 180.0 / rot::pi<double>();
// The step of the one-sided differences that give the rebuilt angular velocity on either side
// of a key, in frames. Second-order differences (below): truncation ~h²·|ω''| and rounding
// ~u/h ≈ 2e-12 rad per frame (u = 2^-53), both far below the jumps of the C¹ methods (see
// README.md: the spline's measured jumps are this floor).
constexpr double kStep = 1e-4;

std::string num(double v) { return format_value(v); }

// Body-frame angular velocity (rad per frame) of the curve at key frame f, from the left
// (side = −1) or the right (side = +1): r(s) = log(q(f)⁻¹ q(f + s)) (a rotation vector) has
// r(0) = 0 and r′(0) = ω; the second-order one-sided difference is
// ω ≈ side · (4 r(side·h) − r(side·2h)) / (2h).
V one_sided_rate(const JointCurve& c, double f, int side) {
  const Q q0 = c.at(f);
  const double h = side * kStep;
  const V r1 = rot::to_rotation_vector(Q(rot::compose(rot::conjugate(q0), c.at(f + h)))).v;
  const V r2 = rot::to_rotation_vector(Q(rot::compose(rot::conjugate(q0), c.at(f + 2 * h)))).v;
  const double s = 1.0 / (2 * h);
  return {(4 * r1.x - r2.x) * s, (4 * r1.y - r2.y) * s, (4 * r1.z - r2.z) * s};
}

double norm3(const V& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// Joint positions seen from the front (as studies/blend does): relative to the pose's root
// horizontally, turned about the vertical (y) by the heading of `root` (its local +z in the
// ground plane) so that this heading is +z; the front view is the x-y plane.
std::vector<V> front_view(const std::vector<V>& pos, const Q& root_rotation) {
  const V forward = rot::rotate(root_rotation, V{0, 0, 1});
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

struct Stats {
  double median = 0, p95 = 0, max = 0;
};
Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  s.max = *std::max_element(v.begin(), v.end());
  s.median = quantile(v, 0.5);
  s.p95 = quantile(v, 0.95);
  return s;
}

struct Where {
  std::string clip, joint;
  std::size_t frame = 0;
  double value = -1;
};

}  // namespace

double quantile(std::vector<double>& v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double h = static_cast<double>(v.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

std::filesystem::path default_mocap_dir() { return ROT_MOCAP_DIR; }

Config default_config() {
  Config c;
  for (const char* s : {"131_01", "131_02", "131_03"}) c.clips.push_back(default_mocap_dir() / (std::string(s) + ".bvh"));
  c.keep_every = {2, 4, 8, 16};
  c.methods = all_methods();
  return c;
}

std::vector<std::size_t> parse_keep_every(const std::string& text) {
  std::set<std::size_t> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const bool digits = !item.empty() && item.size() <= 9 && std::all_of(item.begin(), item.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
    if (!digits || std::stoul(item) < 2)
      throw config_error("invalid --keep-every value \"" + item + "\": expected integers of at least 2, e.g. 2,4,8,16 (k = 1 drops no frame)");
    if (!out.insert(std::stoul(item)).second) throw config_error("--keep-every lists " + item + " twice");
  }
  if (out.empty()) throw config_error("no --keep-every values given: expected e.g. 2,4,8,16");
  return {out.begin(), out.end()};
}

std::vector<Method> parse_methods(const std::string& text) {
  std::vector<Method> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto m = parse_method(item);
    if (!m) throw config_error("unknown method \"" + item + "\" in --methods: expected euler, slerp, squad or spline");
    if (std::find(out.begin(), out.end(), *m) != out.end()) throw config_error("--methods lists " + item + " twice");
    out.push_back(*m);
  }
  if (out.empty()) throw config_error("no --methods given: expected e.g. euler,slerp,squad,spline");
  return out;
}

void validate(const Config& c) {
  if (c.clips.empty()) throw config_error("no clips (--clips)");
  if (c.keep_every.empty()) throw config_error("no --keep-every values");
  if (c.methods.empty()) throw config_error("no --methods");
  if (c.out.empty()) throw config_error("no output folder (--out)");
  for (const std::size_t k : c.keep_every)
    if (k < 2) throw config_error("--keep-every " + std::to_string(k) + ": k must be at least 2 (k = 1 drops no frame)");
  std::set<std::string> stems;
  for (const auto& p : c.clips) {
    if (!std::filesystem::is_regular_file(p)) throw config_error("clip " + p.string() + " does not exist or is not a file");
    if (!stems.insert(p.stem().string()).second)
      throw config_error("two clips are named " + p.stem().string() + " (the outputs name clips by file stem)");
  }
}

RunSummary run(const Config& c) {
  validate(c);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string started = utc_now_iso8601();
  RunSummary summary;

  std::vector<std::pair<std::string, rot::Clip>> clips;
  for (const auto& p : c.clips) {
    rot::Clip clip = rot::read_bvh(p.string());
    if (clip.frame_count < 3)
      throw config_error("clip " + p.string() + " has " + std::to_string(clip.frame_count) + " frames: at least 3 are needed");
    clips.emplace_back(p.stem().string(), std::move(clip));
  }

  std::string csv = csv_line({"study", "clip", "joint", "k", "method", "metric", "value"});
  auto row = [&](const std::string& clip, const std::string& joint, std::size_t k, const std::string& method, const std::string& metric,
                 double v) { csv += csv_line({"resample", clip, joint, std::to_string(k), method, metric, num(v)}); };

  // Pooled values: (k, method) over everything, and per clip.
  std::map<std::pair<std::size_t, std::string>, std::vector<double>> errors_all, jumps_all;
  std::map<std::pair<std::size_t, std::string>, double> key_error_all;
  std::map<std::pair<std::size_t, std::string>, Where> max_at;
  std::map<std::tuple<std::string, std::size_t, std::string>, std::vector<double>> errors_clip, jumps_clip;

  for (const auto& [name, clip] : clips) {
    const rot::Skeleton& sk = clip.skeleton;
    const double to_deg_s = kDeg / clip.frame_time;
    for (const std::size_t k : c.keep_every) {
      const std::vector<std::size_t> keys = key_frames(clip.frame_count, k);
      std::vector<bool> is_key(clip.frame_count, false);
      for (const std::size_t f : keys) is_key[f] = true;
      for (const Method m : c.methods) {
        const std::string mn = method_name(m);
        for (const rot::Joint& j : sk.joints) {
          if (!rot::has_rotation(j)) continue;
          const JointCurve curve(clip, j, keys, m);
          std::vector<double> err, jump;
          double key_err = 0;
          Where worst{name, j.name, 0, -1};
          for (std::size_t f = 0; f < clip.frame_count; ++f) {
            const double d = rot::angular_distance(curve.at(static_cast<double>(f)), rot::local_rotation<double>(j, clip.frame(f))) * kDeg;
            if (is_key[f]) {
              key_err = std::max(key_err, d);
              continue;
            }
            err.push_back(d);
            if (d > worst.value) worst = {name, j.name, f, d};
          }
          for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
            const double f = static_cast<double>(keys[i]);
            const V a = one_sided_rate(curve, f, -1), b = one_sided_rate(curve, f, +1);
            jump.push_back(norm3({b.x - a.x, b.y - a.y, b.z - a.z}) * to_deg_s);
          }
          const Stats e = stats(err), jm = stats(jump);
          row(name, j.name, k, mn, "error_median_deg", e.median);
          row(name, j.name, k, mn, "error_p95_deg", e.p95);
          row(name, j.name, k, mn, "error_max_deg", e.max);
          row(name, j.name, k, mn, "error_argmax_frame", static_cast<double>(worst.frame));
          row(name, j.name, k, mn, "key_error_max_deg", key_err);
          row(name, j.name, k, mn, "angvel_jump_median_deg_s", jm.median);
          row(name, j.name, k, mn, "angvel_jump_p95_deg_s", jm.p95);
          row(name, j.name, k, mn, "angvel_jump_max_deg_s", jm.max);
          const auto key = std::make_pair(k, mn);
          auto& ea = errors_all[key];
          ea.insert(ea.end(), err.begin(), err.end());
          auto& ja = jumps_all[key];
          ja.insert(ja.end(), jump.begin(), jump.end());
          key_error_all[key] = std::max(key_error_all[key], key_err);
          if (worst.value > max_at[key].value) max_at[key] = worst;
          auto& ec = errors_clip[{name, k, mn}];
          ec.insert(ec.end(), err.begin(), err.end());
          auto& jc = jumps_clip[{name, k, mn}];
          jc.insert(jc.end(), jump.begin(), jump.end());
        }
      }
    }
  }

  // Pooled rows: per clip (joint "all") and over all clips (clip "all", joint "all").
  for (const auto& [name, clip] : clips)
    for (const std::size_t k : c.keep_every)
      for (const Method m : c.methods) {
        const std::string mn = method_name(m);
        const Stats e = stats(errors_clip[{name, k, mn}]), jm = stats(jumps_clip[{name, k, mn}]);
        row(name, "all", k, mn, "error_median_deg", e.median);
        row(name, "all", k, mn, "error_p95_deg", e.p95);
        row(name, "all", k, mn, "error_max_deg", e.max);
        row(name, "all", k, mn, "angvel_jump_median_deg_s", jm.median);
        row(name, "all", k, mn, "angvel_jump_p95_deg_s", jm.p95);
        row(name, "all", k, mn, "angvel_jump_max_deg_s", jm.max);
      }
  json per_k = json::array();
  json winners = json::object();
  for (const std::size_t k : c.keep_every) {
    json methods = json::object();
    Winner w{k, "", 0};
    for (const Method m : c.methods) {
      const std::string mn = method_name(m);
      const auto key = std::make_pair(k, mn);
      const Stats e = stats(errors_all[key]), jm = stats(jumps_all[key]);
      row("all", "all", k, mn, "error_median_deg", e.median);
      row("all", "all", k, mn, "error_p95_deg", e.p95);
      row("all", "all", k, mn, "error_max_deg", e.max);
      row("all", "all", k, mn, "key_error_max_deg", key_error_all[key]);
      row("all", "all", k, mn, "angvel_jump_median_deg_s", jm.median);
      row("all", "all", k, mn, "angvel_jump_p95_deg_s", jm.p95);
      row("all", "all", k, mn, "angvel_jump_max_deg_s", jm.max);
      const Where& mx = max_at[key];
      methods[mn] = {{"error_median_deg", e.median},
                     {"error_p95_deg", e.p95},
                     {"error_max_deg", e.max},
                     {"error_max_at", {{"clip", mx.clip}, {"joint", mx.joint}, {"frame", mx.frame}}},
                     {"key_error_max_deg", key_error_all[key]},
                     {"angvel_jump_median_deg_s", jm.median},
                     {"angvel_jump_p95_deg_s", jm.p95},
                     {"angvel_jump_max_deg_s", jm.max},
                     {"dropped_frame_samples", errors_all[key].size()},
                     {"key_samples", jumps_all[key].size()}};
      summary.pooled.push_back({k, mn, e.median, e.p95, e.max, jm.p95});
      // Strictly lower wins: a tie keeps the method listed first in --methods.
      if (w.method.empty() || e.p95 < w.p95_deg) w = {k, mn, e.p95};
    }
    per_k.push_back({{"k", k}, {"methods", methods}});
    summary.winners.push_back(w);
    json runner_up = nullptr;
    for (const auto& p : summary.pooled)
      if (p.k == k && p.method != w.method && (runner_up.is_null() || p.p95_deg < runner_up["error_p95_deg"].get<double>()))
        runner_up = {{"method", p.method}, {"error_p95_deg", p.p95_deg}};
    winners[std::to_string(k)] = {{"method", w.method}, {"error_p95_deg", w.p95_deg}, {"runner_up", runner_up}};
  }

  // The worst frame: for the method with the highest pooled p95 at the largest k, the (clip,
  // dropped frame) where some joint's world position is farthest from the true one, the
  // translations taken from the true frame so that the gap measures the rotations only.
  const std::size_t k_max = c.keep_every.back();
  std::string worst_method;
  double worst_p95 = -1;
  for (const auto& p : summary.pooled)
    if (p.k == k_max && p.p95_deg > worst_p95) worst_method = p.method, worst_p95 = p.p95_deg;
  struct PoseAt {
    std::size_t clip = 0, frame = 0;
    std::string joint;
    double gap = -1;
  } worst_pose;
  std::string pose_csv = csv_line({"study", "clip", "k", "frame", "pose", "joint", "parent", "x", "y", "z"});
  auto curves_for = [&](const rot::Clip& clip, const std::vector<std::size_t>& keys, Method m) {
    std::vector<std::optional<JointCurve>> cv(clip.skeleton.joints.size());
    for (std::size_t j = 0; j < cv.size(); ++j)
      if (rot::has_rotation(clip.skeleton.joints[j])) cv[j].emplace(clip, clip.skeleton.joints[j], keys, m);
    return cv;
  };
  auto pose_of = [&](const rot::Clip& clip, const std::vector<std::optional<JointCurve>>* cv, std::size_t f) {
    const rot::Skeleton& sk = clip.skeleton;
    std::vector<Q> local;
    std::vector<V> translation;
    for (std::size_t j = 0; j < sk.joints.size(); ++j) {
      local.push_back(cv && (*cv)[j] ? (*cv)[j]->at(static_cast<double>(f)) : rot::local_rotation<double>(sk.joints[j], clip.frame(f)));
      translation.push_back(rot::local_translation<double>(sk.joints[j], clip.frame(f)));
    }
    return rot::forward_kinematics<double>(sk, local, translation);
  };
  std::vector<std::vector<std::size_t>> keys_max;
  for (const auto& [name, clip] : clips) keys_max.push_back(key_frames(clip.frame_count, k_max));
  const Method wm = *parse_method(worst_method);
  for (std::size_t ci = 0; ci < clips.size(); ++ci) {
    const rot::Clip& clip = clips[ci].second;
    const auto cv = curves_for(clip, keys_max[ci], wm);
    std::vector<bool> is_key(clip.frame_count, false);
    for (const std::size_t f : keys_max[ci]) is_key[f] = true;
    for (std::size_t f = 0; f < clip.frame_count; ++f) {
      if (is_key[f]) continue;
      const auto truth = pose_of(clip, nullptr, f), rebuilt = pose_of(clip, &cv, f);
      for (std::size_t j = 0; j < clip.skeleton.joints.size(); ++j) {
        const V& a = truth.position[j];
        const V& b = rebuilt.position[j];
        const double g = std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
        if (g > worst_pose.gap) worst_pose = {ci, f, clip.skeleton.joints[j].name, g};
      }
    }
  }
  json pose_gaps = json::object();
  {
    const auto& [name, clip] = clips[worst_pose.clip];
    const rot::Skeleton& sk = clip.skeleton;
    const auto truth = pose_of(clip, nullptr, worst_pose.frame);
    auto write_pose = [&](const std::string& pose, const rot::Pose<double>& p) {
      const std::vector<V> pos = front_view(p.position, truth.orientation[0]);
      double gap = 0;
      for (std::size_t j = 0; j < sk.joints.size(); ++j) {
        const auto& jt = sk.joints[j];
        const std::string parent = jt.parent < 0 ? "" : sk.joints[static_cast<std::size_t>(jt.parent)].name;
        pose_csv += csv_line({"resample", name, std::to_string(k_max), std::to_string(worst_pose.frame), pose, jt.name, parent,
                              num(pos[j].x), num(pos[j].y), num(pos[j].z)});
        gap = std::max(gap, std::hypot(p.position[j].x - truth.position[j].x, p.position[j].y - truth.position[j].y,
                                       p.position[j].z - truth.position[j].z));
      }
      if (pose != "true") pose_gaps[pose] = gap;
    };
    write_pose("true", truth);
    for (const Method m : c.methods) {
      const auto cv = curves_for(clip, keys_max[worst_pose.clip], m);
      write_pose(method_name(m), pose_of(clip, &cv, worst_pose.frame));
    }
  }

  json j;
  j["study"] = "resample";
  const json build = build_info_json();
  for (const auto& [key, v] : build.items()) j[key] = v;
  json files = json::array();
  for (std::size_t i = 0; i < clips.size(); ++i)
    files.push_back({{"file", c.clips[i].string()}, {"clip", clips[i].first}, {"frames", clips[i].second.frame_count},
                     {"frame_time_s", clips[i].second.frame_time}, {"joints", clips[i].second.skeleton.joints.size()}});
  json methods = json::array();
  for (const Method m : c.methods) methods.push_back(method_name(m));
  j["configuration"] = {{"clips", files}, {"keep_every", c.keep_every}, {"methods", methods},
                        {"angular_velocity_step_frames", kStep}, {"seeds", "none (no randomness)"}};
  j["definitions"] = {
      {"keys", "frames 0, k, 2k, ... and the last frame of each clip are kept; every other frame is dropped and rebuilt"},
      {"methods", "between keys k_i < k_{i+1}, frame f at t = (f - k_i)/(k_{i+1} - k_i): euler = each rotation channel's angle "
                  "(degrees as read) linearly; slerp = slerp(q_i, q_{i+1}, t); squad = Shoemake's squad through all the keys at "
                  "u = i + t; spline = the C2 cubic rotation spline (angular-rate form, rot/spline.hpp) through the keys at their "
                  "frame numbers (studies/resample/reconstruct.hpp, shared with rotcheck resample)"},
      {"rotations", "local joint rotations (relative to the parent), BVH channels as intrinsic rotations in the listed order"},
      {"error_deg", "geodesic angle between the rebuilt and the true local rotation of a joint at a dropped frame"},
      {"key_error_max_deg", "the largest geodesic angle between the curve evaluated at a key frame and the key (0 up to rounding: "
                            "the curves pass through their keys)"},
      {"quantiles", "median and p95 by linear interpolation between order statistics (Hyndman-Fan type 7); per (clip, joint, "
                    "k, method) over the joint's dropped frames; joint 'all': pooled over the clip's joints; clip 'all': pooled "
                    "over every clip and joint"},
      {"angvel_jump_deg_s", "at each interior key frame f: |w+ - w-|, where w- and w+ are the rebuilt curve's body-frame angular "
                            "velocity just before and just after f, each from second-order one-sided differences of "
                            "r(s) = log(q(f)^-1 q(f+s)) with step h = angular_velocity_step_frames (w = +-(4 r(+-h) - r(+-2h))/(2h)), "
                            "in degrees per second (frame time of the clip); 0 for a C1 curve up to the differences' error"},
      {"pose", "resample_pose.csv: world joint positions at the worst frame (worst_frame below), for the true frame and each "
               "method, translations from the true frame; front view: x and z relative to the root, turned about the vertical so "
               "that the true root's heading (its local +z in the ground plane) is +z; the x-y plane is the view from the front"}};
  j["winner_rule"] = "per k, the method with the lowest p95 of error_deg pooled over every dropped frame of every joint of every "
                     "clip (clip all, joint all); a tie keeps the method listed first";
  j["winners"] = winners;
  j["summary"] = per_k;
  j["worst_frame"] = {{"rule", "the method with the highest pooled p95 at the largest k; among its dropped frames of all clips, the one "
                               "where a joint's world position (translations from the true frame) is farthest from the true one"},
                      {"k", k_max},
                      {"method", worst_method},
                      {"clip", clips[worst_pose.clip].first},
                      {"frame", worst_pose.frame},
                      {"joint", worst_pose.joint},
                      {"position_gap", worst_pose.gap},
                      {"position_gap_by_method", pose_gaps},
                      {"units", "CMU length units (1 unit = 0.056444 m)"}};
  j["acknowledgment"] = "The data used in this project was obtained from mocap.cs.cmu.edu. The database was created with "
                        "funding from NSF EIA-0196217.";
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j["run"] = {{"started_utc", started}, {"seconds", summary.seconds}};

  write_file_atomically(c.out / "resample.csv", csv);
  write_file_atomically(c.out / "resample_pose.csv", pose_csv);
  write_file_atomically(c.out / "resample.json", j.dump(2) + "\n");
  return summary;
}

}  // namespace rot::studies::resample

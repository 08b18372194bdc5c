// Rebuilding dropped frames (study resample: resample.json, resample_pose.csv): issue 20.
// Everything shown is read from the study's sidecar (its per (k, method) summary, winners and
// worst frame) and its pose file; nothing is recomputed.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "../figure.hpp"
#include "common.hpp"

namespace rot::reports::detail {

namespace {
double num_at(const Json& o, const char* k) { return o.contains(k) && o[k].is_number() ? o[k].get<double>() : std::nan(""); }
}  // namespace

Section resample_section(const Dataset& d) {
  if (!d.sidecars.count("resample")) return {};  // optional study: no section when it did not run
  Section s{"resample", "Rebuilding dropped motion-capture frames: Euler lerp, SLERP, squad and the C² spline (issue 20)", {}};
  const Json& side = d.sidecars.at("resample");
  const Json* summary = json_path(side, "summary");
  const Json* methods = json_path(side, "configuration.methods");
  if (!summary || !summary->is_array() || summary->empty() || !methods || !methods->is_array()) {
    s.paragraph("resample.json has no summary or no configuration.methods: rerun rotcheck study resample --out DIR.");
    return s;
  }
  std::string clips;
  if (const Json* c = json_path(side, "configuration.clips"); c && c->is_array())
    for (const auto& f : *c)
      if (f.is_object())
        clips += fmt::format("{}{} ({} frames)", clips.empty() ? "" : ", ", f.value("clip", std::string("?")),
                             f.contains("frames") ? f["frames"].dump() : "?");
  s.paragraph("Every k-th frame of each clip is kept (and the last one); the frames between are rebuilt per joint from the keys "
              "alone, by Euler-angle lerp, SLERP between neighbouring keys, Shoemake's squad, or the C² rotation spline, and "
              "compared with the true frames: the geodesic angle between the rebuilt and the true local rotation of each joint "
              "at each dropped frame, pooled over every joint and clip. The angular-velocity jump at a key is |ω₊ − ω₋| of the "
              "rebuilt curve just after and just before it (one-sided differences; definitions in resample.json). Clips: " +
              (clips.empty() ? std::string("—") : clips) + ". Winner rule: " + side.value("winner_rule", std::string("?")) + ". " +
              side.value("acknowledgment", std::string()));

  // Error vs k per method: p95 and median, and the velocity jump at keys.
  std::vector<std::string> names;
  for (const auto& m : *methods)
    if (m.is_string()) names.push_back(m.get<std::string>());
  std::string xtics = "set xtics (";
  for (std::size_t i = 0; i < summary->size(); ++i) xtics += fmt::format("{}\"{}\" {}", i ? ", " : "", (*summary)[i].value("k", 0), (*summary)[i].value("k", 0));
  xtics += ")\n";
  Figure f{"resample-error-vs-k", "Angular error of the rebuilt frames and velocity jump at the keys, against the key spacing k",
           "Pooled over every dropped frame of every joint of every clip (resample.json's summary). Left: p95; middle: median; "
           "right: the p95 of the angular-velocity jump at the interior keys (the spline's and, at most keys, squad's are the "
           "floor of the one-sided differences: they are C¹).", {}, 3, 1200, 420};
  f.shared_key = true;
  const std::pair<const char*, const char*> panels[] = {{"error_p95_deg", "p95 error (degrees)"},
                                                        {"error_median_deg", "median error (degrees)"},
                                                        {"angvel_jump_p95_deg_s", "p95 velocity jump at keys (deg/s)"}};
  for (const auto& [metric, label] : panels) {
    Panel p{label, "k (every k-th frame kept)", label, true, true, {}, {}, xtics};
    for (std::size_t mi = 0; mi < names.size(); ++mi) {
      Series ser{names[mi], {}, {}, {}, {}, "linespoints", static_cast<int>(mi), 1};
      for (const auto& e : *summary) {
        const Json* v = json_path(e, "methods." + names[mi]);
        if (!v) continue;
        ser.x.push_back(e.value("k", std::nan("")));
        ser.y.push_back(num_at(*v, metric));
      }
      p.series.push_back(std::move(ser));
    }
    f.panels.push_back(std::move(p));
  }
  s.figure(std::move(f));

  Table t{"resample-summary", "Rebuilt frames: pooled error and velocity jump per k and method (resample.json)",
          "Error: geodesic angle to the true local rotation at the dropped frames, degrees (median, p95, max; the max is "
          "where the data's thumbs flip by ~180° between two frames, the same for every method). Jump: |ω₊ − ω₋| at the "
          "interior keys, deg/s. Marked: the winner of its k by the sidecar's rule.",
          {"k", "method", "median", "p95", "max", "max at", "jump p95", "jump max"}, {}};
  for (const auto& e : *summary) {
    const std::string k = e.contains("k") ? e["k"].dump() : "?";
    const Json* w = json_path(side, "winners." + k + ".method");
    const std::string winner = w && w->is_string() ? w->get<std::string>() : "";
    for (const auto& name : names) {
      const Json* v = json_path(e, "methods." + name);
      if (!v) continue;
      const Json at = v->value("error_max_at", Json::object());
      t.rows.push_back({{k, "num"}, {name == winner ? name + " (lowest p95)" : name, name == winner ? "good" : ""},
                        {g3(num_at(*v, "error_median_deg")) + "°", "num"}, {g3(num_at(*v, "error_p95_deg")) + "°", "num"},
                        {deg(num_at(*v, "error_max_deg")), "num"},
                        {fmt::format("{} {} frame {}", at.value("clip", std::string("?")), at.value("joint", std::string("?")), at.value("frame", -1))},
                        {g3(num_at(*v, "angvel_jump_p95_deg_s")), "num"}, {g3(num_at(*v, "angvel_jump_max_deg_s")), "num"}});
    }
  }
  t.in_summary = true;
  s.table(std::move(t));

  // The skeleton at the worst frame: the true pose, the worst method's, and the winner's at that k.
  const Json wf = side.value("worst_frame", Json::object());
  if (d.resample_poses.empty() || !wf.is_object()) {
    s.paragraph("No skeleton view: resample_pose.csv is missing or empty (see the problems at the top).");
    return s;
  }
  const std::string worst = wf.value("method", std::string("?")), joint = wf.value("joint", std::string("?"));
  const std::string k_text = wf.contains("k") ? wf["k"].dump() : "?";
  const Json* wk = json_path(side, "winners." + k_text + ".method");
  const std::string best = wk && wk->is_string() ? wk->get<std::string>() : "";
  std::vector<std::pair<std::string, std::string>> shown = {{"true", "the true frame"}, {worst, worst + " (largest p95 at this k)"}};
  if (!best.empty() && best != worst) shown.push_back({best, best + " (lowest p95 at this k)"});
  const double inf = std::numeric_limits<double>::infinity();
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
  for (const auto& r : d.resample_poses) x0 = std::min(x0, r.x), x1 = std::max(x1, r.x), y0 = std::min(y0, r.y), y1 = std::max(y1, r.y);
  const double pad = 1.5;
  Figure sk{"resample-skeleton",
            fmt::format("The skeleton at the worst frame: {} frame {} at k = {}, seen from the front", wf.value("clip", std::string("?")),
                        wf.value("frame", -1), k_text),
            "", {}, static_cast<int>(shown.size()), 1100, 560};
  sk.shared_key = true;
  for (const auto& [pose, label] : shown) {
    Panel p{label, "x (CMU units)", "height y (CMU units)", false, false, {}, {},
            fmt::format("set size ratio -1\nset xrange [{:.4g}:{:.4g}]\nset yrange [{:.4g}:{:.4g}]\n", x0 - pad, x1 + pad,
                        std::min(y0, 0.0) - pad, y1 + pad)};
    std::vector<StickJoint> stick;
    for (const auto& r : d.resample_poses)
      if (r.pose == pose) stick.push_back({r.joint, r.parent, r.x, r.y});
    add_stick_figure(p, stick, joint, joint + " (farthest from its true position)");
    sk.panels.push_back(std::move(p));
  }
  const Json gaps = wf.value("position_gap_by_method", Json::object());
  sk.caption = fmt::format(
      "What to look at: the {} pose against the true one at the frame where {}'s {} is farthest from its true position "
      "({} CMU units, × 0.056444 m; the {} pose there: {} units). The frames between keys are rebuilt from the keys alone; "
      "translations are the true ones, so the difference is the rotations'. Front view: x and z relative to the root, turned "
      "about the vertical so that the true root faces the viewer. Positions from forward kinematics in resample_pose.csv.",
      worst, worst, joint, g3(wf.value("position_gap", std::nan(""))), best.empty() ? "?" : best,
      g3(best.empty() ? std::nan("") : num_at(gaps, best.c_str())));
  s.figure(std::move(sk));
  return s;
}

}  // namespace rot::reports::detail

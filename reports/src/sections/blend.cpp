// Character animation (study blend: blend.json, blend_summary.csv, blend_artefact_pose.csv): C22.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "../figure.hpp"
#include "common.hpp"

namespace rot::reports::detail {

// ---- character animation (issue 9, C22): the blend study ---------------------------------
// The side of a joint for the stick figure's colours, from the CMU names (LeftHip, LThumb,
// lhand ...; RightElbow, RThumb, rhand ...): 0 centre, 1 left, 2 right.
int body_side(const std::string& joint) {
  auto starts = [&](const char* p) { return joint.rfind(p, 0) == 0; };
  const bool cap2 = joint.size() > 1 && std::isupper(static_cast<unsigned char>(joint[1]));
  if (starts("Left") || starts("lhand") || (joint[0] == 'L' && cap2)) return 1;
  if (starts("Right") || starts("rhand") || (joint[0] == 'R' && cap2)) return 2;
  return 0;
}

std::string deg(double v) { return std::isfinite(v) ? fmt::format("{:.1f}°", v) : g3(v); }

void add_stick_figure(Panel& p, const std::vector<StickJoint>& pose, const std::string& mark_joint, const std::string& mark_label) {
  std::map<std::string, const StickJoint*> by_joint;
  for (const StickJoint& r : pose) by_joint[r.joint] = &r;
  Series side_series[3] = {{"spine and head", {}, {}, {}, {}, "lines", 6, 1},
                           {"left limbs", {}, {}, {}, {}, "lines", 0, 1},
                           {"right limbs (the lecture's arm)", {}, {}, {}, {}, "lines", 1, 1}};
  for (const StickJoint& r : pose) {
    if (r.parent.empty() || !by_joint.count(r.parent)) continue;
    const StickJoint* q = by_joint.at(r.parent);
    Series& ser = side_series[body_side(r.joint)];
    for (const auto& [x, y] : {std::pair{q->x, q->y}, std::pair{r.x, r.y}, std::pair{std::nan(""), std::nan("")}}) {
      ser.x.push_back(x);
      ser.y.push_back(y);
    }
  }
  for (auto& ser : side_series)
    if (!ser.x.empty()) p.series.push_back(std::move(ser));
  if (by_joint.count(mark_joint)) {
    Series mark{mark_label, {by_joint.at(mark_joint)->x}, {by_joint.at(mark_joint)->y}, {}, {}, "points pt 7 ps 1.6", 7, 1};
    p.series.push_back(std::move(mark));
  }
  p.guides = {{"0", "ground (y = 0)"}};
}

Section blend_section(const Dataset& d) {
  Section s{"blend", "Character animation: blending two motion-capture clips, Euler angles vs SLERP (C22)", {}};
  const Json* side = d.sidecars.count("blend") ? &d.sidecars.at("blend") : nullptr;
  if (!side && d.blend_summary.empty()) {
    s.paragraph("The blend study did not run (blend.json, blend_summary.csv and blend_artefact_pose.csv are "
                     "missing): run rotcheck study blend --out DIR.");
    return s;
  }
  if (side) {
    std::string clips;
    if (const Json* c = json_path(*side, "configuration.clips"); c && c->is_array())
      for (const auto& f : *c)
        if (f.is_object())
          clips += fmt::format("{}{} ({} frames, {} joints)", clips.empty() ? "" : ", ",
                               std::filesystem::path(f.value("file", std::string("?"))).stem().string(),
                               f.contains("frames") ? f["frames"].dump() : "?", f.contains("joints") ? f["joints"].dump() : "?");
    s.paragraph("Two clips of one character blended frame by frame (time-aligned by normalized time) by "
                     "interpolating each joint's Euler angles as the file stores them, and by SLERP on the shortest path. "
                     "Deviation: the geodesic angle between the Euler blend and the SLERP blend of a joint; path excess: "
                     "d(q_a, e) + d(e, q_b) − d(q_a, q_b), how far the Euler blend leaves the shortest path between the two "
                     "source orientations (0 on it). Clips: " + (clips.empty() ? std::string("—") : clips) + ". " +
                     (side->contains("acknowledgment") ? show(&(*side)["acknowledgment"]) : std::string()));
  }
  // The verdict, as the ledger has it (claims.json), with the study's numbers.
  if (d.claims)
    for (const auto& c : *d.claims)
      if (c.is_object() && c.value("claim", std::string()) == "C22")
        s.paragraph("C22 in the ledger (claims.json): " + verdict_label(c.value("verdict", std::string("?"))) +
                             (c.contains("qualification") && c["qualification"].is_string() ? " — " + c["qualification"].get<std::string>() : ""));

  // Largest artefact per pair and weight (blend.json).
  if (side && side->contains("artefact_poses") && (*side)["artefact_poses"].is_array()) {
    std::map<std::pair<std::string, double>, const Json*> all_joints;
    if (side->contains("results") && (*side)["results"].is_array())
      for (const auto& r : (*side)["results"])
        if (r.is_object() && r.contains("worst_deviation") && r["worst_deviation"].is_array() && !r["worst_deviation"].empty())
          all_joints[{r.value("pair", std::string()), r.value("weight", -1.0)}] = &r["worst_deviation"][0];
    Table t{"blend-worst", "Largest Euler-blend artefact per pair and weight (blend.json)",
            "“smooth sources”: among joints whose two sources never turn by more than 90° in one frame (the uncaptured "
            "thumbs jump by ~179° between frames: a glitch of the data that every method inherits). Position gap: the "
            "largest distance between a joint in the Euler and in the SLERP blend at that frame, CMU units (× 0.056444 m).",
            {"pair", "weight", "joint (smooth sources)", "frame", "deviation from SLERP", "path excess", "position gap at the frame",
             "worst of all joints"}, {}};
    for (const auto& a : (*side)["artefact_poses"]) {
      if (!a.is_object()) continue;
      const std::string pair = a.value("pair", std::string("?"));
      const double w = a.value("weight", std::nan(""));
      std::string worst = "—";
      if (const auto it = all_joints.find({pair, w}); it != all_joints.end())
        worst = fmt::format("{}, frame {}: {}", it->second->value("joint", std::string("?")), it->second->value("frame", -1),
                            deg(it->second->value("deviation_deg", std::nan(""))));
      t.rows.push_back({{pair, "rowhead"}, {g3(w), "num"}, {a.value("joint", std::string("?"))},
                        {std::to_string(a.value("frame", -1)), "num"}, {deg(a.value("deviation_deg", std::nan(""))), "num"},
                        {deg(a.value("path_excess_deg", std::nan(""))), "num"},
                        {f2(a.value("position_gap_max_at_frame", std::nan(""))), "num"}, {worst}});
    }
    t.in_summary = true;
    s.table(std::move(t));
  }

  // The skeleton at the artefact frame: one figure per pair, at weight 0.5 when the study ran it.
  std::map<std::pair<std::string, double>, std::vector<const BlendPoseRow*>> sets;
  for (const auto& r : d.blend_poses) sets[{r.pair, r.weight}].push_back(&r);
  std::set<double> weights;
  for (const auto& [k, v] : sets) weights.insert(k.second);
  const double shown_w = weights.count(0.5) || weights.empty() ? 0.5 : *weights.begin();
  std::vector<std::string> pairs;
  for (const auto& [k, v] : sets)
    if (k.second == shown_w) pairs.push_back(k.first);
  std::map<std::string, std::string> summary_of;  // "pair|joint|metric" at the shown weight
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> S;  // pair -> joint -> "method/metric" -> v
  for (const auto& r : d.blend_summary)
    if (r.weight == shown_w) S[r.pair][r.joint][r.method + "/" + r.metric] = r.value;
  for (const auto& pair : pairs) {
    const auto& rows = sets.at({pair, shown_w});
    const std::string art_joint = rows.front()->artefact_joint;
    const double frame = rows.front()->frame;
    double art_deg = std::nan("");
    if (S.count(pair) && S[pair].count(art_joint) && S[pair][art_joint].count("euler/deviation_max_deg"))
      art_deg = S[pair][art_joint]["euler/deviation_max_deg"];
    // One view for all four panels: the same ranges, equal aspect (formatting, not data).
    const double inf = std::numeric_limits<double>::infinity();
    double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
    for (const BlendPoseRow* r : rows) {
      x0 = std::min(x0, r->x), x1 = std::max(x1, r->x), y0 = std::min(y0, r->y), y1 = std::max(y1, r->y);
    }
    std::string clip_a = pair.substr(0, pair.find('+')), clip_b = pair.substr(pair.find('+') + 1);
    Figure f{"blend-skeleton-" + pair, "", "", {}, 4, 1200, 560};
    for (char& c : f.id) if (c == '+' || c == '.' || c == ' ') c = '_';
    f.title = fmt::format("The skeleton at output frame {} of {} (weight {}), seen from the front: the largest Euler artefact, "
                          "{} {} from SLERP", count(frame), pair, g3(shown_w), art_joint, deg(art_deg));
    const std::pair<const char*, std::string> poses[] = {{"euler", "Euler-angle blend"},
                                                         {"slerp", "SLERP blend"},
                                                         {"source-a", "source a: " + clip_a},
                                                         {"source-b", "source b: " + clip_b}};
    const double pad = 1.5;
    for (const auto& [pose, label] : poses) {
      // One legend for the four panels in a row under them, as coloured labels drawn by the
      // first panel (gnuplot fits a key into one panel's width, which stacks it); the same
      // bottom margin everywhere keeps the four plot areas the same size.
      std::string key = "unset key\n";
      if (f.panels.empty()) {
        const std::pair<std::string, const char*> entries[] = {
            {"━━ spine and head", "#000000"},
            {"━━ left limbs", "#0072B2"},
            {"━━ right limbs (the lecture's arm)", "#D55E00"},
            {"● " + art_joint + " (largest artefact)", "#882255"},
            {"- - - ground (y = 0)", "#555555"}};
        const double at[] = {0.11, 0.27, 0.48, 0.71, 0.89};
        for (std::size_t k = 0; k < std::size(entries); ++k)
          key += fmt::format("set label {} \"{}\" at screen {},0.04 center tc rgb \"{}\" noenhanced\n", 100 + k,
                             entries[k].first, at[k], entries[k].second);
      }
      Panel p{label, "x (CMU units)", "height y (CMU units)", false, false, {}, {},
              fmt::format("set size ratio -1\nset xrange [{:.4g}:{:.4g}]\nset yrange [{:.4g}:{:.4g}]\n{}"
                          "set bmargin 5\nset title offset 0,-0.3\n",
                          x0 - pad, x1 + pad, std::min(y0, 0.0) - pad, y1 + pad, key)};
      std::vector<StickJoint> stick;
      for (const BlendPoseRow* r : rows)
        if (r->pose == pose) stick.push_back({r->joint, r->parent, r->x, r->y});
      add_stick_figure(p, stick, art_joint, art_joint + " (largest artefact)");
      f.panels.push_back(std::move(p));
    }
    f.caption = fmt::format(
        "What to look at: the Euler blend (first panel) against the SLERP blend (second) of the same two source poses "
        "(third, fourth) at the same instant. The four poses share one view: x and z relative to each pose's root, turned "
        "about the vertical so that the SLERP root faces the viewer; the character's left is on the right of each panel. "
        "Where the Euler blend's {} is {} off, the whole body above it turns with it. Positions from forward kinematics "
        "in the study's file blend_artefact_pose.csv (pair {}, weight {}).",
        art_joint, deg(art_deg), pair, g3(shown_w));
    const std::string table_id = "blend-joints-" + f.id.substr(std::string("blend-skeleton-").size());
    s.figure(std::move(f));

    // Per-joint excess: the worst joints of this pair, at the shown weight.
    if (S.count(pair)) {
      std::vector<std::pair<double, std::string>> ranked;
      for (const auto& [joint, m] : S.at(pair))
        if (m.count("euler/deviation_rank")) ranked.push_back({m.at("euler/deviation_rank"), joint});
      std::sort(ranked.begin(), ranked.end());
      Table t{table_id, fmt::format("Per-joint Euler artefact — {}, weight {} (blend_summary.csv), worst 12 joints", pair, g3(shown_w)),
              "deviation: the Euler blend's geodesic distance from SLERP, maximum over the frames and the frame where it "
              "occurs; path excess: the maximum of d(q_a, e) + d(e, q_b) − d(q_a, q_b) over the frames and its frame; "
              "NLERP: its largest deviation from SLERP; smooth: whether both sources turn the joint by less than 90° per "
              "frame.",
              {"rank", "joint", "max deviation", "at frame", "max path excess", "at frame", "mean deviation", "frames > 1°",
               "NLERP max dev.", "smooth sources"}, {}};
      for (std::size_t i = 0; i < ranked.size() && i < 12; ++i) {
        const auto& m = S.at(pair).at(ranked[i].second);
        auto get = [&](const char* k) { return m.count(k) ? m.at(k) : std::nan(""); };
        const double smooth = get("source/smooth_sources");
        t.rows.push_back({{count(ranked[i].first), "num"}, {ranked[i].second, "rowhead"}, {deg(get("euler/deviation_max_deg")), "num"},
                          {count(get("euler/deviation_argmax_frame")), "num"}, {deg(get("euler/path_excess_max_deg")), "num"},
                          {count(get("euler/path_excess_argmax_frame")), "num"}, {deg(get("euler/deviation_mean_deg")), "num"},
                          {count(get("euler/deviation_frames_over_1deg")), "num"},
                          {g3(get("nlerp/deviation_max_deg")) + "°", "num"},
                          std::isnan(smooth) ? Cell{"—"} : smooth != 0 ? Cell{"yes"} : Cell{"no: glitch in a source", "over"}});
      }
      if (!t.rows.empty()) s.table(std::move(t));
    }
  }
  if (pairs.empty() && !d.blend_summary.empty())
    s.paragraph("No skeleton figure: blend_artefact_pose.csv is missing or empty (see the problems at the top).");
  return s;
}

}  // namespace rot::reports::detail

// Generated README text (readme.hpp): blocks and inline values recomputed from a study folder.
// Like the rest of the report it selects and formats what the studies wrote; the only
// arithmetic is taking a maximum over rows and converting units the study states.
#include "rot_reports/readme.hpp"

#include "bench_ratios.hpp"
#include "reynolds_summary.hpp"
#include "sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <tuple>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rot::reports {
namespace {

using Json = nlohmann::json;

std::string g3(double x) { return fmt::format("{:.3g}", x); }

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// ---- accuracy ----------------------------------------------------------------------------
struct Worst {
  double max_u = -1;
  std::string regime;
  long long nan = 0;
  bool present = false;
};

// Per (scalar, operation, algorithm): the largest max_u over the regimes (the aggregate "all"
// excluded), its regime and the NaN count over the regimes.
std::map<std::tuple<std::string, std::string, std::string>, Worst> worst_by_key(const Dataset& d) {
  std::map<std::tuple<std::string, std::string, std::string>, Worst> w;
  for (const auto& r : d.accuracy) {
    if (r.regime == "all") continue;
    auto& x = w[{r.scalar, r.operation, r.algorithm}];
    if (r.metric == "max_u" && (!x.present || r.value > x.max_u)) x.max_u = r.value, x.regime = r.regime, x.present = true;
    if (r.metric == "nan_count") x.nan += static_cast<long long>(r.value);
  }
  return w;
}

// Operations and their algorithms in the order of accuracy.csv.
std::vector<std::pair<std::string, std::vector<std::string>>> ops_in_order(const Dataset& d) {
  std::vector<std::pair<std::string, std::vector<std::string>>> ops;
  for (const auto& r : d.accuracy) {
    auto it = std::find_if(ops.begin(), ops.end(), [&](const auto& p) { return p.first == r.operation; });
    if (it == ops.end()) {
      ops.push_back({r.operation, {}});
      it = ops.end() - 1;
    }
    if (std::find(it->second.begin(), it->second.end(), r.algorithm) == it->second.end()) it->second.push_back(r.algorithm);
  }
  return ops;
}

const Json* goal_of(const Dataset& d, const std::string& op, const std::string& alg) {
  if (!d.sidecars.count("accuracy")) return nullptr;
  const Json* per = json_path(d.sidecars.at("accuracy"), "goal.per_operation");
  if (!per || !per->is_array()) return nullptr;
  for (const auto& g : *per)
    if (g.value("operation", std::string()) == op && g.value("algorithm", std::string()) == alg) return &g;
  return nullptr;
}

// The goal of studies/accuracy (issue 19), recomputed from a per_operation entry's numbers
// rather than read from its "met", so that a run recorded under an earlier rule (issue 5's
// 4u) is shown under the current one: the worst max over the regimes within 2u of the
// correctly rounded floor's worst, no NaN, nothing thrown.
bool goal_met(const Json& g) {
  if (!g.contains("worst_max_u") || !g.contains("correctly_rounded_max_u") || !g["worst_max_u"].is_number()) return false;
  return g["worst_max_u"].get<double>() <= g["correctly_rounded_max_u"].get<double>() + 2.0 && g.value("nan_count", 0) == 0 &&
         g.value("throw_count", 0) == 0;
}

// An entry for a formula as written (src/lecture, outside the library: the lecture's formulas,
// the peers' plain rotation; its "as_written" says why) is listed with its own verdict but not
// counted in the goal.
bool held_to_goal(const Json& g) { return !g.contains("as_written"); }

// The goal's entries in one pass: how many are listed, how many are held to it, and how many
// of those are met (the recomputed rule above).
struct GoalCounts {
  std::size_t listed = 0, held = 0, met = 0;
};

GoalCounts goal_counts(const Json& a) {
  GoalCounts c;
  const Json* per = json_path(a, "goal.per_operation");
  if (!per || !per->is_array()) return c;
  for (const auto& g : *per) {
    ++c.listed;
    if (!held_to_goal(g)) continue;
    ++c.held;
    c.met += goal_met(g) ? 1 : 0;
  }
  return c;
}

const char* const kScalars[] = {"float", "double", "long-double"};
const char* const kEulerFamilies[] = {"quaternion_to_euler", "matrix_to_euler", "euler_to_quaternion", "euler_to_matrix"};

std::string cell(const std::map<std::tuple<std::string, std::string, std::string>, Worst>& w, const std::string& s, const std::string& op,
                 const std::string& alg) {
  const auto it = w.find({s, op, alg});
  if (it == w.end() || !it->second.present) return "–";
  std::string c = g3(it->second.max_u);
  if (s == "double") c += " (" + it->second.regime + ")";
  if (it->second.nan) c += fmt::format(", NaN {}", it->second.nan);
  return c;
}

std::string accuracy_summary(const Dataset& d) {
  if (!d.sidecars.count("accuracy")) throw std::runtime_error("accuracy.json is missing");
  const Json& a = d.sidecars.at("accuracy");
  const Json* build = json_path(a, "build");
  const Json* cfg = json_path(a, "configuration");
  std::string when = a.value("start_time", std::string("?"));
  const std::string git = build && build->is_object() ? build->value("git_revision", std::string("?")) : "?";
  const std::string compiler = build && build->is_object() ? build->value("compiler", std::string("?")) : "?";
  const std::string flags = build && build->is_object() ? build->value("flags", std::string("?")) : "?";
  const Json* cpu = json_path(a, "build.machine.cpu");
  const Json* cpus = json_path(a, "build.machine.logical_cpus");
  const GoalCounts goal = goal_counts(a);
  // The library's algorithms: the goal's entries held to it (not the formulas as written, nor
  // the peers_ comparisons, whose "rot" may be a lecture form), in every scalar.
  std::set<std::pair<std::string, std::string>> library;
  if (const Json* per = json_path(a, "goal.per_operation"); per && per->is_array())
    for (const auto& g : *per)
      if (held_to_goal(g)) library.insert({g.value("operation", std::string()), g.value("algorithm", std::string())});
  long long nan_lib = 0;
  for (const auto& r : d.accuracy)
    if (r.metric == "nan_count" && r.regime != "all" && library.count({r.operation, r.algorithm})) nan_lib += static_cast<long long>(r.value);
  return fmt::format(
      "Run of {} (git {}, {}, {}{}): preset {}, {} operations × {} scalars × {} inputs per operation and scalar; {:.0f} s wall. "
      "The goal (double: the worst max over regimes within 2u of the correctly rounded floor's, no NaN) is met by **{} of {}** library algorithms{}; the library's algorithms returned "
      "{} NaN over all regimes and scalars.",
      when, git, compiler, flags,
      cpu && cpu->is_string() ? fmt::format(", {} × {}", cpus && cpus->is_number() ? cpus->dump() : "?", cpu->get<std::string>()) : "",
      cfg && cfg->is_object() ? cfg->value("preset", std::string("?")) : "?", a.value("operations", 0),
      cfg && cfg->is_object() && cfg->contains("scalars") ? (*cfg)["scalars"].size() : 0, a.value("inputs_per_operation_per_scalar", 0),
      a.value("run_time_seconds", 0.0), goal.met, goal.held,
      goal.held < goal.listed ? fmt::format(" ({} formulas as written, outside the library, are listed, not held to it)", goal.listed - goal.held) : "",
      nan_lib);
}

std::string accuracy_table(const Dataset& d) {
  const auto w = worst_by_key(d);
  std::string out =
      "| operation | algorithm | float max u | double max u (worst regime) | long double max u | double floor | within floor + 2u |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& [op, algs] : ops_in_order(d)) {
    if (op.rfind("peers_", 0) == 0) continue;
    if (std::any_of(std::begin(kEulerFamilies), std::end(kEulerFamilies), [&](const char* f) { return op.rfind(std::string(f) + "_", 0) == 0; })) continue;
    for (const auto& alg : algs) {
      if (alg == "correctly-rounded") continue;
      const Json* g = goal_of(d, op, alg);
      std::string floor = "–";
      if (g && g->contains("correctly_rounded_max_u")) floor = g3((*g)["correctly_rounded_max_u"].get<double>());
      else if (const auto it = w.find({"double", op, "correctly-rounded"}); it != w.end() && it->second.present) floor = g3(it->second.max_u);
      std::string met = g ? (goal_met(*g) ? "yes" : "no") : "";
      if (g && !held_to_goal(*g)) met += " (as written, not in rot)";
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", op, alg, cell(w, "float", op, alg), cell(w, "double", op, alg),
                         cell(w, "long-double", op, alg), floor, met);
    }
  }
  return out;
}

std::string accuracy_euler_table(const Dataset& d) {
  const auto w = worst_by_key(d);
  std::string out =
      "| operation (intrinsic sequences) | float max u | double max u | long double max u | double floor | within floor + 2u in double |\n"
      "|---|---|---|---|---|---|\n";
  for (const char* fam : kEulerFamilies) {
    std::map<std::string, double> worst;
    double floor = 0;
    std::vector<std::string> met, all;
    for (const auto& [op, algs] : ops_in_order(d)) {
      if (op.rfind(std::string(fam) + "_", 0) != 0) continue;
      const std::string seq = op.substr(std::string(fam).size() + 1);
      all.push_back(seq);
      for (const char* s : kScalars)
        if (const auto it = w.find({s, op, "rot"}); it != w.end() && it->second.present) worst[s] = std::max(worst[s], it->second.max_u);
      if (const Json* g = goal_of(d, op, "rot")) {
        floor = std::max(floor, g->value("correctly_rounded_max_u", 0.0));
        if (goal_met(*g)) met.push_back(seq);
      }
    }
    if (all.empty()) continue;
    std::string list;
    for (const auto& m : met) list += (list.empty() ? "" : ", ") + m;
    const auto show = [&](const char* s) { return worst.count(s) ? g3(worst[s]) : std::string("–"); };
    out += fmt::format("| {} | {} | {} | {} | {} | {}/{} ({}) |\n", fam, show("float"), show("double"), show("long-double"), g3(floor), met.size(), all.size(),
                       list.empty() ? "none" : list);
  }
  return out;
}

std::string accuracy_peers_table(const Dataset& d) {
  const auto w = worst_by_key(d);
  // The floor of a peers_ op: its own correctly-rounded rows, else those of the library op
  // whose inputs it shares (studies/accuracy/ops_peers.cpp).
  static const std::map<std::string, std::string> shares = {
      {"peers_compose_quaternion", "compose_quaternion"}, {"peers_compose_matrix", "compose_matrix"},
      {"peers_quaternion_to_matrix", "quaternion_to_matrix"}, {"peers_matrix_to_quaternion", "matrix_to_quaternion"},
      {"peers_slerp", "slerp"}, {"peers_rotate_axis_angle", "rotate_rodrigues"}, {"peers_rotate_fast", "rotate_fast"},
      {"peers_quaternion_to_euler_ZYX", "quaternion_to_euler_ZYX"}, {"peers_matrix_to_euler_XYZ", "matrix_to_euler_XYZ"}};
  std::string out =
      "| operation | float: rot / Eigen / glm | double: rot / Eigen / glm (worst regime) | long double: rot / Eigen / glm | double floor |\n"
      "|---|---|---|---|---|\n";
  for (const auto& [op, algs] : ops_in_order(d)) {
    if (op.rfind("peers_", 0) != 0) continue;
    std::vector<std::string> cells;
    for (const char* s : kScalars) {
      std::string c;
      for (const char* alg : {"rot", "eigen", "glm"}) c += (c.empty() ? "" : " / ") + cell(w, s, op, alg);
      cells.push_back(c);
    }
    auto it = w.find({"double", op, "correctly-rounded"});
    if ((it == w.end() || !it->second.present) && shares.count(op)) it = w.find({"double", shares.at(op), "correctly-rounded"});
    out += fmt::format("| {} | {} | {} | {} | {} |\n", op, cells[0], cells[1], cells[2], it != w.end() && it->second.present ? g3(it->second.max_u) : "–");
  }
  // Issue 19, item 3 ("never worse than the best peer on the same inputs, near the identity
  // included"), per regime in double: where rot's largest error is above the better peer's.
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> per;  // (op, regime) → algorithm → max u
  for (const auto& r : d.accuracy)
    if (r.scalar == "double" && r.regime != "all" && r.metric == "max_u" && r.operation.rfind("peers_", 0) == 0)
      per[{r.operation, r.regime}][r.algorithm] = r.value;
  std::vector<std::string> above;
  std::size_t compared = 0;
  for (const auto& [key, algs] : per) {
    const auto rot = algs.find("rot");
    double best = std::numeric_limits<double>::infinity();
    std::string who;
    for (const char* p : {"eigen", "glm"}) {
      const auto it = algs.find(p);
      if (it != algs.end() && std::isfinite(it->second) && it->second < best) best = it->second, who = p;
    }
    if (rot == algs.end() || who.empty()) continue;
    ++compared;
    // peers_rotate_fast's rot is the peers' formula as written (lecture::rotate_fast), not the library's rotate(q, v).
    if (!(rot->second <= best))
      above.push_back(fmt::format("{} {} (rot {:.4g}{} against {} {:.4g})", key.first, key.second, rot->second,
                                  key.first == "peers_rotate_fast" ? ", lecture::rotate_fast" : "", bench::peer_label(who), best));
  }
  out += fmt::format("\nIn double, rot's largest error is above the better peer's on the same inputs in {} of {} (operation, regime) pairs{}{}.\n",
                     above.size(), compared, above.empty() ? "" : ": ", fmt::join(above, "; "));
  return out;
}

// ---- blend -------------------------------------------------------------------------------
// Per compared pair (reynolds_compare.csv): his value and our max at the last level, the ratio
// over the levels, our RMS and max/RMS at the last level.
std::string reynolds_table(const Dataset& d) {
  if (d.reynolds_compare.empty()) throw std::runtime_error("reynolds_compare.csv is missing or empty");
  std::string out =
      "| ours | his trace | measure | same arithmetic | products | his value | ours (max) | ratio, median [range] over x | ours (RMS) | max/RMS |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& p : detail::reynolds_pairs(d)) {
    const ReynoldsRow* last = p.last;
    const bool angle = p.metric == "angle";
    auto val = [&](double v) { return angle ? fmt::format("{:.3g}°", v) : fmt::format("{:.3g}", v); };
    out += fmt::format("| {} | {} | {} | {} | {:.0f} | {} | {} | {:.2f} [{:.2f}, {:.2f}] | {} | {} |\n", p.ours, p.his,
                       angle ? "angle" : "norm error", last->same_arithmetic ? "yes" : "no (FMA)", last->products,
                       val(last->his_value), val(last->our_max), p.ratio_median, p.ratio_min, p.ratio_max,
                       std::isfinite(last->our_rms) ? val(last->our_rms) : "–",
                       std::isfinite(last->our_rms) ? fmt::format("{:.2f}", last->our_max / last->our_rms) : "–");
  }
  return out;
}

// The recorded long drift sweep (Dataset::sweep_*; sweep.hpp): growth laws, then the costs.
std::string drift_sweep_table(const Dataset& d) {
  using namespace detail;
  if (d.sweep_fits.empty()) throw std::runtime_error("drift-sweep/*/drift_fits.csv is missing");
  std::string out = markdown_table({"generator", "scalar", "representation", "policy", "seeds", "exponent, mean [min, max] over seeds",
                                    "c in c·√N·u [min, max]", "law"},
                                   sweep_law_rows(d));
  out += "\n";
  for (const auto& line : sweep_law_summary(d)) out += "- " + line + "\n";
  return out;
}

// The sweep in a few lines (the drift README): its size, the laws of the fits and where √N
// starts and breaks, per generator.
std::string drift_sweep_summary(const Dataset& d) {
  using namespace detail;
  if (d.sweep_fits.empty()) throw std::runtime_error("drift-sweep/*/drift_fits.csv is missing");
  std::string out;
  for (const auto& [g, j] : d.sweep_runs)
    if (const auto* c = j.contains("configuration") ? &j["configuration"] : nullptr)
      out += fmt::format("- {}: {:.0e} steps × {} seeds, {} families.\n", c->value("generator", g), c->value("steps", 0.0), c->value("seeds", 0),
                         j.value("families_total", 0));
  for (const auto& line : sweep_law_summary(d)) out += "- Fit over N ≥ 10, " + line + "\n";
  for (const auto& line : sweep_growth_summary(d)) out += "- " + line + "\n";
  return out;
}

// Where the law starts and stops: the seeds' RMS per decade (drift_angle_u.csv).
std::string drift_sweep_growth(const Dataset& d) {
  using namespace detail;
  if (d.sweep_points.empty()) throw std::runtime_error("drift-sweep/*/drift_angle_u.csv is missing");
  std::vector<std::string> head;
  const auto rows = sweep_growth_rows(d, head);
  std::string out = markdown_table(head, rows) + "\n";
  for (const auto& line : sweep_growth_summary(d)) out += "- " + line + "\n";
  return out;
}

std::string drift_sweep_cost(const Dataset& d) {
  using namespace detail;
  if (d.sweep_runs.empty()) throw std::runtime_error("drift-sweep/*/drift.json is missing");
  std::string out = markdown_table({"generator", "scalar", "representation", "families", "reference ns/step", "self-check ns/step",
                                    "chains ns/step (all policies)", "one family at N"},
                                   sweep_cost_rows(d));
  std::vector<std::string> head;
  const auto rows = sweep_projection_rows(d, head);
  out += "\n" + markdown_table(head, rows);
  return out;
}

std::string blend_table(const Dataset& d) {
  if (!d.sidecars.count("blend")) throw std::runtime_error("blend.json is missing");
  const Json& b = d.sidecars.at("blend");
  const auto worst = [&](const char* key) {
    std::map<std::string, std::string> m;
    if (b.contains(key) && b[key].is_array())
      for (const auto& x : b[key])
        m[x.value("pair", std::string("?"))] = fmt::format("{}, {}: {:.1f}°", x.value("joint", std::string("?")), x.value("frame", -1), x.value("deviation_deg", std::nan("")));
    return m;
  };
  const auto all = worst("largest_euler_artefact_at_weight_0_5"), smooth = worst("largest_euler_artefact_at_weight_0_5_smooth_sources");
  // The largest position gap per pair at weight 0.5 (blend_summary.csv), in CMU length units
  // and metres (blend.json's definitions: 1 unit = 0.056444 m).
  std::map<std::string, std::pair<const BlendSummaryRow*, double>> gap;
  for (const auto& r : d.blend_summary)
    if (r.weight == 0.5 && r.method == "euler" && r.metric == "position_gap_max" && (!gap[r.pair].first || r.value > gap[r.pair].first->value))
      gap[r.pair].first = &r;
  for (const auto& r : d.blend_summary)
    if (r.weight == 0.5 && r.method == "euler" && r.metric == "position_gap_argmax_frame" && gap.count(r.pair) && gap[r.pair].first &&
        gap[r.pair].first->joint == r.joint)
      gap[r.pair].second = r.value;
  std::string out = "| pair | all joints | joints with smooth sources | largest position gap |\n| --- | --- | --- | --- |\n";
  for (const auto& [pair, text] : all) {
    std::string g = "–";
    if (gap.count(pair) && gap.at(pair).first)
      g = fmt::format("{}, {:.0f}: {:.1f} units ({:.2f} m)", gap.at(pair).first->joint, gap.at(pair).second, gap.at(pair).first->value,
                      gap.at(pair).first->value * 0.056444);
    out += fmt::format("| {} | {} | {} | {} |\n", pair, text, smooth.count(pair) ? smooth.at(pair) : "–", g);
  }
  return out;
}

// ---- resample (studies/resample/README.md: the recorded run) -----------------------------
// Per k: each method's pooled p95 (median) error, the winner by the sidecar's rule, and the
// angular-velocity jump at keys (p95, max), all from resample.json's summary and winners.
std::string resample_table(const Dataset& d) {
  if (!d.sidecars.count("resample")) throw std::runtime_error("resample.json is missing");
  const Json& r = d.sidecars.at("resample");
  const Json* summary = json_path(r, "summary");
  const Json* methods = json_path(r, "configuration.methods");
  if (!summary || !summary->is_array() || !methods || !methods->is_array())
    throw std::runtime_error("resample.json has no summary or configuration.methods");
  const auto get = [](const Json& m, const char* k) {
    if (!m.contains(k) || !m[k].is_number()) throw std::runtime_error(std::string("resample.json: a summary entry has no ") + k);
    return m[k].get<double>();
  };
  std::string head = "| k |", rule = "| ---: |", jhead = "| k |", jrule = "| ---: |";
  for (const auto& m : *methods) {
    head += " " + m.get<std::string>() + " p95 (median) |", rule += " ---: |";
    jhead += " " + m.get<std::string>() + " p95 / max |", jrule += " ---: |";
  }
  head += " lowest p95 |\n", rule += " --- |\n", jhead += "\n", jrule += "\n";
  std::string errors = head + rule, jumps = jhead + jrule;
  for (const auto& e : *summary) {
    const std::string k = e.at("k").dump();
    const Json* w = json_path(r, "winners." + k + ".method");
    const std::string winner = w && w->is_string() ? w->get<std::string>() : "?";
    errors += "| " + k + " |";
    jumps += "| " + k + " |";
    for (const auto& m : *methods) {
      const std::string name = m.get<std::string>();
      const Json& v = e.at("methods").at(name);
      const std::string cell = fmt::format("{:.3g}° ({:.3g}°)", get(v, "error_p95_deg"), get(v, "error_median_deg"));
      errors += " " + (name == winner ? "**" + cell + "**" : cell) + " |";
      jumps += fmt::format(" {:.3g} / {:.3g} |", get(v, "angvel_jump_p95_deg_s"), get(v, "angvel_jump_max_deg_s"));
    }
    errors += " " + winner + " |\n";
    jumps += "\n";
  }
  // The winner per k with its runner-up, and the largest single error at the largest k.
  std::string won, largest;
  for (const auto& e : *summary) {
    const std::string k = e.at("k").dump();
    const Json* w = json_path(r, "winners." + k);
    if (!w || !w->is_object()) throw std::runtime_error("resample.json has no winners." + k);
    const Json& ru = w->value("runner_up", Json());
    won += fmt::format("{}k = {}: {} ({:.3g}°; runner-up {}, {:.3g}°)", won.empty() ? "" : "; ", k, w->value("method", std::string("?")),
                       w->value("error_p95_deg", std::nan("")), ru.is_object() ? ru.value("method", std::string("?")) : std::string("none"),
                       ru.is_object() ? ru.value("error_p95_deg", std::nan("")) : std::nan(""));
  }
  const Json& last = summary->back();
  for (const auto& m : *methods) {
    const Json& v = last.at("methods").at(m.get<std::string>());
    const Json& at = v.value("error_max_at", Json::object());
    largest += fmt::format("{}{} {:.4g}° ({} of {}, frame {})", largest.empty() ? "" : ", ", m.get<std::string>(), get(v, "error_max_deg"),
                           at.value("joint", std::string("?")), at.value("clip", std::string("?")), at.value("frame", -1));
  }
  return "Angular error at the dropped frames, pooled over every joint of every clip (degrees; bold: the lowest p95):\n\n" + errors +
         "\nLowest pooled p95 per k (the sidecar's winner_rule): " + won + ".\n\nThe largest single error at k = " + last.at("k").dump() +
         ": " + largest + ".\n\nAngular-velocity jump at the interior keys, pooled likewise (deg/s):\n\n" + jumps;
}

// ---- drift -------------------------------------------------------------------------------
// Per (scalar, representation, policy) of drift_fits.csv: the RMS over seeds of angle_rad at
// the last checkpoint, c = RMS(angle_u)/sqrt(N) there, and the fit's exponent and c_sqrtN
// with their ranges over seeds (angle_u rows).
std::string drift_table(const Dataset& d) {
  std::string out = "| scalar | rep | policy | angle_rad | c at N | exponent | c_sqrtN fit |\n|---|---|---|---|---|---|---|\n";
  for (const auto& f : d.drift_fits) {
    if (f.metric != "angle_u") continue;
    double last = -1;
    for (const auto& r : d.drift)
      if (r.scalar == f.scalar && r.representation == f.representation && r.policy == f.policy && r.metric == "angle_rad") last = std::max(last, r.step);
    double rad2 = 0, u2 = 0;
    int n = 0, nu = 0;
    for (const auto& r : d.drift) {
      if (r.scalar != f.scalar || r.representation != f.representation || r.policy != f.policy || r.step != last) continue;
      if (r.metric == "angle_rad") rad2 += r.value * r.value, ++n;
      if (r.metric == "angle_u") u2 += r.value * r.value, ++nu;
    }
    if (n == 0 || nu == 0) throw std::runtime_error("drift.csv has no last checkpoint of " + f.scalar + " " + f.representation + " " + f.policy);
    out += fmt::format("| {} | {} | {} | {:.3g} | {:.2f} | {:.2f} [{:.2f}, {:.2f}] | {:.2f} [{:.2f}, {:.2f}] |\n", f.scalar, f.representation, f.policy,
                       std::sqrt(rad2 / n), std::sqrt(u2 / nu) / std::sqrt(last), f.exponent, f.exponent_min, f.exponent_max, f.c_sqrtN, f.c_sqrtN_min,
                       f.c_sqrtN_max);
  }
  return out;
}

// ---- lecture -----------------------------------------------------------------------------
std::string lecture_summary(const Dataset& d) {
  if (!d.sidecars.count("lecture")) throw std::runtime_error("lecture.json is missing");
  const Json& l = d.sidecars.at("lecture");
  const auto num = [&](const std::string& path) {
    const Json* v = json_path(l, path);
    if (!v || !v->is_number()) throw std::runtime_error("lecture.json has no number at " + path);
    return v->get<double>();
  };
  return fmt::format(
      "Run of {} ({:.1f} s): SLERP speed {:.4f} rad per unit t, constant to {} relative (max/min − 1); Euler-lerp speed from {:.3g} to {:.3g} "
      "(max/min {:.3g}); NLERP {:.3g} to {:.3g} (max/min {:.3g}, same path as SLERP, not constant speed); the two rotated axes separate by up to "
      "{:.3g} rad mid-way (same ends); the half-turn blend has det = {:.3g} at t = {:.3g} and an orthonormality defect of {:.4g} there, the "
      "quarter-turn blend det ≥ {:.3g} and defect ≤ {:.4g}; σ_min/d = {:.7f} at d = {:.3g} for ZXZ and {:.7f} at d = {:.3g} for ZYX (closed form "
      "1/√2 = {:.7f}), σ_min = {:.3g} at the lower lock of ZXZ and {:.3g} for ZYX.",
      l.value("start_time", std::string("?")), l.value("run_time_seconds", 0.0), num("summary.c20_angular_speed.slerp.min"),
      g3(num("summary.c20_angular_speed.slerp.max_over_min") - 1), num("summary.c20_angular_speed.euler-lerp.min"),
      num("summary.c20_angular_speed.euler-lerp.max"), num("summary.c20_angular_speed.euler-lerp.max_over_min"),
      num("summary.c20_angular_speed.nlerp.min"), num("summary.c20_angular_speed.nlerp.max"), num("summary.c20_angular_speed.nlerp.max_over_min"),
      num("summary.c2_max_axis_separation_rad"), num("summary.c5_matrix_lerp.half-turn.det_min"), num("summary.c5_matrix_lerp.half-turn.det_min_at_t"),
      num("summary.c5_matrix_lerp.half-turn.ortho_defect_max"), num("summary.c5_matrix_lerp.quarter-turn.det_min"),
      num("summary.c5_matrix_lerp.quarter-turn.ortho_defect_max"), num("summary.c3_gimbal.ZXZ.sigma_min_over_distance_at_smallest_distance"),
      num("summary.c3_gimbal.ZXZ.smallest_distance"), num("summary.c3_gimbal.ZYX.sigma_min_over_distance_at_smallest_distance"),
      num("summary.c3_gimbal.ZYX.smallest_distance"), 1 / std::sqrt(2.0), num("summary.c3_gimbal.ZXZ.sigma_min_at_lower_lock"),
      num("summary.c3_gimbal.ZYX.sigma_min_at_lower_lock"));
}

// ---- inline values -----------------------------------------------------------------------
std::string inline_value(const std::string& spec, const Dataset& d) {
  std::string key = spec, format = ".3g";
  if (const auto bar = spec.find('|'); bar != std::string::npos) key = spec.substr(0, bar), format = spec.substr(bar + 1);
  const auto f = split(key, ':');
  const auto show = [&](double v) { return fmt::format(fmt::runtime("{:" + format + "}"), v); };
  if (f[0] == "acc" && (f.size() == 5 || f.size() == 6)) {
    // acc:METRIC:SCALAR:OP:ALG[:REGIME]
    std::optional<double> best;
    for (const auto& r : d.accuracy)
      if (r.metric == f[1] && r.scalar == f[2] && r.operation == f[3] && r.algorithm == f[4] &&
          (f.size() == 6 ? r.regime == f[5] : r.regime != "all") && (!best || r.value > *best))
        best = r.value;
    if (!best) throw std::runtime_error("no accuracy.csv row for " + key);
    return show(*best);
  }
  if (f[0] == "accregime" && f.size() == 4) {
    const auto w = worst_by_key(d);
    const auto it = w.find({f[1], f[2], f[3]});
    if (it == w.end() || !it->second.present) throw std::runtime_error("no accuracy.csv row for " + key);
    return it->second.regime;
  }
  if (f[0] == "json" && f.size() == 3) {
    // A study's sidecar, or any other NAME.json of the data folder (docs/measured/timings.json).
    Json other;
    if (!d.sidecars.count(f[1])) {
      std::ifstream in(d.dir / (f[1] + ".json"), std::ios::binary);
      if (!in) throw std::runtime_error(f[1] + ".json is missing");
      other = Json::parse(in, nullptr, false);
      if (other.is_discarded()) throw std::runtime_error(f[1] + ".json is not valid JSON");
    }
    const Json* v = json_path(d.sidecars.count(f[1]) ? d.sidecars.at(f[1]) : other, f[2]);
    if (!v) throw std::runtime_error(f[1] + ".json has no " + f[2]);
    if (v->is_number()) return show(v->get<double>());
    if (v->is_string()) return v->get<std::string>();
    return v->dump();
  }
  if (f[0] == "fit" && f.size() >= 6) {
    // fit:SCALAR:REP:POLICY:METRIC:FIELD, where the policy may itself hold a colon (exact:1).
    std::string policy = f[3];
    for (std::size_t k = 4; k + 2 < f.size(); ++k) policy += ":" + f[k];
    const std::string& metric = f[f.size() - 2];
    const std::string& field = f.back();
    for (const auto& r : d.drift_fits)
      if (r.scalar == f[1] && r.representation == f[2] && r.policy == policy && r.metric == metric) {
        const double v = field == "exponent" ? r.exponent : field == "exponent_min" ? r.exponent_min : field == "exponent_max" ? r.exponent_max
                         : field == "c_sqrtN" ? r.c_sqrtN : field == "c_sqrtN_min" ? r.c_sqrtN_min : field == "c_sqrtN_max" ? r.c_sqrtN_max
                         : throw std::runtime_error("drift_fits.csv has no field " + field);
        return show(v);
      }
    throw std::runtime_error("no drift_fits.csv row for " + key);
  }
  if (f[0] == "blend" && f.size() == 5) {
    std::optional<double> best;
    for (const auto& r : d.blend_summary)
      if (r.method == f[1] && r.joint == f[2] && r.metric == f[3] && r.weight == std::stod(f[4]) && (!best || r.value > *best)) best = r.value;
    if (!best) throw std::runtime_error("no blend_summary.csv row for " + key);
    return show(*best);
  }
  throw std::runtime_error("unknown inline key '" + key + "'");
}

// The first number in `text` that reads as a measurement: with a decimal point or an exponent,
// followed by a unit (u, x, ×, %, s, ms, ns, µs, °, deg, rad, MB, min), or of two digits or more
// (counts); not a digit inside a name (q0, atan2, C22), nor a year (1900–2099). Single digits in
// formulas (2·atan, 1 − cos, w = 0) are not measurements.
std::string typed_measurement(const std::string& text) {
  static const std::regex number(R"((\d+(?:\.\d+)?(?:[eE][+-]?\d+)?))");
  static const std::regex unit(R"(^\s?(u\b|x\b|×|%|s\b|ms\b|ns\b|µs\b|°|deg\b|rad\b|MB\b|KB\b|min\b))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
    const auto pos = static_cast<std::size_t>(it->position());
    const std::string tok = it->str();
    if (pos > 0) {
      const unsigned char before = static_cast<unsigned char>(text[pos - 1]);
      if (std::isalpha(before) || before == '_' || before == '.' || before == '-' || before == '/' || before == ':') continue;
    }
    const std::string after = text.substr(pos + tok.size());
    if (!after.empty() && (std::isalpha(static_cast<unsigned char>(after[0])) && after[0] != 'x' && after[0] != 'u')) continue;
    const bool decimal = tok.find_first_of(".eE") != std::string::npos;
    const bool year = tok.size() == 4 && (tok.rfind("19", 0) == 0 || tok.rfind("20", 0) == 0);
    if (decimal || std::regex_search(after, unit) || (tok.size() >= 2 && !year)) return tok;
  }
  return "";
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}


// ---- peers (properties/peers/README.md: the recorded make peers run) -------------------
const Json& peers_json(const Dataset& d) {
  if (!d.peers) throw std::runtime_error("peers.json is missing");
  return *d.peers;
}
std::string js(const Json& o, const char* k) {
  if (!o.is_object() || !o.contains(k) || o[k].is_null()) return "–";
  return o[k].is_string() ? o[k].get<std::string>() : o[k].dump();
}
std::string md_cell(std::string s) {
  for (std::size_t at = 0; (at = s.find('|', at)) != std::string::npos; at += 2) s.replace(at, 1, "\\|");
  for (auto& c : s)
    if (c == '\n') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// One row per suite (a library in one scalar type): laws held / failed / not declared, the
// cases run, the laws it fails.
std::string peers_table(const Dataset& d) {
  const Json& P = peers_json(d);
  std::set<std::string> libraries;
  std::string out = "| library | version | type | laws held | failed | not declared | cases run | fails |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& p : P["peers"]) {
    libraries.insert(js(p, "peer"));
    int held = 0, failed = 0, undeclared = 0;
    long cases = 0;
    std::string fails;
    for (const auto& q : p["properties"]) {
      const std::string v = js(q, "verdict");
      held += v == "holds";
      undeclared += v == "not-declared";
      if (q.contains("cases") && q["cases"].is_number()) cases += q["cases"].get<long>();
      if (v == "fails") {
        ++failed;
        fails += (fails.empty() ? "" : ", ") + js(q, "property");
      }
    }
    const int declared = held + failed;
    out += fmt::format("| {} | {} | `{}` | {}/{} | {} | {} | {} | {} |\n", js(p, "peer"), js(p, "version"), js(p, "type"), held, declared,
                       failed, undeclared, cases, fails.empty() ? "–" : fails);
  }
  std::string missing;
  if (P.contains("not_installed"))
    for (const auto& n : P["not_installed"]) missing += (missing.empty() ? "" : ", ") + js(n, "peer") + " (`" + js(n, "install") + "`)";
  out += fmt::format("\n{} libraries, {} suites; seed {}, {} cases per law; git {}.{}\n", libraries.size(), P["peers"].size(), js(P, "seed"),
                     js(P, "cases"), js(P, "git"), missing.empty() ? "" : " Not installed: " + missing + ".");
  return out;
}

// One row per failure: its classification, the error against the MPFR oracle and its bound
// in ε (or "exact" for the checks without rounding), the source the finding cites.
std::string peers_findings(const Dataset& d) {
  const Json& P = peers_json(d);
  std::map<std::string, int> by_class;
  std::string out = "| library | scalar | law | classification | error (ε) | bound (ε) | source |\n| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& p : P["peers"])
    for (const auto& q : p["properties"]) {
      if (js(q, "verdict") != "fails") continue;
      const std::string cls = q.contains("classification") ? js(q, "classification") : "unclassified";
      ++by_class[cls];
      const bool measured = q.contains("error_eps") && q["error_eps"].is_number();
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", js(p, "peer"), js(p, "scalar"), js(q, "property"), cls,
                         measured ? fmt::format("{:.4g}", q["error_eps"].get<double>()) : "exact check", measured ? fmt::format("{:.4g}", q["bound_eps"].get<double>()) : "–",
                         md_cell(q.contains("source") ? js(q, "source") : "–"));
    }
  std::string classes;
  int total = 0;
  for (const auto& [k, n] : by_class) classes += (classes.empty() ? "" : ", ") + fmt::format("{} {}", n, k), total += n;
  out += fmt::format("\n{} failures: {}.\n", total, classes.empty() ? "none" : classes);
  return out;
}

// The differential rows where a library and rot disagree by an inaccuracy: who is closer.
std::string peers_differential(const Dataset& d) {
  const Json& P = peers_json(d);
  std::string out = "| operation | library | inputs | agree | double cover | convention | inaccuracy | rot closer | library closer | rot max (ε) | library max (ε) |\n"
                    "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  int shown = 0, rows = 0;
  std::set<std::string> libraries;
  if (P.contains("differential"))
    for (const auto& r : P["differential"]) {
      ++rows;
      libraries.insert(js(r, "peer"));
      if (!r.contains("inaccuracy") || !r["inaccuracy"].is_number() || r["inaccuracy"].get<long>() == 0) continue;
      ++shown;
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", js(r, "operation"), js(r, "peer"), js(r, "inputs"), js(r, "agree"),
                         js(r, "double_cover"), js(r, "convention"), js(r, "inaccuracy"), js(r, "rot_closer"), js(r, "peer_closer"),
                         g3(r.value("rot_max_u", std::nan(""))), g3(r.value("peer_max_u", std::nan(""))));
    }
  out += fmt::format("\n{} of the {} differential rows ({} libraries, double) have inaccuracies; the others agree with rot up to "
                     "the double cover or a stated convention.\n", shown, rows, libraries.size());
  return out;
}
}  // namespace

// ---- bench (studies/bench/last-run: bench.json at -O2, bench_native.json at -O3 -march=native)
std::string bench_cell(const std::vector<bench::OpRatios>& r, const std::string& op, const std::string& scalar) {
  const auto it = std::find_if(r.begin(), r.end(), [&](const auto& x) { return x.op == op && x.scalar == scalar; });
  if (it == r.end() || !it->worst.present()) return "–";
  return fmt::format("{:.2f} ({}, {})", it->worst.value, it->worst_mode, bench::peer_label(it->worst.peer));
}

std::string bench_table(const Dataset& d) {
  if (!d.bench) throw std::runtime_error("bench.json is missing");
  const auto o2 = bench::ratios(bench::read(*d.bench));
  const std::vector<bench::OpRatios> o3 = d.bench_native ? bench::ratios(bench::read(*d.bench_native)) : std::vector<bench::OpRatios>{};
  std::vector<std::string> ops;
  for (const auto* list : {&o2, &o3})
    for (const auto& r : *list)
      if (std::find(ops.begin(), ops.end(), r.op) == ops.end()) ops.push_back(r.op);
  std::stable_sort(ops.begin(), ops.end(), [](const std::string& a, const std::string& b) {
    return std::pair(bench::rank_in(bench::op_order(), a), a) < std::pair(bench::rank_in(bench::op_order(), b), b);
  });
  std::string out = "| operation | double -O2 | double -O3n | float -O2 | float -O3n |\n|---|---|---|---|---|\n";
  int met = 0, of = 0;
  for (const auto& op : ops) {
    out += fmt::format("| {} | {} | {} | {} | {} |\n", op, bench_cell(o2, op, "double"), bench_cell(o3, op, "double"),
                       bench_cell(o2, op, "float"), bench_cell(o3, op, "float"));
    for (const auto& r : o2)
      if (r.op == op && r.worst.present()) {
        ++of;
        met += r.worst.value <= 1.00;
      }
  }
  out += fmt::format("\nAt -O2, {} of {} (operation, scalar) pairs have a worst-pattern ratio ≤ 1.00{}.\n", met, of,
                     d.bench_native ? "" : " (bench_native.json is missing: no -O3n columns)");
  return out;
}

std::string bench_summary(const Dataset& d) {
  if (!d.bench) throw std::runtime_error("bench.json is missing");
  const Json c = d.bench->contains("context") && (*d.bench)["context"].is_object() ? (*d.bench)["context"] : Json::object();
  auto get = [&](const char* k) -> std::string {
    if (!c.contains(k)) return "?";
    return c[k].is_string() ? c[k].get<std::string>() : c[k].dump();
  };
  int reps = 0;
  for (const auto& e : (*d.bench)["benchmarks"])
    if (e.is_object() && e.contains("repetitions") && e["repetitions"].is_number()) reps = std::max(reps, e["repetitions"].get<int>());
  const auto bd = bench::read(*d.bench);
  std::string patterns;
  for (const auto& m : bench::modes(bd)) patterns += (patterns.empty() ? "" : ", ") + m;
  return fmt::format("Run of {} (git {}, {}, {} and {}-O3 -march=native; {} × {}): pool of {} inputs, {} repetitions per "
                     "benchmark (median), patterns {}.\n",
                     get("date"), get("git_revision"), get("compiler"), get("cxx_flags"), d.bench_native ? "" : "no ",
                     get("num_cpus"), get("cpu_model"), get("pool_size"), reps, patterns);
}

// Issue 19, item 4 (the bench side): per benchmarked operation, rot / the faster peer (worst
// pattern, double) beside the accuracy study's max u of rot, its correctly rounded floor and
// the better peer's max u (double, worst regime), from the accuracy.csv / accuracy.json
// recorded in the same folder; the two git revisions are stated.
std::string bench_accuracy_table(const Dataset& d) {
  if (!d.bench) throw std::runtime_error("bench.json is missing");
  if (d.accuracy.empty() || !d.sidecars.count("accuracy"))
    return "No accuracy run is recorded beside this bench run (accuracy.csv and accuracy.json in the same folder; make bench-record "
           "copies them from the study folder when `rotcheck study accuracy` has written them there).\n";
  const auto o2 = bench::ratios(bench::read(*d.bench));
  const std::vector<bench::OpRatios> o3 = d.bench_native ? bench::ratios(bench::read(*d.bench_native)) : std::vector<bench::OpRatios>{};
  const auto w = worst_by_key(d);
  auto u = [&](const std::string& op, const std::string& alg) -> std::string {
    if (op.empty()) return "–";
    const auto it = w.find({"double", op, alg});
    if (it == w.end() || !it->second.present) return "–";
    return it->second.nan ? fmt::format("{} (NaN {})", g3(it->second.max_u), it->second.nan) : g3(it->second.max_u);
  };
  // A formula as written (src/lecture, outside the library: listed beside the goal, not held to it) says so.
  auto rot_u = [&](const std::string& op, const std::string& alg) -> std::string {
    const Json* g = op.empty() ? nullptr : goal_of(d, op, alg);
    return u(op, alg) + (g && !held_to_goal(*g) ? " (as written, not in rot)" : "");
  };
  auto best_peer = [&](const std::string& op) -> std::string {
    if (op.empty()) return "–";
    const Worst* best = nullptr;
    std::string who;
    for (const char* p : {"eigen", "glm"}) {
      const auto it = w.find({"double", op, p});
      if (it != w.end() && it->second.present && (!best || it->second.max_u < best->max_u)) best = &it->second, who = p;
    }
    return best ? fmt::format("{} ({})", g3(best->max_u), bench::peer_label(who)) : "–";
  };
  const Json& a = d.sidecars.at("accuracy");
  const Json* build = json_path(a, "build");
  const std::string acc_git = build && build->is_object() ? build->value("git_revision", std::string("?")) : "?";
  const Json c = d.bench->contains("context") && (*d.bench)["context"].is_object() ? (*d.bench)["context"] : Json::object();
  const std::string bench_git = c.contains("git_revision") && c["git_revision"].is_string() ? c["git_revision"].get<std::string>() : "?";
  const Json* cfg = json_path(a, "configuration");
  std::string out = fmt::format(
      "Speed from bench.json / bench_native.json (git {}); accuracy from accuracy.json (git {}; preset {}, {} inputs per operation and "
      "scalar, scalars {}){}.\n\n",
      bench_git, acc_git, cfg && cfg->is_object() ? cfg->value("preset", std::string("?")) : "?", a.value("inputs_per_operation_per_scalar", 0),
      cfg && cfg->is_object() && cfg->contains("scalars") ? (*cfg)["scalars"].dump() : "?",
      bench_git == acc_git ? ": the same commit" : ": **not the same commit**");
  out += "| operation | accuracy operation | rot / fastest peer, double -O2 | double -O3n | rot max u, double | floor | better peer max u |\n"
         "|---|---|---|---|---|---|---|\n";
  for (const auto& p : bench::accuracy_pairs()) {
    const bool benched = std::any_of(o2.begin(), o2.end(), [&](const auto& r) { return r.op == p.bench; });
    if (!benched) continue;
    const std::string lib = p.library, alg = p.algorithm;
    const std::string lib_cell = lib.empty() ? "–" : "`" + lib + "`" + (alg == "rot" ? "" : " (" + alg + ")");
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.bench, lib_cell, bench_cell(o2, p.bench, "double"),
                       bench_cell(o3, p.bench, "double"), rot_u(lib, p.algorithm), u(lib, "correctly-rounded"), best_peer(p.peers));
  }
  return out;
}

std::string render_readme_block(const std::string& name, const Dataset& data) {
  if (name == "accuracy-summary") return accuracy_summary(data);
  if (name == "accuracy-table") return accuracy_table(data);
  if (name == "accuracy-euler-table") return accuracy_euler_table(data);
  if (name == "accuracy-peers-table") return accuracy_peers_table(data);
  if (name == "blend-table") return blend_table(data);
  if (name == "resample-table") return resample_table(data);
  if (name == "lecture-summary") return lecture_summary(data);
  if (name == "drift-table") return drift_table(data);
  if (name == "reynolds-table") return reynolds_table(data);
  if (name == "drift-sweep-table") return drift_sweep_table(data);
  if (name == "drift-sweep-cost") return drift_sweep_cost(data);
  if (name == "drift-sweep-growth") return drift_sweep_growth(data);
  if (name == "drift-sweep-summary") return drift_sweep_summary(data);
  if (name == "peers-table") return peers_table(data);
  if (name == "peers-findings") return peers_findings(data);
  if (name == "peers-differential") return peers_differential(data);
  if (name == "bench-table") return bench_table(data);
  if (name == "bench-summary") return bench_summary(data);
  if (name == "bench-accuracy-table") return bench_accuracy_table(data);
  throw std::invalid_argument("unknown generated block '" + name + "'");
}

ReadmeCheck regenerate_readme(const std::string& text, const std::string& file, const std::filesystem::path& root) {
  ReadmeCheck out;
  static const std::regex data_decl(R"(<!-- readme data: (\S+) -->)");
  std::smatch m;
  if (!std::regex_search(text, m, data_decl)) {
    out.text = text;
    out.problems.push_back(file + ": no '<!-- readme data: DIR -->' line: the README names no data folder");
    return out;
  }
  // The blocks and values read the folder of the last '<!-- readme data: DIR -->' line above
  // them (a README may switch folders: the drift README's default run, then its sweep).
  Dataset d;
  const auto use_folder = [&](const std::string& rel) {
    d = load_dataset(root / rel);
    // Bad content of a file the folder has (a folder holds one study's outputs: the absence of
    // the others is not a problem; a block or value that needs a missing file says so itself).
    for (const auto& diag : d.diagnostics) {
      const auto it = d.present.find(diag.file);
      if (diag.level == Diagnostic::Level::error && it != d.present.end() && it->second)
        out.problems.push_back(file + ": data folder " + rel + ": " + to_string(diag));
    }
    if (!std::filesystem::is_directory(root / rel)) out.problems.push_back(file + ": the data folder " + rel + " does not exist");
  };
  std::string folder = m[1].str();
  use_folder(folder);

  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
  }
  static const std::regex begin(R"(^<!-- generated: ([a-z0-9-]+) -->$)"), end(R"(^<!-- end generated -->$)");
  static const std::regex value(R"(<!--=([^>]*?)-->(.*?)<!--/-->)");
  static const std::regex heading(R"(^#+ )");
  std::vector<std::string> result;
  bool last_run_section = false, fenced = false, checked_table = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    const std::string where = fmt::format("{}:{}", file, i + 1);
    if (std::regex_search(l, m, data_decl) && m[1].str() != folder) {
      folder = m[1].str();
      use_folder(folder);
    }
    if (std::regex_search(l, m, begin)) {
      const std::string name = m[1];
      std::size_t j = i + 1;
      while (j < lines.size() && !std::regex_search(lines[j], end)) ++j;
      if (j == lines.size()) {
        out.problems.push_back(where + ": generated block '" + name + "' has no '<!-- end generated -->'");
        result.insert(result.end(), lines.begin() + static_cast<std::ptrdiff_t>(i), lines.end());
        break;
      }
      std::vector<std::string> fresh;
      try {
        std::istringstream in(render_readme_block(name, d));
        std::string x;
        while (std::getline(in, x)) fresh.push_back(x);
      } catch (const std::exception& e) {
        out.problems.push_back(where + ": generated block '" + name + "': " + e.what());
        fresh.assign(lines.begin() + static_cast<std::ptrdiff_t>(i) + 1, lines.begin() + static_cast<std::ptrdiff_t>(j));
      }
      const std::vector<std::string> old(lines.begin() + static_cast<std::ptrdiff_t>(i) + 1, lines.begin() + static_cast<std::ptrdiff_t>(j));
      if (old != fresh) {
        for (std::size_t k = 0; k < std::max(old.size(), fresh.size()); ++k) {
          const std::string a = k < old.size() ? old[k] : "(no line)", b = k < fresh.size() ? fresh[k] : "(no line)";
          if (a != b) {
            out.stale.push_back(fmt::format("{}:{}: block '{}' is stale:\n    README has:   {}\n    the data give: {}", file, i + 2 + k, name, a, b));
            break;  // the first differing line of the block is enough to read
          }
        }
      }
      result.push_back(l);
      result.insert(result.end(), fresh.begin(), fresh.end());
      result.push_back(lines[j]);
      i = j;
      continue;
    }
    if (std::regex_search(l, heading)) {
      const std::string h = lower(l);
      last_run_section = h.find("last run") != std::string::npos || h.find("last measured") != std::string::npos ||
                         h.find("last default run") != std::string::npos;
      result.push_back(l);
      continue;
    }
    // A table that another test checks against its data (<!-- checked against DIR -->, the
    // drift README's rot_study_drift_readme_test): its rows are not typed numbers.
    if (l.rfind("<!-- checked against ", 0) == 0) {
      checked_table = true;
      result.push_back(l);
      continue;
    }
    if (checked_table && l.rfind("|", 0) == 0) {
      result.push_back(l);
      continue;
    }
    checked_table = false;
    if (l.rfind("```", 0) == 0 || l.rfind("    ", 0) == 0) {
      if (l.rfind("```", 0) == 0) fenced = !fenced;
      result.push_back(l);
      continue;
    }
    // Inline values.
    std::string rebuilt, rest = l, stripped;
    while (std::regex_search(rest, m, value)) {
      std::string fresh = m[2];
      try {
        fresh = inline_value(m[1], d);
      } catch (const std::exception& e) {
        out.problems.push_back(where + ": inline value '" + m[1].str() + "': " + e.what());
      }
      if (fresh != m[2].str())
        out.stale.push_back(fmt::format("{}: value {} is stale: README has {}, the data give {}", where, m[1].str(), m[2].str(), fresh));
      rebuilt += m.prefix().str() + "<!--=" + m[1].str() + "-->" + fresh + "<!--/-->";
      stripped += m.prefix().str();
      rest = m.suffix();
    }
    rebuilt += rest;
    stripped += rest;
    result.push_back(rebuilt);
    if (last_run_section && !fenced) {
      // A typed number in a last-run section: digits outside code spans and inline values.
      std::string plain;
      bool code = false;
      for (char c : stripped) {
        if (c == '`') code = !code;
        else if (!code) plain += c;
      }
      if (const std::string n = typed_measurement(plain); !n.empty())
        out.problems.push_back(where + ": a number typed in a last-run section (\"" + n + "\": make it an inline value or a generated block): " + l);
    }
  }
  std::string joined;
  for (const auto& r : result) joined += r + "\n";
  out.text = joined;
  out.changed = joined != text;
  return out;
}

}  // namespace rot::reports

// The regression gate: key figures of the quick studies against reports/baseline.json.
// The margins and their justification (also in reports/README.md):
//  - accuracy maxima (max error in u over the inputs, per scalar and operation, worst regime):
//    deterministic for a fixed seed and a fixed build, so only a build change (compiler,
//    FMA contraction, libm) moves them, by a fraction of an ulp on single inputs. Margin:
//    5 % relative, at least 0.25 u.
//  - NaN counts: no margin; any new NaN fails.
//  - the drift fits of the angle error (drift_fits.csv, metric angle_u): the exponent and
//    the constant c of c·√N·u, per (scalar, representation, policy, generator). The gate
//    runs them on `study drift --preset gate` (10^5 steps, 4 seeds), deterministic for a
//    fixed seed and build. Two-sided: a constant that moves down beyond the margin fails
//    too ("changed"), since a deterministic drift constant that moves by half means that
//    the numerics changed (5c857c4 changed normalize and the gate, seeing a 2000-step
//    "improvement", let the renormalized quaternion's drift double at 10^6 steps;
//    studies/drift/README.md). Margins: c_sqrtN kCsqrtNMargin relative, exponent
//    kExponentMargin relative; their derivation is at the constants below.
//  - angle error and defects at the largest N, maximum over the seeds: the same perturbation
//    argument, with a seed-to-seed scatter of 2–3× in a single chain's value; the maximum
//    over seeds is steadier. Margin: 100 % relative (a doubling fails), at least 2 u of the
//    scalar (defects that are exactly 0 with a renormalization policy).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "rot_reports/report.hpp"

namespace rot::reports {
namespace {

using Json = nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The drift fits' margins (two-sided). The gate's sample is deterministic: the same build
// gives the same bytes, so a margin only has to absorb a build change (compiler, FMA
// contraction, libm) that alters some roundings of the steps, which perturbs the chains like
// a change of seed. Measured (studies/drift/README.md, "The report gate on drift"): over 3
// disjoint groups of the gate's 8 seeds (seeds 1–24), each group's c_sqrtN lies within 8 % of
// the 24 seeds' and its exponent within 7 %. 25 % sits three times above that and below the
// 1.5× change (+50 %, or −33 % for ÷1.5) the gate must catch.
constexpr double kCsqrtNMargin = 0.25;
constexpr double kExponentMargin = 0.25;
constexpr const char* kCsqrtNWhy =
    "drift constant c_sqrtN: 25 % relative either way; a change of 1.5x fails, disjoint groups of the gate's 8 seeds agree within 8 %";
constexpr const char* kExponentWhy =
    "drift exponent: 25 % relative either way; a change of 1.5x fails, disjoint groups of the gate's 8 seeds agree within 7 %";

double unit_roundoff(const std::string& scalar) {
  if (scalar == "float") return std::ldexp(1.0, -24);
  if (scalar == "double") return std::ldexp(1.0, -53);
  if (scalar == "long-double" || scalar == "long double" || scalar == "long_double") return std::ldexp(1.0, -64);
  return 0.0;
}

// A study configuration as its sidecar records it, to refuse comparing a default run
// against the quick baseline.
Json configuration(const Dataset& d) {
  Json c = Json::object();
  for (const auto& [study, side] : d.sidecars) {
    if (study != "drift" && study != "accuracy") continue;  // the studies the key figures come from
    for (const char* k : {"preset", "configuration", "config"})
      if (side.contains(k)) {
        c[study] = side[k];
        // The number of worker threads does not change what a study computes (same seed,
        // same bytes), and differs between machines: not part of the fingerprint.
        if (c[study].is_object()) c[study].erase("threads");
        break;
      }
  }
  return c;
}

}  // namespace

bool BaselineCheck::failed() const {
  if (!problems.empty()) return true;
  return std::any_of(lines.begin(), lines.end(),
                     [](const Line& l) { return l.status == "worse" || l.status == "changed" || l.status == "missing"; });
}

std::vector<KeyFigure> key_figures(const Dataset& data) {
  std::vector<KeyFigure> out;
  // accuracy: worst regime per (scalar, operation, algorithm), for max_u and backward_max_u;
  // NaN counts summed over regimes (a count of NaN results).
  std::map<std::string, double> worst;
  std::map<std::string, double> nans;
  for (const auto& r : data.accuracy) {
    if (r.metric == "max_u" || r.metric == "backward_max_u") {
      const std::string key = fmt::format("accuracy.{}/{}/{}/{}", r.metric, r.scalar, r.operation, r.algorithm);
      const double v = std::isnan(r.value) ? kInf : r.value;
      worst[key] = worst.count(key) ? std::max(worst[key], v) : v;
    }
    if (r.metric == "nan_count") nans[fmt::format("accuracy.nan_count/{}/{}/{}", r.scalar, r.operation, r.algorithm)] += r.value;
  }
  for (const auto& [k, v] : worst)
    out.push_back({k, v, 0.05, 0.25, "u", "accuracy maximum: deterministic for a fixed seed; 5 % relative, at least 0.25 u"});
  for (const auto& [k, v] : nans) out.push_back({k, v, 0.0, 0.0, "count", "NaN results: none may appear"});

  // fitted exponents and constants of the angle error (angle_rad has the same fit: the
  // same series divided by u)
  for (const auto& f : data.drift_fits)
    if (f.metric == "angle_u") {
      const std::string tail = fmt::format("{}/{}/{}/{}/{}", f.scalar, f.representation, f.policy, f.generator, f.metric);
      out.push_back({"drift.exponent/" + tail, f.exponent, kExponentMargin, 0.0, "1", kExponentWhy, true});
      out.push_back({"drift.c_sqrtN/" + tail, f.c_sqrtN, kCsqrtNMargin, 0.0, "u", kCsqrtNWhy, true});
    }

  // angle error and defects at the largest N of each chain: maximum over the seeds
  std::map<std::tuple<std::string, std::string, std::string, std::string, std::string>, std::map<double, double>> at;
  for (const auto& r : data.drift) {
    if (r.metric != "angle_u" && r.metric != "ortho_defect" && r.metric != "det_defect" && r.metric != "norm_defect") continue;
    auto& by_step = at[{r.scalar, r.representation, r.policy, r.generator, r.metric}];
    const double v = std::isnan(r.value) ? kInf : r.value;
    by_step[r.step] = by_step.count(r.step) ? std::max(by_step[r.step], v) : v;
  }
  for (const auto& [key, by_step] : at) {
    const auto& [scalar, rep, policy, gen, metric] = key;
    const auto& [step, v] = *by_step.rbegin();
    const double floor = metric == "angle_u" ? 2.0 : 2.0 * unit_roundoff(scalar);
    out.push_back({fmt::format("drift.{}@N={:.0f}/{}/{}/{}/{}", metric, step, scalar, rep, policy, gen), v, 1.0, floor,
                   metric == "angle_u" ? "u" : "1", "value at the largest N, max over seeds: a doubling fails, at least 2 u"});
  }
  return out;
}

nlohmann::json baseline_json(const Dataset& data) {
  Json j;
  j["what"] = "Key figures of the default quick studies for `rotcheck report --check-baseline` (reports/README.md). "
              "A figure is worse when value > baseline + max(margin_rel * |baseline|, margin_abs); lower is better, "
              "except for a two_sided figure, which fails as changed when value < baseline - that margin.";
  j["schema_version"] = 1;
  j["configuration"] = configuration(data);
  Json figures = Json::object();
  for (const auto& k : key_figures(data)) {
    Json f;
    f["value"] = std::isfinite(k.value) ? Json(k.value) : Json(k.value > 0 ? "inf" : "nan");
    f["margin_rel"] = k.margin_rel;
    f["margin_abs"] = k.margin_abs;
    f["unit"] = k.unit;
    f["why"] = k.why;
    if (k.two_sided) f["two_sided"] = true;
    figures[k.key] = f;
  }
  j["figures"] = figures;
  return j;
}

BaselineCheck check_baseline(const Dataset& data, const std::filesystem::path& baseline_file) {
  BaselineCheck check;
  std::ifstream in(baseline_file);
  if (!in) {
    check.problems.push_back(baseline_file.string() + ": cannot be read (create it with --update-baseline)");
    return check;
  }
  Json base;
  try {
    std::stringstream s;
    s << in.rdbuf();
    base = Json::parse(s.str());
  } catch (const std::exception& e) {
    check.problems.push_back(baseline_file.string() + ": not valid JSON (" + e.what() + ")");
    return check;
  }
  if (!base.is_object() || !base.contains("figures") || !base["figures"].is_object() || base.value("schema_version", 0) != 1) {
    check.problems.push_back(baseline_file.string() + ": not a baseline of schema 1 (no \"figures\" object)");
    return check;
  }
  const Json now_config = configuration(data);
  if (base.contains("configuration") && base["configuration"] != now_config)
    check.problems.push_back(fmt::format(
        "{}: the baseline was made from another study configuration ({}) than this run ({}); compare like with like",
        baseline_file.string(), base["configuration"].dump(), now_config.dump()));
  auto to_number = [](const Json& v) {
    if (v.is_number()) return v.get<double>();
    if (v == "inf") return static_cast<double>(kInf);
    return std::nan("");
  };
  std::map<std::string, KeyFigure> now;
  for (auto& k : key_figures(data)) now[k.key] = k;
  for (const auto& [key, f] : base["figures"].items()) {
    BaselineCheck::Line line{key, to_number(f.value("value", Json())), 0, 0, ""};
    line.allowed = std::max(f.value("margin_rel", 0.0) * std::fabs(line.base), f.value("margin_abs", 0.0));
    const auto it = now.find(key);
    if (it == now.end()) {
      line.status = "missing";
      line.value = std::nan("");
    } else {
      line.value = it->second.value;
      if (!(line.value <= line.base + line.allowed)) line.status = "worse";  // NaN is worse
      else if (line.value < line.base - line.allowed) line.status = f.value("two_sided", false) ? "changed" : "better";
      else line.status = "same";
      now.erase(it);
    }
    check.lines.push_back(line);
  }
  for (const auto& [key, k] : now) check.lines.push_back({key, std::nan(""), k.value, 0, "new"});
  return check;
}

}  // namespace rot::reports

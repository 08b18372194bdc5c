// Internal to rot_reports: what the report section and the README block of a recorded long
// drift sweep compute from it (Dataset::sweep_fits, sweep_runs, sweep): the growth law of each
// configuration by a stated rule, and the cost per step, per chain family and projected to
// longer chains on more nodes. One place, so that studies/drift/SWEEP.md and the report agree.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "common/fit.hpp"
#include "rot_reports/report.hpp"

namespace rot::reports::detail {

// The rule: the fitted exponent of the angle (mean over seeds) within 0.1 of ½ is a random
// walk (√N); at 0.9 or above it is coherent (N); in between neither law holds.
inline std::string sweep_law(double exponent) {
  if (std::fabs(exponent - 0.5) <= 0.1) return "√N";
  if (exponent >= 0.9) return "N";
  return "neither";
}

struct SweepCost {
  std::string generator, scalar, representation;
  int families = 0;
  double reference_ns = 0, check_ns = 0, chains_ns = 0;  // mean ns per step over the families
  double steps = 0;                                      // N of the sweep
  double family_seconds() const { return (reference_ns + chains_ns) * steps * 1e-9; }
};

inline std::vector<SweepCost> sweep_costs(const Dataset& d) {
  std::map<std::tuple<std::string, std::string, std::string>, SweepCost> acc;
  for (const auto& [gen, j] : d.sweep_runs) {
    const double steps = j.contains("configuration") ? j["configuration"].value("steps", 0.0) : 0.0;
    if (!j.contains("run") || !j["run"].contains("timing") || !j["run"]["timing"].is_array()) continue;
    for (const auto& t : j["run"]["timing"]) {
      SweepCost& c = acc[{gen, t.value("scalar", std::string("?")), t.value("representation", std::string("?"))}];
      c.generator = gen;
      c.scalar = t.value("scalar", std::string("?"));
      c.representation = t.value("representation", std::string("?"));
      c.steps = steps;
      c.families += 1;
      c.reference_ns += t.value("reference_ns_per_step", 0.0);
      c.check_ns += t.value("check_ns_per_step", 0.0);
      if (t.contains("chain_ns_per_step") && t["chain_ns_per_step"].is_object())
        for (const auto& [k, v] : t["chain_ns_per_step"].items()) c.chains_ns += v.get<double>();
    }
  }
  std::vector<SweepCost> out;
  for (auto& [k, c] : acc) {
    c.reference_ns /= c.families;
    c.check_ns /= c.families;
    c.chains_ns /= c.families;
    out.push_back(c);
  }
  return out;
}

// CPU seconds of the whole sweep at its N (the self-check runs on the first 10^5 steps only:
// included as such), and the number of chain families (the sweep's largest parallelism).
inline std::pair<double, int> sweep_total(const std::vector<SweepCost>& costs) {
  double cpu = 0;
  int families = 0;
  for (const auto& c : costs) {
    cpu += c.families * (c.family_seconds() + c.check_ns * std::min(c.steps, 1e5) * 1e-9);
    families += c.families;
  }
  return {cpu, families};
}

// Wall time of F families of mean length t seconds on P parallel slots: ⌈F/P⌉·t.
inline double sweep_wall(int families, double mean_family_seconds, int slots) {
  return std::ceil(double(families) / std::max(1, slots)) * mean_family_seconds;
}

inline std::string human_seconds(double s) {
  if (!std::isfinite(s)) return "?";
  if (s < 120) return fmt::format("{:.0f} s", s);
  if (s < 7200) return fmt::format("{:.0f} min", s / 60);
  if (s < 172800) return fmt::format("{:.1f} h", s / 3600);
  return fmt::format("{:.1f} days", s / 86400);
}

// The growth-law rows (metric angle_u), in reading order: generator, scalar, representation,
// policy, seeds, exponent mean [min, max], c_sqrtN [min, max], the law.
inline std::vector<std::vector<std::string>> sweep_law_rows(const Dataset& d) {
  static const std::map<std::string, int> scalar_rank{{"float", 0}, {"double", 1}, {"long-double", 2}};
  std::vector<const DriftFitRow*> fits;
  for (const auto& f : d.sweep_fits)
    if (f.metric == "angle_u") fits.push_back(&f);
  auto rank = [&](const std::string& s) { return scalar_rank.count(s) ? scalar_rank.at(s) : 9; };
  std::stable_sort(fits.begin(), fits.end(), [&](const DriftFitRow* a, const DriftFitRow* b) {
    return std::tuple(a->generator, rank(a->scalar), a->representation, a->policy) <
           std::tuple(b->generator, rank(b->scalar), b->representation, b->policy);
  });
  std::vector<std::vector<std::string>> rows;
  for (const DriftFitRow* f : fits)
    rows.push_back({f->generator, f->scalar, f->representation, f->policy, fmt::format("{:.0f}", f->seeds),
                    fmt::format("{:.2f} [{:.2f}, {:.2f}]", f->exponent, f->exponent_min, f->exponent_max),
                    fmt::format("{:.3g} [{:.3g}, {:.3g}]", f->c_sqrtN, f->c_sqrtN_min, f->c_sqrtN_max), sweep_law(f->exponent)});
  return rows;
}

// One sentence per generator: how many configurations follow each law, and which do not follow √N.
inline std::vector<std::string> sweep_law_summary(const Dataset& d) {
  std::map<std::string, std::map<std::string, int>> count;
  std::map<std::string, std::vector<std::string>> off;
  for (const auto& f : d.sweep_fits) {
    if (f.metric != "angle_u") continue;
    const std::string law = sweep_law(f.exponent);
    ++count[f.generator][law];
    if (law != "√N")
      off[f.generator].push_back(fmt::format("{} {} {} ({:.2f})", f.scalar, f.representation, f.policy, f.exponent));
  }
  std::vector<std::string> out;
  for (const auto& [gen, c] : count) {
    int total = 0;
    for (const auto& [law, n] : c) total += n;
    std::string line = fmt::format("{}: {} of {} configurations grow like √N", gen, c.count("√N") ? c.at("√N") : 0, total);
    if (c.count("N")) line += fmt::format(", {} like N", c.at("N"));
    if (c.count("neither")) line += fmt::format(", {} like neither", c.at("neither"));
    if (off.count(gen)) {
      line += " — not √N: ";
      for (std::size_t i = 0; i < off.at(gen).size(); ++i) line += (i ? ", " : "") + off.at(gen)[i];
    }
    out.push_back(line + ".");
  }
  return out;
}

// ---- where the law starts and stops: the growth of the seeds' RMS per stretch of N ----------
// For a random walk it is the RMS over seeds that grows exactly like c·√N (each seed's error
// is one draw of it); its log–log slope is read over the checkpoints in [lo, hi].
struct SweepGrowth {
  std::string generator, scalar, representation, policy;
  int seeds = 0;                      // seeds present at every checkpoint used
  std::vector<double> decade_slope;   // slope over [10^k, 10^(k+1)], k = 1 … ; NaN where undefined
  std::vector<double> tail_slope;     // slope over the two decades [10^k, 10^(k+2)], k = 1 …
  double n_max = 0;
  std::string tail_law;               // the rule over the last two decades
  int law_from = 0;                   // smallest k such that every two-decade window from 10^k' (k' ≥ k) gives tail_law; 0: none
  std::map<double, double> rms;       // N → the seeds' RMS angle error in u (checkpoints every seed has)
};

inline double sweep_slope(const std::map<double, double>& rms, double lo, double hi) {
  std::vector<double> n, v;
  for (const auto& [x, y] : rms)
    if (x >= lo * (1 - 1e-12) && x <= hi * (1 + 1e-12)) {
      n.push_back(x);
      v.push_back(y);
    }
  const rot::studies::LineFit f = rot::studies::loglog_fit(n, v);  // the drift study's own fit
  return f.points >= 2 ? f.slope : std::nan("");
}

inline std::vector<SweepGrowth> sweep_growth(const Dataset& d) {
  static const std::map<std::string, int> scalar_rank{{"float", 0}, {"double", 1}, {"long-double", 2}};
  using Key = std::tuple<std::string, int, std::string, std::string, std::string>;  // gen, scalar rank, rep, policy, scalar
  std::map<Key, std::map<double, std::vector<double>>> by;
  for (const auto& p : d.sweep_points) {
    const int rank = scalar_rank.count(p.scalar) ? scalar_rank.at(p.scalar) : 9;
    by[{p.generator, rank, p.representation, p.policy, p.scalar}][p.step].push_back(p.value);
  }
  std::vector<SweepGrowth> out;
  for (const auto& [k, pts] : by) {
    SweepGrowth g{std::get<0>(k), std::get<4>(k), std::get<2>(k), std::get<3>(k), 0, {}, {}, 0, "", 0, {}};
    std::size_t most = 0;
    for (const auto& [n, v] : pts) most = std::max(most, v.size());
    std::map<double, double> rms;
    for (const auto& [n, v] : pts) {
      if (v.size() != most) continue;  // a checkpoint some seeds lack is left out
      double ss = 0;
      for (double x : v) ss += x * x;
      rms[n] = std::sqrt(ss / double(v.size()));
    }
    g.seeds = int(most);
    g.rms = rms;
    g.n_max = rms.empty() ? 0 : rms.rbegin()->first;
    for (int e = 1; std::pow(10.0, e + 1) <= g.n_max * (1 + 1e-12); ++e) g.decade_slope.push_back(sweep_slope(rms, std::pow(10.0, e), std::pow(10.0, e + 1)));
    for (int e = 1; std::pow(10.0, e + 2) <= g.n_max * (1 + 1e-12); ++e) g.tail_slope.push_back(sweep_slope(rms, std::pow(10.0, e), std::pow(10.0, e + 2)));
    if (!g.tail_slope.empty() && std::isfinite(g.tail_slope.back())) {
      g.tail_law = sweep_law(g.tail_slope.back());
      int from = int(g.tail_slope.size());
      while (from >= 1 && std::isfinite(g.tail_slope[std::size_t(from - 1)]) && sweep_law(g.tail_slope[std::size_t(from - 1)]) == g.tail_law) --from;
      g.law_from = from + 1;  // windows are indexed from k = 1
    }
    out.push_back(std::move(g));
  }
  return out;
}

inline std::string power_of_ten(int k) {
  static const char* sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  return k >= 0 && k <= 9 ? std::string("10") + sup[k] : fmt::format("10^{}", k);
}

// Rows: generator, scalar, representation, policy, seeds, slope per decade…, the law of the last
// two decades, and from where on it holds.
inline std::vector<std::vector<std::string>> sweep_growth_rows(const Dataset& d, std::vector<std::string>& head) {
  const auto gs = sweep_growth(d);
  std::size_t decades = 0;
  for (const auto& g : gs) decades = std::max(decades, g.decade_slope.size());
  head = {"generator", "scalar", "representation", "policy", "seeds"};
  for (std::size_t k = 0; k < decades; ++k) head.push_back(power_of_ten(int(k) + 1) + "–" + power_of_ten(int(k) + 2));
  head.push_back("last two decades");
  head.push_back("holds from N =");
  std::vector<std::vector<std::string>> rows;
  for (const auto& g : gs) {
    std::vector<std::string> r{g.generator, g.scalar, g.representation, g.policy, fmt::format("{}", g.seeds)};
    for (std::size_t k = 0; k < decades; ++k)
      r.push_back(k < g.decade_slope.size() && std::isfinite(g.decade_slope[k]) ? fmt::format("{:.2f}", g.decade_slope[k]) : "–");
    r.push_back(g.tail_law.empty() ? "–" : fmt::format("{} ({:.2f})", g.tail_law, g.tail_slope.back()));
    r.push_back(g.law_from ? power_of_ten(g.law_from) : "–");
    rows.push_back(r);
  }
  return rows;
}

// One sentence per generator: the law of the last two decades, counted; the configurations
// that are not √N there, grouped by their law and from where it holds (their slope in
// brackets); and from where √N holds in the others, counted per onset.
inline std::vector<std::string> sweep_growth_summary(const Dataset& d) {
  struct Gen {
    std::map<std::string, int> count;
    std::map<std::pair<std::string, int>, std::vector<std::string>> off;  // (law, from) → names
    std::map<int, int> walk_from;                                          // from → configurations
    double n_max = 0;
  };
  std::map<std::string, Gen> by;
  for (const auto& g : sweep_growth(d)) {
    if (g.tail_law.empty()) continue;
    Gen& x = by[g.generator];
    ++x.count[g.tail_law];
    x.n_max = g.n_max;
    if (g.tail_law == "√N")
      ++x.walk_from[g.law_from];
    else
      x.off[{g.tail_law, g.law_from}].push_back(fmt::format("{} {} {} ({:.2f})", g.scalar, g.representation, g.policy, g.tail_slope.back()));
  }
  std::vector<std::string> out;
  for (const auto& [gen, x] : by) {
    int total = 0;
    for (const auto& [law, n] : x.count) total += n;
    const int top = int(std::lround(std::log10(x.n_max)));
    std::string line = fmt::format("{}, N = {}–{}: the seeds' RMS grows like √N in {} of {} configurations", gen, power_of_ten(top - 2),
                                   power_of_ten(top), x.count.count("√N") ? x.count.at("√N") : 0, total);
    if (x.count.count("N")) line += fmt::format(", like N in {}", x.count.at("N"));
    if (x.count.count("neither")) line += fmt::format(", like neither in {}", x.count.at("neither"));
    line += ".";
    for (const auto& [key, names] : x.off) {
      line += fmt::format(" {} from {}:", key.first, power_of_ten(key.second));
      for (std::size_t i = 0; i < names.size(); ++i) line += (i ? ", " : " ") + names[i];
      line += ".";
    }
    if (!x.walk_from.empty()) {
      line += " √N holds from";
      bool first = true;
      for (const auto& [from, n] : x.walk_from) {
        line += fmt::format("{} {} in {}", first ? "" : ",", power_of_ten(from), n);
        first = false;
      }
      line += ".";
    }
    out.push_back(line);
  }
  return out;
}

// The cost rows: generator, scalar, representation, families, reference ns/step, self-check
// ns/step, all policies' chains ns/step, one family at N.
inline std::vector<std::vector<std::string>> sweep_cost_rows(const Dataset& d) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& c : sweep_costs(d))
    rows.push_back({c.generator, c.scalar, c.representation, fmt::format("{}", c.families), fmt::format("{:.0f}", c.reference_ns),
                    fmt::format("{:.0f}", c.check_ns), fmt::format("{:.0f}", c.chains_ns), human_seconds(c.family_seconds())});
  return rows;
}

// The projection: CPU time of the sweep's families at N, 10·N and 100·N, and the wall time on
// K nodes of C CPUs each (C from sweep.json's node_cpus, else 2): ⌈F/(K·C)⌉ mean families.
inline std::vector<std::vector<std::string>> sweep_projection_rows(const Dataset& d, std::vector<std::string>& head) {
  const auto costs = sweep_costs(d);
  const auto [cpu, families] = sweep_total(costs);
  const int cpus = d.sweep && d.sweep->contains("node_cpus") ? (*d.sweep)["node_cpus"].get<int>() : 2;
  const double steps = costs.empty() ? 0 : costs.front().steps;
  const std::vector<int> nodes{1, 4, 16, 48};
  head = {"N", "CPU time (families × N)", "one family (mean)"};
  for (int k : nodes) head.push_back(fmt::format("wall on {} node{} × {} CPUs", k, k > 1 ? "s" : "", cpus));
  std::vector<std::vector<std::string>> rows;
  if (families == 0) return rows;
  for (double scale : {1.0, 10.0, 100.0}) {
    const double total = cpu * scale, mean = total / families;
    std::vector<std::string> r{fmt::format("{:.0e}", steps * scale), human_seconds(total), human_seconds(mean)};
    for (int k : nodes) r.push_back(human_seconds(sweep_wall(families, mean, k * cpus)));
    rows.push_back(r);
  }
  return rows;
}

inline std::string markdown_table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows) {
  std::string out = "|";
  for (const auto& h : head) out += " " + h + " |";
  out += "\n|";
  for (std::size_t i = 0; i < head.size(); ++i) out += " --- |";
  out += "\n";
  for (const auto& r : rows) {
    out += "|";
    for (const auto& c : r) out += " " + c + " |";
    out += "\n";
  }
  return out;
}

}  // namespace rot::reports::detail

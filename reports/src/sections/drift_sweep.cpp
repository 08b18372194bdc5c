// The recorded long drift sweep (drift-sweep/: studies/drift/last-run/drift-sweep, SWEEP.md;
// issue 17): growth law per configuration with its seed spread, cost per step and per chain,
// and what longer chains would cost on more nodes (sweep.hpp computes all of it).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "../figure.hpp"
#include "../sweep.hpp"
#include "common.hpp"

namespace rot::reports::detail {

Section drift_sweep_section(const Dataset& d) {
  if (d.sweep_fits.empty() && d.sweep_runs.empty()) return {};  // no recorded sweep: no section
  Section s{"drift-sweep", "Drift sweep: long chains, many seeds, through Slurm", {}};
  // What ran, from the merged sidecars (and tools/drift-sweep-on-local-slurm.sh's sweep.json
  // when it was written): steps, seeds, policies, generators, the shards' time.
  std::string how, gens;
  double shard_seconds = 0;
  int shards = 0;
  const Json* config = nullptr;
  for (const auto& [g, j] : d.sweep_runs) {
    gens += (gens.empty() ? "" : ", ") + g;
    if (!config) config = json_path(j, "configuration");
    if (const Json* m = json_path(j, "run.merged_from"); m && m->is_array())
      for (const auto& x : *m) {
        shard_seconds += x.value("seconds", 0.0);
        ++shards;
      }
  }
  if (config) {
    std::string policies;
    if (const Json* p = json_path(*config, "policies"); p && p->is_array())
      for (const auto& x : *p) policies += (policies.empty() ? "" : ", ") + x.get<std::string>();
    how = fmt::format(" Recorded: {} steps, {} seeds per configuration, policies {}; generators merged: {}; {} shards ran {} in all "
                      "(tools/drift-sweep-on-local-slurm.sh: `rotcheck study drift --plan slurm` on a throw-away one-node Slurm{}).",
                      json_path(*config, "steps") ? fmt::format("{:.0e}", json_path(*config, "steps")->get<double>()) : std::string("?"), show(json_path(*config, "seeds")), policies, gens, shards,
                      human_seconds(shard_seconds),
                      d.sweep ? ", " + human_seconds(d.sweep->value("wall_seconds", std::nan(""))) + " of wall time" : std::string());
  }
  s.paragraph("The drift study's question at a scale one run on one machine does not reach: every configuration's angle error "
              "against N, fitted per seed; law by the rule |exponent − ½| ≤ 0.1: √N (random walk), exponent ≥ 0.9: N "
              "(coherent), else neither." + how);
  for (const auto& line : sweep_law_summary(d)) s.paragraph(line);
  Table t{"drift-sweep-laws", "Growth of the angle error per configuration (drift-sweep/*/drift_fits.csv, metric angle_u)",
          "exponent: log–log slope over the checkpoints, mean over the seeds, [min, max] over them; c: the constant of c·√N·u.",
          {"generator", "scalar", "representation", "policy", "seeds", "exponent", "c", "law"}, {}};
  for (const auto& r : sweep_law_rows(d)) {
    std::vector<Cell> row;
    for (std::size_t i = 0; i < r.size(); ++i) row.push_back({r[i], i >= 4 && i <= 6 ? "num" : ""});
    t.rows.push_back(row);
  }
  t.place = Table::Place::folded;
  s.table(std::move(t));
  // summary.md gets one line per generator instead of the whole table (24 rows per generator).
  Table ts{"drift-sweep-law-summary", "Growth laws of the drift sweep, per generator", "the rule: |exponent − ½| ≤ 0.1 √N, ≥ 0.9 N.",
           {"generator: configurations by law"}, {}};
  for (const auto& line : sweep_law_summary(d)) ts.rows.push_back({{line}});
  ts.place = Table::Place::summary;
  ts.in_summary = true;
  s.table(std::move(ts));
  // Where the law starts and stops (drift_angle_u.csv: every seed at every checkpoint).
  if (!d.sweep_points.empty()) {
    s.paragraph("Where √N starts and where it breaks: the log–log slope of the seeds' RMS angle error (the quantity a random walk "
                "makes grow exactly like c·√N) over each decade of N, and over the last two decades, with the same rule; "
                "“holds from” is the smallest 10^k from which every two-decade window [10^k′, 10^(k′+2)], k′ ≥ k, gives that law.");
    for (const auto& line : sweep_growth_summary(d)) s.paragraph(line);
    std::vector<std::string> head;
    const auto rows = sweep_growth_rows(d, head);
    Table g{"drift-sweep-growth", "Growth of the seeds' RMS angle error per decade of N (drift-sweep/*/drift_angle_u.csv)",
            "slope of log RMS against log N over the checkpoints of each decade; ½ is a random walk, 1 a coherent drift.", head, {}};
    for (const auto& r : rows) {
      std::vector<Cell> row;
      for (std::size_t i = 0; i < r.size(); ++i) row.push_back({r[i], i >= 4 && i + 2 < r.size() ? "num" : ""});
      g.rows.push_back(row);
    }
    g.place = Table::Place::folded;
    s.table(std::move(g));
    // The figure: RMS / √N against N, one panel per generator, double (float and long double
    // are in the table): flat is a random walk, a rise of slope ½ a coherent drift.
    Figure f{"drift-sweep-growth", "The seeds' RMS angle error divided by √N, in u, against N (double)", "", {}, 3, 1180, 420};
    f.shared_key = true;
    static const std::vector<std::string> policies{"none", "exact:1", "exact:100", "rescale"};
    std::map<std::string, Panel> panels;
    for (const auto& gr : sweep_growth(d)) {
      if (gr.scalar != "double") continue;
      Panel& p = panels.try_emplace(gr.generator, Panel{gr.generator, "N (steps)", "RMS angle error / (√N·u)", true, true, {}, {}, ""})
                     .first->second;
      const auto at = std::find(policies.begin(), policies.end(), gr.policy);
      Series se{gr.representation + " " + gr.policy, {}, {}, {}, {}, "linespoints", int(at - policies.begin()),
                gr.representation == "matrix" ? 1 : 2};
      for (const auto& [n, v] : gr.rms)
        if (v > 0) {
          se.x.push_back(n);
          se.y.push_back(v / std::sqrt(n));
        }
      p.series.push_back(std::move(se));
    }
    for (auto& [gen, p] : panels) f.panels.push_back(std::move(p));
    f.caption = "What to look at: a flat line is √N (a random walk); a line rising with slope ½ on these axes is N (coherent). "
                "Solid: matrices, dashed: quaternions; colour: the renormalization policy.";
    if (!f.panels.empty()) s.figure(std::move(f));
    Table gs{"drift-sweep-growth-summary", "Where the drift sweep's √N law holds and breaks, per generator",
             "the seeds' RMS over the last two decades; the rule: |slope − ½| ≤ 0.1 √N, ≥ 0.9 N.", {"generator: where √N holds"}, {}};
    for (const auto& line : sweep_growth_summary(d)) gs.rows.push_back({{line}});
    gs.place = Table::Place::summary;
    gs.in_summary = true;
    s.table(std::move(gs));
  }
  Table c{"drift-sweep-cost", "Cost per step and per chain family (drift.json run.timing of the merged shards)",
          "reference: the 256-bit MPFR chain, shared by the policies of a family; self-check: the 320-bit run over the first "
          "10^5 steps; chains: all policies together.",
          {"generator", "scalar", "representation", "families", "reference ns/step", "self-check ns/step", "chains ns/step", "one family at N"},
          {}};
  for (const auto& r : sweep_cost_rows(d)) {
    std::vector<Cell> row;
    for (std::size_t i = 0; i < r.size(); ++i) row.push_back({r[i], i >= 3 ? "num" : ""});
    c.rows.push_back(row);
  }
  s.table(std::move(c));
  std::vector<std::string> head;
  const auto proj = sweep_projection_rows(d, head);
  Table p{"drift-sweep-projection", "What longer chains cost: the same families at 10× and 100× the steps",
          "linear in N (each step costs the same); wall time = ⌈families / (nodes × CPUs)⌉ × one family: the families are the "
          "unit of parallel work, so more slots than families do not help.",
          head, {}};
  for (const auto& r : proj) {
    std::vector<Cell> row;
    for (const auto& x : r) row.push_back({x, "num"});
    p.rows.push_back(row);
  }
  p.in_summary = true;
  s.table(std::move(p));
  return s;
}

}  // namespace rot::reports::detail

// Reynolds 2020 reproduced (study reynolds: reynolds.json, reynolds_compare.csv; issue 17).
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "../figure.hpp"
#include "common.hpp"
#include "../reynolds_summary.hpp"

namespace rot::reports::detail {

namespace {

double u_of_series(const std::string& s) { return unit_roundoff(s.find("double") != std::string::npos ? "double" : "float"); }

}  // namespace

Section reynolds_section(const Dataset& d) {
  Section s{"reynolds", "Reynolds 2020 reproduced: composing uniform random rotations, his figures beside ours", {}};
  const Json* side = d.sidecars.count("reynolds") ? &d.sidecars.at("reynolds") : nullptr;
  if (!side && d.reynolds_compare.empty()) {
    s.paragraph("The Reynolds study did not run (reynolds.json and reynolds_compare.csv are missing): run rotcheck study "
                "reynolds --out DIR (make reynolds records it in studies/reynolds/last-run).");
    return s;
  }
  std::string provenance;
  if (side)
    provenance = fmt::format(" Run: commit {}, {}, {} s on {} threads; generator {}; budget 2^{} trials per level, +{} per record.",
                             show(json_path(*side, "git_revision")), show(json_path(*side, "run.started_utc")),
                             g3(json_path(*side, "run.seconds") ? json_path(*side, "run.seconds")->get<double>() : std::nan("")),
                             show(json_path(*side, "run.threads")), show(json_path(*side, "configuration.generator")),
                             show(json_path(*side, "configuration.budget_log2")), show(json_path(*side, "configuration.extension")));
  s.paragraph("M. B. Reynolds, “Error growth of composing rotations” (2020): n = 2^x uniform random rotations composed onto "
              "Q = 1 and then undone with their conjugates, 2n − 1 products whose exact result is the identity (R·R* = |R|², "
              "A·Aᵀ symmetric: the rounding of the inputs cancels exactly, so no high-precision reference is needed). His "
              "program takes, at each level, the MAXIMUM angle over (2^26 − 1)/2^x trials plus 256 more at each new record; "
              "the study runs the same schedule with rot's products and reports that maximum beside the RMS over the same "
              "trials (the drift study's statistic). His published arrays: data/reynolds2020." + provenance);

  const std::vector<ReynoldsPair> pairs = reynolds_pairs(d);
  Table t{"reynolds-compare", "Ours against his, level by level (reynolds_compare.csv)",
          "ratio: our maximum / his published value at the same level (same number of products); median and range over "
          "the levels x = 1 … 16. same arithmetic: his trace was built without FMA contraction, like rot on x86-64 "
          "(his other traces: clang -O3 -ffast-math -march=haswell). max/RMS: our maximum over the trials divided by "
          "our RMS, at the last level — the factor between his statistic and the drift study's.",
          {"ours", "his trace", "measure", "same arithmetic", "his value at the last level", "ours (max)", "ratio, median",
           "ratio, range", "ours (RMS)", "max/RMS"},
          {}};
  t.in_summary = true;
  for (const auto& p : pairs) {
    const ReynoldsRow* last = p.last;
    const bool angle = p.metric == "angle";
    auto val = [&](double v) { return angle ? fmt::format("{:.3g}°", v) : g3(v); };
    t.rows.push_back({{p.ours}, {p.his}, {angle ? "angle" : "norm error"}, {last->same_arithmetic ? "yes" : "no (FMA)"},
                      {val(last->his_value), "num"}, {val(last->our_max), "num"}, {f2(p.ratio_median), "num"},
                      {f2(p.ratio_min) + " – " + f2(p.ratio_max), "num"}, {std::isfinite(last->our_rms) ? val(last->our_rms) : "—", "num"},
                      {std::isfinite(last->our_rms) ? f2(last->our_max / last->our_rms) : "—", "num"}});
  }
  s.table(std::move(t));

  // The figure: angle in u against the number of products, his traces and ours (max, RMS);
  // one panel for quaternions, one for matrices (the normalized series is in the table only).
  Figure f{"reynolds-angle", "Angle left after the palindromic chain, in u, against the number of products", "", {}, 2, 1180, 460};
  // One legend strip under both panels: inside a panel the ten names covered the traces (the
  // page check in Chromium saw them over the plot area).
  f.shared_key = true;
  Panel pq{"quaternions", "products (2n − 1)", "angle error / u", true, true, {}, {}, ""};
  Panel pm{"matrices", "products (2n − 1)", "angle error / u", true, true, {}, {}, ""};
  constexpr double kRadPerDeg = 0.017453292519943295769236907684886;
  std::set<std::string> ours_drawn;
  int color = 0;
  for (const auto& pr : pairs) {
    const std::string &ours = pr.ours, &his = pr.his;
    const auto& rows = pr.rows;
    if (pr.metric != "angle" || ours.find("norm") != std::string::npos) continue;
    Panel& p = ours.rfind("matrix", 0) == 0 ? pm : pq;
    const double u = u_of_series(ours);
    Series h{"his " + his + (rows.front()->same_arithmetic ? "" : " (FMA)"), {}, {}, {}, {}, "linespoints", color++, 2};
    for (const ReynoldsRow* r : rows) {
      h.x.push_back(r->products);
      h.y.push_back(r->his_value * kRadPerDeg / u);
    }
    p.series.push_back(std::move(h));
    if (ours_drawn.insert(ours).second) {
      Series m{"ours " + ours + " (max)", {}, {}, {}, {}, "linespoints", color, 1};
      Series q{"ours " + ours + " (RMS)", {}, {}, {}, {}, "linespoints", color++, 3};
      for (const ReynoldsRow* r : rows) {
        m.x.push_back(r->products);
        m.y.push_back(r->our_max * kRadPerDeg / u);
        if (std::isfinite(r->our_rms)) {
          q.x.push_back(r->products);
          q.y.push_back(r->our_rms * kRadPerDeg / u);
        }
      }
      p.series.push_back(std::move(m));
      p.series.push_back(std::move(q));
    }
  }
  pq.guides = pm.guides = {{"sqrt(x)", "√N·u"}, {"x", "N·u"}};
  f.panels.push_back(std::move(pq));
  f.panels.push_back(std::move(pm));
  f.caption = "What to look at: our maxima (solid) lie on his traces (dashed) where the arithmetic is the same (no-fma; his "
              "FMA traces a little lower); our RMS over the same trials (dotted) lies below by the factor max/RMS of the table — "
              "what separates his constant (≈ 3·√N·u for quaternions) from the drift study's. Guides √N·u and N·u.";
  s.figure(std::move(f));
  return s;
}

}  // namespace rot::reports::detail

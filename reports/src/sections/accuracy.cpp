// Accuracy per operation and regime (study accuracy: accuracy.csv, accuracy_sweep.csv).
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

namespace {

using Key = std::tuple<std::string, std::string, std::string, std::string, std::string>;

// The Euler operations (12 sequences each) as one row of the overview: the kind of
// conversion and its sequence, or the operation itself and "".
std::pair<std::string, std::string> euler_group(const std::string& op) {
  for (const char* kind : {"quaternion_to_euler_", "matrix_to_euler_", "euler_to_quaternion_", "euler_to_matrix_"}) {
    const std::string k = kind;
    if (op.rfind(k, 0) == 0 && op.size() == k.size() + 3) return {k.substr(0, k.size() - 1) + " (worst of the sequences)", op.substr(k.size())};
  }
  return {op, ""};
}

struct Cellv {
  double ratio = 0, max_u = 0, floor_u = 0, inputs = 0;
  std::string op;  // the operation (the worst sequence's, for an Euler row)
};

// The at-a-glance view of the accuracy study: per scalar, a heatmap of rot's maximum error
// over the correctly rounded floor (operation × regime), and the worst cases in one table.
// The ratio is the only arithmetic: two numbers accuracy.csv wrote, divided for the colour.
void overview(Section& s, const Dataset& d, const std::map<Key, double>& v, const std::vector<std::string>& regime_list) {
  std::vector<std::string> regs;
  for (const auto& r : regime_list)
    if (r != "all") regs.push_back(r);
  std::set<std::string> scalars;
  std::vector<std::string> op_order;  // first appearance in accuracy.csv
  for (const auto& r : d.accuracy) {
    scalars.insert(r.scalar);
    if (r.algorithm == "rot" && r.operation.rfind("peers_", 0) != 0 &&
        std::find(op_order.begin(), op_order.end(), r.operation) == op_order.end())
      op_order.push_back(r.operation);
  }
  std::vector<std::string> rows;
  for (const auto& op : op_order) {
    const std::string g = euler_group(op).first;
    if (std::find(rows.begin(), rows.end(), g) == rows.end()) rows.push_back(g);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return (a.find("(worst of") != std::string::npos) < (b.find("(worst of") != std::string::npos);
  });
  struct Worst {
    std::string scalar, row, regime;
    Cellv c;
  };
  std::vector<Worst> worst;
  for (const auto& sc : sorted_unique(scalars, kScalarOrder)) {
    std::map<std::pair<std::string, std::string>, Cellv> cells;  // (row, regime)
    for (const auto& op : op_order)
      for (const auto& rg : regs) {
        const auto mx = v.find({sc, op, "rot", rg, "max_u"});
        const auto fl = v.find({sc, op, "correctly-rounded", rg, "max_u"});
        if (mx == v.end() || fl == v.end()) continue;
        const double inf = std::numeric_limits<double>::infinity();
        const double m = std::isnan(mx->second) ? inf : mx->second;  // no finite sample: the worst
        const double ratio = fl->second > 0 ? m / fl->second : m == 0 ? 1.0 : inf;
        const auto n = v.find({sc, op, "rot", rg, "count"});
        Cellv c{ratio, mx->second, fl->second, n == v.end() ? std::nan("") : n->second, op};
        auto [it, fresh] = cells.try_emplace({euler_group(op).first, rg}, c);
        if (!fresh && ratio > it->second.ratio) it->second = c;
      }
    if (cells.empty()) continue;
    // The regimes that apply to some operation of this scalar's rows.
    std::vector<std::string> cols;
    for (const auto& rg : regs)
      for (const auto& [k, c] : cells)
        if (k.second == rg) {
          cols.push_back(rg);
          break;
        }
    // ~100 px per regime column keeps the rotated regime names apart (the report test checks
    // that no two texts overlap), beside the row names and the colour box.
    Figure f{"accuracy-heatmap-" + sc, "", "", {}, 1, 320 + 100 * static_cast<int>(cols.size()), 0};
    f.title = "Accuracy at a glance — " + sc + ": rot's maximum error ÷ the correctly rounded floor, per operation and regime";
    f.row_height = 150 + 21 * static_cast<int>(rows.size());
    std::string tics = "set ytics (";
    for (std::size_t i = 0; i < rows.size(); ++i) tics += fmt::format("{}\"{}\" {}", i ? ", " : "", rows[i], i);
    tics += ") font \",10\" noenhanced\nset xtics (";
    for (std::size_t j = 0; j < cols.size(); ++j) tics += fmt::format("{}\"{}\" {}", j ? ", " : "", cols[j], j);
    tics += ") font \",10\" rotate by 40 right noenhanced\n";
    Panel p{"", "input regime (studies/accuracy/README.md)", "", false, false, {}, {},
            tics + fmt::format("set xrange [-0.5:{}]\nset yrange [{}:-0.5]\nunset key\nunset grid\nset tics scale 0\n"
                               "set palette defined (0 \"#f7f7f7\", 1 \"#fee8a8\", 2 \"#fdb863\", 4 \"#e66101\", 6 \"#8c0020\")\n"
                               "set cbrange [0:6]\nset cbtics (\"1\" 0, \"2\" 1, \"4\" 2, \"8\" 3, \"16\" 4, \"32\" 5, \"≥ 64\" 6)\n"
                               "set cblabel \"max error ÷ floor (both in u; log scale)\" noenhanced\nset colorbox user origin graph 1.02, graph 0 size character 2, graph 1\n"
                               "set rmargin 14\n",
                               cols.size() - 0.5, rows.size() - 0.5)};
    Series cellsr{"cells", {}, {}, {}, {}, "heatmap", 0, 1};
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < cols.size(); ++j) {
        const auto it = cells.find({rows[i], cols[j]});
        if (it == cells.end()) continue;
        const double r = it->second.ratio;
        cellsr.x.push_back(static_cast<double>(j));
        cellsr.y.push_back(static_cast<double>(i));
        cellsr.lo.push_back(std::isinf(r) ? 6.0 : std::clamp(std::log2(std::max(r, 1.0)), 0.0, 6.0));  // colour only
        cellsr.hi.push_back(std::isinf(r) ? 1e300 : r);
        worst.push_back({sc, rows[i], cols[j], it->second});
      }
    p.series.push_back(std::move(cellsr));
    f.panels.push_back(std::move(p));
    f.caption = "What to look at: a pale cell is as accurate as the correctly rounded result of the same inputs (ratio 1: "
                "nothing is left to gain); the darker, the further rot's worst case is above that floor. The number in a cell "
                "is the ratio of the two maxima accuracy.csv gives (algorithm rot over algorithm correctly-rounded, max_u, same "
                "regime); ∞ where the floor is exact and rot is not. An Euler row is the worst of its 12 sequences. Empty: "
                "the regime does not apply to that operation. The full per-regime tables are on their own page.";
    s.figure(std::move(f));
  }
  if (worst.empty()) return;
  std::stable_sort(worst.begin(), worst.end(), [](const Worst& a, const Worst& b) { return a.c.ratio > b.c.ratio; });
  Table t{"accuracy-worst", "The worst cases: the largest ratios of rot's maximum error to the correctly rounded floor",
          "ratio = max error ÷ floor (accuracy.csv, max_u of algorithms rot and correctly-rounded in the same regime); "
          "the twelve largest over every scalar, operation and regime.",
          {"scalar", "operation", "regime", "max error (u)", "floor (u)", "ratio", "inputs"}};
  t.in_summary = true;
  for (std::size_t i = 0; i < worst.size() && i < 12; ++i) {
    const Worst& w = worst[i];
    t.rows.push_back({{w.scalar}, {w.c.op, "rowhead"}, {w.regime}, {g3(w.c.max_u), "num"}, {g3(w.c.floor_u), "num"},
                      {std::isinf(w.c.ratio) ? "∞" : g3(w.c.ratio), "num"}, {count(w.c.inputs), "num"}});
  }
  s.table(std::move(t));
}

}  // namespace

Section accuracy_section(const Dataset& d) {
  Section s{"accuracy", "Accuracy of each operation, per regime, in units of u", {}};
  if (d.accuracy.empty() && d.accuracy_sweep.empty()) {
    s.paragraph("No accuracy data (see the problems at the top).");
    return s;
  }
  std::set<std::string> scalars, regimes;
  for (const auto& r : d.accuracy) {
    scalars.insert(r.scalar);
    regimes.insert(r.regime);
  }
  const auto regime_list = sorted_unique(regimes, {"all", "uniform"});
  // value lookup (scalar, op, alg, regime, metric) -> value
  std::map<Key, double> v;
  std::set<std::pair<std::string, std::string>> ops;
  for (const auto& r : d.accuracy) {
    v[{r.scalar, r.operation, r.algorithm, r.regime, r.metric}] = r.value;
    ops.insert({r.operation, r.algorithm});
  }
  overview(s, d, v, regime_list);
  // The goal's floor per (operation, metric): the correctly rounded reference's worst over the
  // regimes, in double (studies/accuracy: a library algorithm within 2u of it meets the goal).
  std::map<std::pair<std::string, std::string>, double> floor_of;
  for (const auto& r : d.accuracy)
    if (r.scalar == "double" && r.algorithm == "correctly-rounded" && r.regime != "all" && (r.metric == "max_u" || r.metric == "backward_max_u")) {
      double& f = floor_of[{r.operation, r.metric}];
      f = std::max(f, r.value);
    }
  s.paragraph("Each cell: maximum / 99.9th percentile of the error in units of u of the scalar, over the inputs "
                   "of that regime; for Euler outputs both the angle error (ill-conditioned at gimbal lock) and the "
                   "backward error (the rotation rebuilt from the angles) are shown. Cells in double more than "
                   "2 u above the correctly rounded floor (the goal: the floor's worst over the regimes) are marked; NaN counts are shown when non-zero. The peers_ operations measure "
                   "Eigen and glm beside rot on the same inputs (their cells are not marked: the goal is rot's); see "
                   "“Speed beside accuracy” under Cost.");
  for (const auto& sc : sorted_unique(scalars, kScalarOrder)) {
    Table t{"accuracy-" + sc, "Error in u — " + sc, "", {"operation", "algorithm", "measure"}, {}};
    for (const auto& rg : regime_list) t.head.push_back(rg);
    struct Measure {
      const char* label;
      const char* max;
      const char* p999;
    };
    const Measure measures[] = {{"error", "max_u", "p999_u"},
                                {"angle", "angle_max_u", "angle_p999_u"},
                                {"backward", "backward_max_u", "backward_p999_u"}};
    for (const auto& [op, alg] : ops) {
      for (const Measure& m : measures) {
        bool any = false;
        for (const auto& rg : regime_list) any = any || v.count({sc, op, alg, rg, m.max});
        if (!any) continue;
        std::vector<Cell> row{{op, "rowhead"}, {alg}, {m.label}};
        for (const auto& rg : regime_list) {
          const auto mx = v.find({sc, op, alg, rg, m.max});
          if (mx == v.end()) {
            row.push_back({"—", "num"});
            continue;
          }
          const auto p = v.find({sc, op, alg, rg, m.p999});
          const auto n = v.find({sc, op, alg, rg, "count"});
          const auto nan = v.find({sc, op, alg, rg, "nan_count"});
          const auto thrown = v.find({sc, op, alg, rg, "throw_count"});
          Cell c{g3(mx->second) + (p != v.end() ? " / " + g3(p->second) : ""), "num"};
          // The goal is the library's: a peer's cells (peers_ operations) are not marked.
          const bool peer = alg == "eigen" || alg == "glm";
          const auto fl = floor_of.find({op, m.max});
          if (sc == "double" && !peer && alg != "correctly-rounded" && (m.label != std::string("angle")) && fl != floor_of.end() &&
              !(mx->second <= fl->second + 2.0))
            c.cls += " over";
          if (nan != v.end() && nan->second != 0) {
            c.text += " · " + count(nan->second) + " NaN";
            c.cls += " bad";
          }
          if (thrown != v.end() && thrown->second != 0) {
            c.text += " · " + count(thrown->second) + " thrown";
            c.cls += " bad";
          }
          if (n != v.end()) c.title = count(n->second) + " inputs";
          row.push_back(std::move(c));
        }
        t.rows.push_back(std::move(row));
      }
    }
    t.place = Table::Place::page;
    t.page = "accuracy-tables.html";
    s.table(std::move(t));
  }

  // Singularity sweeps: one figure per (singularity, scalar), one panel per operation, the
  // library's algorithm (solid) beside the naive ones (dashed) it replaces.
  std::set<std::string> sweep_metrics;
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::map<std::string, std::map<double, double>>>> S;
  for (const auto& r : d.accuracy_sweep) sweep_metrics.insert(r.metric);
  // The maximum error when the study wrote it, else its first metric.
  const std::string metric = sweep_metrics.count("max_u") ? "max_u" : sweep_metrics.empty() ? "" : *sweep_metrics.begin();
  for (const auto& r : d.accuracy_sweep)
    if (r.metric == metric) S[{r.singularity, r.scalar}][r.operation][r.algorithm][r.distance] = r.value;
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& [k, ops_] : S) keys.push_back(k);
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
    return std::tuple(rank(a.first, {"zero", "pi", "gimbal", "antipodal"}), a.first, rank(a.second, {"double", "float", "long-double"})) <
           std::tuple(rank(b.first, {"zero", "pi", "gimbal", "antipodal"}), b.first, rank(b.second, {"double", "float", "long-double"}));
  });
  for (const auto& key : keys) {
    const auto& [sing, sc] = key;
    const auto& by_op = S.at(key);
    Figure f{"sweep-" + sing + "-" + sc, "", "", {}, by_op.size() > 2 ? 3 : static_cast<int>(by_op.size()), 1200, 300};
    f.shared_key = true;  // every panel: rot, its naive variant, the correctly rounded floor
    f.title = fmt::format("Error ({}) vs distance to the singularity “{}” — {}", metric, sing, sc);
    for (const auto& [op, algs] : by_op) {
      std::string naive;
      for (const auto& [alg, pts] : algs)
        if (alg != "rot" && alg != "correctly-rounded") naive += (naive.empty() ? "" : ", ") + alg;
      Panel p{naive.empty() ? op : op + " (naive: " + naive + ")", "distance to the singularity (rad)", "error / u", true, true, {}, {},
              "set xtics 1e4\nset title offset 0,-0.5\n"};
      for (const auto& [alg, pts] : algs) {
        // One name per kind across the panels, so that one legend serves them all.
        const bool library = alg == "rot", floor = alg == "correctly-rounded";
        Series ser{library ? "rot" : floor ? "correctly rounded (the floor)" : "naive variant (named in the panel's title)",
                   {}, {}, {}, {}, "linespoints", library ? 0 : floor ? 2 : 1, library ? 1 : floor ? 3 : 2};
        for (const auto& [x, y] : pts) {
          ser.x.push_back(x);
          ser.y.push_back(y);
        }
        p.series.push_back(std::move(ser));
      }
      f.panels.push_back(std::move(p));
    }
    if (sc != "double") f.page = "accuracy-tables.html";  // double inline; the other scalars beside the full tables
    f.caption = "What to look at: toward the singularity (to the left) a naive algorithm (dashed) loses accuracy — "
                "typically like 1/distance or 1/√distance — while the library's algorithm (rot, solid) should stay flat "
                "within 2 u of the correctly rounded floor; the gap is why each accurate algorithm was chosen. One panel per operation.";
    s.figure(std::move(f));
  }
  return s;
}

}  // namespace rot::reports::detail

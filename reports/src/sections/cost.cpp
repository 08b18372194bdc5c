// Cost: opcount.json, bench.json, bench_native.json (C23, C24, C25, C27).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include <fmt/format.h>

#include "../bench_ratios.hpp"
#include "../figure.hpp"
#include "common.hpp"

namespace rot::reports::detail {

// ---- memory (C23), speed (C27): opcount.json's memory entries and the benchmark files ----
const Json* opcount_entry(const Json* ops, const std::string& operation, const std::string& representation) {
  if (!ops || !ops->is_array()) return nullptr;
  for (const auto& o : *ops)
    if (o.is_object() && o.value("operation", std::string()) == operation &&
        o.value("representation", std::string()) == representation)
      return &o;
  return nullptr;
}

std::string json_number(const Json& o, const char* k) {
  if (!o.is_object() || !o.contains(k) || o[k].is_null()) return "—";
  return o[k].is_number() ? o[k].dump() : show(&o[k]);
}

void memory_tables(Section& s, const Dataset& d, const Json* ops) {
  // Memory entries: operation "memory" with bytes (rotcheck opcount --json), or any entry with
  // bytes/sizeof in the list or in a "memory" list of an object-form opcount.json.
  std::vector<const Json*> mem;
  if (d.opcount && d.opcount->is_object() && d.opcount->contains("memory") && (*d.opcount)["memory"].is_array())
    for (const auto& m : (*d.opcount)["memory"]) mem.push_back(&m);
  if (ops && ops->is_array())
    for (const auto& o : *ops)
      if (o.is_object() && (o.contains("bytes") || o.contains("sizeof"))) mem.push_back(&o);
  const char* lecture_rows[][3] = {{"matrix", "rotation matrix", "9"},
                                   {"quaternion", "quaternion", "4"},
                                   {"axis-angle", "axis-angle", "4"},
                                   {"rotvec", "rotation vector (axis × angle)", "3"}};
  if (mem.empty()) {
    Table t{"memory-lecture", "Memory per representation — the lecture's numbers (C23), not measured",
            d.opcount ? "opcount.json has no memory entries: rerun rotcheck opcount --json (it measures sizeof)"
                      : "opcount.json is missing: run rotcheck opcount --json",
            {"representation", "numbers (lecture)", "measured"}, {}};
    for (const auto& r : lecture_rows) t.rows.push_back({{r[1], "rowhead"}, {r[2], "num"}, {"not measured", "bad"}});
    s.table(std::move(t));
    return;
  }
  // One row per representation, the bytes of each scalar type side by side.
  std::vector<std::string> reps, scalars;
  std::map<std::pair<std::string, std::string>, const Json*> by;
  for (const Json* m : mem) {
    if (!m->is_object()) continue;
    const std::string rep = m->value("representation", m->value("type", std::string("?")));
    const std::string sc = m->value("scalar", std::string("—"));
    if (std::find(reps.begin(), reps.end(), rep) == reps.end()) reps.push_back(rep);
    if (std::find(scalars.begin(), scalars.end(), sc) == scalars.end()) scalars.push_back(sc);
    by[{rep, sc}] = m;
  }
  std::stable_sort(scalars.begin(), scalars.end(), [](const auto& a, const auto& b) {
    return rank(a, kScalarOrder) < rank(b, kScalarOrder);
  });
  Table t{"memory", "Memory per representation (C23): measured with sizeof on rot's types (opcount.json), beside the lecture's numbers",
          "numbers stored: scalars of the type measured from its layout (sizeof / sizeof(scalar), or the offset of the "
          "first non-angle member for Euler angles); other bytes: the Euler sequence, the gimbal-lock flag and padding.",
          {"representation", "numbers (lecture)", "numbers stored (measured)", "as the lecture?"}, {}};
  for (const auto& sc : scalars) t.head.push_back("bytes, " + sc);
  t.head.push_back("other bytes");
  for (const auto& rep : reps) {
    const Json* first = nullptr;
    for (const auto& sc : scalars)
      if (by.count({rep, sc}) && !first) first = by.at({rep, sc});
    std::string label = rep;
    for (const auto& r : lecture_rows)
      if (rep == r[0]) label = r[1];
    if (rep == "euler") label = "Euler angles";
    const Json lecture = first && first->contains("lecture") ? (*first)["lecture"] : Json();
    const std::string lect = lecture.is_object() ? json_number(lecture, "numbers") : "—";
    const std::string stored = first ? show(find_key(*first, {"scalars", "numbers", "count"})) : "—";
    std::vector<Cell> row{{label, "rowhead"}, {lect, "num"}, {stored, "num"}};
    if (lect == "—") row.push_back({"—"});
    else row.push_back(lect == stored ? Cell{"same", "good"} : Cell{"differs", "over"});
    std::string other;
    for (const auto& sc : scalars) {
      const auto it = by.find({rep, sc});
      if (it == by.end()) {
        row.push_back({"—", "num"});
        continue;
      }
      row.push_back({show(find_key(*it->second, {"bytes", "sizeof"})), "num"});
      if (it->second->contains("other_bytes")) other += (other.empty() ? "" : " / ") + show(&(*it->second)["other_bytes"]);
    }
    row.push_back({other.empty() ? "—" : other, "num"});
    t.rows.push_back(std::move(row));
  }
  s.table(std::move(t));
}

using BenchEntry = bench::Entry;
using BenchData = bench::Data;
BenchData read_bench(const Json& b) { return bench::read(b); }

// The operation counts (opcount.json) of rot's code behind a benchmarked operation.
std::pair<std::string, std::string> opcount_key_of(const std::string& op) {
  static const std::map<std::string, std::pair<std::string, std::string>> m = {
      {"quat_mul", {"compose", "quaternion-compensated"}},
      {"quat_mul_plain", {"compose", "quaternion"}},
      {"mat_mul", {"compose", "matrix"}},
      {"mat_vec", {"rotate", "matrix"}},
      {"quat_rotate_sandwich", {"rotate", "quaternion-sandwich"}},
      {"quat_rotate_fast", {"rotate", "quaternion-fast"}},
      {"axis_angle_rotate", {"rotate", "axis-angle"}},
      {"quat_to_mat", {"convert", "quaternion-to-matrix"}},
      {"mat_to_quat", {"convert", "matrix-to-quaternion"}},
      {"slerp", {"slerp", "quaternion"}},
      {"normalize", {"normalize", "quaternion"}},
      {"euler_from_quat", {"convert", "quaternion-to-euler:ZYX"}},
      {"euler_from_mat", {"convert", "matrix-to-euler:ZYX"}},
  };
  const auto it = m.find(op);
  return it == m.end() ? std::pair<std::string, std::string>{} : it->second;
}

std::string counts_cell(const Json* o) {
  if (!o) return "—";
  std::string s = json_number(*o, "mul") + " mul + " + json_number(*o, "add") + " add";
  for (const char* k : {"div", "sqrt", "trig"})
    if (o->contains(k) && (*o)[k].is_number() && (*o)[k].get<double>() != 0) s += " + " + json_number(*o, k) + " " + k;
  return s;
}

std::string context_text(const Json& b) {
  const Json c = b.contains("context") && b["context"].is_object() ? b["context"] : Json::object();
  auto get = [&](const char* k) { return c.contains(k) ? show(&c[k]) : std::string("?"); };
  return fmt::format("Machine: {} ({} CPUs at {} MHz, host {}); compiler {}, flags {}, variant {}; rot at {}; "
                     "Google Benchmark library built as {}; run {}.",
                     get("cpu_model"), get("num_cpus"), get("mhz_per_cpu"), get("host_name"), get("compiler"),
                     get("cxx_flags"), get("variant"), get("git_revision"), get("library_build_type"), get("date"));
}

void bench_table(Section& s, const Json& b, const std::string& file, const Json* ops) {
  const BenchData bd = read_bench(b);
  std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, const BenchEntry*>> by;
  std::vector<const BenchEntry*> reference;
  for (const auto& e : bd.entries) {
    if (e.op.rfind("ref_", 0) == 0) reference.push_back(&e);
    else by[{e.op, e.scalar, e.mode}][e.impl] = &e;
  }
  std::string note = context_text(b) +
                     " ns/op: the median over the repetitions of the ns_per_op counter (CPU time per single "
                     "operation); noise: the cv aggregate of rot's entry. ratio: rot / the faster of Eigen and glm, same "
                     "operation, scalar and input pattern (mode), same file; marked above 1.00 (issue 19's target: as fast "
                     "as the fastest peer). Patterns (studies/bench/README.md): throughput, independent inputs in a random "
                     "order; latency, a dependent chain; window, one call at a time through the whole pool.";
  if (bd.unnamed) note += fmt::format(" {} entries whose names are not op/impl/scalar/mode are not shown.", bd.unnamed);
  if (bd.without_counter) note += fmt::format(" {} median entries without an ns_per_op counter are not shown.", bd.without_counter);
  Table t{"bench-" + file.substr(0, file.find('.')), "Measured speed, ns per operation (" + file + ")", note,
          {"operation", "scalar", "pattern", "rot's op count (opcount.json)", "rot", "Eigen", "glm", "rot / fastest peer", "noise (rot)"}, {}};
  std::vector<std::tuple<std::string, std::string, std::string>> keys;
  for (const auto& [k, v] : by) keys.push_back(k);
  auto op_rank = [&](const std::string& op) { return bench::rank_in(bench::op_order(), op); };
  auto mode_rank = [&](const std::string& m) { return bench::rank_in(bench::mode_order(), m); };
  std::stable_sort(keys.begin(), keys.end(), [&](const auto& a, const auto& c) {
    return std::tuple(op_rank(std::get<0>(a)), std::get<0>(a), rank(std::get<1>(a), kScalarOrder), mode_rank(std::get<2>(a)), std::get<2>(a)) <
           std::tuple(op_rank(std::get<0>(c)), std::get<0>(c), rank(std::get<1>(c), kScalarOrder), mode_rank(std::get<2>(c)), std::get<2>(c));
  });
  for (const auto& key : keys) {
    const auto& impls = by.at(key);
    const auto [operation, representation] = opcount_key_of(std::get<0>(key));
    std::string counts = operation.empty() ? "—" : counts_cell(opcount_entry(ops, operation, representation));
    if (std::get<0>(key) == "euler_from_mat" && counts != "—") counts += " (ZYX; the benchmark extracts XYZ)";
    auto ns = [&](const char* impl) -> const BenchEntry* {
      const auto it = impls.find(impl);
      return it == impls.end() ? nullptr : it->second;
    };
    const BenchEntry* r = ns("rot");
    const BenchEntry* e = ns("eigen");
    const BenchEntry* g = ns("glm");
    std::vector<Cell> row{{std::get<0>(key), "rowhead"}, {std::get<1>(key)}, {std::get<2>(key)}, {counts}};
    for (const BenchEntry* x : {r, e, g}) row.push_back({x ? g3(x->ns) : "—", "num"});
    const double fastest = std::min(e ? e->ns : std::numeric_limits<double>::infinity(), g ? g->ns : std::numeric_limits<double>::infinity());
    if (r && std::isfinite(fastest)) {
      const double ratio = r->ns / fastest;
      row.push_back({f2(ratio), ratio > 1.00 ? "num over" : "num"});
    } else {
      row.push_back({"—", "num"});
    }
    row.push_back({r && std::isfinite(r->cv) ? fmt::format("{:.1f} %", 100 * r->cv) : "—", "num"});
    t.rows.push_back(std::move(row));
  }
  // Folded: the worst-pattern table above is the headline; this one has every number behind it.
  t.place = Table::Place::folded;
  if (t.rows.empty()) {
    s.paragraph(file + " has no rot/Eigen/glm entries with an ns_per_op median: nothing to show.");
  } else {
    s.table(std::move(t));
  }
  if (!reference.empty()) {
    Table r{"bench-reference-" + file.substr(0, file.find('.')),
            "Cost of one step of the high-precision reference chains (" + file + ")",
            "One composition step of a dependent chain in each high-precision type (issue 7); `study` is the drift "
            "study's own reference. ns/op: median of ns_per_op; steps/s: items_per_second as the benchmark reports it.",
            {"step", "type", "bits", "ns/op", "steps/s", "noise"}, {}};
    for (const BenchEntry* x : reference)
      r.rows.push_back({{x->op, "rowhead"}, {x->impl, "code"}, {x->scalar, "num"}, {g3(x->ns), "num"},
                        {std::isfinite(x->items_per_second) ? g3(x->items_per_second) : "—", "num"},
                        {std::isfinite(x->cv) ? fmt::format("{:.1f} %", 100 * x->cv) : "—", "num"}});
    s.table(std::move(r));
  }
}

// Issue 19's headline: per operation and scalar, rot / the faster of Eigen and glm in each
// input pattern and the worst of them, at -O2 (bench.json) and -O3 -march=native
// (bench_native.json) side by side.
void bench_worst_table(Section& s, const Dataset& d) {
  struct Build {
    const char* label;
    std::vector<bench::OpRatios> ratios;
    std::vector<std::string> modes;
  };
  std::vector<Build> builds;
  if (d.bench) {
    const auto bd = bench::read(*d.bench);
    builds.push_back({"-O2", bench::ratios(bd), bench::modes(bd)});
  }
  if (d.bench_native) {
    const auto bd = bench::read(*d.bench_native);
    builds.push_back({"-O3n", bench::ratios(bd), bench::modes(bd)});
  }
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& b : builds)
    for (const auto& r : b.ratios)
      if (std::find(keys.begin(), keys.end(), std::pair(r.op, r.scalar)) == keys.end()) keys.push_back({r.op, r.scalar});
  std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& c) {
    return std::tuple(bench::rank_in(bench::op_order(), a.first), a.first, bench::scalar_rank(a.second)) <
           std::tuple(bench::rank_in(bench::op_order(), c.first), c.first, bench::scalar_rank(c.second));
  });
  if (keys.empty()) return;
  std::vector<std::string> head{"operation", "scalar"};
  for (const auto& b : builds) {
    for (const auto& m : b.modes) head.push_back(std::string(b.label) + " " + m);
    head.push_back(std::string(b.label) + " worst pattern");
  }
  Table t{"bench-worst", "Speed: rot / the faster of Eigen and glm, per input pattern, and the worst pattern",
          "Each cell: rot's median ns per operation over the faster peer's, same operation, scalar, pattern and file "
          "(bench.json: -O2, the default a user gets; bench_native.json: -O3 -march=native, \"-O3n\"); the faster peer "
          "is named. worst pattern: the largest ratio over the patterns of that file, the headline ratio of issue 19 "
          "(target ≤ 1.00). Marked above 1.00. Patterns: throughput, independent inputs visited in a random order; "
          "latency, a dependent chain; window, one call at a time, each result observed before the next call, through "
          "the whole pool in a random order (studies/bench/README.md).",
          head, {}};
  t.in_summary = true;
  for (const auto& [op, scalar] : keys) {
    std::vector<Cell> row{{op, "rowhead"}, {scalar}};
    for (const auto& b : builds) {
      const auto it = std::find_if(b.ratios.begin(), b.ratios.end(), [&](const auto& r) { return r.op == op && r.scalar == scalar; });
      auto cell = [](const bench::Ratio& r, const std::string& extra) -> Cell {
        if (!r.present()) return {"—", "num"};
        return {fmt::format("{} ({}{})", f2(r.value), extra, bench::peer_label(r.peer)), r.value > 1.00 ? "num over" : "num"};
      };
      for (const auto& m : b.modes) {
        if (it == b.ratios.end() || !it->by_mode.count(m)) row.push_back({"—", "num"});
        else row.push_back(cell(it->by_mode.at(m), ""));
      }
      row.push_back(it == b.ratios.end() ? Cell{"—", "num"} : cell(it->worst, it->worst_mode + ", "));
    }
    t.rows.push_back(std::move(row));
  }
  s.table(std::move(t));
}

void bench_tables(Section& s, const Dataset& d, const Json* ops) {
  if (!d.bench && !d.bench_native) {
    s.paragraph("Speed (C27): not measured: run make bench (it writes bench.json and bench_native.json into the "
                     "study folder).");
    return;
  }
  bench_worst_table(s, d);
  if (d.bench) bench_table(s, *d.bench, "bench.json", ops);
  else s.paragraph("bench.json (-O2, the default a user gets) is missing: run make bench.");
  if (d.bench_native) bench_table(s, *d.bench_native, "bench_native.json", ops);
}

// Speed beside accuracy (issue 7: "where a peer is faster because it is less accurate, show the
// accuracy of both"): for each benchmarked operation that the accuracy study measures in rot,
// Eigen and glm (its peers_ operations, studies/accuracy/ops_peers.cpp), the ratio rot / the
// faster peer from bench.json beside the worst max error in u of each library from
// accuracy.csv. The floor is the correctly rounded result on the same inputs: the peers_ op's
// own, or that of the library op whose inputs it shares.
void bench_accuracy_table(Section& s, const Dataset& d) {
  // (scalar, operation, algorithm) -> worst regime's max_u, that regime, NaN + thrown count
  struct Worst {
    double max_u = -1;
    std::string regime;
    double bad = 0;
  };
  std::map<std::tuple<std::string, std::string, std::string>, Worst> worst;
  bool any = false;
  for (const auto& r : d.accuracy) {
    if (r.regime == "all") continue;
    any = any || r.operation.rfind("peers_", 0) == 0;
    Worst& w = worst[{r.scalar, r.operation, r.algorithm}];
    const double v = std::isnan(r.value) ? std::numeric_limits<double>::infinity() : r.value;  // no finite sample
    if (r.metric == "max_u" && v > w.max_u) {
      w.max_u = v;
      w.regime = r.regime;
    }
    if (r.metric == "nan_count" || r.metric == "throw_count") w.bad += r.value;
  }
  if (!any) {
    s.paragraph("Accuracy beside speed: accuracy.csv has no peers_ operations (rot, Eigen and glm measured on the "
                     "benchmarked operations): run rotcheck study accuracy without --only, or with --only peers_.");
    return;
  }
  std::vector<bench::OpRatios> speed;
  if (d.bench) speed = bench::ratios(bench::read(*d.bench));
  auto ratio = [&](const char* op, const std::string& sc, const char* mode) -> Cell {
    const auto it = std::find_if(speed.begin(), speed.end(), [&](const auto& r) { return r.op == op && r.scalar == sc; });
    if (it == speed.end()) return {"—", "num"};
    const bool over_patterns = mode == std::string("worst");
    if (!over_patterns && !it->by_mode.count(mode)) return {"—", "num"};
    const bench::Ratio& r = over_patterns ? it->worst : it->by_mode.at(mode);
    if (!r.present()) return {"—", "num"};
    return {fmt::format("{} ({}{})", f2(r.value), over_patterns ? it->worst_mode + ", " : "", bench::peer_label(r.peer)),
            r.value > 1.00 ? "num over" : "num"};
  };
  auto acc = [&](const std::string& sc, const std::string& op, const std::string& floor_op, const char* alg) -> Cell {
    const auto it = worst.find({sc, op, alg});
    if (it == worst.end() || it->second.regime.empty()) return {"—", "num"};
    Cell c{g3(it->second.max_u) + " (" + it->second.regime + ")", "num"};
    const auto fl = worst.find({sc, floor_op, "correctly-rounded"});
    if (fl != worst.end() && !fl->second.regime.empty() && it->second.max_u > 100 * fl->second.max_u) c.cls += " bad";
    if (it->second.bad != 0) {
      c.text += " · " + count(it->second.bad) + " NaN/thrown";
      c.cls += " bad";
    }
    return c;
  };
  Table t{"bench-accuracy", "Speed beside accuracy: rot, Eigen and glm on the benchmarked operations",
          std::string("Speed: rot / the faster of Eigen and glm (named), median ns/op of bench.json (-O2), in throughput "
                      "and over the worst input pattern (named), marked above 1.00; ") +
              (d.bench ? "" : "bench.json is missing (run make bench), so no ratios; ") +
              "accuracy: the largest error in u over the accuracy study's inputs (accuracy.csv, peers_ operations: the "
              "bench adapters' exact calls), worst regime named — rotations by the geodesic angle, vectors by the "
              "relative error, Euler angles by the backward error (the rotation rebuilt from the angles, so Eigen's "
              "other angle ranges do not count), normalize by the largest relative error of a component. floor: the "
              "correctly rounded result on the same inputs; in red: more than 100× the floor (digits lost). Euler: ZYX from a quaternion (glm::eulerAngles; Eigen "
              "through toRotationMatrix), XYZ from a matrix.",
          {"operation", "scalar", "rot / faster peer, throughput", "rot / faster peer, worst pattern", "rot max u", "Eigen max u",
           "glm max u", "floor"},
          {}};
  for (const bench::AccuracyPair& p : bench::accuracy_pairs()) {
    if (*p.peers == '\0') continue;  // no peers_ operation in the accuracy study
    for (const std::string sc : {"double", "float"}) {
      if (!worst.count({sc, p.peers, "rot"})) continue;
      std::vector<Cell> row{{p.bench, "rowhead"}, {sc}, ratio(p.bench, sc, "throughput"), ratio(p.bench, sc, "worst"),
                            // rot from the library operation (on the peers_ operation's inputs: the same
                            // streams), which for quat_rotate is rotate(q, v) and not the peers' formula;
                            // its algorithm the one the bench times (to_matrix_unit for quat_to_mat)
                            acc(sc, *p.library ? p.library : p.peers, p.library, *p.library ? p.algorithm : "rot"), acc(sc, p.peers, p.library, "eigen"),
                            acc(sc, p.peers, p.library, "glm")};
      const auto fl = worst.find({sc, p.library, "correctly-rounded"});
      row.push_back({fl == worst.end() || fl->second.regime.empty() ? "—" : g3(fl->second.max_u), "num"});
      t.rows.push_back(std::move(row));
    }
  }
  s.table(std::move(t));
}

// What the report's own data say about a claim whose verdict points to a study (shown beside
// claims.json's evidence; the verdict stays claims.json's). Selected numbers, none computed.

Section cost_section(const Dataset& d) {
  Section s{"cost", "Cost: operation counts, memory, speed (C23, C24, C25, C27)", {}};
  // opcount: a list of objects, or {"operations": [...], "memory": [...]}
  const Json* ops = nullptr;
  const Json* memory = nullptr;
  if (d.opcount) {
    if (d.opcount->is_array()) ops = &*d.opcount;
    else {
      if (d.opcount->contains("operations")) ops = &(*d.opcount)["operations"];
      if (d.opcount->contains("memory")) memory = &(*d.opcount)["memory"];
    }
  }
  auto num = [](const Json& o, const char* k) -> std::string {
    if (!o.is_object() || !o.contains(k) || o[k].is_null()) return "—";
    return o[k].is_number() ? o[k].dump() : show(&o[k]);
  };
  if (ops && ops->is_array()) {
    Table t{"opcount", "Operation counts measured with the counting scalar Counted<double> (opcount.json), beside the lecture's",
            "add counts additions and subtractions; a fused multiply-add counts as one mul and one add.",
            {"operation", "representation", "mul", "add", "div", "sqrt", "trig", "lecture mul", "lecture add", "lecture trig", "as the lecture?"}, {}};
    for (const auto& o : *ops) {
      if (!o.is_object() || !o.contains("operation")) continue;
      if (o.contains("bytes") || o.contains("sizeof")) continue;  // memory entries, below
      const Json lecture = o.contains("lecture") ? o["lecture"] : Json();
      std::string same = "—";
      std::string cls;
      if (lecture.is_object()) {
        const bool eq = lecture.value("mul", -1.0) == o.value("mul", -2.0) && lecture.value("add", -1.0) == o.value("add", -2.0) &&
                        (!lecture.contains("trig") || lecture.value("trig", -1.0) == o.value("trig", -2.0));
        same = eq ? "same" : "differs";
        cls = eq ? "good" : "over";
      }
      t.rows.push_back({{show(&o["operation"]), "rowhead"}, {o.contains("representation") ? show(&o["representation"]) : "—"},
                        {num(o, "mul"), "num"}, {num(o, "add"), "num"}, {num(o, "div"), "num"}, {num(o, "sqrt"), "num"},
                        {num(o, "trig"), "num"}, {num(lecture, "mul"), "num"}, {num(lecture, "add"), "num"},
                        {num(lecture, "trig"), "num"}, {same, cls}});
      if (!memory && (o.contains("bytes") || o.contains("sizeof"))) memory = nullptr;
    }
    // summary.md: the rows the lecture gives figures for (C24, C25).
    Table head{"opcount-lecture-rows", "Operation counts beside the lecture's (the rows it gives; opcount.json)", t.note, t.head};
    head.place = Table::Place::summary;
    head.in_summary = true;
    for (const auto& row : t.rows)
      if (row.back().text != "—") head.rows.push_back(row);
    s.table(std::move(t));
    if (!head.rows.empty()) s.table(std::move(head));
  } else {
    Table t{"opcount-lecture", "The lecture's operation counts (C24, C25) — not measured: opcount.json is missing",
            "", {"operation", "representation", "lecture mul", "lecture add", "lecture sin/cos", "measured"}, {}};
    const char* rows[][5] = {{"compose", "matrix", "27", "18", "—"},     {"compose", "quaternion", "16", "12", "—"},
                             {"rotate", "matrix", "9", "6", "—"},         {"rotate", "quaternion", "21", "18", "—"},
                             {"rotate", "axis-angle", "23", "16", "2"}};
    for (const auto& r : rows)
      t.rows.push_back({{r[0], "rowhead"}, {r[1]}, {r[2], "num"}, {r[3], "num"}, {r[4], "num"}, {"not measured", "bad"}});
    s.table(std::move(t));
  }
  memory_tables(s, d, ops);
  bench_tables(s, d, ops);
  bench_accuracy_table(s, d);
  return s;
}

}  // namespace rot::reports::detail

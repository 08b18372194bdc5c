// Internal to rot_reports: what the report's Cost section and the bench README's generated
// table read from Google Benchmark's bench.json / bench_native.json (studies/bench): the
// median aggregate's ns_per_op of each op/impl/scalar/pattern, and per (op, scalar) the ratio
// rot / the faster of Eigen and glm in each input pattern and the worst of them (issue 19: the
// headline ratio is the worst over the patterns). Selection and one division per ratio, as
// the Cost section always did; no other arithmetic.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

namespace rot::reports::bench {

struct Entry {
  std::string op, impl, scalar, mode;
  double ns = std::nan(""), cv = std::nan(""), items_per_second = std::nan("");
};
struct Data {
  std::vector<Entry> entries;  // one per run_name, from its median aggregate
  int unnamed = 0, without_counter = 0;
};

// The median aggregate of each benchmark, its ns_per_op counter, and the cv aggregate's
// ns_per_op (the relative noise).
inline Data read(const nlohmann::json& b) {
  Data out;
  std::map<std::string, std::size_t> index;
  auto fields = [](const std::string& name) {
    std::vector<std::string> f;
    std::size_t a = 0;
    for (std::size_t i = 0; i <= name.size(); ++i)
      if (i == name.size() || name[i] == '/') {
        f.push_back(name.substr(a, i - a));
        a = i + 1;
      }
    return f;
  };
  if (!b.is_object() || !b.contains("benchmarks") || !b["benchmarks"].is_array()) return out;
  for (const char* which : {"median", "cv"})
    for (const auto& e : b["benchmarks"]) {
      if (!e.is_object() || e.value("aggregate_name", std::string()) != which) continue;
      const std::string name = e.value("run_name", e.value("name", std::string()));
      const auto f = fields(name);
      const bool median = which == std::string("median");
      if (f.size() != 4) {
        out.unnamed += median;
        continue;
      }
      const bool has = e.contains("ns_per_op") && e["ns_per_op"].is_number();
      if (median) {
        if (!has) {
          ++out.without_counter;
          continue;
        }
        Entry be{f[0], f[1], f[2], f[3], e["ns_per_op"].get<double>(), std::nan(""), std::nan("")};
        if (e.contains("items_per_second") && e["items_per_second"].is_number())
          be.items_per_second = e["items_per_second"].get<double>();
        index[name] = out.entries.size();
        out.entries.push_back(be);
      } else if (has && index.count(name)) {
        out.entries[index[name]].cv = e["ns_per_op"].get<double>();
      }
    }
  return out;
}

// The benchmark's operations in the order of its README's table, and its input patterns in
// the order the README describes them; names not listed follow, alphabetically.
inline const std::vector<std::string>& op_order() {
  static const std::vector<std::string> o = {"quat_mul",        "quat_mul_plain", "mat_mul",     "mat_vec",           "quat_rotate_sandwich",
                                             "quat_rotate_fast", "quat_rotate", "axis_angle_rotate", "quat_to_mat", "mat_to_quat",
                                             "slerp",           "normalize",        "normalize_near_unit",
                                             "euler_from_quat", "euler_from_mat"};
  return o;
}
inline const std::vector<std::string>& mode_order() {
  static const std::vector<std::string> o = {"throughput", "latency", "window"};
  return o;
}
inline int rank_in(const std::vector<std::string>& order, const std::string& x) {
  return static_cast<int>(std::find(order.begin(), order.end(), x) - order.begin());
}
inline int scalar_rank(const std::string& s) { return s == "float" ? 0 : s == "double" ? 1 : 2; }

struct Ratio {
  double value = std::nan("");  // rot / the faster peer; NaN when rot or both peers are missing
  std::string peer;             // "eigen" or "glm"
  double rot_ns = std::nan(""), peer_ns = std::nan("");
  bool present() const { return std::isfinite(value); }
};
struct OpRatios {
  std::string op, scalar;
  std::map<std::string, Ratio> by_mode;
  Ratio worst;  // the largest ratio over the patterns present
  std::string worst_mode;
};

// Per (op, scalar) of the rot entries (the reference-chain entries, ref_*, excluded), in op
// order then float, double.
inline std::vector<OpRatios> ratios(const Data& d) {
  std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, double>> ns;
  for (const auto& e : d.entries)
    if (e.op.rfind("ref_", 0) != 0) ns[{e.op, e.scalar, e.mode}][e.impl] = e.ns;
  std::map<std::pair<std::string, std::string>, OpRatios> by;
  for (const auto& [key, impls] : ns) {
    const auto& [op, scalar, mode] = key;
    if (!impls.count("rot")) continue;
    OpRatios& o = by[{op, scalar}];
    o.op = op;
    o.scalar = scalar;
    Ratio r;
    r.rot_ns = impls.at("rot");
    for (const char* p : {"eigen", "glm"})
      if (impls.count(p) && (r.peer.empty() || impls.at(p) < r.peer_ns)) {
        r.peer = p;
        r.peer_ns = impls.at(p);
      }
    if (!r.peer.empty()) r.value = r.rot_ns / r.peer_ns;
    o.by_mode[mode] = r;
    if (r.present() && (!o.worst.present() || r.value > o.worst.value)) {
      o.worst = r;
      o.worst_mode = mode;
    }
  }
  std::vector<OpRatios> out;
  for (auto& [k, v] : by) out.push_back(std::move(v));
  std::stable_sort(out.begin(), out.end(), [](const OpRatios& a, const OpRatios& b) {
    return std::tuple(rank_in(op_order(), a.op), a.op, scalar_rank(a.scalar)) <
           std::tuple(rank_in(op_order(), b.op), b.op, scalar_rank(b.scalar));
  });
  return out;
}

// The patterns present in a file, in mode_order() then alphabetically.
inline std::vector<std::string> modes(const Data& d) {
  std::vector<std::string> m;
  for (const auto& e : d.entries)
    if (e.op.rfind("ref_", 0) != 0 && std::find(m.begin(), m.end(), e.mode) == m.end()) m.push_back(e.mode);
  std::stable_sort(m.begin(), m.end(), [](const std::string& a, const std::string& b) {
    return std::pair(rank_in(mode_order(), a), a) < std::pair(rank_in(mode_order(), b), b);
  });
  return m;
}

// The accuracy study's operations behind a benchmarked one (studies/accuracy): the library
// operation (rot's error in u and the correctly rounded floor) and the peers_ operation (the
// bench adapters' exact calls in rot, Eigen and glm, on the library operation's inputs);
// empty where the study has none (normalize_near_unit is one of normalize's regimes, whose
// per-regime numbers are in studies/accuracy/README.md, not a worst over regimes). algorithm:
// the library operation's algorithm that the bench times — "unit" for quat_to_mat, whose rot
// side is to_matrix_unit (the peers' contract: a unit q, no division), not to_matrix.
struct AccuracyPair {
  const char *bench, *library, *peers;
  const char* algorithm = "rot";
};
inline const std::vector<AccuracyPair>& accuracy_pairs() {
  static const std::vector<AccuracyPair> p = {{"quat_mul", "compose_quaternion", "peers_compose_quaternion"},
                                              {"quat_mul_plain", "", ""},
                                              {"mat_mul", "compose_matrix", "peers_compose_matrix"},
                                              {"mat_vec", "rotate_matrix", ""},
                                              {"quat_rotate_sandwich", "rotate_sandwich", ""},
                                              {"quat_rotate_fast", "rotate_fast", "peers_rotate_fast"},
                                              {"quat_rotate", "rotate_quaternion", "peers_rotate_fast"},
                                              {"axis_angle_rotate", "rotate_rodrigues", "peers_rotate_axis_angle"},
                                              {"quat_to_mat", "quaternion_to_matrix", "peers_quaternion_to_matrix", "unit"},
                                              {"mat_to_quat", "matrix_to_quaternion", "peers_matrix_to_quaternion"},
                                              {"slerp", "slerp", "peers_slerp"},
                                              {"normalize", "normalize", "peers_normalize"},
                                              {"normalize_near_unit", "", ""},
                                              {"euler_from_quat", "quaternion_to_euler_ZYX", "peers_quaternion_to_euler_ZYX"},
                                              {"euler_from_mat", "matrix_to_euler_XYZ", "peers_matrix_to_euler_XYZ"}};
  return p;
}

inline std::string peer_label(const std::string& p) { return p == "eigen" ? "Eigen" : p == "glm" ? "glm" : p; }

}  // namespace rot::reports::bench

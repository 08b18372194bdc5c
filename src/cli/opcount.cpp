// rotcheck opcount [--json]: the cost of every operation of rot, measured by running the
// library's own code on the counting scalar Counted<double> (rot/counted.hpp), side by side
// with the lecture's table (C24, C25), and the memory of each representation measured with
// sizeof for float, double and long double (C23). Nothing here is a count written by hand: the only
// numbers in this file are the lecture's own figures and the inputs.
//
// Inputs are generic (no zero component, no special angle, far from every singular branch):
// the branch measured is the one almost every input takes. Branches for special inputs
// (angle exactly 0, a zero vector part) are cheaper and are not what the lecture counts.
#include <fmt/format.h>

#include <cstddef>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <rot/axis_angle.hpp>
#include <rot/convert.hpp>
#include <rot/counted.hpp>
#include <rot/distance.hpp>
#include <rot/euler.hpp>
#include <rot/matrix.hpp>
#include <rot/orthonormalize.hpp>
#include <rot/quaternion.hpp>
#include <rot/slerp.hpp>
#include <rot/vec3.hpp>

#include "lecture/forms.hpp"
#include "commands.hpp"
#include "counts_text.hpp"

namespace rotcheck::cli {
namespace {

using C = rot::Counted<double>;
using Q = rot::Quaternion<C>;
using M = rot::Mat3<C>;
using V = rot::Vec3<C>;

// The lecture's own figures (C24, C25); trig only where it gives one.
struct LectureFigure {
  int mul = 0, add = 0;
  std::optional<int> trig;
};

struct Row {
  std::string operation, representation;
  rot::OpCounts counts;
  std::optional<LectureFigure> lecture;
  std::string why;  // what the code does, and why it differs from the lecture where it does
};

template <class F>
rot::OpCounts measure(F&& f) {
  rot::CountScope scope;
  [[maybe_unused]] const auto result = f();
  return scope.counts();
}

// Generic inputs, built in double and lifted to Counted (the lifting is not counted).
Q lift(const rot::Quaternion<double>& q) { return {q.w, q.x, q.y, q.z}; }
M lift(const rot::Mat3<double>& m) {
  M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
  return r;
}
V lift(const rot::Vec3<double>& v) { return {v.x, v.y, v.z}; }

const rot::Quaternion<double> kQ0 = rot::normalize(rot::Quaternion<double>{1, 2, 3, 4});
const rot::Quaternion<double> kQ1 = rot::normalize(rot::Quaternion<double>{-5, 1, 7, 2});
const rot::Vec3<double> kV{0.25, -1.5, 2.0};


void add_compose_and_rotate(std::vector<Row>& rows) {
  const Q q0 = lift(kQ0), q1 = lift(kQ1);
  const M m0 = lift(rot::to_matrix(kQ0)), m1 = lift(rot::to_matrix(kQ1));
  const V v = lift(kV);

  rows.push_back({"compose", "matrix", measure([&] { return rot::compose(m0, m1); }), LectureFigure{27, 18, {}},
                  "9 entries, each a 3-term dot product (3 mul + 2 add)"});
  rows.push_back({"compose", "quaternion", measure([&] { return lecture::hamilton(q0, q1); }), LectureFigure{16, 12, {}},
                  "the Hamilton product written out: 4 components of 4 products and 3 sums"});
  rows.push_back({"compose", "quaternion-compensated", measure([&] { return rot::compose(q0, q1); }), std::nullopt,
                  "rot::compose(p, q) in double: the same 16 products split exactly (FMA) and each component's "
                  "4 terms summed by TwoSum, the errors added once (compensated.hpp), within the correctly "
                  "rounded floor where the plain product above reaches ~4u near the half turn "
                  "(studies/accuracy, compose_quaternion)"});
  {
    const auto a0 = rot::to_axis_angle(q0), a1 = rot::to_axis_angle(q1);
    const auto r0 = rot::to_rotation_vector(q0), r1 = rot::to_rotation_vector(q1);
    rows.push_back({"compose", "axis-angle", measure([&] { return rot::compose(a0, a1); }), std::nullopt,
                    "no closed form: to quaternions, one Hamilton product, back to axis-angle"});
    rows.push_back({"compose", "rotvec", measure([&] { return rot::compose(r0, r1); }), std::nullopt,
                    "no closed form: to quaternions, one Hamilton product, back to a rotation vector"});
  }

  rows.push_back({"rotate", "matrix", measure([&] { return rot::rotate(m0, v); }), LectureFigure{9, 6, {}},
                  "3 dot products of 3 terms"});
  // Sub-operations, measured on the library's own functions, to explain the totals.
  const rot::OpCounts hamilton = measure([&] { return lecture::hamilton(q0, q1); });
  const rot::OpCounts cross = measure([&] { return rot::cross(v, v); });
  rows.push_back({"rotate", "quaternion-sandwich", measure([&] { return lecture::rotate_sandwich(q0, v); }),
                  LectureFigure{21, 18, {}},
                  "q (0, v) q* exactly as the lecture writes it (C16) is two full Hamilton products (each " +
                      counts_text(hamilton) +
                      ", measured); the conjugate is free, and the zero scalar part of (0, v) is multiplied like "
                      "any other number. Skipping that zero and the unused scalar part of the result would need "
                      "24 mul + 17 add (by hand); the lecture's 21 + 18 is neither form"});
  rows.push_back({"rotate", "quaternion-fast", measure([&] { return lecture::rotate_fast(q0, v); }),
                  LectureFigure{21, 18, {}},
                  "t = 2 (u x v), v' = v + w t + u x t (Giesen 2019): two cross products (each " +
                      counts_text(cross) +
                      ", measured), two scalings of a vector (2 (u x v) and w t, 3 mul each) and two vector "
                      "sums (3 add each) - cheaper than the lecture's quaternion figure. Doubling by t + t "
                      "instead of 2 t would trade 3 mul for 3 add"});
  {
    const auto a0 = rot::to_axis_angle(q0);
    const rot::OpCounts unit_axis = measure([&] { return rot::detail::unit_axis(a0, "opcount"); });
    const rot::OpCounts total = measure([&] { return rot::detail::rotate_rodrigues_plain(a0, v); });
    rows.push_back({"rotate", "axis-angle", total, LectureFigure{23, 16, 2},
                    "Rodrigues v + sin t (n x v) + 2 sin^2(t/2) n x (n x v). The library renormalizes the "
                    "axis on every call (an overflow-safe norm and a division, " +
                        counts_text(unit_axis) + ", measured); the formula itself is " +
                        counts_text(total - unit_axis) +
                        ": it uses n x (n x v) for n (n.v) - v and 2 sin^2(t/2) for 1 - cos t, which "
                        "cancels for small t"});
    rows.push_back({"rotate", "axis-angle-compensated", measure([&] { return rot::rotate(a0, v); }), std::nullopt,
                    "rotate(AxisAngle, v) in double: cos t v + k n + (sin t/|n|) (n x v) with every product's "
                    "and sum's rounding error carried (compensated.hpp), within 1.5u where the plain form "
                    "above reaches ~10u near the half turn (studies/accuracy, rotate_rodrigues)"});
  }
  rows.push_back({"rotate", "quaternion-compensated", measure([&] { return rot::rotate(q0, v); }), std::nullopt,
                  "rotate(q, v) in double: the fast form's value with every product's and sum's rounding "
                  "error carried (compensated.hpp), within 1u where the plain fast form reaches ~6u near "
                  "the half turn (studies/accuracy, rotate_quaternion)"});
}

void add_conversions(std::vector<Row>& rows) {
  const Q q = lift(kQ0);
  const M m = lift(rot::to_matrix(kQ0));
  rows.push_back({"convert", "quaternion-to-matrix", measure([&] { return rot::to_matrix(q); }), std::nullopt,
                  "full-diagonal form divided by |q|^2 (valid for non-unit q)"});
  rows.push_back({"convert", "matrix-to-quaternion", measure([&] { return rot::to_quaternion(m); }), std::nullopt,
                  "Shepperd's largest pivot: one sqrt, one division"});
  {
    const auto a = rot::to_axis_angle(q);
    const auto r = rot::to_rotation_vector(q);
    rows.push_back({"convert", "quaternion-to-axis-angle", measure([&] { return rot::to_axis_angle(q); }),
                    std::nullopt, "angle 2 atan2(|V|, w), axis V/|V|"});
    rows.push_back({"convert", "quaternion-to-rotvec", measure([&] { return rot::to_rotation_vector(q); }),
                    std::nullopt, "(2 atan2(|V|, w)/|V|) V"});
    rows.push_back({"convert", "matrix-to-axis-angle", measure([&] { return rot::to_axis_angle(m); }),
                    std::nullopt, "through Shepperd's quaternion"});
    rows.push_back({"convert", "matrix-to-rotvec", measure([&] { return rot::to_rotation_vector(m); }),
                    std::nullopt, "through Shepperd's quaternion"});
    {
      rows.push_back({"convert", "axis-angle-to-quaternion", measure([&] { return rot::to_quaternion(a); }),
                      std::nullopt, "(cos(t/2), sin(t/2) n) after renormalizing the axis"});
      rows.push_back({"convert", "axis-angle-to-matrix", measure([&] { return rot::to_matrix(a); }),
                      std::nullopt, "Rodrigues I + sin t K + 2 sin^2(t/2) K^2 after renormalizing the axis"});
      rows.push_back({"convert", "axis-angle-to-rotvec", measure([&] { return rot::to_rotation_vector(a); }),
                      std::nullopt, "angle times the renormalized axis"});
      rows.push_back({"convert", "rotvec-to-quaternion", measure([&] { return rot::to_quaternion(r); }),
                      std::nullopt, "(cos(t/2), (sin(t/2)/t) v), t = |v|"});
      rows.push_back({"convert", "rotvec-to-matrix", measure([&] { return rot::to_matrix(r); }), std::nullopt,
                      "Rodrigues in terms of v: sinc and (1 - cos t)/t^2 by half-angle sines"});
      rows.push_back({"convert", "rotvec-to-axis-angle", measure([&] { return rot::to_axis_angle(r); }),
                      std::nullopt, "axis v/|v|, angle |v|"});
    }
  }
  for (const char* name : {"ZXZ", "ZYX"}) {
    const rot::EulerSequence seq = rot::parse_euler_sequence(name);
    const std::string s = name;
    const auto e = rot::to_euler(q, seq);
    rows.push_back({"convert", "quaternion-to-euler:" + s, measure([&] { return rot::to_euler(q, seq); }),
                    std::nullopt, "Bernardes & Viollet 2022, direct"});
    rows.push_back({"convert", "matrix-to-euler:" + s, measure([&] { return rot::to_euler(m, seq); }),
                    std::nullopt, "from the matrix entries"});
    rows.push_back({"convert", "euler:" + s + "-to-quaternion", measure([&] { return rot::to_quaternion(e); }),
                    std::nullopt, "three elementary quaternions multiplied"});
    rows.push_back({"convert", "euler:" + s + "-to-matrix", measure([&] { return rot::to_matrix(e); }),
                    std::nullopt, "three elementary rotations"});
  }
}

void add_inverse_and_normalize(std::vector<Row>& rows) {
  const Q q = lift(kQ0);
  const M m = lift(rot::to_matrix(kQ0));
  rows.push_back({"inverse", "matrix", measure([&] { return rot::inverse(m); }), std::nullopt,
                  "the transpose: no arithmetic"});
  rows.push_back({"inverse", "quaternion", measure([&] { return rot::inverse(q); }), std::nullopt,
                  "q*/|q|^2 for any q, scaled by the largest component (the conjugate alone is free)"});
  // A quaternion off unit norm by 1e-3, as after many compositions.
  const Q qd = lift(rot::Quaternion<double>{kQ0.w * 1.001, kQ0.x * 1.001, kQ0.y * 1.001, kQ0.z * 1.001});
  rows.push_back({"normalize", "quaternion", measure([&] { return rot::normalize(qd); }), std::nullopt,
                  "q/|q| scaled by the largest component: one sqrt"});
  rows.push_back({"normalize", "quaternion-first-order", measure([&] { return rot::rescale_first_order(qd); }),
                  std::nullopt, "q 2/(1 + |q|^2): no sqrt"});
  M md = m;
  md.m[0][1] += 1e-3;
  md.m[2][0] -= 1e-3;
  rows.push_back({"orthonormalize", "matrix-gram-schmidt", measure([&] { return rot::gram_schmidt(md); }),
                  std::nullopt, "Gram-Schmidt on the rows or columns"});
  rows.push_back({"orthonormalize", "matrix-nearest-rotation", measure([&] { return rot::nearest_rotation(md); }),
                  std::nullopt, "polar decomposition by Newton iteration: the count depends on how far from a "
                                "rotation the input is (measured 1e-3 off)"});
}

void add_interpolation_and_distance(std::vector<Row>& rows) {
  const Q q0 = lift(kQ0), q1 = lift(kQ1);
  const C t = 0.3;
  rows.push_back({"slerp", "quaternion", measure([&] { return rot::slerp(q0, q1, t); }), std::nullopt,
                  "the library's default (shortest path, accurate near 0 and near pi)"});
  rows.push_back({"slerp", "quaternion-power", measure([&] { return lecture::slerp_power(q0, q1, t); }),
                  std::nullopt, "the lecture's (r q^-1)^t q (C18): an inverse, two products, log and exp"});
  rows.push_back({"slerp", "quaternion-sine", measure([&] { return lecture::slerp_sine(q0, q1, t); }),
                  std::nullopt, "the lecture's sine form (C19)"});
  rows.push_back({"nlerp", "quaternion", measure([&] { return rot::nlerp(q0, q1, t); }), std::nullopt,
                  "linear blend then normalize"});
  const M m0 = lift(rot::to_matrix(kQ0)), m1 = lift(rot::to_matrix(kQ1));
  rows.push_back({"distance", "quaternion", measure([&] { return rot::angular_distance(q0, q1); }),
                  std::nullopt, "geodesic angle with compensated arithmetic (no acos of a dot product)"});
  rows.push_back({"distance", "matrix", measure([&] { return rot::angular_distance(m0, m1); }), std::nullopt,
                  "geodesic angle between two matrices"});
}

// ---- memory per representation (C23) ---------------------------------------------------
// Measured with sizeof on rot's types for each IEEE scalar. The number of scalars stored is
// measured from the layout too: for the types made only of S (static_asserted below: the
// ratio sizeof(T<S>) / sizeof(S) is the same integer for float, double and long double, so no
// padding hides in it) it is that ratio; EulerAngles keeps its three angles first and then the
// sequence and the lock flag, so its scalars are offsetof(seq) / sizeof(S) and the rest is
// reported as other bytes.
struct MemoryRow {
  std::string representation, type, scalar;
  std::size_t bytes = 0, scalar_bytes = 0, scalars = 0, other_bytes = 0;
  std::optional<int> lecture;  // the lecture's count of numbers (C23), where it gives one
};

template <template <class> class T>
constexpr std::size_t pure_scalars() {
  constexpr std::size_t f = sizeof(T<float>) / sizeof(float), d = sizeof(T<double>) / sizeof(double),
                        l = sizeof(T<long double>) / sizeof(long double);
  static_assert(sizeof(T<float>) % sizeof(float) == 0 && sizeof(T<double>) % sizeof(double) == 0 &&
                    sizeof(T<long double>) % sizeof(long double) == 0 && f == d && d == l,
                "a type expected to hold only scalars has padding or other members");
  return d;
}

template <class S>
const char* scalar_name() {
  if constexpr (std::is_same_v<S, float>) return "float";
  else if constexpr (std::is_same_v<S, double>) return "double";
  else return "long-double";
}

template <class S>
void add_memory_rows(std::vector<MemoryRow>& rows) {
  const std::string sc = scalar_name<S>();
  auto pure = [&](const char* rep, const char* type, std::size_t bytes, std::size_t n, std::optional<int> lecture) {
    rows.push_back({rep, fmt::format("rot::{}<{}>", type, sc == "long-double" ? "long double" : sc), sc, bytes,
                    sizeof(S), n, bytes - n * sizeof(S), lecture});
  };
  pure("matrix", "Mat3", sizeof(rot::Mat3<S>), pure_scalars<rot::Mat3>(), 9);
  pure("quaternion", "Quaternion", sizeof(rot::Quaternion<S>), pure_scalars<rot::Quaternion>(), 4);
  pure("axis-angle", "AxisAngle", sizeof(rot::AxisAngle<S>), pure_scalars<rot::AxisAngle>(), 4);
  pure("rotvec", "RotationVector", sizeof(rot::RotationVector<S>), pure_scalars<rot::RotationVector>(), 3);
  static_assert(std::is_standard_layout_v<rot::EulerAngles<S>>, "offsetof needs a standard-layout type");
  const std::size_t angles = offsetof(rot::EulerAngles<S>, seq) / sizeof(S);
  pure("euler", "EulerAngles", sizeof(rot::EulerAngles<S>), angles, std::nullopt);
}

std::vector<MemoryRow> measure_memory() {
  std::vector<MemoryRow> rows;
  add_memory_rows<float>(rows);
  add_memory_rows<double>(rows);
  add_memory_rows<long double>(rows);
  return rows;
}

std::vector<Row> measure_all() {
  std::vector<Row> rows;
  add_compose_and_rotate(rows);
  add_conversions(rows);
  add_inverse_and_normalize(rows);
  add_interpolation_and_distance(rows);
  return rows;
}

bool matches(const Row& r) {
  return r.lecture && r.counts.mul == r.lecture->mul && r.counts.add == r.lecture->add &&
         (!r.lecture->trig || r.counts.trig == *r.lecture->trig);
}

std::string lecture_text(const LectureFigure& f) {
  std::string s = fmt::format("{} mul + {} add", f.mul, f.add);
  if (f.trig) s += fmt::format(" + {} sin/cos", *f.trig);
  return s;
}

// "+5 mul, -2 add" relative to the lecture.
std::string difference_text(const Row& r) {
  std::vector<std::string> parts;
  auto part = [&](std::int64_t d, const char* what) {
    if (d != 0) parts.push_back(fmt::format("{:+d} {}", d, what));
  };
  part(r.counts.mul - r.lecture->mul, "mul");
  part(r.counts.add - r.lecture->add, "add");
  part(r.counts.div, "div");
  part(r.counts.sqrt, "sqrt");
  part(r.counts.trig - r.lecture->trig.value_or(0), "trig");
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : ", ") + p;
  return s;
}

void print_text(const std::vector<Row>& rows, const std::vector<MemoryRow>& memory) {
  std::string out;
  out += "Operation counts measured by running rot's code on Counted<double> (rot/counted.hpp),\n"
         "on generic inputs; additions and subtractions both count as add, an fma as 1 mul + 1 add,\n"
         "trig counts every transcendental call (sin, cos, atan2, exp, log, ...). Lecture: C24, C25.\n\n";
  out += fmt::format("{:<15} {:<28} {:>4} {:>4} {:>4} {:>4} {:>4}  {:<28} {}\n", "operation", "representation",
                     "mul", "add", "div", "sqrt", "trig", "lecture", "");
  std::vector<std::string> notes;
  for (const Row& r : rows) {
    std::string verdict;
    if (r.lecture) {
      if (matches(r)) {
        verdict = "same";
      } else {
        notes.push_back(fmt::format("{} by {} differs from the lecture ({}): {}.", r.operation, r.representation,
                                    difference_text(r), r.why));
        verdict = fmt::format("differs, note {}", notes.size());
      }
    }
    out += fmt::format("{:<15} {:<28} {:>4} {:>4} {:>4} {:>4} {:>4}  {:<28} {}\n", r.operation, r.representation,
                       r.counts.mul, r.counts.add, r.counts.div, r.counts.sqrt, r.counts.trig,
                       r.lecture ? lecture_text(*r.lecture) : "-", verdict);
  }
  if (!notes.empty()) {
    out += "\nWhere the measured counts differ from the lecture, and why:\n";
    for (std::size_t i = 0; i < notes.size(); ++i) out += fmt::format("  {}. {}\n", i + 1, notes[i]);
  }
  out += "\nWhat each row's code does:\n";
  for (const Row& r : rows)
    if (r.lecture == std::nullopt || matches(r))
      out += fmt::format("  {} {}: {}.\n", r.operation, r.representation, r.why);
  out += "\nMemory per representation (C23), measured with sizeof; scalars: the numbers stored, other: the "
         "bytes of everything else (the Euler sequence, the lock flag, padding):\n";
  out += fmt::format("{:<12} {:<32} {:>6} {:>8} {:>6} {:>8}\n", "rep", "type", "bytes", "scalars", "other", "lecture");
  for (const MemoryRow& m : memory)
    out += fmt::format("{:<12} {:<32} {:>6} {:>8} {:>6} {:>8}\n", m.representation, m.type, m.bytes, m.scalars,
                       m.other_bytes, m.lecture ? std::to_string(*m.lecture) : "-");
  std::fwrite(out.data(), 1, out.size(), stdout);
}

void print_json(const std::vector<Row>& rows, const std::vector<MemoryRow>& memory) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Row& r : rows) {
    nlohmann::ordered_json o;
    o["operation"] = r.operation;
    o["representation"] = r.representation;
    o["mul"] = r.counts.mul;
    o["add"] = r.counts.add;
    o["div"] = r.counts.div;
    o["sqrt"] = r.counts.sqrt;
    o["trig"] = r.counts.trig;
    if (r.lecture) {
      nlohmann::ordered_json l;
      l["mul"] = r.lecture->mul;
      l["add"] = r.lecture->add;
      if (r.lecture->trig) l["trig"] = *r.lecture->trig;
      o["lecture"] = l;
    } else {
      o["lecture"] = nullptr;
    }
    list.push_back(o);
  }
  // Memory entries (C23): told apart from the counts by operation "memory" and their "bytes".
  for (const MemoryRow& m : memory) {
    nlohmann::ordered_json o;
    o["operation"] = "memory";
    o["representation"] = m.representation;
    o["type"] = m.type;
    o["scalar"] = m.scalar;
    o["bytes"] = m.bytes;
    o["scalar_bytes"] = m.scalar_bytes;
    o["scalars"] = m.scalars;
    o["other_bytes"] = m.other_bytes;
    if (m.lecture) o["lecture"] = {{"numbers", *m.lecture}};
    else o["lecture"] = nullptr;
    list.push_back(o);
  }
  const std::string s = list.dump(2) + "\n";
  std::fwrite(s.data(), 1, s.size(), stdout);
}

}  // namespace

void add_opcount_command(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand(
      "opcount", "Count the arithmetic of every operation by running rot on a counting scalar, beside the lecture's table");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json,
                "Print a JSON list of {operation, representation, mul, add, div, sqrt, trig, lecture} objects, then "
                "the memory entries {operation: memory, representation, type, scalar, bytes, scalar_bytes, scalars, "
                "other_bytes, lecture}");
  cmd->callback([json, &ctx] {
    const std::vector<Row> rows = measure_all();
    const std::vector<MemoryRow> memory = measure_memory();
    if (*json) {
      print_json(rows, memory);
    } else {
      print_text(rows, memory);
    }
    ctx.exit_code = 0;
  });
}

}  // namespace rotcheck::cli

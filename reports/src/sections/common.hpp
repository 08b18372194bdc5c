// Internal to rot_reports: the report's document model (sections of paragraphs, tables and
// figures) and the formatting helpers every section shares. A section is one function in
// sections/<name>.cpp that reads the Dataset and returns its Section; render.cpp lists them
// in reading order, output.cpp turns them into index.html, accuracy-tables.html and summary.md.
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "../figure.hpp"
#include "rot_reports/report.hpp"

namespace rot::reports::detail {

using Json = nlohmann::json;
// ---- the report's document model -----------------------------------------------------
struct Cell {
  Cell(std::string text_ = {}, std::string cls_ = {}) : text(std::move(text_)), cls(std::move(cls_)) {}
  std::string text;
  std::string cls;   // CSS class: "bad", "good", "over", "verdict holds", ...
  std::string href;  // optional link (HTML only)
  std::string title; // optional tooltip (HTML only)
};
struct Table {
  Table(std::string id_, std::string title_, std::string note_, std::vector<std::string> head_,
        std::vector<std::vector<Cell>> rows_ = {})
      : id(std::move(id_)), title(std::move(title_)), note(std::move(note_)), head(std::move(head_)), rows(std::move(rows_)) {}
  std::string id, title, note;
  std::vector<std::string> head;
  std::vector<std::vector<Cell>> rows;
  // Where the page shows it: in the flow; folded (a <details> that opens on a click or on a
  // link into it); or on the separate page `page` (e.g. "accuracy-tables.html"), with a link
  // where it would have been. summary.md holds only the tables marked `in_summary`.
  // `summary`: only in summary.md (a headline cut of a table the page shows whole).
  enum class Place { flow, folded, page, summary } place = Place::flow;
  std::string page;
  bool in_summary = false;
};
struct Block {
  enum class Kind { paragraph, table, figure } kind;
  std::size_t index = 0;  // into tables / figures
  std::string text;       // paragraph (plain text)
};
// A section of the report: its own paragraphs, tables and figures, in order. Each section
// is built by one function of sections/<name>.cpp from the Dataset alone.
struct Section {
  Section() = default;
  Section(std::string id_, std::string title_, std::vector<Block> blocks_ = {})
      : id(std::move(id_)), title(std::move(title_)), blocks(std::move(blocks_)) {}
  std::string id, title;
  std::vector<Block> blocks;
  std::vector<Table> tables;
  std::vector<Figure> figures;
  bool empty() const { return id.empty(); }  // a section with no id is not shown
  void paragraph(std::string text) { blocks.push_back({Block::Kind::paragraph, 0, std::move(text)}); }
  void table(Table t) {
    tables.push_back(std::move(t));
    blocks.push_back({Block::Kind::table, tables.size() - 1, {}});
  }
  void figure(Figure f) {
    figures.push_back(std::move(f));
    blocks.push_back({Block::Kind::figure, figures.size() - 1, {}});
  }
};

struct Document {
  std::vector<Section> sections;
  // The first screen: what was run (commit, machine, time) and the gates' results, one line
  // each (header.cpp: first_screen()).
  std::vector<std::string> first_screen;
};

inline std::string html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}
inline std::string md(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

inline std::string g3(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.3g}", v);
}
inline std::string f2(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : g3(v); }
inline std::string count(double v) { return std::isfinite(v) ? fmt::format("{:.0f}", v) : g3(v); }

// The unit roundoff u of a scalar named as the studies name them, for the guide lines
// of the figures in absolute units (a constant of the format, not a measured number).
inline double unit_roundoff(const std::string& scalar) {
  if (scalar == "float") return std::ldexp(1.0, -24);
  if (scalar == "double") return std::ldexp(1.0, -53);
  if (scalar == "long-double" || scalar == "long double" || scalar == "long_double")
    return std::ldexp(1.0, -64);
  return std::nan("");
}

// Order of scalars and regimes as a reader expects them, others after, alphabetically.
inline int rank(const std::string& v, std::initializer_list<const char*> order) {
  int i = 0;
  for (const char* o : order) {
    if (v == o) return i;
    ++i;
  }
  return i;
}
template <class C>
std::vector<std::string> sorted_unique(const C& values, std::initializer_list<const char*> order = {}) {
  std::vector<std::string> out(values.begin(), values.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  std::stable_sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
    return rank(a, order) < rank(b, order);
  });
  return out;
}
inline constexpr std::initializer_list<const char*> kScalarOrder = {"float", "double", "long-double"};

// ---- sidecar fields for the header ---------------------------------------------------
// The first of `keys` (dotted paths) present in j; then the same keys one level down.
inline const Json* find_key(const Json& j, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return nullptr;
  for (const char* k : keys)
    if (const Json* v = json_path(j, k)) return v;
  for (const auto& [name, v] : j.items())
    if (v.is_object())
      for (const char* k : keys)
        if (const Json* w = json_path(v, k)) return w;
  return nullptr;
}
inline std::string show(const Json* v) {
  if (!v) return "—";
  if (v->is_string()) return v->get<std::string>();
  if (v->is_array()) {
    std::string out;
    for (const auto& e : *v) out += (out.empty() ? "" : ", ") + (e.is_string() ? e.get<std::string>() : e.dump());
    return out.size() > 240 ? out.substr(0, 240) + "…" : out;
  }
  if (v->is_number_float()) return fmt::format("{:.4g}", v->get<double>());
  std::string out = v->dump();
  return out.size() > 240 ? out.substr(0, 240) + "…" : out;
}

// A sidecar's machine object {cpu, logical_cpus, memory_bytes} (studies/common/study_io.hpp)
// as one line; anything else as show() gives it.
inline std::string show_machine(const Json* v) {
  if (!v || !v->is_object()) return show(v);
  std::string out = v->contains("cpu") ? show(&(*v)["cpu"]) : "unknown CPU";
  if (v->contains("logical_cpus")) out += ", " + show(&(*v)["logical_cpus"]) + " logical CPUs";
  if (v->contains("memory_bytes") && (*v)["memory_bytes"].is_number())
    out += fmt::format(", {:.1f} GiB memory", (*v)["memory_bytes"].get<double>() / 1073741824.0);  // unit conversion
  return out;
}

// ---- claims --------------------------------------------------------------------------
struct ClaimInfo {
  const char* id;
  const char* text;
  const char* section;  // where the report shows the evidence of a study
};
// Short statements of C1–C29 (docs/lecture-claims.md); the report shows the text
// from claims.json when present, this one otherwise.
inline constexpr ClaimInfo kClaims[] = {
    {"C1", "A rotation is three successive rotations: precession about Oz, nutation about the line of nodes, spin about Oz' (intrinsic z-x-z).", "gimbal"},
    {"C2", "Interpolating the three Euler angles linearly is not quite the geodesic.", "interpolation"},
    {"C3", "Gimbal lock: when the nutation aligns two axes, one degree of freedom is lost.", "gimbal"},
    {"C4", "A 3×3 rotation matrix has no gimbal lock.", "gimbal"},
    {"C5", "Interpolating the 9 entries of two rotation matrices does not give orthonormal matrices, and can lose a degree of freedom.", "interpolation"},
    {"C6", "z = x + iy with i² = −1; real part, imaginary part, conjugate x − iy.", ""},
    {"C7", "Equality, sum, difference, scalar product and product zw = (xu − yv) + i(xv + yu).", ""},
    {"C8", "Every z has a polar form r(cos θ + i sin θ) = r·e^{iθ}, r ≥ 0.", ""},
    {"C9", "Multiplying z by e^{iθ} rotates P(z) by θ about the origin.", ""},
    {"C10", "A quaternion is a + bi + cj + dk with i² = j² = k² = ijk = −1.", ""},
    {"C11", "ij = k, jk = i, ki = j, ji = −k, kj = −i, ik = −j; the product is not commutative.", ""},
    {"C12", "QQ' = aa' − V·V' + aV' + a'V + V×V'.", ""},
    {"C13", "Q* = a − V; ‖Q‖² = QQ* = a² + V²; norm-1 quaternions are unit.", ""},
    {"C14", "Q⁻¹ = Q*/‖Q‖², Q** = Q, (Q+Q')* = Q*+Q'*, (QQ')* = Q'*Q*, (QQ')⁻¹ = Q'⁻¹Q⁻¹.", ""},
    {"C15", "A quaternion of norm q can be written q(cos Φ + sin Φ N), N unit.", ""},
    {"C16", "(cos Φ + sin Φ N)(0 + U)(cos Φ + sin Φ N)* rotates U by 2Φ about N.", ""},
    {"C17", "Applying R1 (Q1) then R2 (Q2) gives the rotation Q2·Q1.", ""},
    {"C18", "s(t) = (r q⁻¹)^t q interpolates from q to r.", ""},
    {"C19", "Equivalently s(t) = (sin((1−t)θ) q + sin(tθ) r) / sin θ, cos θ = q·r.", ""},
    {"C20", "As t goes from 0 to 1, s(t) turns about a fixed axis at constant speed.", "interpolation"},
    {"C21", "If q0 = q1 then s(t) = q0 for every t (the formula divides by sin θ = 0).", ""},
    {"C22", "In pose blending, Euler-angle interpolation shows artefacts that quaternion interpolation avoids.", "blend"},
    {"C23", "Memory: matrix 9 numbers, quaternion 4, axis-angle 4 (or 3 as axis×angle).", "cost"},
    {"C24", "Composition: matrices 27 mul + 18 add; quaternions 16 mul + 12 add.", "cost"},
    {"C25", "Rotating a vector: matrix 9+6; quaternion 21+18; axis-angle 23+16 + 2 sin/cos.", "cost"},
    {"C26", "Operations on quaternions are numerically more stable than on matrices.", "drift"},
    {"C27", "Quaternions are faster than matrices.", "cost"},
    {"C28", "Quaternions avoid gimbal lock.", "gimbal"},
    {"C29", "Quaternions are useful for interpolating between two rotations.", "interpolation"},
};

inline std::string verdict_label(const std::string& v) {
  if (v == "holds") return "holds";
  if (v == "holds-with-qualification") return "holds with a qualification";
  if (v == "does-not-hold") return "does not hold";
  if (v == "mixed") return "mixed";
  if (v == "not-measured") return "not measured";
  return v;
}
inline std::string verdict_class(const std::string& v) {
  if (v == "holds") return "verdict holds";
  if (v == "holds-with-qualification") return "verdict qualified";
  if (v == "does-not-hold") return "verdict fails";
  if (v == "mixed") return "verdict mixed";
  if (v == "not-measured") return "verdict none";
  return "verdict none";
}

inline constexpr const char* kPiTics =
    "set xtics (\"−π\" -pi, \"−π/2\" -pi/2, \"0\" 0, \"π/4\" pi/4, \"π/2\" pi/2, \"3π/4\" 3*pi/4, \"π\" pi)\n";

// ---- the sections, in the files of the same name -------------------------------------
Section ledger_section(const Dataset& d);
Section header_section(const Dataset& d, const ReportOptions& opt);
Section thorough_section(const Dataset& d);
Section drift_section(const Dataset& d);
Section reynolds_section(const Dataset& d);
Section drift_sweep_section(const Dataset& d);
Section accuracy_section(const Dataset& d);
Section interpolation_section(const Dataset& d);
Section blend_section(const Dataset& d);
Section resample_section(const Dataset& d);
// The stick figure of the blend and resample sections (blend.cpp): a pose's joints in the
// front view, drawn into p as spine / left / right limbs (body_side: 0 centre, 1 left, 2 right
// from the CMU names), one marked joint, and the ground line.
struct StickJoint {
  std::string joint, parent;
  double x = 0, y = 0;
};
int body_side(const std::string& joint);
std::string deg(double v);
void add_stick_figure(Panel& p, const std::vector<StickJoint>& pose, const std::string& mark_joint, const std::string& mark_label);
Section gimbal_section(const Dataset& d);
Section cost_section(const Dataset& d);
Section peers_section(const Dataset& d);
Section gate_section(const BaselineCheck& check);
// The lines of the first screen: provenance and the gates (header.cpp).
std::vector<std::string> first_screen(const Dataset& d, const ReportOptions& opt);

// ---- output (output.cpp) ---------------------------------------------------------------
std::string render_html(const Document& doc, const std::vector<Diagnostic>& problems);
std::string render_markdown(const Document& doc, const std::vector<Diagnostic>& problems);
// The separate pages the tables placed on one (Table::Place::page), file name -> content.
std::vector<std::pair<std::string, std::string>> render_pages(const Document& doc);

}  // namespace rot::reports::detail

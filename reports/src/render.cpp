// The report: sections of tables and figures built from the Dataset, rendered twice — as a
// self-contained HTML page (inline SVG and CSS, a print stylesheet, no script, no network)
// and as Markdown with the same tables. Numbers are selected, sorted and formatted, never
// recomputed: the only reductions are the median/min/max of the seeds at one checkpoint,
// which pick values the study wrote.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <unistd.h>

#include <fmt/format.h>

#include "figure.hpp"
#include "rot_reports/report.hpp"

#ifndef ROT_REPORT_TOOL_VERSION
#define ROT_REPORT_TOOL_VERSION "unknown"
#endif
#ifndef ROT_REPORT_GIT_REVISION
#define ROT_REPORT_GIT_REVISION "unknown"
#endif

namespace rot::reports {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

namespace {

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
  std::string id, title, note;
  std::vector<std::string> head;
  std::vector<std::vector<Cell>> rows;
};
struct Block {
  enum class Kind { paragraph, table, figure } kind;
  std::size_t index = 0;  // into tables / figures
  std::string text;       // paragraph (plain text)
};
struct Section {
  std::string id, title;
  std::vector<Block> blocks;
};
struct Document {
  std::vector<Section> sections;
  std::vector<Table> tables;
  std::vector<Figure> figures;
  void paragraph(Section& s, std::string text) { s.blocks.push_back({Block::Kind::paragraph, 0, std::move(text)}); }
  void table(Section& s, Table t) {
    tables.push_back(std::move(t));
    s.blocks.push_back({Block::Kind::table, tables.size() - 1, {}});
  }
  void figure(Section& s, Figure f) {
    figures.push_back(std::move(f));
    s.blocks.push_back({Block::Kind::figure, figures.size() - 1, {}});
  }
};

std::string html(const std::string& s) {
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
std::string md(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

std::string g3(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.3g}", v);
}
std::string f2(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : g3(v); }
std::string count(double v) { return std::isfinite(v) ? fmt::format("{:.0f}", v) : g3(v); }

// The unit roundoff u of a scalar named as the studies name them, for the guide lines
// of the figures in absolute units (a constant of the format, not a measured number).
double unit_roundoff(const std::string& scalar) {
  if (scalar == "float") return std::ldexp(1.0, -24);
  if (scalar == "double") return std::ldexp(1.0, -53);
  if (scalar == "long-double" || scalar == "long double" || scalar == "long_double")
    return std::ldexp(1.0, -64);
  return std::nan("");
}

// Order of scalars and regimes as a reader expects them, others after, alphabetically.
int rank(const std::string& v, std::initializer_list<const char*> order) {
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
constexpr std::initializer_list<const char*> kScalarOrder = {"float", "double", "long-double"};

// ---- sidecar fields for the header ---------------------------------------------------
// The first of `keys` (dotted paths) present in j; then the same keys one level down.
const Json* find_key(const Json& j, std::initializer_list<const char*> keys) {
  if (!j.is_object()) return nullptr;
  for (const char* k : keys)
    if (const Json* v = json_path(j, k)) return v;
  for (const auto& [name, v] : j.items())
    if (v.is_object())
      for (const char* k : keys)
        if (const Json* w = json_path(v, k)) return w;
  return nullptr;
}
std::string show(const Json* v) {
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
std::string show_machine(const Json* v) {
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
constexpr ClaimInfo kClaims[] = {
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

std::string verdict_label(const std::string& v) {
  if (v == "holds") return "holds";
  if (v == "holds-with-qualification") return "holds with a qualification";
  if (v == "does-not-hold") return "does not hold";
  if (v == "mixed") return "mixed";
  if (v == "not-measured") return "not measured";
  return v;
}
std::string verdict_class(const std::string& v) {
  if (v == "holds") return "verdict holds";
  if (v == "holds-with-qualification") return "verdict qualified";
  if (v == "does-not-hold") return "verdict fails";
  if (v == "mixed") return "verdict mixed";
  if (v == "not-measured") return "verdict none";
  return "verdict none";
}

// ---- section builders ----------------------------------------------------------------
void header_section(Document& doc, const Dataset& d, const ReportOptions& opt) {
  Section s{"run", "What was run", {}};
  Table t{"run-table", "Provenance of the data, from the studies' sidecars", "", {"", }, {}};
  std::vector<std::string> studies;
  for (const char* st : {"drift", "accuracy", "lecture", "blend"})
    if (d.sidecars.count(st)) studies.push_back(st);
  for (const auto& st : studies) t.head.push_back(st);
  struct Field {
    const char* label;
    std::initializer_list<const char*> keys;
  };
  const Field fields[] = {
      {"tool version", {"tool_version", "version"}},
      {"git revision", {"git_revision", "git", "revision", "git_describe"}},
      {"compiler", {"compiler"}},
      {"build type", {"build_type"}},
      {"flags", {"flags", "compiler_flags", "cxx_flags", "build_flags"}},
      {"preset", {"configuration.preset", "preset"}},
      {"seeds", {"seed_list", "seeds", "seed"}},
      {"reference precision (bits)", {"reference.precision_bits", "reference_precision_bits", "reference_bits", "reference_precision"}},
      {"reference self-check", {"reference.self_check.passed", "reference_self_check", "self_check"}},
      {"machine", {"machine", "build.machine", "hostname", "host", "run.host"}},
      {"started (UTC)", {"start_time", "run.started_utc", "started", "date"}},
      {"run time (s)", {"run_time_seconds", "run.seconds", "run_time_s", "run_time", "elapsed_s"}},
  };
  for (const Field& f : fields) {
    std::vector<Cell> row{{f.label, "rowhead"}};
    for (const auto& st : studies) {
      const Json* v = find_key(d.sidecars.at(st), f.keys);
      row.push_back({f.label == std::string("machine") ? show_machine(v) : show(v)});
    }
    t.rows.push_back(std::move(row));
  }
  char host[256] = "unknown";
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  doc.paragraph(s, fmt::format("Report rendered {} on {} by rotcheck {} ({}) from the study folder {}.",
                               when, host, ROT_REPORT_TOOL_VERSION, ROT_REPORT_GIT_REVISION,
                               opt.in.string()));
  std::string inputs;
  for (const auto& [file, present] : d.present) inputs += fmt::format("{}{} {}", inputs.empty() ? "" : ", ", file, present ? "✓" : "missing");
  doc.paragraph(s, "Inputs: " + inputs + ".");
  if (studies.empty())
    doc.paragraph(s, "No study sidecar could be read: nothing is known about how the data were produced.");
  else
    doc.table(s, std::move(t));
  doc.sections.push_back(std::move(s));
}

void ledger_section(Document& doc, const Dataset& d) {
  Section s{"ledger", "The claim ledger (C1–C29)", {}};
  std::map<std::string, const Json*> by_id;
  if (d.claims)
    for (const auto& c : *d.claims)
      if (c.is_object() && c.contains("claim") && c["claim"].is_string()) by_id[c["claim"]] = &c;
  // First the one-line-per-claim view (claim, verdict, the rule that decided it), then the
  // details: the qualification with its numbers, the evidence, the command.
  Table glance{"ledger-glance", "Claim → verdict at a glance (the details follow)", "", {"claim", "statement", "verdict", "decided by"}, {}};
  for (const ClaimInfo& info : kClaims) {
    const auto it = by_id.find(info.id);
    const std::string verdict = it == by_id.end() ? std::string("no evidence yet") : it->second->value("verdict", std::string("no evidence yet"));
    Cell v{verdict_label(verdict), verdict_class(verdict)};
    v.href = std::string("#ledger-table-") + info.id;
    std::string rule = it == by_id.end() ? std::string("—") : it->second->value("rule", std::string("—"));
    if (rule.size() > 160) rule = rule.substr(0, rule.rfind(' ', 157)) + " …";
    glance.rows.push_back({{info.id, "rowhead"}, {info.text}, v, {rule}});
  }
  Table t{"ledger-table", "Verdicts from `rotcheck prove --all --json` (claims.json)", "",
          {"claim", "statement", "verdict", "qualification", "evidence", "reproduce"}, {}};
  std::map<std::string, int> tally;
  for (const ClaimInfo& info : kClaims) {
    const auto it = by_id.find(info.id);
    std::vector<Cell> row{{info.id, "rowhead"}};
    if (it == by_id.end()) {
      row.push_back({info.text});
      row.push_back({"no evidence yet", "verdict none"});
      row.push_back({"—"});
      row.push_back({d.claims ? "claims.json has no entry for this claim" : "claims.json is missing"});
      row.push_back({"—"});
      ++tally["no evidence yet"];
    } else {
      const Json& c = *it->second;
      const std::string verdict = c.value("verdict", std::string("no evidence yet"));
      row.push_back({c.contains("text") && c["text"].is_string() ? c["text"].get<std::string>() : info.text});
      Cell v{verdict_label(verdict), verdict_class(verdict)};
      if (info.section[0] != '\0') v.href = std::string("#") + info.section;
      row.push_back(v);
      row.push_back({c.contains("qualification") && c["qualification"].is_string() && !c["qualification"].get<std::string>().empty()
                         ? c["qualification"].get<std::string>() : "—"});
      std::string evidence;
      if (c.contains("evidence") && c["evidence"].is_array())
        for (const auto& e : c["evidence"]) {
          if (!e.is_object()) continue;
          std::string item = fmt::format("{} {}", e.value("kind", std::string("?")), e.value("name", std::string("?")));
          if (e.contains("cases") && e["cases"].is_number()) item += fmt::format(" ({} cases)", e["cases"].dump());
          if (e.contains("detail") && e["detail"].is_string() && !e["detail"].get<std::string>().empty())
            item += ": " + e["detail"].get<std::string>();
          evidence += (evidence.empty() ? "" : "; ") + item;
        }
      row.push_back({evidence.empty() ? "—" : evidence});
      row.push_back({c.value("command", std::string("—")), "code"});
      ++tally[verdict_label(verdict)];
    }
    t.rows.push_back(std::move(row));
  }
  std::string summary;
  for (const auto& [label, n] : tally) summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", n, label);
  doc.paragraph(s, "Tally: " + summary + ". A claim without an entry in claims.json is shown as “no evidence yet”: "
                   "the report never supplies a verdict of its own. Each verdict is computed by `rotcheck prove` from a rule over the laws "
                   "and the study outputs (the rule and every number it used, with its file and line, are in claims.json); a verdict "
                   "links to the section with the study's data.");
  doc.table(s, std::move(glance));
  doc.table(s, std::move(t));
  doc.sections.push_back(std::move(s));
}

// The thorough property run (make properties-thorough), when its summary is in the folder:
// its seed, totals, and every property that did not pass, as the summary states them.
void thorough_section(Document& doc, const Dataset& d) {
  if (!d.thorough) return;
  const Json& t = *d.thorough;
  Section s{"thorough", "Properties, thorough profile (make properties-thorough)", {}};
  const Json& tot = t.contains("totals") && t["totals"].is_object() ? t["totals"] : Json::object();
  doc.paragraph(s, fmt::format("Run of {} (git {}, RapidCheck seed {}, RC_PARAMS \"{}\", {} s wall): {} properties, {} passed, {} failed, {} did not "
                               "finish, {} cases in all. Replay a failure with RC_PARAMS=\"seed={}\" and the test's executable and filter "
                               "(properties/README.md).",
                               t.value("started_utc", std::string("?")), t.value("git_revision", std::string("?")), t.value("seed", std::string("?")),
                               t.value("rc_params", std::string()), t.value("wall_seconds", 0), tot.value("properties", 0), tot.value("passed", 0),
                               tot.value("failed", 0), tot.value("did_not_finish", 0), tot.value("cases", 0), t.value("seed", std::string("?"))));
  Table bad{"thorough-failures", "Properties that did not pass in the thorough run", "", {"test", "verdict", "cases"}, {}};
  if (t.contains("tests") && t["tests"].is_array())
    for (const auto& x : t["tests"])
      if (x.is_object() && !x.value("passed", false))
        bad.rows.push_back({{x.value("id", std::string("?")), "code"}, {x.value("verdict", std::string("?")), "bad"}, {fmt::format("{}", x.value("cases", 0))}});
  if (bad.rows.empty()) doc.paragraph(s, "Every property passed (or, for the lecture's counter-examples, was falsified as expected).");
  else doc.table(s, std::move(bad));
  doc.sections.push_back(std::move(s));
}

// median / min / max of the values at each step (values the study wrote, picked, not computed)
struct Reduced {
  std::vector<double> x, med, lo, hi;
};
Reduced reduce_by_step(const std::map<double, std::vector<double>>& by_step) {
  Reduced r;
  for (auto [step, values] : by_step) {
    std::sort(values.begin(), values.end(), [](double a, double b) {
      return std::isnan(b) ? !std::isnan(a) : a < b;  // NaN last
    });
    r.x.push_back(step);
    r.med.push_back(values[(values.size() - 1) / 2]);  // the lower median: a value that was written
    r.lo.push_back(values.front());
    r.hi.push_back(values.back());
  }
  return r;
}

void drift_section(Document& doc, const Dataset& d) {
  Section s{"drift", "Drift: error growth along chains of compositions (C26)", {}};
  if (d.drift.empty() && d.drift_fits.empty()) {
    doc.paragraph(s, "No drift data (see the problems at the top).");
    doc.sections.push_back(std::move(s));
    return;
  }
  std::set<std::string> gens, scalars;
  for (const auto& r : d.drift) {
    gens.insert(r.generator);
    scalars.insert(r.scalar);
  }
  auto fit_of = [&](const std::string& sc, const std::string& rep, const std::string& pol,
                    const std::string& gen, const std::string& metric) -> const DriftFitRow* {
    for (const auto& f : d.drift_fits)
      if (f.scalar == sc && f.representation == rep && f.policy == pol && f.generator == gen && f.metric == metric)
        return &f;
    return nullptr;
  };
  doc.paragraph(s, "Each chain composes N steps; the error is measured against the same chain in high precision "
                   "(see the header for its precision and self-check). On log–log axes a straight line of slope 1 is the "
                   "deterministic bound N·u, slope ½ the random-walk estimate √N·u (u = unit roundoff of the scalar).");
  for (const auto& gen : sorted_unique(gens)) {
    for (const auto& sc : sorted_unique(scalars, kScalarOrder)) {
      // angle error in u, one series per representation × policy
      std::map<std::pair<std::string, std::string>, std::map<double, std::vector<double>>> angle;
      std::map<std::tuple<std::string, std::string, std::string>, std::map<double, std::vector<double>>> defects;
      for (const auto& r : d.drift) {
        if (r.generator != gen || r.scalar != sc) continue;
        if (r.metric == "angle_u") angle[{r.representation, r.policy}][r.step].push_back(r.value);
        if (r.metric == "ortho_defect" || r.metric == "det_defect" || r.metric == "norm_defect")
          defects[{r.representation, r.policy, r.metric}][r.step].push_back(r.value);
      }
      if (!angle.empty()) {
        Figure f{"drift-angle-" + gen + "-" + sc, "", "", {}, 1, 960, 480, "", "", "", "", ""};
        for (char& c : f.id) if (c == ':' || c == '/' || c == ' ') c = '_';
        f.title = fmt::format("Angle error vs N — {} steps, {}", gen, sc);
        Panel p{f.title, "N (number of compositions)", "angle error / u", true, true, {}, {}, ""};
        int k = 0;
        for (const auto& [key, by_step] : angle) {
          const Reduced r = reduce_by_step(by_step);
          const DriftFitRow* fit = fit_of(sc, key.first, key.second, gen, "angle_u");
          if (!fit) fit = fit_of(sc, key.first, key.second, gen, "angle_rad");
          Series ser{fmt::format("{} / {}{}", key.first, key.second,
                                 fit ? fmt::format(" (slope {})", f2(fit->exponent)) : ""),
                     r.x, r.med, r.lo, r.hi, "linespoints", k++, 1};
          p.series.push_back(std::move(ser));
        }
        p.guides = {{"x", "N·u"}, {"sqrt(x)", "√N·u"}};
        f.panels.push_back(std::move(p));
        f.caption = "What to look at: the slope of each line against the two dashed guides — parallel to √N·u means "
                    "rounding errors add up like a random walk, parallel to N·u means they accumulate coherently; "
                    "the vertical gap between matrix and quaternion lines is the C26 comparison. Line: median over seeds; "
                    "shaded band: min–max over seeds; slope in the legend: the study's fitted exponent. Exact zeros "
                    "are not drawn on the log axis.";
        doc.figure(s, std::move(f));
      }
      if (!defects.empty()) {
        Figure f{"drift-defects-" + gen + "-" + sc, "", "", {}, 1, 960, 480, "", "", "", "", ""};
        for (char& c : f.id) if (c == ':' || c == '/' || c == ' ') c = '_';
        f.title = fmt::format("Orthogonality, determinant and norm defects vs N — {} steps, {}", gen, sc);
        Panel p{f.title, "N (number of compositions)", "defect", true, true, {}, {}, ""};
        int k = 0;
        for (const auto& [key, by_step] : defects) {
          const Reduced r = reduce_by_step(by_step);
          const auto& [rep, pol, metric] = key;
          p.series.push_back({fmt::format("{} {} / {}", rep, metric, pol), r.x, r.med, r.lo, r.hi,
                              "linespoints", k++, 1});
        }
        const double u = unit_roundoff(sc);
        if (std::isfinite(u))
          p.guides = {{fmt::format("{:.17g}*x", u), "N·u"}, {fmt::format("{:.17g}*sqrt(x)", u), "√N·u"}};
        f.panels.push_back(std::move(p));
        f.caption = "What to look at: without renormalization the matrix loses orthogonality (‖RᵀR − I‖_F, |det R − 1|) "
                    "and the quaternion its unit norm (| |q| − 1 |), growing roughly like the guides; a renormalization "
                    "policy should hold its defect flat near u. Median over seeds, band min–max.";
        doc.figure(s, std::move(f));
      }
    }
  }
  if (!d.drift_fits.empty()) {
    Table t{"drift-fits", "Fitted growth of each error against N (drift_fits.csv)",
            "exponent: log–log least-squares slope over the checkpoints (½: √N, 1: N); c: the constant in c·√N·u; "
            "ranges are over the seeds.",
            {"generator", "scalar", "representation", "policy", "metric", "seeds", "exponent", "exponent min–max", "c (√N·u)", "c min–max"}, {}};
    std::vector<DriftFitRow> fits = d.drift_fits;
    std::stable_sort(fits.begin(), fits.end(), [](const auto& a, const auto& b) {
      return std::tuple(a.generator, rank(a.scalar, kScalarOrder), a.scalar, a.metric, a.representation, a.policy) <
             std::tuple(b.generator, rank(b.scalar, kScalarOrder), b.scalar, b.metric, b.representation, b.policy);
    });
    for (const auto& f : fits)
      t.rows.push_back({{f.generator}, {f.scalar}, {f.representation}, {f.policy}, {f.metric}, {count(f.seeds)},
                        {f2(f.exponent), "num"}, {f2(f.exponent_min) + " – " + f2(f.exponent_max), "num"},
                        {g3(f.c_sqrtN), "num"}, {g3(f.c_sqrtN_min) + " – " + g3(f.c_sqrtN_max), "num"}});
    doc.table(s, std::move(t));
  }
  // Seed spread at the last checkpoint of each configuration.
  std::map<std::tuple<std::string, std::string, std::string, std::string, std::string>, std::map<double, std::vector<double>>> last;
  for (const auto& r : d.drift)
    if (r.metric == "angle_u" || r.metric == "angle_rad")
      last[{r.generator, r.scalar, r.representation, r.policy, r.metric}][r.step].push_back(r.value);
  if (!last.empty()) {
    Table t{"drift-spread", "Spread across seeds at the largest N of each chain", "min, median and max over the seeds of the value at the last checkpoint.",
            {"generator", "scalar", "representation", "policy", "metric", "N", "seeds", "min", "median", "max"}, {}};
    for (const auto& [key, by_step] : last) {
      auto values = by_step.rbegin()->second;
      std::sort(values.begin(), values.end());
      const auto& [gen, sc, rep, pol, metric] = key;
      t.rows.push_back({{gen}, {sc}, {rep}, {pol}, {metric}, {g3(by_step.rbegin()->first), "num"},
                        {std::to_string(values.size()), "num"}, {g3(values.front()), "num"},
                        {g3(values[(values.size() - 1) / 2]), "num"}, {g3(values.back()), "num"}});
    }
    doc.table(s, std::move(t));
  }
  doc.sections.push_back(std::move(s));
}

void accuracy_section(Document& doc, const Dataset& d) {
  Section s{"accuracy", "Accuracy of each operation, per regime, in units of u", {}};
  if (d.accuracy.empty() && d.accuracy_sweep.empty()) {
    doc.paragraph(s, "No accuracy data (see the problems at the top).");
    doc.sections.push_back(std::move(s));
    return;
  }
  std::set<std::string> scalars, regimes;
  for (const auto& r : d.accuracy) {
    scalars.insert(r.scalar);
    regimes.insert(r.regime);
  }
  const auto regime_list = sorted_unique(regimes, {"all", "uniform"});
  // value lookup (scalar, op, alg, regime, metric) -> value
  std::map<std::tuple<std::string, std::string, std::string, std::string, std::string>, double> v;
  std::set<std::pair<std::string, std::string>> ops;
  for (const auto& r : d.accuracy) {
    v[{r.scalar, r.operation, r.algorithm, r.regime, r.metric}] = r.value;
    ops.insert({r.operation, r.algorithm});
  }
  doc.paragraph(s, "Each cell: maximum / 99.9th percentile of the error in units of u of the scalar, over the inputs "
                   "of that regime; for Euler outputs both the angle error (ill-conditioned at gimbal lock) and the "
                   "backward error (the rotation rebuilt from the angles) are shown. Cells in double above the "
                   "library's 4 u goal are marked; NaN counts are shown when non-zero. The peers_ operations measure "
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
          // The 4u goal is the library's: a peer's cells (peers_ operations) are not marked.
          const bool peer = alg == "eigen" || alg == "glm";
          if (sc == "double" && !peer && (m.label != std::string("angle")) && !(mx->second <= 4.0)) c.cls += " over";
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
    doc.table(s, std::move(t));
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
    Figure f{"sweep-" + sing + "-" + sc, "", "", {}, by_op.size() > 1 ? 2 : 1, 1000, 430, "", "", "", "", ""};
    f.title = fmt::format("Error ({}) vs distance to the singularity “{}” — {}", metric, sing, sc);
    for (const auto& [op, algs] : by_op) {
      Panel p{op, "distance to the singularity", "error / u", true, true, {}, {},
              "set key outside below center horizontal spacing 1.0\nset bmargin 7\nset title offset 0,-0.5\n"};
      for (const auto& [alg, pts] : algs) {
        const bool library = alg == "rot";
        Series ser{alg, {}, {}, {}, {}, "linespoints", library ? 0 : 1 + static_cast<int>(p.series.size()), library ? 1 : 2};
        for (const auto& [x, y] : pts) {
          ser.x.push_back(x);
          ser.y.push_back(y);
        }
        p.series.push_back(std::move(ser));
      }
      p.guides = {{"4", "4 u"}};
      f.panels.push_back(std::move(p));
    }
    f.caption = "What to look at: toward the singularity (to the left) a naive algorithm (dashed) loses accuracy — "
                "typically like 1/distance or 1/√distance — while the library's algorithm (rot, solid) should stay flat "
                "near the 4 u line; the gap is why each accurate algorithm was chosen. One panel per operation.";
    doc.figure(s, std::move(f));
  }
  doc.sections.push_back(std::move(s));
}

constexpr const char* kPiTics =
    "set xtics (\"−π\" -pi, \"−π/2\" -pi/2, \"0\" 0, \"π/4\" pi/4, \"π/2\" pi/2, \"3π/4\" 3*pi/4, \"π\" pi)\n";

void interpolation_section(Document& doc, const Dataset& d) {
  Section s{"interpolation", "Interpolation: Euler angles, SLERP, matrix lerp (C2, C20, C5, C29)", {}};
  if (d.lecture.empty()) {
    doc.paragraph(s, "No lecture data (see the problems at the top).");
    doc.sections.push_back(std::move(s));
    return;
  }
  // figure -> method -> metric -> t -> value
  std::map<std::string, std::map<std::string, std::map<std::string, std::map<double, double>>>> L;
  for (const auto& r : d.lecture) L[r.figure][r.method][r.metric][r.t] = r.value;

  if (L.count("c2-path")) {
    Figure f{"c2-path", "C2: the path of a rotated axis on the unit sphere, Euler-angle lerp vs SLERP", "", {}, 2, 1000, 520, "", "", "", "", ""};
    const std::pair<const char*, const char*> views[] = {{"x", "y"}, {"x", "z"}};
    for (const auto& [a, b] : views) {
      Panel p{fmt::format("seen along {} ({}–{} plane)", a == std::string("x") && b == std::string("y") ? "+z" : "−y", a, b), a, b, false, false, {}, {},
              "set size ratio -1\nset xrange [-1.15:1.15]\nset yrange [-1.15:1.15]\n"
              "set object 1 circle at 0,0 size 1 fs empty border lc rgb \"#999999\" dt 3\n"
              "set key outside below center horizontal spacing 1.0\nset bmargin 6\n"};
      int k = 0;
      for (const auto& [method, metrics] : L["c2-path"]) {
        Series ser{method, {}, {}, {}, {}, "lines", k++, 1};
        if (!metrics.count(a) || !metrics.count(b)) continue;
        for (const auto& [t, va] : metrics.at(a)) {
          const auto vb = metrics.at(b).find(t);
          if (vb == metrics.at(b).end()) continue;
          ser.x.push_back(va);
          ser.y.push_back(vb->second);
        }
        p.series.push_back(std::move(ser));
      }
      f.panels.push_back(std::move(p));
    }
    f.caption = "What to look at: orthographic projections of the tip of the rotated axis for t from 0 to 1. SLERP "
                "follows a great-circle arc (the geodesic, a straight chord-like arc in projection), Euler-angle "
                "interpolation between the same two orientations bends away from it — C2's “not quite the geodesic”. "
                "Dotted circle: the unit sphere's outline.";
    doc.figure(s, std::move(f));
  }
  if (L.count("c20-speed")) {
    Figure f{"c20-speed", "C20: angular speed along the interpolation", "", {}, 1, 960, 440, "", "", "", "", ""};
    Panel p{f.title, "t", "angular speed (rad per unit t)", false, false, {}, {}, ""};
    int k = 0;
    for (const auto& [method, metrics] : L["c20-speed"]) {
      Series ser{method, {}, {}, {}, {}, "lines", k++, 1};
      for (const auto& [metric, pts] : metrics)
        for (const auto& [t, v] : pts) {
          ser.x.push_back(t);
          ser.y.push_back(v);
        }
      p.series.push_back(std::move(ser));
    }
    f.panels.push_back(std::move(p));
    f.caption = "What to look at: SLERP's angular speed is flat (constant speed about a fixed axis, C20); Euler-angle "
                "interpolation speeds up and slows down along the way.";
    doc.figure(s, std::move(f));
  }
  if (L.count("c5-matrix-lerp")) {
    Figure f{"c5-matrix-lerp", "C5: element-wise interpolation of two rotation matrices", "", {}, 2, 1000, 460, "", "", "", "", ""};
    for (const char* metric : {"ortho_defect", "det"}) {
      Panel p{metric == std::string("det") ? "det M(t)" : "orthogonality defect ‖MᵀM − I‖_F", "t",
              metric == std::string("det") ? "det" : "‖MᵀM − I‖_F", false, false, {}, {}, "set key outside below center horizontal spacing 1.0\nset bmargin 8\n"};
      int k = 0;
      for (const auto& [method, metrics] : L["c5-matrix-lerp"]) {
        if (!metrics.count(metric)) continue;
        Series ser{method, {}, {}, {}, {}, "lines", k++, 1};
        for (const auto& [t, v] : metrics.at(metric)) {
          ser.x.push_back(t);
          ser.y.push_back(v);
        }
        p.series.push_back(std::move(ser));
      }
      if (metric == std::string("det")) {
        p.guides = {{"1", "det = 1"}};
        p.settings += "set yrange [*:1.08]\n";  // keep the det = 1 guide off the frame
      }
      f.panels.push_back(std::move(p));
    }
    f.caption = "What to look at: at the ends the matrices are rotations (defect 0, det 1); in between the "
                "element-wise blend is not orthonormal and its determinant drops below 1 — to 0 for two rotations "
                "half a turn apart, where a degree of freedom is lost (C5).";
    doc.figure(s, std::move(f));
  }
  // Any other lecture figure the study wrote: one panel per metric, one series per method.
  for (const auto& [fig, methods] : L) {
    if (fig == "c2-path" || fig == "c20-speed" || fig == "c5-matrix-lerp") continue;
    std::set<std::string> metric_names;
    for (const auto& [m, metrics] : methods)
      for (const auto& [metric, pts] : metrics) metric_names.insert(metric);
    Figure f{"lecture-" + fig, "Lecture figure " + fig, "", {}, metric_names.size() > 1 ? 2 : 1, 1000, 440, "", "", "", "", ""};
    for (const auto& metric : metric_names) {
      Panel p{metric, "t", metric, false, false, {}, {}, "set key outside below center horizontal spacing 1.0\nset bmargin 6\n"};
      int k = 0;
      for (const auto& [method, metrics] : methods) {
        if (!metrics.count(metric)) continue;
        Series ser{method, {}, {}, {}, {}, "lines", k++, 1};
        for (const auto& [t, v] : metrics.at(metric)) {
          ser.x.push_back(t);
          ser.y.push_back(v);
        }
        p.series.push_back(std::move(ser));
      }
      f.panels.push_back(std::move(p));
    }
    f.caption = "Data of the lecture study's figure “" + fig + "”, as written in lecture.csv.";
    doc.figure(s, std::move(f));
  }
  doc.sections.push_back(std::move(s));
}

void gimbal_section(Document& doc, const Dataset& d) {
  Section s{"gimbal", "Gimbal lock: conditioning of the Euler-angle parametrization (C3, C4, C28)", {}};
  if (d.gimbal.empty()) {
    doc.paragraph(s, "No gimbal data (see the problems at the top).");
    doc.sections.push_back(std::move(s));
    return;
  }
  std::map<std::string, std::map<std::string, std::map<double, double>>> G;  // metric -> seq -> angle -> v
  for (const auto& r : d.gimbal) G[r.metric][r.sequence][r.middle_angle] = r.value;
  Figure f{"gimbal-sigma", "C3: singular values of the Euler-angle Jacobian vs the middle angle", "", {}, G.size() > 1 ? 2 : 1, 1000, 460, "", "", "", "", ""};
  std::vector<std::string> order;  // σ_min first: it is the one that shows the lock
  for (const auto& [metric, seqs] : G) order.push_back(metric);
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return (a == "sigma_min") > (b == "sigma_min"); });
  for (const auto& metric : order) {
    const auto& seqs = G.at(metric);
    const std::string label = metric == "sigma_min" ? "σ_min" : metric == "sigma_max" ? "σ_max" : metric;
    const bool singular_value = metric == "sigma_min" || metric == "sigma_max";
    Panel p{singular_value ? label + " of ∂(rotation)/∂(angles)" : label + " vs the middle angle", "middle angle (rad)", label,
            false, false, {}, {},
            std::string(kPiTics) + "set key outside below center horizontal spacing 1.0\nset bmargin 6\n"};
    int k = 0;
    for (const auto& [seq, pts] : seqs) {
      Series ser{seq, {}, {}, {}, {}, "lines", k++, 1};
      for (const auto& [a, v] : pts) {
        ser.x.push_back(a);
        ser.y.push_back(v);
      }
      p.series.push_back(std::move(ser));
    }
    f.panels.push_back(std::move(p));
  }
  f.caption = "What to look at: σ_min falls to 0 where the middle angle aligns the first and third axes — at 0 and π for "
              "the proper sequence ZXZ, at ±π/2 for the Tait–Bryan ZYX: there the three angles move the rotation in only "
              "two directions (gimbal lock, C3). A rotation matrix or a quaternion has no such point (C4, C28).";
  doc.figure(s, std::move(f));
  doc.sections.push_back(std::move(s));
}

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

void memory_tables(Document& doc, Section& s, const Dataset& d, const Json* ops) {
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
    doc.table(s, std::move(t));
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
  doc.table(s, std::move(t));
}

struct BenchEntry {
  std::string op, impl, scalar, mode;
  double ns = std::nan(""), cv = std::nan(""), items_per_second = std::nan("");
};
struct BenchData {
  std::vector<BenchEntry> entries;  // one per run_name, from its median aggregate
  int unnamed = 0, without_counter = 0;
};
// The median aggregate of each benchmark, its ns_per_op counter, and the cv aggregate's
// ns_per_op (the relative noise), as API.md "bench.json (by bench)" defines them.
BenchData read_bench(const Json& b) {
  BenchData out;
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
  for (const char* which : {"median", "cv"})
    for (const auto& e : b["benchmarks"]) {
      if (!e.is_object() || e.value("aggregate_name", std::string()) != which) continue;
      const std::string name = e.value("run_name", e.value("name", std::string()));
      const auto f = fields(name);
      if (f.size() != 4) {
        out.unnamed += which == std::string("median");
        continue;
      }
      const bool has = e.contains("ns_per_op") && e["ns_per_op"].is_number();
      if (which == std::string("median")) {
        if (!has) {
          ++out.without_counter;
          continue;
        }
        BenchEntry be{f[0], f[1], f[2], f[3], e["ns_per_op"].get<double>(), std::nan(""), std::nan("")};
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

// The operation counts (opcount.json) of rot's code behind a benchmarked operation.
std::pair<std::string, std::string> opcount_key_of(const std::string& op) {
  static const std::map<std::string, std::pair<std::string, std::string>> m = {
      {"quat_mul", {"compose", "quaternion"}},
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

void bench_table(Document& doc, Section& s, const Json& b, const std::string& file, const Json* ops) {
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
                     "operation, scalar and mode, same file; marked above the 1.10 target (issue 7).";
  if (bd.unnamed) note += fmt::format(" {} entries whose names are not op/impl/scalar/mode are not shown.", bd.unnamed);
  if (bd.without_counter) note += fmt::format(" {} median entries without an ns_per_op counter are not shown.", bd.without_counter);
  Table t{"bench-" + file.substr(0, file.find('.')), "Measured speed, ns per operation (" + file + ")", note,
          {"operation", "scalar", "mode", "rot's op count (opcount.json)", "rot", "Eigen", "glm", "rot / fastest peer", "noise (rot)"}, {}};
  std::vector<std::tuple<std::string, std::string, std::string>> keys;
  for (const auto& [k, v] : by) keys.push_back(k);
  static const std::vector<std::string> op_order = {"quat_mul", "mat_mul", "mat_vec", "quat_rotate_sandwich", "quat_rotate_fast",
                                                    "axis_angle_rotate", "quat_to_mat", "mat_to_quat", "slerp", "normalize",
                                                    "euler_from_quat", "euler_from_mat"};
  auto op_rank = [&](const std::string& op) {
    return static_cast<int>(std::find(op_order.begin(), op_order.end(), op) - op_order.begin());
  };
  std::stable_sort(keys.begin(), keys.end(), [&](const auto& a, const auto& c) {
    return std::tuple(op_rank(std::get<0>(a)), std::get<0>(a), rank(std::get<1>(a), kScalarOrder), std::get<2>(a)) <
           std::tuple(op_rank(std::get<0>(c)), std::get<0>(c), rank(std::get<1>(c), kScalarOrder), std::get<2>(c));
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
      row.push_back({f2(ratio), ratio > 1.10 ? "num over" : "num"});
    } else {
      row.push_back({"—", "num"});
    }
    row.push_back({r && std::isfinite(r->cv) ? fmt::format("{:.1f} %", 100 * r->cv) : "—", "num"});
    t.rows.push_back(std::move(row));
  }
  if (t.rows.empty()) {
    doc.paragraph(s, file + " has no rot/Eigen/glm entries with an ns_per_op median: nothing to show.");
  } else {
    doc.table(s, std::move(t));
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
    doc.table(s, std::move(r));
  }
}

void bench_tables(Document& doc, Section& s, const Dataset& d, const Json* ops) {
  if (!d.bench && !d.bench_native) {
    doc.paragraph(s, "Speed (C27): not measured: run make bench (it writes bench.json and bench_native.json into the "
                     "study folder).");
    return;
  }
  if (d.bench) bench_table(doc, s, *d.bench, "bench.json", ops);
  else doc.paragraph(s, "bench.json (-O2, the default a user gets) is missing: run make bench.");
  if (d.bench_native) bench_table(doc, s, *d.bench_native, "bench_native.json", ops);
}

// Speed beside accuracy (issue 7: "where a peer is faster because it is less accurate, show the
// accuracy of both"): for each benchmarked operation that the accuracy study measures in rot,
// Eigen and glm (its peers_ operations, studies/accuracy/ops_peers.cpp), the ratio rot / the
// faster peer from bench.json beside the worst max error in u of each library from
// accuracy.csv. The floor is the correctly rounded result on the same inputs: the peers_ op's
// own, or that of the library op whose inputs it shares.
void bench_accuracy_table(Document& doc, Section& s, const Dataset& d) {
  struct Pair {
    const char *bench, *peers, *library;
  };
  static const Pair pairs[] = {{"quat_rotate_fast", "peers_rotate_fast", "rotate_fast"},
                               {"axis_angle_rotate", "peers_rotate_axis_angle", "rotate_rodrigues"},
                               {"quat_to_mat", "peers_quaternion_to_matrix", "quaternion_to_matrix"},
                               {"mat_to_quat", "peers_matrix_to_quaternion", "matrix_to_quaternion"},
                               {"slerp", "peers_slerp", "slerp"},
                               {"normalize", "peers_normalize", "peers_normalize"},
                               {"euler_from_quat", "peers_quaternion_to_euler_ZYX", "quaternion_to_euler_ZYX"},
                               {"euler_from_mat", "peers_matrix_to_euler_XYZ", "matrix_to_euler_XYZ"}};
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
    doc.paragraph(s, "Accuracy beside speed: accuracy.csv has no peers_ operations (rot, Eigen and glm measured on the "
                     "benchmarked operations): run rotcheck study accuracy without --only, or with --only peers_.");
    return;
  }
  std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, double>> ns;
  if (d.bench)
    for (const auto& e : read_bench(*d.bench).entries) ns[{e.op, e.scalar, e.mode}][e.impl] = e.ns;
  auto ratio = [&](const char* op, const std::string& sc, const char* mode) -> Cell {
    const auto it = ns.find({op, sc, mode});
    if (it == ns.end() || !it->second.count("rot")) return {"—", "num"};
    const auto& m = it->second;
    const char* faster = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const char* p : {"eigen", "glm"})
      if (m.count(p) && m.at(p) < best) {
        best = m.at(p);
        faster = p;
      }
    if (!faster) return {"—", "num"};
    const double r = m.at("rot") / best;
    return {fmt::format("{} ({})", f2(r), faster == std::string("eigen") ? "Eigen" : "glm"), r > 1.10 ? "num over" : "num"};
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
          std::string("Speed: rot / the faster of Eigen and glm (named), median ns/op of bench.json (-O2), marked above "
                      "1.10; ") +
              (d.bench ? "" : "bench.json is missing (run make bench), so no ratios; ") +
              "accuracy: the largest error in u over the accuracy study's inputs (accuracy.csv, peers_ operations: the "
              "bench adapters' exact calls), worst regime named — rotations by the geodesic angle, vectors by the "
              "relative error, Euler angles by the backward error (the rotation rebuilt from the angles, so Eigen's "
              "other angle ranges do not count), normalize by the largest relative error of a component. floor: the "
              "correctly rounded result on the same inputs; in red: more than 100× the floor (digits lost). Euler: ZYX from a quaternion (glm::eulerAngles; Eigen "
              "through toRotationMatrix), XYZ from a matrix.",
          {"operation", "scalar", "rot / faster peer, throughput", "rot / faster peer, latency", "rot max u", "Eigen max u",
           "glm max u", "floor"},
          {}};
  for (const Pair& p : pairs) {
    for (const std::string sc : {"double", "float"}) {
      if (!worst.count({sc, p.peers, "rot"})) continue;
      std::vector<Cell> row{{p.bench, "rowhead"}, {sc}, ratio(p.bench, sc, "throughput"), ratio(p.bench, sc, "latency"),
                            acc(sc, p.peers, p.library, "rot"), acc(sc, p.peers, p.library, "eigen"),
                            acc(sc, p.peers, p.library, "glm")};
      const auto fl = worst.find({sc, p.library, "correctly-rounded"});
      row.push_back({fl == worst.end() || fl->second.regime.empty() ? "—" : g3(fl->second.max_u), "num"});
      t.rows.push_back(std::move(row));
    }
  }
  doc.table(s, std::move(t));
}

// What the report's own data say about a claim whose verdict points to a study (shown beside
// claims.json's evidence; the verdict stays claims.json's). Selected numbers, none computed.

void cost_section(Document& doc, const Dataset& d) {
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
    doc.table(s, std::move(t));
  } else {
    Table t{"opcount-lecture", "The lecture's operation counts (C24, C25) — not measured: opcount.json is missing",
            "", {"operation", "representation", "lecture mul", "lecture add", "lecture sin/cos", "measured"}, {}};
    const char* rows[][5] = {{"compose", "matrix", "27", "18", "—"},     {"compose", "quaternion", "16", "12", "—"},
                             {"rotate", "matrix", "9", "6", "—"},         {"rotate", "quaternion", "21", "18", "—"},
                             {"rotate", "axis-angle", "23", "16", "2"}};
    for (const auto& r : rows)
      t.rows.push_back({{r[0], "rowhead"}, {r[1]}, {r[2], "num"}, {r[3], "num"}, {r[4], "num"}, {"not measured", "bad"}});
    doc.table(s, std::move(t));
  }
  memory_tables(doc, s, d, ops);
  bench_tables(doc, s, d, ops);
  bench_accuracy_table(doc, s, d);
  doc.sections.push_back(std::move(s));
}

// ---- character animation (issue 9, C22): the blend study ---------------------------------
// The side of a joint for the stick figure's colours, from the CMU names (LeftHip, LThumb,
// lhand ...; RightElbow, RThumb, rhand ...): 0 centre, 1 left, 2 right.
int body_side(const std::string& joint) {
  auto starts = [&](const char* p) { return joint.rfind(p, 0) == 0; };
  const bool cap2 = joint.size() > 1 && std::isupper(static_cast<unsigned char>(joint[1]));
  if (starts("Left") || starts("lhand") || (joint[0] == 'L' && cap2)) return 1;
  if (starts("Right") || starts("rhand") || (joint[0] == 'R' && cap2)) return 2;
  return 0;
}

std::string deg(double v) { return std::isfinite(v) ? fmt::format("{:.1f}°", v) : g3(v); }

void blend_section(Document& doc, const Dataset& d) {
  Section s{"blend", "Character animation: blending two motion-capture clips, Euler angles vs SLERP (C22)", {}};
  const Json* side = d.sidecars.count("blend") ? &d.sidecars.at("blend") : nullptr;
  if (!side && d.blend_summary.empty()) {
    doc.paragraph(s, "The blend study did not run (blend.json, blend_summary.csv and blend_artefact_pose.csv are "
                     "missing): run rotcheck study blend --out DIR.");
    doc.sections.push_back(std::move(s));
    return;
  }
  if (side) {
    std::string clips;
    if (const Json* c = json_path(*side, "configuration.clips"); c && c->is_array())
      for (const auto& f : *c)
        if (f.is_object())
          clips += fmt::format("{}{} ({} frames, {} joints)", clips.empty() ? "" : ", ",
                               std::filesystem::path(f.value("file", std::string("?"))).stem().string(),
                               f.contains("frames") ? f["frames"].dump() : "?", f.contains("joints") ? f["joints"].dump() : "?");
    doc.paragraph(s, "Two clips of one character blended frame by frame (time-aligned by normalized time) by "
                     "interpolating each joint's Euler angles as the file stores them, and by SLERP on the shortest path. "
                     "Deviation: the geodesic angle between the Euler blend and the SLERP blend of a joint; path excess: "
                     "d(q_a, e) + d(e, q_b) − d(q_a, q_b), how far the Euler blend leaves the shortest path between the two "
                     "source orientations (0 on it). Clips: " + (clips.empty() ? std::string("—") : clips) + ". " +
                     (side->contains("acknowledgment") ? show(&(*side)["acknowledgment"]) : std::string()));
  }
  // The verdict, as the ledger has it (claims.json), with the study's numbers.
  if (d.claims)
    for (const auto& c : *d.claims)
      if (c.is_object() && c.value("claim", std::string()) == "C22")
        doc.paragraph(s, "C22 in the ledger (claims.json): " + verdict_label(c.value("verdict", std::string("?"))) +
                             (c.contains("qualification") && c["qualification"].is_string() ? " — " + c["qualification"].get<std::string>() : ""));

  // Largest artefact per pair and weight (blend.json).
  if (side && side->contains("artefact_poses") && (*side)["artefact_poses"].is_array()) {
    std::map<std::pair<std::string, double>, const Json*> all_joints;
    if (side->contains("results") && (*side)["results"].is_array())
      for (const auto& r : (*side)["results"])
        if (r.is_object() && r.contains("worst_deviation") && r["worst_deviation"].is_array() && !r["worst_deviation"].empty())
          all_joints[{r.value("pair", std::string()), r.value("weight", -1.0)}] = &r["worst_deviation"][0];
    Table t{"blend-worst", "Largest Euler-blend artefact per pair and weight (blend.json)",
            "“smooth sources”: among joints whose two sources never turn by more than 90° in one frame (the uncaptured "
            "thumbs jump by ~179° between frames: a glitch of the data that every method inherits). Position gap: the "
            "largest distance between a joint in the Euler and in the SLERP blend at that frame, CMU units (× 0.056444 m).",
            {"pair", "weight", "joint (smooth sources)", "frame", "deviation from SLERP", "path excess", "position gap at the frame",
             "worst of all joints"}, {}};
    for (const auto& a : (*side)["artefact_poses"]) {
      if (!a.is_object()) continue;
      const std::string pair = a.value("pair", std::string("?"));
      const double w = a.value("weight", std::nan(""));
      std::string worst = "—";
      if (const auto it = all_joints.find({pair, w}); it != all_joints.end())
        worst = fmt::format("{}, frame {}: {}", it->second->value("joint", std::string("?")), it->second->value("frame", -1),
                            deg(it->second->value("deviation_deg", std::nan(""))));
      t.rows.push_back({{pair, "rowhead"}, {g3(w), "num"}, {a.value("joint", std::string("?"))},
                        {std::to_string(a.value("frame", -1)), "num"}, {deg(a.value("deviation_deg", std::nan(""))), "num"},
                        {deg(a.value("path_excess_deg", std::nan(""))), "num"},
                        {f2(a.value("position_gap_max_at_frame", std::nan(""))), "num"}, {worst}});
    }
    doc.table(s, std::move(t));
  }

  // The skeleton at the artefact frame: one figure per pair, at weight 0.5 when the study ran it.
  std::map<std::pair<std::string, double>, std::vector<const BlendPoseRow*>> sets;
  for (const auto& r : d.blend_poses) sets[{r.pair, r.weight}].push_back(&r);
  std::set<double> weights;
  for (const auto& [k, v] : sets) weights.insert(k.second);
  const double shown_w = weights.count(0.5) || weights.empty() ? 0.5 : *weights.begin();
  std::vector<std::string> pairs;
  for (const auto& [k, v] : sets)
    if (k.second == shown_w) pairs.push_back(k.first);
  std::map<std::string, std::string> summary_of;  // "pair|joint|metric" at the shown weight
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> S;  // pair -> joint -> "method/metric" -> v
  for (const auto& r : d.blend_summary)
    if (r.weight == shown_w) S[r.pair][r.joint][r.method + "/" + r.metric] = r.value;
  for (const auto& pair : pairs) {
    const auto& rows = sets.at({pair, shown_w});
    const std::string art_joint = rows.front()->artefact_joint;
    const double frame = rows.front()->frame;
    double art_deg = std::nan("");
    if (S.count(pair) && S[pair].count(art_joint) && S[pair][art_joint].count("euler/deviation_max_deg"))
      art_deg = S[pair][art_joint]["euler/deviation_max_deg"];
    // One view for all four panels: the same ranges, equal aspect (formatting, not data).
    const double inf = std::numeric_limits<double>::infinity();
    double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
    for (const BlendPoseRow* r : rows) {
      x0 = std::min(x0, r->x), x1 = std::max(x1, r->x), y0 = std::min(y0, r->y), y1 = std::max(y1, r->y);
    }
    std::string clip_a = pair.substr(0, pair.find('+')), clip_b = pair.substr(pair.find('+') + 1);
    Figure f{"blend-skeleton-" + pair, "", "", {}, 4, 1200, 560, "", "", "", "", ""};
    for (char& c : f.id) if (c == '+' || c == '.' || c == ' ') c = '_';
    f.title = fmt::format("The skeleton at output frame {} of {} (weight {}), seen from the front: the largest Euler artefact, "
                          "{} {} from SLERP", count(frame), pair, g3(shown_w), art_joint, deg(art_deg));
    const std::pair<const char*, std::string> poses[] = {{"euler", "Euler-angle blend"},
                                                         {"slerp", "SLERP blend"},
                                                         {"source-a", "source a: " + clip_a},
                                                         {"source-b", "source b: " + clip_b}};
    const double pad = 1.5;
    for (const auto& [pose, label] : poses) {
      // One legend for the four panels in a row under them, as coloured labels drawn by the
      // first panel (gnuplot fits a key into one panel's width, which stacks it); the same
      // bottom margin everywhere keeps the four plot areas the same size.
      std::string key = "unset key\n";
      if (f.panels.empty()) {
        const std::pair<std::string, const char*> entries[] = {
            {"━━ spine and head", "#000000"},
            {"━━ left limbs", "#0072B2"},
            {"━━ right limbs (the lecture's arm)", "#D55E00"},
            {"● " + art_joint + " (largest artefact)", "#882255"},
            {"- - - ground (y = 0)", "#555555"}};
        const double at[] = {0.11, 0.27, 0.48, 0.71, 0.89};
        for (std::size_t k = 0; k < std::size(entries); ++k)
          key += fmt::format("set label {} \"{}\" at screen {},0.04 center tc rgb \"{}\" noenhanced\n", 100 + k,
                             entries[k].first, at[k], entries[k].second);
      }
      Panel p{label, "x (CMU units)", "height y (CMU units)", false, false, {}, {},
              fmt::format("set size ratio -1\nset xrange [{:.4g}:{:.4g}]\nset yrange [{:.4g}:{:.4g}]\n{}"
                          "set bmargin 5\nset title offset 0,-0.3\n",
                          x0 - pad, x1 + pad, std::min(y0, 0.0) - pad, y1 + pad, key)};
      std::map<std::string, const BlendPoseRow*> by_joint;
      for (const BlendPoseRow* r : rows)
        if (r->pose == pose) by_joint[r->joint] = r;
      Series side_series[3] = {{"spine and head", {}, {}, {}, {}, "lines", 6, 1},
                               {"left limbs", {}, {}, {}, {}, "lines", 0, 1},
                               {"right limbs (the lecture's arm)", {}, {}, {}, {}, "lines", 1, 1}};
      for (const BlendPoseRow* r : rows) {
        if (r->pose != pose || r->parent.empty() || !by_joint.count(r->parent)) continue;
        const BlendPoseRow* q = by_joint.at(r->parent);
        Series& ser = side_series[body_side(r->joint)];
        for (const auto& [x, y] : {std::pair{q->x, q->y}, std::pair{r->x, r->y}, std::pair{std::nan(""), std::nan("")}}) {
          ser.x.push_back(x);
          ser.y.push_back(y);
        }
      }
      for (auto& ser : side_series)
        if (!ser.x.empty()) p.series.push_back(std::move(ser));
      if (by_joint.count(art_joint)) {
        Series mark{art_joint + " (largest artefact)", {by_joint.at(art_joint)->x}, {by_joint.at(art_joint)->y}, {}, {},
                    "points pt 7 ps 1.6", 7, 1};
        p.series.push_back(std::move(mark));
      }
      p.guides = {{"0", "ground (y = 0)"}};
      f.panels.push_back(std::move(p));
    }
    f.caption = fmt::format(
        "What to look at: the Euler blend (first panel) against the SLERP blend (second) of the same two source poses "
        "(third, fourth) at the same instant. The four poses share one view: x and z relative to each pose's root, turned "
        "about the vertical so that the SLERP root faces the viewer; the character's left is on the right of each panel. "
        "Where the Euler blend's {} is {} off, the whole body above it turns with it. Positions from forward kinematics "
        "in the study's file blend_artefact_pose.csv (pair {}, weight {}).",
        art_joint, deg(art_deg), pair, g3(shown_w));
    const std::string table_id = "blend-joints-" + f.id.substr(std::string("blend-skeleton-").size());
    doc.figure(s, std::move(f));

    // Per-joint excess: the worst joints of this pair, at the shown weight.
    if (S.count(pair)) {
      std::vector<std::pair<double, std::string>> ranked;
      for (const auto& [joint, m] : S.at(pair))
        if (m.count("euler/deviation_rank")) ranked.push_back({m.at("euler/deviation_rank"), joint});
      std::sort(ranked.begin(), ranked.end());
      Table t{table_id, fmt::format("Per-joint Euler artefact — {}, weight {} (blend_summary.csv), worst 12 joints", pair, g3(shown_w)),
              "deviation: the Euler blend's geodesic distance from SLERP, maximum over the frames and the frame where it "
              "occurs; path excess: the maximum of d(q_a, e) + d(e, q_b) − d(q_a, q_b) over the frames and its frame; "
              "NLERP: its largest deviation from SLERP; smooth: whether both sources turn the joint by less than 90° per "
              "frame.",
              {"rank", "joint", "max deviation", "at frame", "max path excess", "at frame", "mean deviation", "frames > 1°",
               "NLERP max dev.", "smooth sources"}, {}};
      for (std::size_t i = 0; i < ranked.size() && i < 12; ++i) {
        const auto& m = S.at(pair).at(ranked[i].second);
        auto get = [&](const char* k) { return m.count(k) ? m.at(k) : std::nan(""); };
        const double smooth = get("source/smooth_sources");
        t.rows.push_back({{count(ranked[i].first), "num"}, {ranked[i].second, "rowhead"}, {deg(get("euler/deviation_max_deg")), "num"},
                          {count(get("euler/deviation_argmax_frame")), "num"}, {deg(get("euler/path_excess_max_deg")), "num"},
                          {count(get("euler/path_excess_argmax_frame")), "num"}, {deg(get("euler/deviation_mean_deg")), "num"},
                          {count(get("euler/deviation_frames_over_1deg")), "num"},
                          {g3(get("nlerp/deviation_max_deg")) + "°", "num"},
                          std::isnan(smooth) ? Cell{"—"} : smooth != 0 ? Cell{"yes"} : Cell{"no: glitch in a source", "over"}});
      }
      if (!t.rows.empty()) doc.table(s, std::move(t));
    }
  }
  if (pairs.empty() && !d.blend_summary.empty())
    doc.paragraph(s, "No skeleton figure: blend_artefact_pose.csv is missing or empty (see the problems at the top).");
  doc.sections.push_back(std::move(s));
}

// ---- peers (issue 8): rotcheck peers --------------------------------------------------
void peers_section(Document& doc, const Dataset& d) {
  Section s{"peers", "Other people's code: the properties run against Eigen and glm (peers.json)", {}};
  if (!d.peers) {
    doc.paragraph(s, d.present.count("peers.json") && d.present.at("peers.json")
                         ? "peers.json could not be read (see the problems at the top)."
                         : "Not run: peers.json is missing (rotcheck peers --out DIR writes it).");
    doc.sections.push_back(std::move(s));
    return;
  }
  const Json& P = *d.peers;
  auto str = [](const Json& o, const char* k) {
    return o.is_object() && o.contains(k) && !o[k].is_null() ? show(&o[k]) : std::string("—");
  };
  doc.paragraph(s, fmt::format("{} {} ({}), seed {}, {} cases per property, started {}, {} s. A failure in a peer is a "
                               "finding about the peer, not a failure of this project: “expected” is what the project's "
                               "tests assert each peer does, so a change in a peer's behaviour is noticed.",
                               str(P, "tool"), str(P, "tool_version"), str(P, "git"), str(P, "seed"), str(P, "cases"),
                               str(P, "start_time"), str(P, "run_seconds")));
  Table sum{"peers-summary", "Properties per peer: how many hold and fail", "", {"peer", "version", "type", "scalar", "hold", "fail", "not declared", "as expected?", "conventions"}, {}};
  Table fails{"peers-failures", "Every property a peer fails, with RapidCheck's shrunk counterexample", "",
              {"peer", "type", "property", "expected", "cases before", "failure", "counterexample", "replay"}, {}};
  for (const auto& p : P["peers"]) {
    if (!p.is_object()) continue;
    int hold = 0, fail = 0, undeclared = 0, unexpected = 0;
    if (p.contains("properties") && p["properties"].is_array())
      for (const auto& q : p["properties"]) {
        const std::string v = str(q, "verdict");
        hold += v == "holds";
        fail += v == "fails";
        undeclared += v == "not-declared";
        if (q.contains("expected") && str(q, "expected") != v) ++unexpected;
        if (v == "fails")
          fails.rows.push_back({{str(p, "peer"), "rowhead"}, {str(p, "type"), "code"}, {str(q, "property"), "code"},
                                {str(q, "expected"), str(q, "expected") == "fails" ? "" : "bad"}, {str(q, "cases"), "num"},
                                {str(q, "failure")}, {str(q, "counterexample"), "code pre"}, {str(q, "replay"), "code"}});
      }
    std::string conventions;
    if (p.contains("conventions") && p["conventions"].is_array())
      for (const auto& c : p["conventions"]) conventions += (conventions.empty() ? "" : "; ") + (c.is_string() ? c.get<std::string>() : c.dump());
    sum.rows.push_back({{str(p, "peer"), "rowhead"}, {str(p, "version")}, {str(p, "type"), "code"}, {str(p, "scalar")},
                        {std::to_string(hold), "num"}, {std::to_string(fail), fail ? "num bad" : "num"},
                        {std::to_string(undeclared), "num"},
                        unexpected ? Cell{fmt::format("{} unexpected", unexpected), "bad"} : Cell{"yes", "good"},
                        {conventions.empty() ? "—" : conventions}});
  }
  doc.table(s, std::move(sum));
  if (fails.rows.empty()) doc.paragraph(s, "No peer fails any property.");
  else doc.table(s, std::move(fails));
  if (P.contains("differential") && P["differential"].is_array() && !P["differential"].empty()) {
    Table t{"peers-differential", "Differential tests: the same inputs through rot and each peer",
            "a disagreement beyond rot's bound is classified: double cover (q vs −q), a stated convention, or an inaccuracy — "
            "then measured against MPFR: who was closer, and each side's largest error in units of ε.",
            {"operation", "peer", "scalar", "inputs", "agree", "double cover", "convention", "inaccuracy", "peer closer",
             "rot closer", "rot max (ε)", "peer max (ε)", "worst input"}, {}};
    for (const auto& r : P["differential"]) {
      if (!r.is_object()) continue;
      t.rows.push_back({{str(r, "operation"), "rowhead"}, {str(r, "peer")}, {str(r, "scalar")}, {str(r, "inputs"), "num"},
                        {str(r, "agree"), "num"}, {str(r, "double_cover"), "num"}, {str(r, "convention"), "num"},
                        {str(r, "inaccuracy"), "num"}, {str(r, "peer_closer"), "num"}, {str(r, "rot_closer"), "num"},
                        {str(r, "rot_max_u"), "num"}, {str(r, "peer_max_u"), "num"}, {str(r, "worst"), "code"}});
    }
    doc.table(s, std::move(t));
  }
  doc.sections.push_back(std::move(s));
}

void gate_section(Document& doc, const BaselineCheck& check) {
  Section s{"gate", "Regression gate (reports/baseline.json)", {}};
  int same = 0;
  for (const auto& l : check.lines) same += l.status == "same";
  doc.paragraph(s, fmt::format("{} — {} key figures within their margin; the others are listed below.",
                               check.failed() ? "FAILED" : "passed", same));
  for (const auto& p : check.problems) doc.paragraph(s, "Problem: " + p);
  Table t{"gate-table", "Key figures outside the baseline's margin, or missing", "worse: value > baseline + allowed; better: value < baseline − allowed.",
          {"figure", "status", "baseline", "now", "allowed"}, {}};
  for (const auto& l : check.lines)
    if (l.status != "same")
      t.rows.push_back({{l.key, "code"}, {l.status, l.status == "worse" || l.status == "missing" ? "bad" : "good"},
                        {g3(l.base), "num"}, {g3(l.value), "num"}, {g3(l.allowed), "num"}});
  if (!t.rows.empty()) doc.table(s, std::move(t));
  doc.sections.push_back(std::move(s));
}

// ---- output --------------------------------------------------------------------------
constexpr const char* kCss = R"css(
:root { --ink:#1b1b1b; --muted:#5a5a5a; --rule:#d0d0d0; --bad:#b00020; --good:#1b7f3b; --warn:#8a5a00; }
* { box-sizing: border-box; }
body { font: 15px/1.45 "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; color: var(--ink); margin: 0 auto; max-width: 1100px; padding: 1.5em 2em 4em; background: #fff; }
h1 { font-size: 1.7em; margin: 0 0 .2em; } h2 { font-size: 1.3em; margin-top: 2.2em; border-bottom: 2px solid var(--rule); padding-bottom: .2em; }
p.lead { color: var(--muted); margin-top: 0; }
nav ol { columns: 2; column-gap: 3em; padding-left: 1.4em; } nav li { break-inside: avoid; } nav a { color: #0b4f8a; }
table { border-collapse: collapse; margin: .6em 0 1.4em; font-size: 13px; width: 100%; }
caption { text-align: left; font-weight: bold; padding: .3em 0; caption-side: top; }
th, td { border: 1px solid var(--rule); padding: .25em .45em; vertical-align: top; text-align: left; }
th { background: #f2f2f2; } td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.rowhead { font-weight: bold; white-space: nowrap; } td.code { font-family: "DejaVu Sans Mono", monospace; font-size: 12px; overflow-wrap: anywhere; }
td.over { background: #fff1d6; } td.pre { white-space: pre-wrap; } td.bad { color: var(--bad); font-weight: bold; } td.good { color: var(--good); }
td.verdict { font-weight: bold; white-space: nowrap; } td.holds { color: var(--good); } td.qualified { color: var(--warn); }
td.fails { color: var(--bad); } td.mixed { color: #8a4b0b; } td.study { color: #0b4f8a; } td.none { color: var(--muted); font-style: italic; font-weight: normal; }
p.note { color: var(--muted); font-size: 13px; margin: -.8em 0 1.2em; }
figure { margin: 1.2em 0 2em; } figure svg { width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 13.5px; color: #333; margin-top: .4em; } figcaption b { color: var(--ink); }
.figerror { border: 2px solid var(--bad); color: var(--bad); padding: .8em; white-space: pre-wrap; font-family: monospace; }
.problems { border: 2px solid var(--bad); background: #fff5f6; padding: .4em 1.2em; margin: 1em 0; }
.problems li.warning { color: var(--warn); } .problems li.error { color: var(--bad); }
.ok { border: 1px solid var(--good); color: var(--good); padding: .4em 1em; }
@media print {
  body { max-width: none; padding: 0; font-size: 10.5pt; } nav { display: none; }
  h2 { break-after: avoid; } figure, table { break-inside: avoid; } tr { break-inside: avoid; }
  figure svg { border: none; } a { color: inherit; text-decoration: none; }
  figcaption a[href]::after { content: " (" attr(href) ")"; font-size: 9pt; }
  @page { size: A4; margin: 14mm; }
}
)css";

std::string render_html(const Document& doc, const std::vector<Diagnostic>& problems) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; img-src data:\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>rotcheck — numerical-stability report</title>\n<style>" + std::string(kCss) + "</style>\n</head>\n<body>\n";
  h += "<h1>rotcheck — the numerical-stability report</h1>\n";
  h += "<p class=\"lead\">What the studies measured about the lecture “Quaternions for character animation”: the claim "
       "ledger, drift along chains of compositions, the accuracy of every operation, interpolation, gimbal lock, and cost. "
       "Every number comes from the study files named in each caption; this page computes none.</p>\n";
  h += "<nav><ol>\n<li><a href=\"#problems\">Problems with the input</a></li>\n";
  for (const auto& s : doc.sections) h += "<li><a href=\"#" + s.id + "\">" + html(s.title) + "</a></li>\n";
  h += "</ol></nav>\n";
  h += "<section id=\"problems\">\n<h2>Problems with the input</h2>\n";
  if (problems.empty()) h += "<p class=\"ok\">None: every input was found and read.</p>\n";
  else {
    h += "<ul class=\"problems\">\n";
    for (const auto& p : problems)
      h += fmt::format("<li class=\"{}\"><b>{}</b>: {}</li>\n", p.level == Diagnostic::Level::error ? "error" : "warning",
                       html(p.file), html(p.message));
    h += "</ul>\n";
  }
  h += "</section>\n";
  for (const auto& s : doc.sections) {
    h += "<section id=\"" + s.id + "\">\n<h2>" + html(s.title) + "</h2>\n";
    for (const auto& b : s.blocks) {
      if (b.kind == Block::Kind::paragraph) h += "<p>" + html(b.text) + "</p>\n";
      if (b.kind == Block::Kind::table) {
        const Table& t = doc.tables[b.index];
        h += "<table id=\"" + t.id + "\">\n<caption>" + html(t.title) + "</caption>\n<thead><tr>";
        for (const auto& c : t.head) h += "<th>" + html(c) + "</th>";
        h += "</tr></thead>\n<tbody>\n";
        for (const auto& row : t.rows) {
          // The rows of the ledger's details can be linked to: <tr id="ledger-table-C7">.
          h += t.id == "ledger-table" && !row.empty() ? "<tr id=\"ledger-table-" + html(row[0].text) + "\">" : std::string("<tr>");
          for (const auto& c : row) {
            h += "<td" + (c.cls.empty() ? "" : " class=\"" + c.cls + "\"") + (c.title.empty() ? "" : " title=\"" + html(c.title) + "\"") + ">";
            h += c.href.empty() ? html(c.text) : "<a href=\"" + html(c.href) + "\">" + html(c.text) + "</a>";
            h += "</td>";
          }
          h += "</tr>\n";
        }
        h += "</tbody></table>\n";
        if (!t.note.empty()) h += "<p class=\"note\">" + html(t.note) + "</p>\n";
      }
      if (b.kind == Block::Kind::figure) {
        const Figure& f = doc.figures[b.index];
        h += "<figure id=\"fig-" + f.id + "\" class=\"" + (f.svg.empty() ? "failed" : "drawn") + "\">\n";
        if (f.svg.empty()) h += "<div class=\"figerror\">Figure “" + html(f.title) + "” could not be drawn: " + html(f.error) + "</div>\n";
        else h += f.svg + "\n";
        h += "<figcaption><b>" + html(f.title) + ".</b> " + html(f.caption) + " Data: <a href=\"" + html(f.data_file) +
             "\">" + html(f.data_file) + "</a>; script: <a href=\"figures/" + html(f.id) + ".gp\">figures/" + html(f.id) + ".gp</a>.";
        if (!f.warnings.empty()) h += " <i>gnuplot: " + html(f.warnings) + "</i>";
        h += "</figcaption>\n</figure>\n";
      }
    }
    h += "</section>\n";
  }
  h += "</body>\n</html>\n";
  return h;
}

std::string render_markdown(const Document& doc, const std::vector<Diagnostic>& problems) {
  std::string m = "# rotcheck — the numerical-stability report\n\n"
                  "The same tables as index.html (which also has the figures inline).\n\n## Problems with the input\n\n";
  if (problems.empty()) m += "None: every input was found and read.\n";
  for (const auto& p : problems) m += "- **" + md(to_string(p)) + "**\n";
  for (const auto& s : doc.sections) {
    m += "\n## " + s.title + "\n\n";
    for (const auto& b : s.blocks) {
      if (b.kind == Block::Kind::paragraph) m += md(b.text) + "\n\n";
      if (b.kind == Block::Kind::table) {
        const Table& t = doc.tables[b.index];
        m += "**" + md(t.title) + "**\n\n|";
        for (const auto& c : t.head) m += " " + md(c) + " |";
        m += "\n|";
        for (std::size_t i = 0; i < t.head.size(); ++i) m += "---|";
        m += "\n";
        for (const auto& row : t.rows) {
          m += "|";
          for (const auto& c : row) m += " " + md(c.text) + (c.cls.find("over") != std::string::npos ? " ⚠" : "") + " |";
          m += "\n";
        }
        if (!t.note.empty()) m += "\n" + md(t.note) + "\n";
        m += "\n";
      }
      if (b.kind == Block::Kind::figure) {
        const Figure& f = doc.figures[b.index];
        if (f.svg.empty()) m += "*Figure “" + md(f.title) + "” could not be drawn: " + md(f.error) + "*\n\n";
        else m += "![" + md(f.title) + "](" + f.svg_file + ")\n\n";
        m += "*" + md(f.title) + ".* " + md(f.caption) + " Data: [" + f.data_file + "](" + f.data_file + ").\n\n";
      }
    }
  }
  return m;
}

}  // namespace

ReportResult render_report(const Dataset& data, const ReportOptions& options) {
  std::filesystem::create_directories(options.out);
  Document doc;
  ledger_section(doc, data);
  header_section(doc, data, options);
  thorough_section(doc, data);
  drift_section(doc, data);
  accuracy_section(doc, data);
  interpolation_section(doc, data);
  blend_section(doc, data);
  gimbal_section(doc, data);
  cost_section(doc, data);
  peers_section(doc, data);
  if (options.baseline) gate_section(doc, *options.baseline);

  ReportResult result;
  result.diagnostics = data.diagnostics;
  for (Figure& f : doc.figures) {
    if (draw(f, options.out, options.gnuplot)) ++result.figures_ok;
    else {
      ++result.figures_failed;
      result.diagnostics.push_back({Diagnostic::Level::error, "figures/" + f.id + ".gp", "figure not drawn: " + f.error});
    }
  }
  result.index_html = options.out / "index.html";
  result.summary_md = options.out / "summary.md";
  write_file_atomically(result.index_html, render_html(doc, result.diagnostics));
  write_file_atomically(result.summary_md, render_markdown(doc, result.diagnostics));
  return result;
}

}  // namespace rot::reports

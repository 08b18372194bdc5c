// Reading the study outputs (API.md, "Data contracts"): tidy CSV with a header line, JSON
// sidecars, opcount.json, claims.json, bench.json. Every problem becomes a Diagnostic that
// names the file (and the line for CSV); rows that are well formed are kept.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "rot_reports/report.hpp"

#ifndef ROT_REPORT_TOOL_VERSION
#define ROT_REPORT_TOOL_VERSION "unknown"
#endif

namespace rot::reports {
namespace {

using Json = nlohmann::json;

void add(Dataset& d, Diagnostic::Level level, const std::string& file, std::string message) {
  d.diagnostics.push_back({level, file, std::move(message)});
}

// Splits one CSV record (RFC 4180 quoting: "a,b" and "" inside quotes). Returns false when a
// quote is left open, which for a file read line by line means a truncated record.
bool split_csv_line(std::string_view line, std::vector<std::string>& fields) {
  fields.clear();
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(std::move(field));
  return !quoted;
}

// A number as the studies print it: strtod syntax including nan/inf, nothing left over.
bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  // ERANGE on underflow still gives the nearest representable value (a denormal or 0),
  // which is what the study meant; an overflow gives ±inf, which is shown as such.
  return end == text.c_str() + text.size();
}

struct CsvSpec {
  std::string file;
  std::string study;                  // the expected value of the `study` column, if any
  std::vector<std::string> columns;   // required columns, in the order given to `row`
  std::vector<std::string> numeric;   // of those, the ones that must parse as numbers
};

// Reads `spec.file` from `dir`; calls row(fields ordered as spec.columns, numbers) for each
// well-formed record. Returns whether the file was present.
bool read_csv(Dataset& d, const CsvSpec& spec,
              const std::function<void(const std::vector<std::string>&,
                                       const std::vector<double>&, std::size_t)>& row) {
  const std::filesystem::path path = d.dir / spec.file;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    d.present[spec.file] = false;
    return false;
  }
  d.present[spec.file] = true;
  std::string line;
  if (!std::getline(in, line)) {
    add(d, Diagnostic::Level::error, spec.file, "the file is empty (no header line)");
    return true;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> header;
  split_csv_line(line, header);
  std::vector<std::size_t> index;
  std::vector<std::string> missing;
  for (const auto& c : spec.columns) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != c) ++k;
    if (k == header.size()) missing.push_back(c);
    index.push_back(k);
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    add(d, Diagnostic::Level::error, spec.file,
        fmt::format("the header lacks the column(s) {} (header: \"{}\"); the file was not read",
                    list, line));
    return true;
  }
  std::vector<bool> is_numeric(spec.columns.size(), false);
  for (std::size_t k = 0; k < spec.columns.size(); ++k)
    for (const auto& n : spec.numeric) is_numeric[k] = is_numeric[k] || spec.columns[k] == n;

  std::vector<std::string> fields, ordered(spec.columns.size());
  std::vector<double> numbers(spec.columns.size(), 0.0);
  std::size_t line_number = 1, bad_rows = 0, wrong_study = 0;
  std::string first_bad;
  const bool ends_with_newline = [&] {
    std::ifstream tail(path, std::ios::binary | std::ios::ate);
    const auto size = static_cast<std::streamoff>(tail.tellg());
    if (size <= 0) return true;
    tail.seekg(size - 1);
    return tail.get() == '\n';
  }();
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::string problem;
    if (!split_csv_line(line, fields)) {
      problem = "an unterminated quote";
    } else if (fields.size() != header.size()) {
      problem = fmt::format("{} fields where the header has {}", fields.size(), header.size());
    } else {
      for (std::size_t k = 0; k < spec.columns.size() && problem.empty(); ++k) {
        ordered[k] = fields[index[k]];
        if (is_numeric[k] && !parse_number(ordered[k], numbers[k]))
          problem = fmt::format("column {} is not a number: \"{}\"", spec.columns[k], ordered[k]);
      }
    }
    if (!problem.empty()) {
      if (bad_rows++ == 0) first_bad = fmt::format("line {} has {}", line_number, problem);
      continue;
    }
    if (!spec.study.empty() && ordered[0] != spec.study) {
      ++wrong_study;
      continue;
    }
    row(ordered, numbers, line_number);
  }
  if (bad_rows > 0) {
    const bool last_line_truncated = bad_rows == 1 && !ends_with_newline;
    add(d, Diagnostic::Level::error, spec.file,
        fmt::format("{}{}; {} malformed line(s) skipped{}", first_bad,
                    last_line_truncated ? " and no final newline (the file looks truncated)" : "",
                    bad_rows, ", the other rows are shown"));
  }
  if (wrong_study > 0)
    add(d, Diagnostic::Level::warning, spec.file,
        fmt::format("{} row(s) whose study column is not \"{}\" were skipped", wrong_study,
                    spec.study));
  return true;
}

std::optional<Json> read_json(Dataset& d, const std::string& file, bool optional_file) {
  const std::filesystem::path path = d.dir / file;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    d.present[file] = false;
    if (!optional_file)
      add(d, Diagnostic::Level::warning, file, "not found in the study folder");
    return std::nullopt;
  }
  d.present[file] = true;
  std::stringstream text;
  text << in.rdbuf();
  try {
    return Json::parse(text.str());
  } catch (const std::exception& e) {
    add(d, Diagnostic::Level::error, file, fmt::format("is not valid JSON ({})", e.what()));
    return std::nullopt;
  }
}

// The sidecar of a study: checked for its schema, its study name and the tool version.
// Returns false when the sidecar declares a schema this renderer cannot read: the study's
// data are then not shown (their columns may mean something else).
bool read_sidecar(Dataset& d, const std::string& study) {
  const std::string file = study + ".json";
  auto j = read_json(d, file, true);
  if (!d.present[file]) return true;  // reported by the caller when the CSV exists
  if (!j) return true;  // invalid JSON, already reported; the CSV may still be fine
  if (!j->is_object()) {
    add(d, Diagnostic::Level::error, file, "is not a JSON object");
    return true;
  }
  for (const char* key : {"schema_version", "schema"}) {
    if (!j->contains(key)) continue;
    const Json& v = (*j)[key];
    const bool ok = v.is_number_integer() && v.get<long long>() == kSidecarSchemaVersion;
    if (!ok) {
      add(d, Diagnostic::Level::error, file,
          fmt::format("declares {} {} but this report reads schema {}; the {} study is not shown",
                      key, v.dump(), kSidecarSchemaVersion, study));
      return false;
    }
  }
  if (j->contains("study") && (*j)["study"].is_string() && (*j)["study"] != study)
    add(d, Diagnostic::Level::error, file,
        fmt::format("says it is the sidecar of study {}, not {}", (*j)["study"].dump(), study));
  for (const char* key : {"tool_version", "version", "build.version"}) {
    const Json* v = json_path(*j, key);
    if (!v || !v->is_string()) continue;
    if (*v != ROT_REPORT_TOOL_VERSION)
      add(d, Diagnostic::Level::warning, file,
          fmt::format("was written by rotcheck {} and this report is rotcheck {}: the data are "
                      "shown, but rerun the study if the formats changed",
                      v->get<std::string>(), ROT_REPORT_TOOL_VERSION));
    break;
  }
  for (const char* key : {"interrupted", "run.interrupted"}) {
    const Json* v = json_path(*j, key);
    if (v && v->is_boolean() && v->get<bool>()) {
      add(d, Diagnostic::Level::warning, file,
          fmt::format("says the {} study was interrupted: its data are incomplete", study));
      break;
    }
  }
  if (const Json* v = json_path(*j, "reference.self_check.passed"); v && v->is_boolean() && !v->get<bool>())
    add(d, Diagnostic::Level::error, file, "says the reference failed its self-check: the errors shown are not trustworthy");
  d.sidecars[study] = std::move(*j);
  return true;
}

}  // namespace

const nlohmann::json* json_path(const nlohmann::json& j, const std::string& dotted) {
  const nlohmann::json* at = &j;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', from);
    const std::string key = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
    if (dot == std::string::npos) return at;
    from = dot + 1;
  }
}

std::string to_string(const Diagnostic& d) {
  return fmt::format("{}: {}: {}", d.level == Diagnostic::Level::error ? "error" : "warning",
                     d.file, d.message);
}

Dataset load_dataset(const std::filesystem::path& dir) {
  Dataset d;
  d.dir = dir;
  if (!std::filesystem::is_directory(dir)) {
    add(d, Diagnostic::Level::error, dir.string(), "the study folder does not exist");
    return d;
  }

  // drift
  const bool drift_ok = read_sidecar(d, "drift");
  if (drift_ok) {
    const bool a = read_csv(
        d,
        {"drift.csv", "drift",
         {"study", "scalar", "representation", "policy", "generator", "seed", "step", "metric",
          "value"},
         {"seed", "step", "value"}},
        [&](const auto& f, const auto& n, std::size_t ln) {
          d.drift.push_back({f[1], f[2], f[3], f[4], f[7], static_cast<long long>(n[5]), n[6], n[8], ln});
        });
    const bool b = read_csv(
        d,
        {"drift_fits.csv", "drift",
         {"study", "scalar", "representation", "policy", "generator", "metric", "seeds",
          "exponent", "exponent_min", "exponent_max", "c_sqrtN", "c_sqrtN_min", "c_sqrtN_max"},
         {"seeds", "exponent", "exponent_min", "exponent_max", "c_sqrtN", "c_sqrtN_min",
          "c_sqrtN_max"}},
        [&](const auto& f, const auto& n, std::size_t ln) {
          d.drift_fits.push_back(
              {f[1], f[2], f[3], f[4], f[5], n[6], n[7], n[8], n[9], n[10], n[11], n[12], ln});
        });
    if (!a) add(d, Diagnostic::Level::error, "drift.csv", "not found: the drift study did not run (rotcheck study drift --out DIR)");
    if (!b) add(d, Diagnostic::Level::error, "drift_fits.csv", "not found: no fitted exponents to show");
  }

  // accuracy
  if (read_sidecar(d, "accuracy")) {
    const bool a = read_csv(
        d,
        {"accuracy.csv", "accuracy",
         {"study", "scalar", "operation", "algorithm", "regime", "metric", "value"},
         {"value"}},
        [&](const auto& f, const auto& n, std::size_t ln) {
          d.accuracy.push_back({f[1], f[2], f[3], f[4], f[5], n[6], ln});
        });
    const bool b = read_csv(
        d,
        {"accuracy_sweep.csv", "accuracy",
         {"study", "scalar", "operation", "algorithm", "singularity", "distance", "metric",
          "value"},
         {"distance", "value"}},
        [&](const auto& f, const auto& n, std::size_t ln) {
          d.accuracy_sweep.push_back({f[1], f[2], f[3], f[4], f[6], n[5], n[7]});
          (void)ln;
        });
    if (!a) add(d, Diagnostic::Level::error, "accuracy.csv", "not found: the accuracy study did not run (rotcheck study accuracy --out DIR)");
    if (!b) add(d, Diagnostic::Level::error, "accuracy_sweep.csv", "not found: no singularity sweeps to show");
  }

  // lecture
  if (read_sidecar(d, "lecture")) {
    const bool a = read_csv(
        d, {"lecture.csv", "lecture", {"study", "figure", "method", "t", "metric", "value"}, {"t", "value"}},
        [&](const auto& f, const auto& n, std::size_t ln) { d.lecture.push_back({f[1], f[2], f[4], n[3], n[5], ln}); });
    const bool b = read_csv(
        d,
        {"gimbal.csv", "lecture", {"study", "sequence", "middle_angle", "metric", "value"},
         {"middle_angle", "value"}},
        [&](const auto& f, const auto& n, std::size_t ln) { d.gimbal.push_back({f[1], f[3], n[2], n[4], ln}); });
    if (!a) add(d, Diagnostic::Level::error, "lecture.csv", "not found: the lecture study did not run (rotcheck study lecture --out DIR)");
    if (!b) add(d, Diagnostic::Level::error, "gimbal.csv", "not found: no gimbal-lock figure");
  }

  // blend (optional: the character-animation study of issue 9)
  if (read_sidecar(d, "blend")) {
    const bool a = read_csv(
        d,
        {"blend_summary.csv", "blend", {"study", "pair", "weight", "method", "joint", "metric", "value"}, {"weight", "value"}},
        [&](const auto& f, const auto& n, std::size_t ln) { d.blend_summary.push_back({f[1], f[3], f[4], f[5], n[2], n[6], ln}); });
    const bool b = read_csv(
        d,
        {"blend_artefact_pose.csv", "blend",
         {"study", "pair", "weight", "frame", "artefact_joint", "pose", "joint", "parent", "x", "y", "z"},
         {"weight", "frame", "x", "y", "z"}},
        [&](const auto& f, const auto& n, std::size_t ln) {
          d.blend_poses.push_back({f[1], f[4], f[5], f[6], f[7], n[2], n[3], n[8], n[9], n[10]});
          (void)ln;
        });
    if (!a && !b && !d.present["blend.json"])
      add(d, Diagnostic::Level::warning, "blend.json",
          "not found: the blend study did not run (rotcheck study blend --out DIR); no skeleton figure");
    else if (!a)
      add(d, Diagnostic::Level::error, "blend_summary.csv", "not found: no per-joint table of the blend study");
    else if (!b)
      add(d, Diagnostic::Level::error, "blend_artefact_pose.csv",
          "not found: no skeleton figure (written by rotcheck study blend since it draws the artefact frame; rerun it)");
  }

  // resample (optional: rebuilding dropped frames of the CMU clips, issue 20); the report reads
  // the sidecar's summary and the poses at the worst frame, not the per-joint resample.csv.
  if (read_sidecar(d, "resample") && d.present["resample.json"]) {
    const bool a = read_csv(
        d,
        {"resample_pose.csv", "resample", {"study", "clip", "k", "frame", "pose", "joint", "parent", "x", "y", "z"},
         {"k", "frame", "x", "y", "z"}},
        [&](const auto& f, const auto& n, std::size_t ln) {
          d.resample_poses.push_back({f[1], f[4], f[5], f[6], n[2], n[3], n[7], n[8], n[9]});
          (void)ln;
        });
    if (!a) add(d, Diagnostic::Level::warning, "resample_pose.csv", "not found: no skeleton view of the resample study's worst frame");
  }

  // reynolds (optional: Reynolds 2020 reproduced, issue 17)
  if (read_sidecar(d, "reynolds")) {
    const bool a = read_csv(
        d,
        {"reynolds_compare.csv", "reynolds",
         {"study", "ours", "his", "metric", "same_arithmetic", "x", "products", "his_value", "our_max", "our_rms"},
         {"x", "products", "his_value", "our_max"}},
        [&](const auto& f, const auto& n, std::size_t ln) {
          ReynoldsRow r{f[1], f[2], f[3], f[4] == "true", n[5], n[6], n[7], n[8]};
          double rms = 0;
          if (parse_number(f[9], rms)) r.our_rms = rms;
          d.reynolds_compare.push_back(r);
          (void)ln;
        });
    if (!a && d.present["reynolds.json"])
      add(d, Diagnostic::Level::error, "reynolds_compare.csv", "not found: no comparison with the published values");
  }

  // drift-sweep (optional): the recorded long sweep, a folder per generator.
  if (std::filesystem::is_directory(dir / "drift-sweep")) {
    d.sweep = read_json(d, "drift-sweep/sweep.json", true);
    std::vector<std::string> gens;
    for (const auto& e : std::filesystem::directory_iterator(dir / "drift-sweep"))
      if (e.is_directory() && std::filesystem::exists(e.path() / "drift_fits.csv")) gens.push_back(e.path().filename().string());
    std::sort(gens.begin(), gens.end());
    for (const auto& g : gens) {
      const std::string base = "drift-sweep/" + g + "/";
      read_csv(d,
               {base + "drift_fits.csv", "drift",
                {"study", "scalar", "representation", "policy", "generator", "metric", "seeds", "exponent", "exponent_min",
                 "exponent_max", "c_sqrtN", "c_sqrtN_min", "c_sqrtN_max"},
                {"seeds", "exponent", "exponent_min", "exponent_max", "c_sqrtN", "c_sqrtN_min", "c_sqrtN_max"}},
               [&](const auto& f, const auto& n, std::size_t ln) {
                 d.sweep_fits.push_back({f[1], f[2], f[3], f[4], f[5], n[6], n[7], n[8], n[9], n[10], n[11], n[12], ln});
               });
      if (std::filesystem::exists(dir / (base + "drift_angle_u.csv")))
        read_csv(d,
                 {base + "drift_angle_u.csv", "drift",
                  {"study", "scalar", "representation", "policy", "generator", "seed", "step", "metric", "value"},
                  {"seed", "step", "value"}},
                 [&](const auto& f, const auto& n, std::size_t ln) {
                   if (f[7] != "angle_u") {
                     add(d, Diagnostic::Level::error, base + "drift_angle_u.csv",
                         fmt::format("line {}: metric {}, expected angle_u only", ln, f[7]));
                     return;
                   }
                   d.sweep_points.push_back({f[1], f[2], f[3], f[4], f[7], static_cast<long long>(n[5]), n[6], n[8], ln});
                 });
      if (auto j = read_json(d, base + "drift.json", false)) d.sweep_runs[g] = std::move(*j);
    }
  }

  for (const char* study : {"drift", "accuracy", "lecture", "blend"}) {
    const std::string csv = std::string(study) + ".csv", sidecar = std::string(study) + ".json";
    // find, not operator[]: a study whose CSV the report does not read (blend.csv) must not
    // enter the inputs list as "missing".
    const auto has = [&](const std::string& f) {
      const auto it = d.present.find(f);
      return it != d.present.end() && it->second;
    };
    if (has(csv) && !has(sidecar))
      add(d, Diagnostic::Level::warning, sidecar,
          "the sidecar is missing: the header cannot say how this study was run");
  }

  d.opcount = read_json(d, "opcount.json", false);
  if (d.opcount && !d.opcount->is_array() && !d.opcount->is_object()) {
    add(d, Diagnostic::Level::error, "opcount.json", "is neither a list nor an object");
    d.opcount.reset();
  }
  d.claims = read_json(d, "claims.json", false);
  if (d.claims && !d.claims->is_array()) {
    add(d, Diagnostic::Level::error, "claims.json", "is not a list of claims");
    d.claims.reset();
  }
  for (auto [file, slot] : {std::pair{"bench.json", &d.bench}, std::pair{"bench_native.json", &d.bench_native}}) {
    *slot = read_json(d, file, true);
    if (*slot && (!(*slot)->is_object() || !(*slot)->contains("benchmarks") || !(**slot)["benchmarks"].is_array())) {
      add(d, Diagnostic::Level::error, file, "is not Google Benchmark JSON (no \"benchmarks\" list)");
      slot->reset();
    }
  }
  d.thorough = read_json(d, "properties-thorough.json", true);
  if (d.thorough && (!d.thorough->is_object() || d.thorough->value("schema", std::string()) != "rotcheck-property-summary/1")) {
    add(d, Diagnostic::Level::error, "properties-thorough.json", "is not a rotcheck-property-summary/1 (make properties-thorough writes it)");
    d.thorough.reset();
  }
  d.peers = read_json(d, "peers.json", true);
  if (d.peers && (!d.peers->is_object() || !d.peers->contains("peers") || !(*d.peers)["peers"].is_array())) {
    add(d, Diagnostic::Level::error, "peers.json", "is not the output of rotcheck peers (no \"peers\" list)");
    d.peers.reset();
  }
  d.peers_ecosystem = read_json(d, "peers-ecosystem.json", true);
  if (d.peers_ecosystem && (!d.peers_ecosystem->is_object() || !d.peers_ecosystem->contains("peers") || !(*d.peers_ecosystem)["peers"].is_array())) {
    add(d, Diagnostic::Level::error, "peers-ecosystem.json", "is not the output of rotcheck peers --ecosystem (no \"peers\" list)");
    d.peers_ecosystem.reset();
  }
  return d;
}

}  // namespace rot::reports

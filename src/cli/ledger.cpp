// The claim ledger's engine (ledger.hpp): evidence lookups that record every number they
// return, and the order in which a claim's verdict is decided.
#include "ledger.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace rotcheck::cli::ledger {

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::holds: return "holds";
    case Verdict::qualified: return "holds-with-qualification";
    case Verdict::mixed: return "mixed";
    case Verdict::fails: return "does-not-hold";
    case Verdict::not_measured: return "not-measured";
  }
  throw std::logic_error("ledger: unknown verdict");
}

bool Evidence::has(const std::string& file) const {
  const auto it = data_.present.find(file);
  return it != data_.present.end() && it->second;
}

const LawOutcome* Evidence::law(const std::string& name) const {
  const auto it = laws_.find(name);
  return it == laws_.end() ? nullptr : &it->second;
}

bool Evidence::law_ok(const std::string& name) const {
  const LawOutcome* l = law(name);
  return l && l->expected;
}

double Evidence::record(const std::string& name, double value, const std::string& source, const std::string& row) {
  numbers_.push_back({name, value, source, row});
  return value;
}

std::optional<double> Evidence::drift_fit(const std::string& scalar, const std::string& rep, const std::string& policy,
                                          const std::string& metric, const std::string& field) {
  for (const auto& r : data_.drift_fits) {
    if (r.scalar != scalar || r.representation != rep || r.policy != policy || r.metric != metric) continue;
    const double v = field == "c_sqrtN"       ? r.c_sqrtN
                     : field == "c_sqrtN_min" ? r.c_sqrtN_min
                     : field == "c_sqrtN_max" ? r.c_sqrtN_max
                     : field == "exponent"    ? r.exponent
                     : field == "exponent_min" ? r.exponent_min
                     : field == "exponent_max" ? r.exponent_max
                                               : throw std::logic_error("ledger: drift_fits.csv has no field " + field);
    return record(fmt::format("{} {} {} {} {} ({})", field, scalar, rep, policy, metric, r.generator), v, "drift_fits.csv",
                  fmt::format("line {}", r.line));
  }
  return std::nullopt;
}

std::optional<Evidence::Spread> Evidence::drift_final(const std::string& scalar, const std::string& rep, const std::string& policy,
                                                      const std::string& metric) {
  double last = -1;
  for (const auto& r : data_.drift)
    if (r.scalar == scalar && r.representation == rep && r.policy == policy && r.metric == metric) last = std::max(last, r.step);
  if (last < 0) return std::nullopt;
  Spread s;
  s.step = last;
  double sum2 = 0;
  std::string lines;
  for (const auto& r : data_.drift) {
    if (r.scalar != scalar || r.representation != rep || r.policy != policy || r.metric != metric || r.step != last) continue;
    s.min = s.seeds == 0 ? r.value : std::min(s.min, r.value);
    s.max = s.seeds == 0 ? r.value : std::max(s.max, r.value);
    sum2 += r.value * r.value;
    ++s.seeds;
    lines += (lines.empty() ? "" : ", ") + std::to_string(r.line);
  }
  s.rms = std::sqrt(sum2 / s.seeds);
  const std::string what = fmt::format("{} {} {} {} at N = {:.0f}", metric, scalar, rep, policy, last);
  const std::string row = fmt::format("lines {}", lines);
  record("RMS over seeds of " + what, s.rms, "drift.csv", row);
  record("min over seeds of " + what, s.min, "drift.csv", row);
  record("max over seeds of " + what, s.max, "drift.csv", row);
  return s;
}

std::optional<double> Evidence::accuracy(const std::string& scalar, const std::string& operation, const std::string& algorithm,
                                         const std::string& regime, const std::string& metric) {
  for (const auto& r : data_.accuracy)
    if (r.scalar == scalar && r.operation == operation && r.algorithm == algorithm && r.regime == regime && r.metric == metric)
      return record(fmt::format("{} {} {} {} ({})", metric, scalar, operation, algorithm, regime), r.value, "accuracy.csv",
                    fmt::format("line {}", r.line));
  return std::nullopt;
}

std::optional<std::pair<double, std::string>> Evidence::accuracy_worst(const std::string& scalar, const std::string& operation,
                                                                       const std::string& algorithm, const std::string& metric) {
  const rot::reports::AccuracyRow* worst = nullptr;
  for (const auto& r : data_.accuracy)
    if (r.scalar == scalar && r.operation == operation && r.algorithm == algorithm && r.metric == metric && std::isfinite(r.value) &&
        (!worst || r.value > worst->value))
      worst = &r;
  if (!worst) return std::nullopt;
  record(fmt::format("{} {} {} {}, worst regime ({})", metric, scalar, operation, algorithm, worst->regime), worst->value, "accuracy.csv",
         fmt::format("line {}", worst->line));
  return std::pair{worst->value, worst->regime};
}

std::optional<double> Evidence::blend(const std::string& method, const std::string& joint, const std::string& metric, double weight) {
  const rot::reports::BlendSummaryRow* worst = nullptr;  // the largest over the clip pairs
  for (const auto& r : data_.blend_summary)
    if (r.method == method && r.joint == joint && r.metric == metric && r.weight == weight && (!worst || r.value > worst->value)) worst = &r;
  if (!worst) return std::nullopt;
  return record(fmt::format("{} {} {}, largest over the clip pairs ({}, weight {})", metric, method, joint, worst->pair, weight), worst->value,
                "blend_summary.csv", fmt::format("line {}", worst->line));
}

bool Evidence::blend_smooth(const std::string& joint) const {
  bool any = false;
  for (const auto& r : data_.blend_summary)
    if (r.method == "source" && r.joint == joint && r.metric == "smooth_sources") {
      if (r.value != 1) return false;
      any = true;
    }
  return any;
}

std::optional<std::pair<double, std::string>> Evidence::blend_worst(const std::string& method, const std::string& joint_part,
                                                                   const std::string& metric, double weight, bool smooth_only) {
  const rot::reports::BlendSummaryRow* worst = nullptr;
  for (const auto& r : data_.blend_summary)
    if (r.method == method && r.joint.find(joint_part) != std::string::npos && r.metric == metric && r.weight == weight &&
        (!smooth_only || blend_smooth(r.joint)) && (!worst || r.value > worst->value))
      worst = &r;
  if (!worst) return std::nullopt;
  record(fmt::format("{} {}, largest over joints named *{}* ({}, {}, weight {})", metric, method, joint_part, worst->joint, worst->pair, weight),
         worst->value, "blend_summary.csv", fmt::format("line {}", worst->line));
  return std::pair{worst->value, worst->joint};
}

std::optional<double> Evidence::bench_ns(const std::string& op, const std::string& lib, const std::string& scalar, const std::string& mode) {
  if (!data_.bench) return std::nullopt;
  const std::string name = fmt::format("{}/{}/{}/{}_median", op, lib, scalar, mode);
  const auto& list = (*data_.bench)["benchmarks"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& b = list[i];
    if (!b.is_object() || b.value("name", std::string()) != name) continue;
    // bench_common.hpp: each benchmark times a batch; ns_per_op is the median time per operation.
    const double ns = b.contains("ns_per_op") ? b["ns_per_op"].get<double>() : b.value("real_time", 0.0);
    return record(name + " (ns per operation)", ns, "bench.json", fmt::format("benchmarks[{}]", i));
  }
  return std::nullopt;
}

const Claim* find_claim(const std::string& id) {
  std::string up = id;
  for (auto& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (const auto& c : claims())
    if (c.id == up) return &c;
  return nullptr;
}

std::vector<std::string> all_tests(const Claim& c) {
  std::vector<std::string> v = c.laws;
  v.insert(v.end(), c.counterexamples.begin(), c.counterexamples.end());
  v.insert(v.end(), c.known_answers.begin(), c.known_answers.end());
  return v;
}

Entry decide(const Claim& c, const rot::reports::Dataset& data, const std::map<std::string, LawOutcome>& laws) {
  Entry e;
  e.claim = &c;
  std::map<std::string, LawOutcome> mine;
  std::string broken;
  for (const auto& t : all_tests(c)) {
    const auto it = laws.find(t);
    LawOutcome l = it != laws.end() ? it->second : LawOutcome{t, "law", false, 0, "did not run", "", ""};
    if (!l.expected) broken += (broken.empty() ? "" : ", ") + t;
    e.laws.push_back(l);
    mine.emplace(t, l);
  }
  if (!broken.empty()) {
    // A law behind the claim did not give its expected result: on this evidence the claim is
    // not shown to hold, and either rot or the law is wrong (rotcheck prove CLAIM shows which).
    e.laws_as_expected = false;
    e.verdict = Verdict::fails;
    e.text = "on this evidence: " + broken + " did not give the expected result (the library or the law is wrong: rotcheck prove " + c.id +
             " shows the output)";
    return e;
  }
  Evidence ev(data, std::move(mine));
  for (const auto& f : c.inputs)
    if (!ev.has(f)) e.missing.push_back(f);
  if (!e.missing.empty()) {
    std::string list;
    for (const auto& m : e.missing) list += (list.empty() ? "" : ", ") + m;
    e.verdict = Verdict::not_measured;
    const bool by_report = c.command.rfind("rotcheck study", 0) == 0;
    e.text = fmt::format("{} not found in the evidence folder: run {} ({})", list, c.command,
                         by_report ? "make report runs it" : "it writes into build/studies, where make report's prove reads it");
    return e;
  }
  const Decision d = c.decide(ev);
  e.verdict = d.verdict;
  e.text = d.text;
  e.numbers = ev.numbers();
  return e;
}

nlohmann::json to_json(const Entry& e, const std::filesystem::path& evidence_dir) {
  const Claim& c = *e.claim;
  nlohmann::json laws = nlohmann::json::array(), numbers = nlohmann::json::array(), ev = nlohmann::json::array();
  for (const auto& l : e.laws) {
    std::string detail = l.detail;
    if (!l.counterexample.empty()) {
      // The last line of RapidCheck's report that is the law's own explanation.
      std::string last, line;
      for (std::size_t from = 0; from < l.counterexample.size();) {
        const std::size_t nl = l.counterexample.find('\n', from);
        line = l.counterexample.substr(from, nl == std::string::npos ? std::string::npos : nl - from);
        if (!line.empty() && line.rfind("/", 0) != 0 && line.rfind("RC_", 0) != 0) last = line;
        if (nl == std::string::npos) break;
        from = nl + 1;
      }
      if (!last.empty()) detail += "; e.g. " + last;
    }
    const std::string shown = l.kind == "counterexample" ? l.name + " (expected falsified)" : l.name;
    laws.push_back({{"name", l.name}, {"kind", l.kind}, {"expected", l.expected}, {"cases", l.cases}, {"detail", detail}});
    ev.push_back({{"kind", "property"}, {"name", shown}, {"cases", l.cases}, {"detail", detail}});
  }
  for (const auto& n : e.numbers) {
    nlohmann::json v = std::isfinite(n.value) ? nlohmann::json(n.value) : nlohmann::json(fmt::format("{}", n.value));
    numbers.push_back({{"name", n.name}, {"value", v}, {"source", n.source}, {"row", n.row}});
  }
  std::vector<std::string> sources;
  for (const auto& n : e.numbers)
    if (std::find(sources.begin(), sources.end(), n.source) == sources.end()) sources.push_back(n.source);
  for (const auto& s : sources) {
    int count = 0;
    for (const auto& n : e.numbers) count += n.source == s ? 1 : 0;
    ev.push_back({{"kind", s.rfind("measured", 0) == 0 ? "measurement" : "study"}, {"name", s}, {"detail", fmt::format("{} number(s) used by the rule", count)}});
  }
  return {{"claim", c.id},
          {"text", c.text},
          {"verdict", to_string(e.verdict)},
          {"rule", c.rule},
          {"qualification", e.text},
          {"expected", e.laws_as_expected},
          {"laws", laws},
          {"numbers", numbers},
          {"missing", e.missing},
          {"evidence_dir", evidence_dir.string()},
          {"evidence", ev},
          {"command", "rotcheck prove " + c.id + (c.command.empty() ? "" : "; " + c.command)}};
}

}  // namespace rotcheck::cli::ledger

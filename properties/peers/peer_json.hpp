// One peer suite as a peers.json entry (API.md "peers.json"): rot_peers --json
// (peers_main.cpp) and rot_peers_ecosystem --json (ecosystem_main.cpp) both build their rows
// here, so that the two executables' rows cannot drift apart.
//
// Per law: the verdict, the cases run, the failing assertion, the shrunk counterexample and
// the replay line; for a failure also the error and the bound in units of ε as the law
// measured them against the MPFR oracle (parsed from require_within's message; "exact" for
// the laws that compare without rounding: components read back, angle ranges, a sign), and,
// for a known failure, its finding with the classification (bug, documented convention,
// documented precondition: the finding's first words) and the library source it cites.
// Per suite: the laws held / failed / not declared, the cases run, and the convention hints
// (../rot_check/hints.hpp) that the pattern of failures suggests.
#pragma once

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "../rot_check/hints.hpp"
#include "registry.hpp"

namespace rot_peers {

struct Classified {
  std::string classification;  // "bug", "documented convention", "documented precondition" or "unclassified"
  std::string source;          // the library files and lines the finding cites, "; "-separated
};

// A finding's classification is its first words, before ':' or '(' ("bug (inaccuracy,
// marginal): ..." is a bug); its source, every "file.ext:line" (or "file.ext") it cites.
inline Classified classify_finding(const std::string& finding) {
  Classified c{"unclassified", ""};
  for (const char* k : {"documented convention", "documented precondition", "bug"})
    if (finding.rfind(k, 0) == 0) {
      const char next = finding.size() > std::string(k).size() ? finding[std::string(k).size()] : ':';
      if (next == ':' || next == ' ') c.classification = k;
      break;
    }
  static const std::regex file(R"(([A-Za-z_][A-Za-z0-9_./]*\.(?:hpp|hxx|cpp|cxx|inl|h)\b)(:[0-9]+(?:-[0-9]+)?)?)");
  for (std::sregex_iterator it(finding.begin(), finding.end(), file), end; it != end; ++it)
    c.source += (c.source.empty() ? "" : "; ") + it->str();
  return c;
}

struct MeasuredError {
  bool measured = false;  // false: the law's check is exact (no bound in ε)
  double error_eps = 0, bound_eps = 0;
};
// The error and bound of a failing require_within (../support/require.hpp): "...: error E eps
// exceeds the bound B eps".
inline MeasuredError measured_error(const std::string& failure) {
  static const std::regex re(R"(error (\S+) eps exceeds the bound (\S+) eps)");
  std::smatch m;
  MeasuredError e;
  if (std::regex_search(failure, m, re)) {
    e.measured = true;
    e.error_eps = std::strtod(m[1].str().c_str(), nullptr);
    e.bound_eps = std::strtod(m[2].str().c_str(), nullptr);
  }
  return e;
}

inline nlohmann::json suite_json(const PeerSuite& s, const char* exe) {
  nlohmann::json p{{"peer", s.peer}, {"version", s.version}, {"type", s.type}, {"scalar", s.scalar}, {"conventions", s.conventions}};
  p["properties"] = nlohmann::json::array();
  std::vector<rot::check::law_outcome> outcomes;
  long cases = 0;
  int held = 0, failed = 0, undeclared = 0;
  for (const Law& law : s.laws) {
    const std::string* finding = nullptr;
    for (const auto& k : s.known)
      if (k.first == law.name) finding = &k.second;
    nlohmann::json r{{"property", law.name}, {"expected", law.body ? (finding ? "fails" : "holds") : "not-declared"},
                     {"cases", 0}, {"failure", ""}, {"counterexample", ""}, {"replay", ""}};
    if (!law.body) {
      r["verdict"] = "not-declared";
      ++undeclared;
      outcomes.push_back({law.name, false, true, "", ""});
    } else {
      const std::string id = s.suite + "." + law.name;
      const LawResult o = run_law(id, law.body);
      r["verdict"] = o.passed ? "holds" : "fails";
      r["cases"] = o.cases;
      cases += o.cases;
      (o.passed ? held : failed) += 1;
      outcomes.push_back({law.name, true, o.passed, o.failure, o.counterexample});
      if (!o.passed) {
        r["failure"] = o.failure;
        r["counterexample"] = o.counterexample;
        r["replay"] = std::string("RC_PARAMS=\"") + (std::getenv("RC_PARAMS") ? std::getenv("RC_PARAMS") : "") + "\" " + exe +
                      " --gtest_filter='" + id + "'";
        const MeasuredError e = measured_error(o.failure);
        r["check"] = e.measured ? "MPFR oracle" : "exact";
        r["error_eps"] = e.measured ? nlohmann::json(e.error_eps) : nlohmann::json(nullptr);
        r["bound_eps"] = e.measured ? nlohmann::json(e.bound_eps) : nlohmann::json(nullptr);
        const Classified c = finding ? classify_finding(*finding) : Classified{"unclassified", ""};
        r["classification"] = c.classification;
        r["source"] = c.source;
      }
    }
    if (finding) r["finding"] = *finding;
    p["properties"].push_back(r);
  }
  p["laws_held"] = held;
  p["laws_failed"] = failed;
  p["laws_not_declared"] = undeclared;
  p["cases_run"] = cases;
  p["hints"] = rot::check::convention_hints(outcomes);
  return p;
}

}  // namespace rot_peers

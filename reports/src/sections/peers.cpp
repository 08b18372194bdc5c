// Other people's code (rotcheck peers: peers.json; the recorded make peers run:
// peers-ecosystem.json).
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

std::string str(const Json& o, const char* k) {
  return o.is_object() && o.contains(k) && !o[k].is_null() ? show(&o[k]) : std::string("—");
}

// One suite (a library in one scalar type) as the section shows it.
struct Suite {
  const Json* p;
  bool recorded;  // from peers-ecosystem.json, not this run
};

}  // namespace

// ---- peers (issues 8, 18): rotcheck peers ---------------------------------------------
Section peers_section(const Dataset& d) {
  Section s{"peers", "Other people's code: the laws run against rotation libraries (peers.json)", {}};
  if (!d.peers && !d.peers_ecosystem) {
    s.paragraph(d.present.count("peers.json") && d.present.at("peers.json")
                    ? "peers.json could not be read (see the problems at the top)."
                    : "Not run: peers.json is missing (rotcheck peers --out DIR writes it; make peers adds the ecosystem).");
    return s;
  }
  // This run's suites, then the recorded ecosystem run's suites that this run does not have.
  std::vector<Suite> suites;
  std::set<std::pair<std::string, std::string>> have;
  auto add_suites = [&](const std::optional<Json>& j, bool recorded) {
    if (!j) return;
    for (const auto& p : (*j)["peers"]) {
      if (!p.is_object()) continue;
      const auto key = std::make_pair(str(p, "peer"), str(p, "scalar"));
      if (have.insert(key).second) suites.push_back({&p, recorded});
    }
  };
  add_suites(d.peers, false);
  add_suites(d.peers_ecosystem, true);
  std::set<std::string> libraries, recorded_libraries;
  for (const Suite& x : suites) (x.recorded ? recorded_libraries : libraries).insert(str(*x.p, "peer"));
  for (const std::string& l : libraries) recorded_libraries.erase(l);

  auto describe_run = [&](const Json& P, const char* what) {
    return fmt::format("{}: {} {} ({}), seed {}, {} cases per law, started {}, {} s", what, str(P, "tool"), str(P, "tool_version"),
                       str(P, "git"), str(P, "seed"), str(P, "cases"), str(P, "start_time"), str(P, "run_seconds"));
  };
  std::string runs;
  if (d.peers) runs = describe_run(*d.peers, "this run");
  if (d.peers_ecosystem && !recorded_libraries.empty())
    runs += (runs.empty() ? "" : "; ") + describe_run(*d.peers_ecosystem, "the recorded make peers run (properties/peers/last-run)");

  // The laws, in the order of the first suite that lists them (properties<Q>()), numbered.
  std::vector<std::string> laws;
  for (const Suite& x : suites)
    if (x.p->contains("properties") && (*x.p)["properties"].is_array())
      for (const auto& q : (*x.p)["properties"]) {
        const std::string name = str(q, "property");
        if (std::find(laws.begin(), laws.end(), name) == laws.end()) laws.push_back(name);
      }

  // Narrow on purpose (the page is read at 1400 px): the library with its version, the type
  // as the cell's tooltip, one numbered column per law.
  std::vector<std::string> head = {"library", "scalar"};
  for (std::size_t i = 0; i < laws.size(); ++i) head.push_back(std::to_string(i + 1));
  head.insert(head.end(), {"held", "failed", "cases", "expected?"});
  Table matrix{"peers-matrix", "Library × law: ✓ held, ✗N failed after N passing cases, — not declared; the cases run per suite",
               "✓: the law held over every case RapidCheck ran (the number is the cell's tooltip; “cases” sums them per suite). "
               "✗N: RapidCheck found a counterexample after N passing cases "
               "(then shrank it: see the failures below). The laws' numbers are listed under the table; “expected?”: "
               "whether every verdict is the one the project's tests assert (“N not”: N differ).",
               head, {}};
  Table fails{"peers-failures", "Every law a library fails: its classification, the error against the MPFR oracle, the shrunk counterexample", "",
              {"library", "scalar", "law", "classification", "source", "error (ε)", "bound (ε)", "finding", "counterexample", "replay"}, {}};
  Table hints{"peers-hints", "What the pattern of failures suggests about each library's conventions (rot_check/hints.hpp)", "",
              {"library", "scalar", "hints"}, {}};
  std::map<std::string, int> by_class;
  long total_cases = 0;
  int total_unexpected = 0;
  for (const Suite& x : suites) {
    const Json& p = *x.p;
    std::map<std::string, const Json*> row;
    if (p.contains("properties") && p["properties"].is_array())
      for (const auto& q : p["properties"]) row[str(q, "property")] = &q;
    Cell library{str(p, "peer") + " " + str(p, "version") + (x.recorded ? " †" : ""), "rowhead"};
    library.title = str(p, "type");
    std::vector<Cell> cells = {library, {str(p, "scalar")}};
    int held = 0, failed = 0, unexpected = 0;
    long cases = 0;
    for (const std::string& law : laws) {
      const auto it = row.find(law);
      if (it == row.end()) {
        cells.push_back({"·", "num"});
        continue;
      }
      const Json& q = *it->second;
      const std::string v = str(q, "verdict"), expected = str(q, "expected");
      const long n = q.contains("cases") && q["cases"].is_number() ? q["cases"].get<long>() : 0;
      cases += n;
      const bool as_expected = !q.contains("expected") || expected == v;
      if (!as_expected) ++unexpected;
      Cell c;
      if (v == "holds") {
        ++held;
        c = {"✓", as_expected ? "num good" : "num bad"};
        c.title = law + ": holds over " + std::to_string(n) + " cases";
      } else if (v == "fails") {
        ++failed;
        c = {"✗" + std::to_string(n), as_expected ? "num over" : "num bad"};
        c.title = law + ": " + str(q, "classification") + (as_expected ? " (a known finding)" : " (NOT expected)");
        const std::string cls = q.contains("classification") ? str(q, "classification") : std::string("unclassified");
        ++by_class[cls];
        const bool measured = q.contains("error_eps") && q["error_eps"].is_number();
        fails.rows.push_back({{str(p, "peer"), "rowhead"}, {str(p, "scalar")}, {law, "code"}, {cls, as_expected ? "" : "bad"},
                              {q.contains("source") ? str(q, "source") : "—", "code"},
                              {measured ? fmt::format("{:.4g}", q["error_eps"].get<double>()) : "exact check", "num"},
                              {measured ? fmt::format("{:.4g}", q["bound_eps"].get<double>()) : "—", "num"},
                              {q.contains("finding") ? str(q, "finding") : "not a known finding"},
                              {str(q, "counterexample"), "code pre"}, {str(q, "replay"), "code"}});
      } else {
        c = {"—", "num"};
        c.title = law + ": the adapter does not declare the operation";
      }
      cells.push_back(c);
    }
    total_cases += cases;
    total_unexpected += unexpected;
    cells.push_back({std::to_string(held), "num"});
    cells.push_back({std::to_string(failed), failed ? "num over" : "num"});
    cells.push_back({std::to_string(cases), "num"});
    cells.push_back(unexpected ? Cell{fmt::format("{} not", unexpected), "bad"} : Cell{"yes", "good"});
    matrix.rows.push_back(std::move(cells));
    if (p.contains("hints") && p["hints"].is_array() && !p["hints"].empty()) {
      std::string h;
      for (const auto& e : p["hints"]) h += (h.empty() ? "" : " • ") + (e.is_string() ? e.get<std::string>() : e.dump());
      hints.rows.push_back({{str(p, "peer"), "rowhead"}, {str(p, "scalar")}, {h}});
    }
  }
  std::string classes;
  for (const auto& [k, n] : by_class) classes += (classes.empty() ? "" : ", ") + fmt::format("{} {}", n, k);
  s.paragraph(fmt::format("{} libraries in {} suites (a library in one scalar type), {} laws, {} cases run; {} failures ({}). {}. "
                          "A failure in a library is a finding about it, not a failure of this project: “expected” is what the "
                          "project's tests assert each library does, so that a change in a library's behaviour is noticed{}.",
                          libraries.size() + recorded_libraries.size(), suites.size(), laws.size(), total_cases, fails.rows.size(),
                          classes.empty() ? "none" : classes, runs,
                          total_unexpected ? fmt::format(" — {} verdicts differ from it", total_unexpected) : ""));
  matrix.in_summary = true;
  s.table(std::move(matrix));
  std::string legend;
  for (std::size_t i = 0; i < laws.size(); ++i) legend += (legend.empty() ? "" : "; ") + fmt::format("{} {}", i + 1, laws[i]);
  s.paragraph("Laws: " + legend + (recorded_libraries.empty() ? "." : ". †: from the recorded make peers run, not rerun here."));
  std::vector<std::string> missing;
  for (const auto* j : {&d.peers, &d.peers_ecosystem})
    if (*j && (**j).contains("not_installed") && (**j)["not_installed"].is_array())
      for (const auto& n : (**j)["not_installed"])
        if (std::find(missing.begin(), missing.end(), str(n, "peer") + " (" + str(n, "install") + ")") == missing.end())
          missing.push_back(str(n, "peer") + " (" + str(n, "install") + ")");
  if (!missing.empty()) {
    std::string m;
    for (const auto& x : missing) m += (m.empty() ? "" : ", ") + x;
    s.paragraph("Not installed, so not checked: " + m + ".");
  }
  if (fails.rows.empty()) {
    s.paragraph("No library fails any law.");
  } else {
    fails.place = Table::Place::folded;
    s.table(std::move(fails));
  }
  if (!hints.rows.empty()) {
    hints.place = Table::Place::folded;
    s.table(std::move(hints));
  }
  // The differential rows: this run's, then the recorded run's for the libraries shown from it.
  Table t{"peers-differential", "Differential tests: the same inputs through rot and each library (double)",
          "a disagreement beyond rot's bound is classified: double cover (q vs −q), a stated convention, or an inaccuracy — "
          "then measured against MPFR: who was closer, and each side's largest error in units of ε.",
          {"operation", "library", "scalar", "inputs", "agree", "double cover", "convention", "inaccuracy", "library closer",
           "rot closer", "rot max (ε)", "library max (ε)", "worst input"}, {}};
  auto add_rows = [&](const std::optional<Json>& j, bool recorded) {
    if (!j || !j->contains("differential") || !(*j)["differential"].is_array()) return;
    for (const auto& r : (*j)["differential"]) {
      if (!r.is_object()) continue;
      if (recorded && !recorded_libraries.count(str(r, "peer"))) continue;
      t.rows.push_back({{str(r, "operation"), "rowhead"}, {str(r, "peer") + (recorded ? " †" : "")}, {str(r, "scalar")}, {str(r, "inputs"), "num"},
                        {str(r, "agree"), "num"}, {str(r, "double_cover"), "num"}, {str(r, "convention"), "num"},
                        {str(r, "inaccuracy"), "num"}, {str(r, "peer_closer"), "num"}, {str(r, "rot_closer"), "num"},
                        {str(r, "rot_max_u"), "num"}, {str(r, "peer_max_u"), "num"}, {str(r, "worst"), "code"}});
    }
  };
  add_rows(d.peers, false);
  add_rows(d.peers_ecosystem, true);
  if (!t.rows.empty()) {
    if (t.rows.size() > 20) t.place = Table::Place::folded;
    s.table(std::move(t));
  }
  return s;
}

}  // namespace rot::reports::detail

// The claim ledger: each lecture claim C1–C29 is a record (claims.cpp) whose verdict is
// computed by a rule over its evidence, never typed. The evidence of a claim is
// - the outcome of its laws (the property executables, run by prove.cpp): a law passes, or an
//   expected-falsified law is falsified for its stated reason;
// - numbers read from the study outputs of an evidence folder (drift_fits.csv, drift.csv,
//   accuracy.csv, lecture.csv, gimbal.csv, blend_summary.csv, bench.json), through the report's
//   reader (rot_reports::load_dataset), each recorded with its file and line;
// - numbers measured by rotcheck itself (sizeof, operation counts on Counted<double>, worked
//   instances in double), recorded with the source "measured by rotcheck prove".
// A rule returns a Decision: the verdict and a text whose numbers are the recorded ones. A
// claim whose study output is missing is "not measured", with the command that produces it.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rot_reports/report.hpp"

namespace rotcheck::cli::ledger {

// The verdict vocabulary, in one place. `mixed`: some measures support the claim and others
// contradict it, beyond the seed spread.
enum class Verdict { holds, qualified, mixed, fails, not_measured };
std::string to_string(Verdict v);

// One number a rule used: where it comes from (a study file and its line, or rotcheck's own
// measurement) and what it is.
struct Number {
  std::string name;    // e.g. "c_sqrtN double quaternion exact:1 angle_u"
  double value = 0;
  std::string source;  // "drift_fits.csv", "bench.json", "measured by rotcheck prove"
  std::string row;     // "line 14 (scalar=double, representation=quaternion, ...)"
};

// The outcome of one law over its scalar instances (filled by prove.cpp).
struct LawOutcome {
  std::string name;    // "Suite.property"
  std::string kind;    // "law", "counterexample" (expected falsified), "known-answer"
  bool expected = false;  // passed / falsified for its stated reason
  int cases = 0;
  std::string detail;          // one line: "passed in float, double, ..."
  std::string counterexample;  // the shrunk one (expected-falsified laws)
  std::string failure;         // the output of an unexpected result
};

class Evidence {
 public:
  Evidence(const rot::reports::Dataset& data, std::map<std::string, LawOutcome> laws)
      : data_(data), laws_(std::move(laws)) {}

  const rot::reports::Dataset& data() const { return data_; }
  bool has(const std::string& file) const;  // the study output was found in the folder
  const LawOutcome* law(const std::string& name) const;
  bool law_ok(const std::string& name) const;  // the law gave its expected result

  // Records a number and returns it.
  double record(const std::string& name, double value, const std::string& source, const std::string& row);
  double measured(const std::string& name, double value) { return record(name, value, "measured by rotcheck prove", "-"); }

  // Study lookups; each records what it returns, or returns nullopt when the row is absent.
  std::optional<double> drift_fit(const std::string& scalar, const std::string& rep, const std::string& policy,
                                  const std::string& metric, const std::string& field);
  struct Spread {
    double rms = 0, min = 0, max = 0, step = 0;
    int seeds = 0;
  };
  // The drift metric at the last checkpoint of (scalar, rep, policy): RMS, min and max over seeds.
  std::optional<Spread> drift_final(const std::string& scalar, const std::string& rep, const std::string& policy,
                                    const std::string& metric);
  std::optional<double> accuracy(const std::string& scalar, const std::string& operation, const std::string& algorithm,
                                 const std::string& regime, const std::string& metric);
  // The largest value of `metric` over every regime of (scalar, operation, algorithm), with the regime.
  std::optional<std::pair<double, std::string>> accuracy_worst(const std::string& scalar, const std::string& operation,
                                                               const std::string& algorithm, const std::string& metric);
  // blend_summary.csv: the largest value over the clip pairs of (method, joint, metric, weight).
  std::optional<double> blend(const std::string& method, const std::string& joint, const std::string& metric, double weight);
  // The largest blend value of `metric` over the joints whose name contains `joint_part`, with
  // the joint; with smooth_only, only joints whose two sources move smoothly in every pair (the
  // blend study's smooth_sources = 1: no capture glitch).
  std::optional<std::pair<double, std::string>> blend_worst(const std::string& method, const std::string& joint_part,
                                                           const std::string& metric, double weight, bool smooth_only = false);
  bool blend_smooth(const std::string& joint) const;
  // Google Benchmark: the median real time in ns of "op/lib/scalar/mode" in bench.json.
  std::optional<double> bench_ns(const std::string& op, const std::string& lib, const std::string& scalar, const std::string& mode);

  const std::vector<Number>& numbers() const { return numbers_; }

 private:
  const rot::reports::Dataset& data_;
  std::map<std::string, LawOutcome> laws_;
  std::vector<Number> numbers_;
};

struct Decision {
  Verdict verdict = Verdict::not_measured;
  std::string text;  // the qualification: why, with the recorded numbers
};

struct Claim {
  std::string id, text;
  std::vector<std::string> laws;             // must pass for every scalar type
  std::vector<std::string> counterexamples;  // expected falsified, for the stated reason
  std::vector<std::string> known_answers;    // fixed cases (Regressions)
  std::vector<std::string> inputs;           // study outputs the rule reads, e.g. "drift_fits.csv"
  std::string rule;                          // the decision rule, in words
  std::string command;                       // what produces the study outputs
  std::function<Decision(Evidence&)> decide;  // called only when every input is present
};

const std::vector<Claim>& claims();  // claims.cpp
const Claim* find_claim(const std::string& id);
std::vector<std::string> all_tests(const Claim& c);

// The computed entry of one claim.
struct Entry {
  const Claim* claim = nullptr;
  Verdict verdict = Verdict::not_measured;
  std::string text;
  bool laws_as_expected = true;  // false: a law failed, or a counterexample was not found
  std::vector<LawOutcome> laws;
  std::vector<Number> numbers;
  std::vector<std::string> missing;  // study outputs not found
};

// Applies the claim's rule: laws first (a law that does not give its expected result makes the
// verdict does-not-hold on this evidence), then missing inputs (not measured), then the rule.
Entry decide(const Claim& c, const rot::reports::Dataset& data, const std::map<std::string, LawOutcome>& laws);

nlohmann::json to_json(const Entry& e, const std::filesystem::path& evidence_dir);

}  // namespace rotcheck::cli::ledger

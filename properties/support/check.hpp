// Running a property through RapidCheck from GoogleTest (and from `rotcheck prove`).
//
// Debian's RapidCheck has no typed RC_GTEST_PROP, so every property is a function template
// with no arguments that draws its inputs with `*gen` (rc::gen), and a TYPED_TEST runs it
// through rc::detail::checkTestable. The test id is "Suite/scalar.property", so RC_PARAMS
// (seed=..., max_success=..., reproduce=...) works as RapidCheck documents.
#pragma once

#include <rapidcheck.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

#include "scalars.hpp"

namespace rot_props {

struct Outcome {
  bool passed = false;      // every case passed
  bool falsified = false;   // a counterexample was found
  int cases = 0;            // successful cases before the verdict
  std::string message;      // RapidCheck's report (counterexample, distribution, ...)
  rc::detail::Example counterexample;
  std::string failure;      // the description of the failing assertion
  std::map<std::string, int> regimes;  // cases per RC_TAG/RC_CLASSIFY tag (a case may carry several)
  std::uint64_t seed = 0;   // RapidCheck's seed for this run
  double seconds = 0;
};

// The shrunk counterexample as RapidCheck shows it, one value per line.
inline std::string counterexample_text(const rc::detail::Example& example) {
  std::string shown;
  for (const auto& [type, value] : example) shown += value + "\n";
  return shown;
}

// The outcome of a RapidCheck run: verdict, cases, the counterexample, the cases per regime.
inline Outcome outcome_of(const rc::detail::TestResult& result) {
  Outcome out;
  std::ostringstream ss;
  rc::detail::printResultMessage(result, ss);
  out.message = ss.str();
  if (result.template is<rc::detail::SuccessResult>()) {
    out.passed = true;
    const auto& success = result.template get<rc::detail::SuccessResult>();
    out.cases = success.numSuccess;
    for (const auto& [tags, count] : success.distribution)
      for (const std::string& tag : tags) {  // RC_TAG shows a string quoted: "tiny angle"
        const bool quoted = tag.size() >= 2 && tag.front() == '"' && tag.back() == '"';
        out.regimes[quoted ? tag.substr(1, tag.size() - 2) : tag] += count;
      }
  } else if (result.template is<rc::detail::FailureResult>()) {
    const auto& f = result.template get<rc::detail::FailureResult>();
    out.falsified = true;
    out.cases = f.numSuccess;
    out.counterexample = f.counterExample;
    out.failure = f.description;
  }
  return out;
}

template <class Fn>
Outcome run_property(const std::string& id, Fn&& fn) {
  apply_default_rc_params();
  rc::detail::TestMetadata metadata;
  metadata.id = id;
  metadata.description = id;
  const auto start = std::chrono::steady_clock::now();
  Outcome out = outcome_of(rc::detail::checkTestable(std::forward<Fn>(fn), metadata));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.seed = rc::detail::configuration().testParams.seed;
  return out;
}

// With explicit parameters (the law-power tests: a fixed seed, more cases, no shrinking).
template <class Fn>
Outcome run_property(const std::string& id, Fn&& fn, const rc::detail::TestParams& params) {
  rc::detail::TestMetadata metadata;
  metadata.id = id;
  metadata.description = id;
  const auto start = std::chrono::steady_clock::now();
  Outcome out = outcome_of(rc::detail::checkTestable(std::forward<Fn>(fn), metadata, params));
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.seed = params.seed;
  return out;
}

// The falsification is the law's own: RapidCheck found a counterexample and the failing
// assertion is the one whose message contains `reason` — not an exception, and not another
// assertion (a NaN caught elsewhere, a broken precondition).
inline bool falsified_for(const Outcome& out, const std::string& reason) {
  return out.falsified && out.failure.find(reason) != std::string::npos;
}

// The line that replays a property run: RapidCheck's seed, this executable, the test.
inline std::string replay_line(const std::string& gtest_id, std::uint64_t seed) {
  char exe[4096] = {};
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  std::ostringstream os;
  os << "replay: RC_PARAMS=\"seed=" << seed << "\" " << (n > 0 ? std::string(exe, static_cast<std::size_t>(n)) : std::string("<test executable>"))
     << " --gtest_filter='" << gtest_id << "'";
  return os.str();
}

// With ROT_PROPERTY_RECORDS=<dir> (set by CTest, cmake/RotHelpers.cmake), every property run
// leaves <dir>/<Suite>.<scalar>.<law>.tsv: its outcome, cases, seconds, seed and the cases per
// regime tag, which tools/show-regimes.sh and tools/property-summary.sh read. Written to a
// temporary file and renamed, so a reader never sees half a record; a record saying "did not
// finish" (written before the run) marks a run that crashed or timed out.
inline void write_record(const std::string& gtest_id, const char* verdict, const Outcome& out) {
  const char* dir = std::getenv("ROT_PROPERTY_RECORDS");
  if (!dir || !*dir) return;
  std::string name = gtest_id;
  for (char& c : name)
    if (c == '/') c = '.';
  const std::string path = std::string(dir) + "/" + name + ".tsv", tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    f << "id\t" << gtest_id << "\nverdict\t" << verdict << "\ncases\t" << out.cases << "\nseconds\t" << out.seconds << "\nseed\t" << out.seed << "\n";
    for (const auto& [tag, count] : out.regimes) f << "regime\t" << tag << "\t" << count << "\n";
    if (!f) return;
  }
  std::rename(tmp.c_str(), path.c_str());
}

inline std::string current_gtest_id() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

}  // namespace rot_props

// In a TYPED_TEST: the property must hold for every case.
// A failure prints the line that replays it (seed, executable, test).
#define ROT_CHECK_PROPERTY(fn)                                                              \
  do {                                                                                      \
    const std::string id_ = ::rot_props::current_gtest_id();                                \
    ::rot_props::write_record(id_, "did not finish", ::rot_props::Outcome{});               \
    const auto out_ = ::rot_props::run_property(id_, fn);                                   \
    std::cout << out_.message << std::endl;                                                 \
    ::rot_props::write_record(id_, out_.passed ? "passed" : "failed", out_);                \
    EXPECT_TRUE(out_.passed) << out_.message << "\n" << ::rot_props::replay_line(id_, out_.seed); \
  } while (0)

// In a TYPED_TEST: a lecture counter-example — the test passes only when RapidCheck finds
// a counterexample for the stated reason: the failing assertion's message contains `reason`
// (the law's tag for a finite result breaking the claim by its stated margin), so that an
// exception or a NaN does not count as the counterexample. The shrunk one is printed.
#define ROT_EXPECT_FALSIFIED(fn, reason)                                                    \
  do {                                                                                      \
    const std::string id_ = ::rot_props::current_gtest_id();                                \
    ::rot_props::write_record(id_, "did not finish", ::rot_props::Outcome{});               \
    const auto out_ = ::rot_props::run_property(id_, fn);                                   \
    std::cout << "expected to be falsified; RapidCheck says:\n" << out_.message << std::endl; \
    const bool for_reason_ = ::rot_props::falsified_for(out_, reason);                      \
    ::rot_props::write_record(id_, for_reason_ ? "falsified as expected" : "not falsified", out_); \
    EXPECT_TRUE(out_.falsified) << "no counterexample found:\n" << out_.message << "\n"    \
                                << ::rot_props::replay_line(id_, out_.seed);                \
    EXPECT_TRUE(for_reason_) << "falsified, but not for the stated reason \"" << (reason) << "\":\n" \
                             << out_.failure << "\n" << ::rot_props::replay_line(id_, out_.seed); \
  } while (0)

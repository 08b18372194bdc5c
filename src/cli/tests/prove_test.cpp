// Tests of `rotcheck prove` (label cli): it runs the built property executables, so this test
// depends on them (CMakeLists.txt). --cases 20 keeps it to a few seconds.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Result {
  int exit_code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

Result run(const std::vector<std::string>& args) {
  static int counter = 0;
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("rotcheck_prove_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  std::string cmd = "'" ROTCHECK_BINARY "'";
  for (const std::string& a : args) cmd += " '" + a + "'";
  cmd += " > '" + (dir / "out").string() + "' 2> '" + (dir / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

TEST(Prove, listNamesEveryClaimWithItsEvidence) {
  const Result r = run({"prove", "--list"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 1; i <= 29; ++i)
    EXPECT_TRUE(std::regex_search(r.out, std::regex("(^|\n)C" + std::to_string(i) + " "))) << "C" << i << " missing:\n" << r.out;
  EXPECT_NE(r.out.find("QuaternionAlgebra.hamiltonTableHolds"), std::string::npos);
  EXPECT_NE(r.out.find("CounterExamples.multiplicationCommutes (expected falsified)"), std::string::npos);
  EXPECT_NE(r.out.find("study output: drift_fits.csv (rotcheck study drift --out DIR)"), std::string::npos);  // C26
  EXPECT_NE(r.out.find("study output: bench.json (make bench)"), std::string::npos);                        // C27
  EXPECT_NE(r.out.find("rule: holds iff"), std::string::npos);
}

TEST(Prove, c11HoldsWithCasesAndAWorkedInstance) {
  const Result r = run({"prove", "C11", "--cases", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("verdict: holds"), std::string::npos) << r.out;
  // 20 cases for each of float, double, long double, cpp_bin_float_50.
  EXPECT_NE(r.out.find("property QuaternionAlgebra.hamiltonTableHolds: 80 cases"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ij = (0, 0, 0, 1) = k, ji = (0, 0, 0, -1) = -k"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shrunk counterexample"), std::string::npos) << r.out;
}

TEST(Prove, c2PrintsTheCounterexample) {
  const Result r = run({"prove", "C2", "--cases", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Falsifiable after"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("[C2 counterexample] Euler midpoint"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("from the geodesic midpoint"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("from the SLERP midpoint"), std::string::npos) << r.out;  // worked instance
}

TEST(Prove, unknownClaimFailsWithAClearMessage) {
  const Result r = run({"prove", "C99"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown claim 'C99'"), std::string::npos) << r.err;
  const Result none = run({"prove"});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("exactly one of"), std::string::npos) << none.err;
}

// A stand-in property executable (a shell script) whose law fails: prove must report the
// failure, print its output, decide does-not-hold on this evidence, and exit 1.
TEST(Prove, aFailingPropertyGivesAnUnexpectedVerdictAndExitStatus1) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("rotcheck_prove_fake_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path exe = dir / "rot_properties_algebra";
  {
    std::ofstream f(exe);
    f << "#!/bin/sh\n"
         "if [ \"$1\" = --gtest_list_tests ]; then\n"
         "  printf 'QuaternionAlgebra/double.  # TypeParam = double\\n  hamiltonTableHolds\\n'; exit 0; fi\n"
         "echo \"[ RUN      ] QuaternionAlgebra/double.hamiltonTableHolds\"\n"
         "echo \"Falsifiable after 3 tests and 2 shrinks\"\n"
         "echo \"ij = -k (a broken table)\"\n"
         "echo \"[  FAILED  ] QuaternionAlgebra/double.hamiltonTableHolds, where TypeParam = double (1 ms)\"\n"
         "exit 1\n";
  }
  std::filesystem::permissions(exe, std::filesystem::perms::owner_all);
  ::setenv("ROT_PROPERTIES_DIR", dir.c_str(), 1);
  const Result r = run({"prove", "C10"});
  const Result json = run({"prove", "C10", "--json"});
  ::setenv("ROT_PROPERTIES_DIR", (dir / "missing").c_str(), 1);
  const Result missing = run({"prove", "C10"});
  ::unsetenv("ROT_PROPERTIES_DIR");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("verdict: does-not-hold  (a law did not give its expected result)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 cases, FAILED for 1 of 1 scalar types"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ij = -k (a broken table)"), std::string::npos) << r.out;
  EXPECT_EQ(json.exit_code, 1);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j.at(0).at("verdict"), "does-not-hold");
  EXPECT_FALSE(j.at(0).at("expected").get<bool>());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;
}

// ---- the ledger over real study outputs -----------------------------------------------
// The quick studies (drift, lecture, accuracy of slerp), run once for this file by the built
// rotcheck, and the report fixtures' bench.json: an evidence folder like the one `make report`
// writes, small enough for a test.
class ProveEvidence : public ::testing::Test {
 protected:
  static std::filesystem::path dir_;
  static std::string all_json_;  // prove --all --json over dir_, made when a test asks for it

  // CTest runs each test in its own process: the studies run once per test, prove --all only
  // for the tests that compare with it.
  static void SetUpTestSuite() {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("rotcheck_prove_evidence_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"study", "drift", "--preset", "quick", "--no-progress", "--out", dir_.string()},
             {"study", "lecture", "--out", dir_.string()},
             {"study", "accuracy", "--preset", "quick", "--only", "slerp", "--out", dir_.string()}}) {
      const Result r = run(args);
      ASSERT_EQ(r.exit_code, 0) << args[1] << ": " << r.out << r.err;
    }
    std::filesystem::copy_file(ROT_REPORT_FIXTURES "/bench.json", dir_ / "bench.json");
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static const std::string& all_json() {
    if (all_json_.empty()) {
      const Result r = run({"prove", "--all", "--json", "--cases", "10", "--evidence", dir_.string()});
      EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
      all_json_ = r.out;
    }
    return all_json_;
  }

  // A copy of the evidence folder to doctor.
  static std::filesystem::path copy(const std::string& name) {
    const std::filesystem::path d = dir_.parent_path() / (dir_.filename().string() + "_" + name);
    std::filesystem::remove_all(d);
    std::filesystem::copy(dir_, d);
    return d;
  }
  static const nlohmann::json* claim(const nlohmann::json& all, const std::string& id) {
    for (const auto& c : all)
      if (c.at("claim") == id) return &c;
    return nullptr;
  }
};
std::filesystem::path ProveEvidence::dir_;
std::string ProveEvidence::all_json_;

TEST_F(ProveEvidence, everyClaimHasAComputedVerdictWithItsRuleAndNumbers) {
  const nlohmann::json j = nlohmann::json::parse(all_json());
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 29u);
  const std::set<std::string> verdicts{"holds", "holds-with-qualification", "mixed", "does-not-hold", "not-measured"};
  for (size_t i = 0; i < j.size(); ++i) {
    const auto& c = j[i];
    const std::string id = c.at("claim");
    EXPECT_EQ(id, "C" + std::to_string(i + 1));
    EXPECT_TRUE(verdicts.count(c.at("verdict").get<std::string>())) << c.dump();
    EXPECT_FALSE(c.at("rule").get<std::string>().empty()) << id;
    EXPECT_FALSE(c.at("qualification").get<std::string>().empty()) << id;
    EXPECT_TRUE(c.at("expected").get<bool>()) << c.dump();
    EXPECT_EQ(c.at("command").get<std::string>().rfind("rotcheck prove " + id, 0), 0u) << c.dump();
    for (const auto& l : c.at("laws")) EXPECT_GT(l.at("cases").get<int>(), 0) << l.dump();
    for (const auto& n : c.at("numbers")) {
      EXPECT_FALSE(n.at("source").get<std::string>().empty()) << n.dump();
      EXPECT_FALSE(n.at("row").get<std::string>().empty()) << n.dump();
    }
    // Only the blend study is absent from this folder: C22 alone is not measured.
    if (id == "C22") {
      EXPECT_EQ(c.at("verdict"), "not-measured") << c.dump();
      EXPECT_NE(c.at("qualification").get<std::string>().find("rotcheck study blend"), std::string::npos) << c.dump();
    } else {
      EXPECT_NE(c.at("verdict"), "not-measured") << c.dump();
    }
  }
  // C26 reads both drift files, and says which way each measure goes.
  const auto* c26 = claim(j, "C26");
  ASSERT_NE(c26, nullptr);
  std::set<std::string> sources;
  for (const auto& n : c26->at("numbers")) sources.insert(n.at("source"));
  EXPECT_EQ(sources, (std::set<std::string>{"drift_fits.csv", "drift.csv"})) << c26->dump();
  EXPECT_NE(c26->at("qualification").get<std::string>().find("angle error"), std::string::npos);
  // C24: the counts are rotcheck's own measurement.
  const auto* c24 = claim(j, "C24");
  ASSERT_NE(c24, nullptr);
  EXPECT_EQ(c24->at("verdict"), "holds") << c24->dump();
  EXPECT_EQ(c24->at("numbers").at(0).at("source"), "measured by rotcheck prove");
}

TEST_F(ProveEvidence, aMissingStudyMakesOnlyTheClaimsThatCiteItNotMeasured) {
  const std::filesystem::path d = copy("no_accuracy");
  std::filesystem::remove(d / "accuracy.csv");
  const Result r = run({"prove", "--all", "--json", "--cases", "10", "--evidence", d.string()});
  std::filesystem::remove_all(d);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json before = nlohmann::json::parse(all_json()), after = nlohmann::json::parse(r.out);
  ASSERT_EQ(after.size(), before.size());
  for (size_t i = 0; i < after.size(); ++i) {
    const std::string id = after[i].at("claim");
    if (id == "C18" || id == "C19") {
      EXPECT_EQ(after[i].at("verdict"), "not-measured") << after[i].dump();
      EXPECT_NE(after[i].at("qualification").get<std::string>().find("accuracy.csv not found"), std::string::npos) << after[i].dump();
      EXPECT_NE(after[i].at("qualification").get<std::string>().find("rotcheck study accuracy"), std::string::npos) << after[i].dump();
      EXPECT_EQ(after[i].at("missing"), nlohmann::json::array({"accuracy.csv"}));
    } else {
      nlohmann::json a = after[i], b = before[i];
      a.erase("evidence_dir"), b.erase("evidence_dir");
      EXPECT_EQ(a, b) << id << " changed although it does not cite accuracy.csv";
    }
  }
}

// Doctored drift fits: the quaternion chains' fitted angle constants (c in c·√N·u, with their
// seed range) are set to a tenth of the matrix chains' of the same scalar and policy, i.e. the
// quaternion chains, renormalized or not, drift ten times less in angle. The verdict of C26
// (mixed on the real quick run: the matrix is better in angle, the quaternion nearer the group)
// and its text must follow the data.
TEST_F(ProveEvidence, aDoctoredDriftFitChangesTheVerdictOfC26) {
  const std::filesystem::path d = copy("doctored");
  {
    std::ifstream in(d / "drift_fits.csv");
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      std::string x;
      while (std::getline(ss, x, ',')) f.push_back(x);
      rows.push_back(f);
    }
    // study,scalar,representation,policy,generator,metric,seeds,exponent,exponent_min,exponent_max,c_sqrtN,c_sqrtN_min,c_sqrtN_max
    ASSERT_EQ(rows.at(0).at(10), "c_sqrtN");
    int doctored = 0;
    for (auto& q : rows)
      if (q.size() == 13 && q[2] == "quaternion" && q[5] == "angle_u")
        for (const auto& m : rows)
          if (m.size() == 13 && m[2] == "matrix" && m[1] == q[1] && m[3] == q[3] && m[5] == q[5]) {
            for (int k : {10, 11, 12}) q[k] = std::to_string(std::stod(m[k]) / 10);
            ++doctored;
          }
    ASSERT_GT(doctored, 0);
    std::ofstream out(d / "drift_fits.csv", std::ios::trunc);
    for (const auto& f : rows) {
      for (size_t k = 0; k < f.size(); ++k) out << (k ? "," : "") << f[k];
      out << "\n";
    }
  }
  const Result r = run({"prove", "C26", "--json", "--evidence", d.string()});
  std::filesystem::remove_all(d);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json after = nlohmann::json::parse(r.out).at(0);
  const Result plain = run({"prove", "C26", "--json", "--evidence", dir_.string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.out << plain.err;
  const nlohmann::json b = nlohmann::json::parse(plain.out).at(0);
  const nlohmann::json* before = &b;
  EXPECT_EQ(before->at("verdict"), "mixed") << before->dump();
  EXPECT_NE(after.at("verdict"), before->at("verdict")) << after.dump();
  EXPECT_TRUE(after.at("verdict") == "holds" || after.at("verdict") == "holds-with-qualification") << after.dump();
  EXPECT_NE(after.at("qualification"), before->at("qualification"));
  // Every angle comparison now reads "quaternion ... smaller".
  const std::string text = after.at("qualification");
  std::size_t at = 0;
  int angle_lines = 0;
  while ((at = text.find("angle error (c in c·√N·u): quaternion", at)) != std::string::npos) {
    const std::size_t end = text.find('\n', at);
    EXPECT_NE(text.substr(at, end - at).find("x smaller"), std::string::npos) << text.substr(at, end - at);
    ++angle_lines, at = end;
  }
  EXPECT_GT(angle_lines, 0) << text;
}

TEST_F(ProveEvidence, withoutAnEvidenceFolderTheStudyClaimsAreNotMeasured) {
  const Result r = run({"prove", "C26", "--json", "--evidence", (dir_ / "nonexistent").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  const nlohmann::json c = nlohmann::json::parse(r.out).at(0);
  EXPECT_EQ(c.at("verdict"), "not-measured");
  EXPECT_NE(c.at("qualification").get<std::string>().find("rotcheck study drift"), std::string::npos) << c.dump();
}

// rotcheck readme: a README whose data changed fails the check with both values; --update
// rewrites it; a number typed in a last-run section is refused.
TEST(Readme, aChangedResultFailsTheCheckWithBothValuesAndUpdateRewritesIt) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(::testing::TempDir()) / ("rotcheck_readme_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "studies/blend");
  fs::copy(ROT_SOURCE_DIR "/studies/blend/last-run", root / "studies/blend/last-run");
  fs::copy_file(ROT_SOURCE_DIR "/studies/blend/README.md", root / "studies/blend/README.md");
  const std::string readme = (root / "studies/blend/README.md").string();
  const Result same = run({"readme", "--root", root.string(), readme});
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  // The right shoulder's largest Euler deviation, doctored in every pair to 12.5 degrees.
  {
    std::ifstream in(root / "studies/blend/last-run/blend_summary.csv");
    std::string text, line;
    int changed = 0;
    while (std::getline(in, line)) {
      if (line.find(",0.5,euler,RightShoulder,deviation_max_deg,") != std::string::npos) {
        line = line.substr(0, line.rfind(',') + 1) + "12.5";
        ++changed;
      }
      text += line + "\n";
    }
    ASSERT_GT(changed, 0);
    std::ofstream(root / "studies/blend/last-run/blend_summary.csv", std::ios::trunc) << text;
  }
  const Result stale = run({"readme", "--root", root.string(), readme});
  EXPECT_EQ(stale.exit_code, 1);
  EXPECT_NE(stale.err.find("value blend:euler:RightShoulder:deviation_max_deg:0.5 is stale"), std::string::npos) << stale.err;
  EXPECT_NE(stale.err.find("the data give 12.5"), std::string::npos) << stale.err;
  const Result update = run({"readme", "--update", "--root", root.string(), readme});
  EXPECT_EQ(update.exit_code, 0) << update.out << update.err;
  EXPECT_NE(slurp(readme).find("-->12.5<!--/-->° at the shoulder"), std::string::npos);
  EXPECT_EQ(run({"readme", "--root", root.string(), readme}).exit_code, 0);
  // A typed measurement in the last-run section.
  { std::ofstream(readme, std::ios::app) << "\nThe hips blend took 3.5 s.\n"; }
  const Result typed = run({"readme", "--root", root.string(), readme});
  EXPECT_EQ(typed.exit_code, 1);
  EXPECT_NE(typed.err.find("a number typed in a last-run section (\"3.5\""), std::string::npos) << typed.err;
  fs::remove_all(root);
}

}  // namespace

// C27 holds only for what is faster in every input pattern bench.json has (the bench's
// headline is the worst pattern, issue 19). The fixture has throughput and latency, where
// composing is faster with quaternions and rotating a vector is not: qualified. A window
// pattern where composing too is slower with quaternions makes it fail.
TEST_F(ProveEvidence, c27NeedsQuaternionsFasterInEveryPattern) {
  const Result plain = run({"prove", "C27", "--json", "--evidence", dir_.string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.out << plain.err;
  const nlohmann::json before = nlohmann::json::parse(plain.out).at(0);
  EXPECT_EQ(before.at("verdict"), "holds-with-qualification") << before.dump();

  const std::filesystem::path d = copy("c27_window");
  {
    std::ifstream in(d / "bench.json");
    nlohmann::json b = nlohmann::json::parse(in);
    for (const auto& [op, ns] : std::vector<std::pair<std::string, double>>{
             {"quat_mul_plain", 6.0}, {"mat_mul", 5.0}, {"quat_rotate_fast", 3.0}, {"mat_vec", 2.0}}) {
      const std::string run_name = op + "/rot/double/window";
      b["benchmarks"].push_back({{"name", run_name + "_median"}, {"run_name", run_name}, {"run_type", "aggregate"},
                                 {"aggregate_name", "median"}, {"real_time", ns}, {"cpu_time", ns}, {"time_unit", "ns"}, {"ns_per_op", ns}});
    }
    std::ofstream(d / "bench.json", std::ios::trunc) << b.dump();
  }
  const Result r = run({"prove", "C27", "--json", "--evidence", d.string()});
  std::filesystem::remove_all(d);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json after = nlohmann::json::parse(r.out).at(0);
  EXPECT_EQ(after.at("verdict"), "does-not-hold") << after.dump();
  const std::string text = after.at("qualification");
  EXPECT_NE(text.find("window: composing 6 ns as quaternions vs 5 ns as matrices"), std::string::npos) << text;
  EXPECT_NE(text.find("Over the 3 input pattern(s) measured"), std::string::npos) << text;
}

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
  EXPECT_NE(r.out.find("studies/drift/README.md"), std::string::npos);  // C26
  EXPECT_NE(r.out.find("measured by make bench (studies/bench/README.md)"), std::string::npos);  // C27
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
  EXPECT_NE(r.out.find("from the geodesic midpoint (C2)"), std::string::npos) << r.out;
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

TEST(Prove, allJsonHas29ClaimsEachWithAVerdict) {
  const Result r = run({"prove", "--all", "--json", "--cases", "20"});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 29u);
  const std::set<std::string> verdicts{"holds", "holds-with-qualification", "does-not-hold", "see-study"};
  for (size_t i = 0; i < j.size(); ++i) {
    const auto& c = j[i];
    EXPECT_EQ(c.at("claim"), "C" + std::to_string(i + 1));
    EXPECT_TRUE(verdicts.count(c.at("verdict").get<std::string>())) << c.dump();
    EXPECT_TRUE(c.at("text").is_string() && !c.at("text").get<std::string>().empty());
    EXPECT_TRUE(c.at("evidence").is_array() && !c.at("evidence").empty()) << c.dump();
    EXPECT_EQ(c.at("command"), "rotcheck prove " + c.at("claim").get<std::string>());
    EXPECT_TRUE(c.at("expected").get<bool>()) << c.dump();
    for (const auto& e : c.at("evidence")) {
      if (e.at("kind") == "property") {
        EXPECT_GT(e.at("cases").get<int>(), 0) << e.dump();
      }
    }
  }
  EXPECT_EQ(j[25].at("verdict"), "does-not-hold");  // C26, from the drift study
  EXPECT_EQ(j[23].at("verdict"), "holds");          // C24, counted
}

// A stand-in property executable (a shell script) whose law fails: prove must report the
// failure, print its output, give a verdict that is not the expected one, and exit 1.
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
  EXPECT_NE(r.out.find("verdict: does-not-hold  (NOT the verdict the suite expects)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 cases, FAILED for 1 of 1 scalar types"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ij = -k (a broken table)"), std::string::npos) << r.out;
  EXPECT_EQ(json.exit_code, 1);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j.at(0).at("verdict"), "does-not-hold");
  EXPECT_FALSE(j.at(0).at("expected").get<bool>());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("does not exist"), std::string::npos) << missing.err;
}

}  // namespace

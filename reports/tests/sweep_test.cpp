// Tests of the drift sweep's summary (label report): the recorded sweep in
// studies/drift/last-run/drift-sweep has the size issue 17 asks for, and what the report
// section and SWEEP.md say about it (reports/src/sweep.hpp) is recomputed here from the CSV and
// JSON files with the test's own reading and its own copy of the rule; a doctored fit is seen
// to change the verdict, so that a summary that ignored the data would fail.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <rot_reports/report.hpp>

#include "../src/sweep.hpp"

namespace fs = std::filesystem;
using namespace rot::reports;

namespace {

const fs::path kRecorded = fs::path(ROT_DRIFT_LAST_RUN);  // holds drift-sweep/<generator>/

struct Fit {
  std::string generator, scalar, representation, policy;
  double seeds, exponent, exponent_min, exponent_max, c, c_min, c_max;
};

// The test's own reading of drift_fits.csv (metric angle_u only): split on commas, columns
// found by header name.
std::vector<Fit> read_fits(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> head;
  std::vector<Fit> out;
  auto split = [](const std::string& s) {
    std::vector<std::string> f;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  if (!std::getline(in, line)) return out;
  head = split(line);
  auto col = [&](const std::string& name) {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    ADD_FAILURE() << csv << ": no column " << name;
    return std::size_t(0);
  };
  const std::size_t g = col("generator"), s = col("scalar"), r = col("representation"), p = col("policy"), m = col("metric"),
                    n = col("seeds"), e = col("exponent"), e0 = col("exponent_min"), e1 = col("exponent_max"), c = col("c_sqrtN"),
                    c0 = col("c_sqrtN_min"), c1 = col("c_sqrtN_max");
  while (std::getline(in, line)) {
    const auto f = split(line);
    if (f.size() != head.size()) {
      ADD_FAILURE() << csv << ": a line of " << f.size() << " fields: " << line;
      continue;
    }
    if (f[m] != "angle_u") continue;
    out.push_back({f[g], f[s], f[r], f[p], std::stod(f[n]), std::stod(f[e]), std::stod(f[e0]), std::stod(f[e1]), std::stod(f[c]),
                   std::stod(f[c0]), std::stod(f[c1])});
  }
  return out;
}

// Issue 17's rule, written out again: |exponent − ½| ≤ 0.1 is √N, ≥ 0.9 is N, else neither.
std::string rule(double exponent) { return std::fabs(exponent - 0.5) <= 0.1 ? "√N" : exponent >= 0.9 ? "N" : "neither"; }

std::vector<std::string> generator_folders(const fs::path& sweep) {
  std::vector<std::string> g;
  for (const auto& e : fs::directory_iterator(sweep))
    if (e.is_directory() && fs::exists(e.path() / "drift_fits.csv")) g.push_back(e.path().filename().string());
  std::sort(g.begin(), g.end());
  return g;
}

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// A study folder holding only a copy of the recorded sweep (to doctor).
fs::path sweep_copy(const std::string& name) {
  const fs::path dir = fs::path(ROT_REPORT_TEST_OUT) / ("sweep-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(kRecorded / "drift-sweep", dir / "drift-sweep", fs::copy_options::recursive);
  return dir;
}

}  // namespace

// Issue 17, item 4: ≥ 10^7 steps × ≥ 16 seeds × 3 scalars × 2 representations × the 4 policies
// × 3 generators, every configuration fitted over every seed.
TEST(RecordedSweep, HasTheSizeTheIssueAsks) {
  const auto gens = generator_folders(kRecorded / "drift-sweep");
  EXPECT_EQ(gens, (std::vector<std::string>{"fixed-0.1", "small-0.1", "uniform"}));
  for (const auto& g : gens) {
    const auto j = read_json(kRecorded / "drift-sweep" / g / "drift.json");
    const auto& cfg = j.at("configuration");
    EXPECT_GE(cfg.at("steps").get<double>(), 1e7) << g;
    EXPECT_GE(cfg.at("seeds").get<int>(), 16) << g;
    EXPECT_TRUE(j.at("complete").get<bool>()) << g;
    EXPECT_EQ(j.at("families_done"), j.at("families_total")) << g;
    std::set<std::string> configs;
    for (const auto& f : read_fits(kRecorded / "drift-sweep" / g / "drift_fits.csv")) {
      configs.insert(f.scalar + "/" + f.representation + "/" + f.policy);
      EXPECT_EQ(f.seeds, cfg.at("seeds").get<double>()) << g << " " << f.scalar << " " << f.representation << " " << f.policy;
      // The mean over the seeds lies within their range.
      EXPECT_LE(f.exponent_min, f.exponent) << g;
      EXPECT_LE(f.exponent, f.exponent_max) << g;
      EXPECT_LE(f.c_min, f.c) << g;
      EXPECT_LE(f.c, f.c_max) << g;
    }
    std::set<std::string> want;
    for (const char* s : {"float", "double", "long-double"})
      for (const char* r : {"matrix", "quaternion"})
        for (const char* p : {"none", "exact:1", "exact:100", "rescale"}) want.insert(fmt::format("{}/{}/{}", s, r, p));
    EXPECT_EQ(configs, want) << g;
  }
}

// Every row of the report's table (and SWEEP.md's, the same function) is a CSV row with the
// law the rule gives, and the per-generator sentence counts what the rule counts.
TEST(RecordedSweep, LawTableAndSummaryAreTheRuleOverTheCsv) {
  const Dataset d = load_dataset(kRecorded);
  const auto rows = detail::sweep_law_rows(d);
  std::map<std::string, std::map<std::string, int>> count;
  std::size_t n = 0;
  for (const auto& g : generator_folders(kRecorded / "drift-sweep"))
    for (const auto& f : read_fits(kRecorded / "drift-sweep" / g / "drift_fits.csv")) {
      ++n;
      ++count[f.generator][rule(f.exponent)];
      bool found = false;
      for (const auto& r : rows)
        if (r[0] == f.generator && r[1] == f.scalar && r[2] == f.representation && r[3] == f.policy) {
          found = true;
          EXPECT_EQ(r[5], fmt::format("{:.2f} [{:.2f}, {:.2f}]", f.exponent, f.exponent_min, f.exponent_max));
          EXPECT_EQ(r[7], rule(f.exponent)) << f.generator << " " << f.scalar << " " << f.representation << " " << f.policy;
        }
      EXPECT_TRUE(found) << f.generator << " " << f.scalar << " " << f.representation << " " << f.policy;
    }
  EXPECT_EQ(rows.size(), n);
  const auto summary = detail::sweep_law_summary(d);
  ASSERT_EQ(summary.size(), count.size());
  std::size_t i = 0;
  for (const auto& [gen, c] : count) {
    int total = 0;
    for (const auto& [law, k] : c) total += k;
    EXPECT_EQ(summary[i].rfind(fmt::format("{}: {} of {} configurations grow like √N", gen, c.count("√N") ? c.at("√N") : 0, total), 0), 0u)
        << summary[i];
    if (c.count("N")) {
      EXPECT_NE(summary[i].find(fmt::format("{} like N", c.at("N"))), std::string::npos) << summary[i];
    }
    if (c.count("neither")) {
      EXPECT_NE(summary[i].find(fmt::format("{} like neither", c.at("neither"))), std::string::npos) << summary[i];
    }
    ++i;
  }
}

// The sentence follows the data: one fit doctored to a coherent exponent and one to an
// in-between one are named, with their exponents, and counted.
TEST(RecordedSweep, DoctoredFitsChangeTheVerdict) {
  const fs::path dir = sweep_copy("doctored");
  const fs::path csv = dir / "drift-sweep" / "uniform" / "drift_fits.csv";
  std::ifstream in(csv);
  std::stringstream all;
  all << in.rdbuf();
  in.close();
  std::string text = all.str(), out;
  std::stringstream lines(text);
  int changed = 0;
  for (std::string line; std::getline(lines, line);) {
    // study,scalar,representation,policy,generator,metric,seeds,exponent,...
    const bool coherent = line.rfind("drift,double,quaternion,none,uniform,angle_u,", 0) == 0;
    const bool between = line.rfind("drift,float,matrix,rescale,uniform,angle_u,", 0) == 0;
    if (coherent || between) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      f[7] = coherent ? "0.95" : "0.75";
      f[8] = coherent ? "0.93" : "0.70";
      f[9] = coherent ? "0.97" : "0.80";
      line.clear();
      for (std::size_t k = 0; k < f.size(); ++k) line += (k ? "," : "") + f[k];
      ++changed;
    }
    out += line + "\n";
  }
  ASSERT_EQ(changed, 2);
  std::ofstream(csv, std::ios::binary) << out;
  const auto summary = detail::sweep_law_summary(load_dataset(dir));
  std::string uniform;
  for (const auto& s : summary)
    if (s.rfind("uniform:", 0) == 0) uniform = s;
  const auto base = detail::sweep_law_summary(load_dataset(kRecorded));
  std::string base_uniform;
  for (const auto& s : base)
    if (s.rfind("uniform:", 0) == 0) base_uniform = s;
  EXPECT_NE(uniform, base_uniform);
  EXPECT_NE(uniform.find("1 like N"), std::string::npos) << uniform;
  EXPECT_NE(uniform.find("1 like neither"), std::string::npos) << uniform;
  EXPECT_NE(uniform.find("double quaternion none (0.95)"), std::string::npos) << uniform;
  EXPECT_NE(uniform.find("float matrix rescale (0.75)"), std::string::npos) << uniform;
}

// The cost table is the mean of the shards' timing over the families of each (generator,
// scalar, representation), and the projection is ⌈families / slots⌉ × one family.
TEST(RecordedSweep, CostAndProjectionAreTheTimingsArithmetic) {
  const Dataset d = load_dataset(kRecorded);
  const auto rows = detail::sweep_cost_rows(d);
  double cpu = 0;
  int families = 0;
  for (const auto& g : generator_folders(kRecorded / "drift-sweep")) {
    const auto j = read_json(kRecorded / "drift-sweep" / g / "drift.json");
    const double steps = j.at("configuration").at("steps").get<double>();
    std::map<std::string, std::vector<const nlohmann::json*>> by;
    for (const auto& t : j.at("run").at("timing")) by[t.at("scalar").get<std::string>() + "/" + t.at("representation").get<std::string>()].push_back(&t);
    for (const auto& [key, ts] : by) {
      double ref = 0, chains = 0, check = 0;
      for (const auto* t : ts) {
        ref += t->at("reference_ns_per_step").get<double>();
        check += t->at("check_ns_per_step").get<double>();
        for (const auto& [p, v] : t->at("chain_ns_per_step").items()) chains += v.get<double>();
      }
      const double n = double(ts.size());
      families += int(ts.size());
      cpu += ref * steps * 1e-9 + chains * steps * 1e-9 + check * std::min(steps, 1e5) * 1e-9;
      const std::string scalar = key.substr(0, key.find('/')), rep = key.substr(key.find('/') + 1);
      bool found = false;
      for (const auto& r : rows)
        if (r[0] == g && r[1] == scalar && r[2] == rep) {
          found = true;
          EXPECT_EQ(r[3], fmt::format("{}", ts.size()));
          EXPECT_EQ(r[4], fmt::format("{:.0f}", ref / n)) << g << " " << key;
          EXPECT_EQ(r[6], fmt::format("{:.0f}", chains / n)) << g << " " << key;
          EXPECT_EQ(r[7], detail::human_seconds((ref + chains) / n * steps * 1e-9)) << g << " " << key;
        }
      EXPECT_TRUE(found) << g << " " << key;
    }
  }
  const auto [total, fam] = detail::sweep_total(detail::sweep_costs(d));
  EXPECT_EQ(fam, families);
  EXPECT_NEAR(total, cpu, 1e-9 * cpu);
  std::vector<std::string> head;
  const auto proj = detail::sweep_projection_rows(d, head);
  ASSERT_EQ(proj.size(), 3u);
  const int cpus = d.sweep && d.sweep->contains("node_cpus") ? (*d.sweep)["node_cpus"].get<int>() : 2;
  // 10× the steps on 4 nodes: ⌈F / (4·C)⌉ families of 10× the mean one.
  EXPECT_EQ(proj[1][1], detail::human_seconds(10 * cpu));
  EXPECT_EQ(proj[1][4], detail::human_seconds(std::ceil(double(families) / (4 * cpus)) * 10 * cpu / families));
  EXPECT_EQ(detail::sweep_wall(96, 10.0, 2), 480.0);
  EXPECT_EQ(detail::sweep_wall(96, 10.0, 200), 10.0);
}

// The growth per decade on chains whose law is known: c·√N·(1 + seed noise) is √N from 10¹;
// c·N is N from 10¹; linear to 10³ and a walk after is √N only from a later decade; a drift
// that turns coherent at 10⁴ is N over the last two decades, and named as such.
TEST(SweepGrowth, KnownLawsAreFoundWhereTheyHold) {
  Dataset d;
  std::vector<double> steps;
  for (double dec = 1; dec <= 1e6; dec *= 10)
    for (double m : {1.0, 2.0, 5.0}) steps.push_back(dec * m);
  steps.push_back(1e7);
  auto add = [&](const std::string& policy, auto law) {
    for (int seed = 1; seed <= 16; ++seed)
      for (double n : steps) d.sweep_points.push_back({"double", "quaternion", policy, "test", "angle_u", seed, n, law(n, seed), 0});
  };
  add("walk", [](double n, int seed) { return 0.8 * std::sqrt(n) * (1 + 0.01 * seed); });
  add("coherent", [](double n, int) { return 1e-3 * n; });
  add("late-walk", [](double n, int) { return n <= 1e3 ? n : 1e3 * std::sqrt(n / 1e3); });
  add("turns-coherent", [](double n, int) { return n <= 1e4 ? std::sqrt(n) : 100 * (n / 1e4); });
  const auto gs = detail::sweep_growth(d);
  ASSERT_EQ(gs.size(), 4u);
  std::map<std::string, detail::SweepGrowth> by;
  for (const auto& g : gs) by[g.policy] = g;
  EXPECT_EQ(by["walk"].tail_law, "√N");
  EXPECT_EQ(by["walk"].law_from, 1);
  EXPECT_EQ(by["walk"].seeds, 16);
  ASSERT_EQ(by["walk"].decade_slope.size(), 6u);
  for (double s : by["walk"].decade_slope) EXPECT_NEAR(s, 0.5, 1e-12);
  EXPECT_EQ(by["coherent"].tail_law, "N");
  EXPECT_EQ(by["coherent"].law_from, 1);
  EXPECT_EQ(by["late-walk"].tail_law, "√N");
  EXPECT_NEAR(by["late-walk"].decade_slope[0], 1.0, 1e-12);
  EXPECT_NEAR(by["late-walk"].decade_slope[3], 0.5, 1e-12);
  EXPECT_EQ(by["late-walk"].law_from, 3);
  EXPECT_EQ(by["turns-coherent"].tail_law, "N");
  EXPECT_EQ(by["turns-coherent"].law_from, 4);
  const auto summary = detail::sweep_growth_summary(d);
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0],
            "test, N = 10⁵–10⁷: the seeds' RMS grows like √N in 2 of 4 configurations, like N in 2. N from 10¹: double "
            "quaternion coherent (1.00). N from 10⁴: double quaternion turns-coherent (1.00). √N holds from 10¹ in 1, 10³ in 1.");
}

// On the recorded sweep: the last-two-decades law of every configuration, recomputed here
// from drift_angle_u.csv (RMS over the seeds, least squares over the checkpoints N ≥ N_max/100).
// (The "holds from" column is checked on the synthetic laws above.)
TEST(RecordedSweep, GrowthTableIsTheRmsOverTheSeeds) {
  const Dataset d = load_dataset(kRecorded);
  std::vector<std::string> head;
  const auto rows = detail::sweep_growth_rows(d, head);
  std::size_t configs = 0;
  for (const auto& g : generator_folders(kRecorded / "drift-sweep")) {
    std::ifstream in(kRecorded / "drift-sweep" / g / "drift_angle_u.csv");
    ASSERT_TRUE(in) << g << ": drift_angle_u.csv is missing";
    std::string line;
    std::getline(in, line);
    ASSERT_EQ(line, "study,scalar,representation,policy,generator,seed,step,metric,value");
    std::map<std::string, std::map<double, std::pair<double, int>>> ss;  // config → N → (Σ v², seeds)
    double n_max = 0;
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream sl(line);
      for (std::string x; std::getline(sl, x, ',');) f.push_back(x);
      ASSERT_EQ(f.size(), 9u) << line;
      ASSERT_EQ(f[7], "angle_u") << line;
      auto& cell = ss[f[4] + "|" + f[1] + "|" + f[2] + "|" + f[3]][std::stod(f[6])];
      cell.first += std::stod(f[8]) * std::stod(f[8]);
      cell.second += 1;
      n_max = std::max(n_max, std::stod(f[6]));
    }
    for (const auto& [key, pts] : ss) {
      ++configs;
      std::vector<double> x, y;
      for (const auto& [n, c] : pts)
        if (n >= n_max / 100 && c.first > 0) {
          x.push_back(std::log(n));
          y.push_back(0.5 * std::log(c.first / c.second));
        }
      ASSERT_GE(x.size(), 3u) << key;
      double mx = 0, my = 0, sxy = 0, sxx = 0;
      for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / double(x.size()), my += y[i] / double(y.size());
      for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
      const double slope = sxy / sxx;
      const std::string want = fmt::format("{} ({:.2f})", rule(slope), slope);
      bool found = false;
      for (const auto& r : rows)
        if (r[0] + "|" + r[1] + "|" + r[2] + "|" + r[3] == key) {
          found = true;
          EXPECT_EQ(r[r.size() - 2], want) << key;
          EXPECT_EQ(r[4], fmt::format("{}", pts.begin()->second.second)) << key;
        }
      EXPECT_TRUE(found) << key;
    }
  }
  EXPECT_EQ(rows.size(), configs);
  EXPECT_EQ(configs, 72u) << "3 generators × 24 configurations";
}

// What SWEEP.md's reading says in words, held against the data (so that a sweep with other
// results fails here until the words are changed): uniform is √N over the last two decades
// everywhere; small:0.1 is √N there everywhere while the pooled fit from N = 10 calls most of it
// "neither"; fixed:0.1 drifts like N in every configuration that renormalizes after every step.
TEST(RecordedSweep, TheReadingInSweepMdHolds) {
  const Dataset d = load_dataset(kRecorded);
  std::map<std::string, std::map<std::string, std::string>> tail;  // generator → config → law
  for (const auto& g : detail::sweep_growth(d)) tail[g.generator][g.scalar + " " + g.representation + " " + g.policy] = g.tail_law;
  ASSERT_EQ(tail.size(), 3u);
  for (const auto& gen : {"uniform", "small:0.1"})
    for (const auto& [config, law] : tail[gen]) EXPECT_EQ(law, "√N") << gen << " " << config;
  int pooled_neither = 0, pooled = 0;
  for (const auto& f : d.sweep_fits)
    if (f.generator == "small:0.1" && f.metric == "angle_u") {
      ++pooled;
      pooled_neither += detail::sweep_law(f.exponent) == "neither";
    }
  EXPECT_GT(2 * pooled_neither, pooled) << "most of small:0.1's pooled fits are 'neither'";
  int every_step = 0;
  for (const auto& [config, law] : tail["fixed:0.1"])
    if (config.ends_with(" exact:1") || config.ends_with(" rescale")) {
      ++every_step;
      EXPECT_EQ(law, "N") << "fixed:0.1 " << config;
    }
  EXPECT_EQ(every_step, 12);
}

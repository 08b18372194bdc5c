// The numbers of studies/drift/README.md's result tables against the run they come from,
// committed under studies/drift/last-run/ (drift.csv, drift_fits.csv, drift.json of
// `rotcheck study drift --preset default`, and of the normalize comparison in
// last-run/normalize/). Each table cell printed with k digits must be the file's value
// rounded to those digits (|value − printed| ≤ half a unit of the last digit); a failure
// shows both, side by side. Self-contained on purpose (a mechanism for all READMEs is
// planned separately).
//
// A table is checked when the line just before it (blank lines skipped) is
// `<!-- checked against last-run/DIR -->`, DIR holding the three files. Its columns:
//   scalar | rep | policy | angle_rad | c at N | exponent m [min, max] | c_sqrtN fit m [min, max]
// angle_rad is the RMS over the seeds of angle_rad at the last checkpoint N (drift.csv);
// c at N is that RMS / (√N·u); the last two are drift_fits.csv's row of metric angle_u.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/study_io.hpp"

namespace fs = std::filesystem;
using rot::studies::parse_value;
using rot::studies::read_file;
using rot::studies::split_csv_line;
using rot::studies::split_lines;

namespace {

const fs::path kDriftDir = ROT_DRIFT_DIR;

std::string trim(std::string s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '*')) s.erase(s.begin());
  while (!s.empty() && (s.back() == ' ' || s.back() == '*')) s.pop_back();
  return s;
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::size_t start = row.find('|');
  while (start != std::string::npos) {
    const std::size_t next = row.find('|', start + 1);
    if (next == std::string::npos) break;
    out.push_back(trim(row.substr(start + 1, next - start - 1)));
    start = next;
  }
  return out;
}

// "0.34" → 0.005, "2.03e-5" → 0.005e-5: half a unit of the last printed digit.
double half_unit(const std::string& token) {
  const std::size_t e = token.find_first_of("eE");
  const std::string mant = token.substr(0, e);
  const std::size_t dot = mant.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mant.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::atoi(token.c_str() + e + 1);
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// Compares a printed number with the file's value; returns "" or the mismatch, side by side.
std::string compare(const std::string& what, const std::string& printed, double value) {
  const double p = std::strtod(printed.c_str(), nullptr);
  const double tol = half_unit(printed) * (1 + 1e-9);
  if (std::isfinite(value) && std::fabs(value - p) <= tol) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return what + ": README says " + printed + ", the committed run gives " + buf + "\n";
}

// "0.61 [0.58, 0.63]" → {"0.61", "0.58", "0.63"}
std::vector<std::string> triple(const std::string& cell) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : cell) {
    if (ch == ' ' || ch == '[' || ch == ']' || ch == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

struct CommittedRun {
  std::map<std::string, std::vector<double>> fits;  // scalar,rep,policy → 6 values (angle_u)
  std::map<std::string, std::vector<double>> angle_at_n;  // scalar,rep,policy → per seed
  std::map<std::string, double> u;
  double n = 0;
};

CommittedRun load(const fs::path& dir) {
  CommittedRun r;
  const auto side = nlohmann::json::parse(read_file(dir / "drift.json"));
  r.n = side.at("configuration").at("steps").get<double>();
  for (const auto& [k, v] : side.at("unit_roundoff").items()) r.u[k] = v.get<double>();
  const auto fits = split_lines(read_file(dir / "drift_fits.csv"));
  for (std::size_t i = 1; i < fits.size(); ++i) {
    const auto f = split_csv_line(fits[i]);
    if (f.size() != 13 || f[5] != "angle_u") continue;
    std::vector<double> v;
    for (std::size_t k = 7; k < 13; ++k) v.push_back(parse_value(f[k]));
    r.fits[std::string(f[1]) + "," + std::string(f[2]) + "," + std::string(f[3])] = v;
  }
  const auto rows = split_lines(read_file(dir / "drift.csv"));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto f = split_csv_line(rows[i]);
    if (f.size() != 9 || f[7] != "angle_rad" || parse_value(f[6]) != r.n) continue;
    r.angle_at_n[std::string(f[1]) + "," + std::string(f[2]) + "," + std::string(f[3])].push_back(parse_value(f[8]));
  }
  return r;
}

}  // namespace

TEST(DriftReadme, ResultTablesMatchTheCommittedRuns) {
  const auto lines = split_lines(read_file(kDriftDir / "README.md"));
  const std::string marker = "<!-- checked against last-run/";
  int tables = 0, rows = 0;
  std::string problems;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(marker, 0) != 0) continue;
    const std::string sub = lines[i].substr(marker.size(), lines[i].find(" -->") - marker.size());
    const fs::path dir = kDriftDir / "last-run" / sub;
    ASSERT_TRUE(fs::exists(dir / "drift_fits.csv")) << dir;
    const CommittedRun run = load(dir);
    ++tables;
    std::size_t j = i + 1;
    while (j < lines.size() && trim(lines[j]).empty()) ++j;
    for (; j < lines.size() && lines[j].rfind("|", 0) == 0; ++j) {
      const auto c = cells(lines[j]);
      if (c.size() != 7 || (c[0] != "float" && c[0] != "double" && c[0] != "long-double")) continue;
      ++rows;
      const std::string key = c[0] + "," + c[1] + "," + c[2];
      const std::string where = "last-run/" + sub + " " + key;
      const auto fit = run.fits.find(key);
      const auto at = run.angle_at_n.find(key);
      if (fit == run.fits.end() || at == run.angle_at_n.end()) {
        problems += where + ": the README's row has no configuration in the committed run\n";
        continue;
      }
      double ss = 0;
      for (double a : at->second) ss += a * a;
      const double rms = std::sqrt(ss / static_cast<double>(at->second.size()));
      problems += compare(where + " angle_rad (RMS at N)", c[3], rms);
      problems += compare(where + " c at N", c[4], rms / (std::sqrt(run.n) * run.u.at(c[0])));
      const auto e = triple(c[5]), k = triple(c[6]);
      if (e.size() != 3 || k.size() != 3) {
        problems += where + ": exponent and c_sqrtN cells must read 'm [min, max]'\n";
        continue;
      }
      const char* names[3] = {"", " min", " max"};
      for (int m = 0; m < 3; ++m) {
        problems += compare(where + " exponent" + names[m], e[m], fit->second[m]);
        problems += compare(where + " c_sqrtN" + names[m], k[m], fit->second[3 + m]);
      }
    }
  }
  EXPECT_GE(tables, 2) << "README.md should have the default run's table and the normalize comparison's";
  EXPECT_GE(rows, 8);
  EXPECT_TRUE(problems.empty()) << problems;
}

// The checker itself: a number off by one in its last digit fails, with both values.
TEST(DriftReadme, CheckerSeesAOneDigitChange) {
  EXPECT_EQ(compare("x", "0.34", 0.3449), "");
  EXPECT_EQ(compare("x", "2.03e-5", 2.034e-5), "");
  EXPECT_NE(compare("x", "0.34", 0.3451), "");
  EXPECT_NE(compare("x", "2.03e-5", 2.036e-5).find("README says 2.03e-5, the committed run gives 2.036e-05"),
            std::string::npos);
  EXPECT_EQ(triple("0.61 [0.58, 0.63]"), (std::vector<std::string>{"0.61", "0.58", "0.63"}));
}

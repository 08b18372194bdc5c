// Tests of the rotcheck binary itself (label cli): `rotcheck convert` known answers in every
// representation, stream round trips, --degrees, --json, every invalid input's one-line message
// and exit code, the line number in stream mode, the gimbal-lock notice; `rotcheck opcount`
// reproducing the lecture's 27 + 18, 16 + 12 and 9 + 6 from the counted code.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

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

// Runs rotcheck with `args` (each passed as one word) and `input` on stdin.
Result run(const std::vector<std::string>& args, const std::string& input = "") {
  static int counter = 0;
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("rotcheck_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  {
    std::ofstream in(dir / "in", std::ios::binary);
    in << input;
  }
  std::string cmd = "'" ROTCHECK_BINARY "'";
  for (const std::string& a : args) cmd += " '" + a + "'";  // no test argument holds a quote
  cmd += " < '" + (dir / "in").string() + "' > '" + (dir / "out").string() + "' 2> '" + (dir / "err").string() + "'";
  const int status = std::system(cmd.c_str());
  Result r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

std::vector<double> numbers(const std::string& line) {
  std::istringstream s(line);
  std::vector<double> v;
  for (double x; s >> x;) v.push_back(x);
  return v;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) out.push_back(l);
  return out;
}

std::size_t line_count(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// Tolerance for the known answers of a quarter turn: the input angle fl(π/2) is off by at most
// u·π/2 ≈ 0.8u (u = ε/2), which moves each output component by at most that; the library's
// conversions aim at ≤ 4u per component (issue 3). 8ε = 16u covers the sum with margin.
constexpr double kQuarterTol = 8 * kEps;

void expect_near_all(const std::vector<double>& got, const std::vector<double>& want, double tol,
                     const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " component " << i;
}

const double kH = std::numbers::sqrt2 / 2;  // cos(π/4) = sin(π/4)
const double kHalfPi = std::numbers::pi / 2;

// ---- known answers: a quarter turn about z in every representation ------------------------

TEST(Convert, quarterTurnAboutZInEveryRepresentation) {
  struct Case {
    std::string rep;
    std::vector<double> values;
  };
  const std::vector<Case> cases = {
      {"quat", {kH, 0, 0, kH}},
      {"matrix", {0, -1, 0, 1, 0, 0, 0, 0, 1}},
      {"axis-angle", {0, 0, 1, kHalfPi}},
      {"rotvec", {0, 0, kHalfPi}},
      {"euler:ZXZ", {kHalfPi, 0, 0}},  // gimbal lock: the third angle is 0
      {"euler:zxz", {kHalfPi, 0, 0}},
      {"euler:ZYX", {kHalfPi, 0, 0}},  // R_Z(a) R_Y(b) R_X(c)
      {"euler:XYZ", {0, 0, kHalfPi}},  // R_X(a) R_Y(b) R_Z(c)
      {"euler:xyz", {0, 0, kHalfPi}},  // R_Z(c) R_Y(b) R_X(a)
  };
  for (const Case& from : cases) {
    std::vector<std::string> args = {"convert", "--from", from.rep, "--to", ""};
    for (double v : from.values) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      args.push_back(buf);
    }
    for (const Case& to : cases) {
      args[4] = to.rep;
      const Result r = run(args);
      const std::string what = from.rep + " -> " + to.rep;
      ASSERT_EQ(r.exit_code, 0) << what << ": " << r.err;
      EXPECT_EQ(line_count(r.out), 1u) << what;
      expect_near_all(numbers(r.out), to.values, kQuarterTol, what);
    }
  }
}

TEST(Convert, halfTurnAndIdentityKnownAnswers) {
  // Half turn about x: fl(π) < π, so w = cos(fl(π)/2) ≈ 6.1e-17 > 0 and the axis keeps its sign.
  Result r = run({"convert", "--from", "axis-angle", "--to", "quat", "-1", "0", "0", "3.141592653589793"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_near_all(numbers(r.out), {0, -1, 0, 0}, kQuarterTol, "half turn");
  // The exact half turn (w = 0): printed with the first non-zero component positive.
  r = run({"convert", "--from", "quat", "--to", "quat", "0", "-1", "0", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0 1 0 0\n");
  r = run({"convert", "--from", "quat", "--to", "matrix", "0", "-1", "0", "0"});  // negative VALUES
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1 0 0 0 -1 0 0 0 -1\n");
  r = run({"convert", "--from", "matrix", "--to", "axis-angle", "1", "0", "0", "0", "1", "0", "0", "0", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1 0 0 0\n");  // the identity: angle 0, axis (1, 0, 0) by convention
}

TEST(Convert, quaternionsArePrintedWithNonNegativeWAndUnitNorm) {
  Result r = run({"convert", "--from", "quat", "--to", "quat", "-2", "0", "0", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1 0 0 0\n");
  r = run({"convert", "--from", "quat", "--to", "quat", "0", "0", "0", "-3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0 0 0 1\n");
  r = run({"convert", "--from", "quat", "--to", "quat", "-.5", "-.5", "-.5", "-.5"});  // "-.5" looks like an option
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "0.5 0.5 0.5 0.5\n");
}

TEST(Convert, valuesMayBeOneQuotedWord) {
  const Result r = run({"convert", "--from", "quat", "--to", "matrix", "0 -1 0 0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1 0 0 0 -1 0 0 0 -1\n");
}

TEST(Convert, degreesInAndOut) {
  const Result deg = run({"convert", "--from", "axis-angle", "--to", "quat", "--degrees", "0", "0", "1", "90"});
  const Result rad = run({"convert", "--from", "axis-angle", "--to", "quat", "0", "0", "1", "1.5707963267948966"});
  ASSERT_EQ(deg.exit_code, 0) << deg.err;
  EXPECT_EQ(deg.out, rad.out);  // 90° is converted to the double nearest π/2
  const Result back = run({"convert", "--from", "quat", "--to", "euler:zyx", "--degrees", "0.92387953251128674",
                           "0", "0", "0.38268343236508978"});  // 45° about z
  ASSERT_EQ(back.exit_code, 0) << back.err;
  // 45° to within the quaternion's rounding (≤ u relative per component → ≤ 2u rad ≈ 1.3e-14°).
  expect_near_all(numbers(back.out), {45, 0, 0}, 1e-13, "degrees out");
  const Result rv = run({"convert", "--from", "rotvec", "--to", "axis-angle", "--degrees", "0", "180", "0"});
  ASSERT_EQ(rv.exit_code, 0) << rv.err;
  expect_near_all(numbers(rv.out), {0, 1, 0, 180}, 1e-12, "rotvec in degrees");
}

// ---- stream mode: many lines, round trips -----------------------------------------------------

// Our own bits → [0, 1) mapping (53 random bits), so that the same seed gives the same inputs.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }

// Shoemake's uniform random unit quaternion.
std::vector<double> random_quaternion(std::mt19937_64& rng) {
  const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1), t1 = 2 * std::numbers::pi * u2, t2 = 2 * std::numbers::pi * u3;
  return {b * std::cos(t2), a * std::sin(t1), a * std::cos(t1), b * std::sin(t2)};
}

std::string format_line(const std::vector<double>& v) {
  std::string s;
  for (double x : v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    s += (s.empty() ? "" : " ") + std::string(buf);
  }
  return s + "\n";
}

// Tolerance of a round trip quat → REP → quat, per component, up to sign: each conversion of
// the library aims at ≤ 4u per component (issue 3), two conversions and the final
// normalization add up to ~10u; angles through atan2 near the half turn amplify nothing in
// the quaternion. 16ε = 32u leaves a margin of 3.
constexpr double kRoundTripTol = 16 * kEps;

TEST(ConvertStream, thousandsOfLinesRoundTripThroughEveryRepresentation) {
  std::mt19937_64 rng(20261214);
  constexpr int kLines = 2000;
  std::vector<std::vector<double>> qs;
  std::string input;
  for (int i = 0; i < kLines; ++i) {
    std::vector<double> q = random_quaternion(rng);
    if (q[0] < 0)
      for (double& x : q) x = -x;
    qs.push_back(q);
    input += format_line(q);
  }
  for (const std::string rep : {"matrix", "axis-angle", "rotvec", "euler:ZXZ", "euler:zyx", "euler:YXY"}) {
    const Result there = run({"convert", "--from", "quat", "--to", rep}, input);
    ASSERT_EQ(there.exit_code, 0) << rep << ": " << there.err;
    ASSERT_EQ(line_count(there.out), static_cast<std::size_t>(kLines)) << rep;
    const Result back = run({"convert", "--from", rep, "--to", "quat"}, there.out);
    ASSERT_EQ(back.exit_code, 0) << rep << ": " << back.err;
    const std::vector<std::string> out = lines(back.out);
    ASSERT_EQ(out.size(), static_cast<std::size_t>(kLines)) << rep;
    for (int i = 0; i < kLines; ++i) {
      const std::vector<double> got = numbers(out[static_cast<std::size_t>(i)]);
      ASSERT_EQ(got.size(), 4u);
      EXPECT_GE(got[0], 0.0);
      // Up to sign only when w is ~0 (then either sign is canonical to rounding).
      double sign = 1;
      if (got[0] * qs[static_cast<std::size_t>(i)][0] < 0 ||
          (std::abs(got[0]) < kRoundTripTol && got[1] * qs[static_cast<std::size_t>(i)][1] < 0))
        sign = -1;
      for (int k = 0; k < 4; ++k)
        ASSERT_NEAR(sign * got[static_cast<std::size_t>(k)], qs[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)],
                    kRoundTripTol)
            << rep << " line " << i + 1;
    }
  }
}

TEST(ConvertStream, lastLineWithoutNewlineAndCrLfAreAccepted) {
  const Result r = run({"convert", "--from", "quat", "--to", "quat"}, "1 0 0 0\r\n0 0 0 -1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "1 0 0 0\n0 0 0 1\n");
}

// ---- --json ---------------------------------------------------------------------------------

TEST(ConvertJson, everyRepresentationParsesWithTheDocumentedSchema) {
  using nlohmann::json;
  Result r = run({"convert", "--from", "axis-angle", "--to", "quat", "--json", "0", "0", "1", "1.5707963267948966"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["rep"], "quat");
  EXPECT_NEAR(j["w"].get<double>(), kH, kQuarterTol);
  EXPECT_EQ(j["x"].get<double>(), 0.0);
  EXPECT_NEAR(j["z"].get<double>(), kH, kQuarterTol);

  r = run({"convert", "--from", "quat", "--to", "matrix", "--json", "0", "0", "0", "1"});
  j = json::parse(r.out);
  EXPECT_EQ(j["rep"], "matrix");
  EXPECT_EQ(j["rows"], json::parse("[[-1.0,0.0,0.0],[0.0,-1.0,0.0],[0.0,0.0,1.0]]"));

  r = run({"convert", "--from", "quat", "--to", "axis-angle", "--json", "--degrees", "0", "0", "0", "1"});
  j = json::parse(r.out);
  EXPECT_EQ(j["rep"], "axis-angle");
  EXPECT_EQ(j["axis"], json::parse("[0.0,0.0,1.0]"));
  EXPECT_EQ(j["angle"].get<double>(), 180.0);
  EXPECT_EQ(j["units"], "degrees");

  r = run({"convert", "--from", "quat", "--to", "rotvec", "--json", "0", "1", "0", "0"});
  j = json::parse(r.out);
  EXPECT_EQ(j["rep"], "rotvec");
  EXPECT_EQ(j["vector"][0].get<double>(), std::numbers::pi);
  EXPECT_EQ(j["units"], "radians");

  r = run({"convert", "--from", "euler:ZXZ", "--to", "euler:ZXZ", "--json", "0.5", "0.25", "-1"});
  j = json::parse(r.out);
  EXPECT_EQ(j["rep"], "euler");
  EXPECT_EQ(j["sequence"], "ZXZ");
  EXPECT_EQ(j["intrinsic"], true);
  EXPECT_EQ(j["gimbal_lock"], false);
  // The round trip ZXZ → quaternion → ZXZ: each angle within a few u of its input.
  expect_near_all(j["angles"].get<std::vector<double>>(), {0.5, 0.25, -1}, kRoundTripTol, "euler json");
}

TEST(ConvertJson, streamModeWritesOneObjectPerLine) {
  const Result r = run({"convert", "--from", "quat", "--to", "euler:xyz", "--json"},
                       "0.5 0.5 0.5 0.5\n0.70710678118654757 0 0.70710678118654757 0\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> out = lines(r.out);
  ASSERT_EQ(out.size(), 2u);
  const auto first = nlohmann::json::parse(out[0]), second = nlohmann::json::parse(out[1]);
  EXPECT_EQ(first["sequence"], "xyz");
  EXPECT_EQ(first["intrinsic"], false);
  EXPECT_EQ(first["gimbal_lock"], false);
  EXPECT_EQ(second["gimbal_lock"], true);  // a quarter turn about y: the middle xyz angle is π/2
  EXPECT_EQ(second["angles"][2].get<double>(), 0.0);
}

// ---- gimbal lock ---------------------------------------------------------------------------------

TEST(ConvertGimbalLock, noticeAppearsOnceAndTheAnglesReproduceTheRotation) {
  // Lines 2, 3 and 5 are at ZXZ lock (middle angle 0 or π); 1 and 4 are not.
  const std::string input = "0.5 0.5 0.5 0.5\n1 0 0 0\n0 0 0 1\n0.9 0.1 0.2 0.3\n0 1 0 0\n";
  const Result r = run({"convert", "--from", "quat", "--to", "euler:ZXZ"}, input);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("gimbal lock"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3 of 5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("first at line 2"), std::string::npos) << r.err;
  const std::vector<std::string> out = lines(r.out);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(numbers(out[2])[2], 0.0);  // third angle 0 at lock
  EXPECT_EQ(numbers(out[4])[2], 0.0);
  // The locked angles still reproduce the rotation: back to quaternions.
  const Result back = run({"convert", "--from", "euler:ZXZ", "--to", "quat"}, r.out);
  ASSERT_EQ(back.exit_code, 0) << back.err;
  const std::vector<std::string> q = lines(back.out);
  expect_near_all(numbers(q[1]), {1, 0, 0, 0}, kRoundTripTol, "identity");
  expect_near_all(numbers(q[2]), {0, 0, 0, 1}, kRoundTripTol, "half turn about z");
  expect_near_all(numbers(q[4]), {0, 1, 0, 0}, kRoundTripTol, "half turn about x");

  const Result single = run({"convert", "--from", "quat", "--to", "euler:ZXZ", "1", "0", "0", "0"});
  EXPECT_EQ(line_count(single.err), 1u) << single.err;
  EXPECT_NE(single.err.find("gimbal lock"), std::string::npos);
}

TEST(ConvertGimbalLock, noNoticeAwayFromLock) {
  const Result r = run({"convert", "--from", "quat", "--to", "euler:ZXZ"}, "0.9 0.1 0.2 0.3\n");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
}

// ---- invalid input: one line on stderr naming the problem and the input, non-zero exit ------

struct Invalid {
  std::vector<std::string> args;
  std::string input;     // stdin, for stream mode
  int exit_code;         // 1 bad data, 2 bad usage
  std::vector<std::string> message;  // every piece must appear in the one line
};

void expect_one_line_error(const Invalid& c) {
  const Result r = run(c.args, c.input);
  std::string what;
  for (const auto& a : c.args) what += a + " ";
  EXPECT_EQ(r.exit_code, c.exit_code) << what << r.err;
  EXPECT_EQ(line_count(r.err), 1u) << what << r.err;
  for (const std::string& piece : c.message) EXPECT_NE(r.err.find(piece), std::string::npos) << what << ": " << r.err;
}

const std::vector<std::string> kQuatToMatrix = {"convert", "--from", "quat", "--to", "matrix"};

std::vector<std::string> with(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

TEST(ConvertInvalid, wrongNumberOfValues) {
  expect_one_line_error({with(kQuatToMatrix, {"0", "0", "1"}), "", 1,
                         {"quat takes 4 values (w x y z), got 3", "(input: \"0 0 1\")"}});
  expect_one_line_error({{"convert", "--from", "matrix", "--to", "quat", "1", "0", "0"}, "", 1,
                         {"matrix takes 9 values", "got 3"}});
}

TEST(ConvertInvalid, nonNumericText) {
  expect_one_line_error({with(kQuatToMatrix, {"1", "abc", "0", "0"}), "", 1,
                         {"\"abc\" is not a number", "(input: \"1 abc 0 0\")"}});
  expect_one_line_error({with(kQuatToMatrix, {"1", "0.5x", "0", "0"}), "", 1, {"\"0.5x\" is not a number"}});
}

TEST(ConvertInvalid, nanAndInfinity) {
  expect_one_line_error({with(kQuatToMatrix, {"nan", "0", "0", "1"}), "", 1, {"\"nan\" is not finite"}});
  expect_one_line_error({with(kQuatToMatrix, {"1", "-inf", "0", "0"}), "", 1, {"\"-inf\" is not finite"}});
  expect_one_line_error({with(kQuatToMatrix, {"1", "1e999", "0", "0"}), "", 1, {"\"1e999\" is out of the range"}});
}

TEST(ConvertInvalid, zeroQuaternion) {
  expect_one_line_error({with(kQuatToMatrix, {"0", "0", "0", "0"}), "", 1,
                         {"quaternion is zero", "(input: \"0 0 0 0\")"}});
}

TEST(ConvertInvalid, matrixThatIsNotARotation) {
  const std::vector<std::string> to_quat = {"convert", "--from", "matrix", "--to", "quat"};
  expect_one_line_error({with(to_quat, {"1.1", "0", "0", "0", "1", "0", "0", "0", "1"}), "", 1,
                         {"not a rotation matrix", "not orthonormal", "1e-05", "(input: \"1.1 0 0"}});
  expect_one_line_error({with(to_quat, {"1", "0", "0", "0", "1", "0", "0", "0", "-1"}), "", 1,
                         {"not a rotation matrix", "determinant is -1", "reflection"}});
  // Scaled by 1 + 1e-5: ‖RᵀR − I‖_F = √3 (2·1e-5 + 1e-10) ≈ 3.5e-5 > 1e-5.
  expect_one_line_error({with(to_quat, {"1.00001", "0", "0", "0", "1.00001", "0", "0", "0", "1.00001"}), "", 1,
                         {"not orthonormal"}});
}

TEST(ConvertInvalid, aMatrixPrintedWithSixDigitsIsAccepted) {
  // A 30° rotation about (1, 2, 3)/√14 printed with printf's %g (6 significant digits): within
  // the documented tolerance, and converted to the rotation it stands for.
  const Result r = run({"convert", "--from", "matrix", "--to", "axis-angle", "0.875595", "-0.381753", "0.29597",
                        "0.420031", "0.904304", "-0.0762129", "-0.238552", "0.191048", "0.952152"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> a = numbers(r.out);
  ASSERT_EQ(a.size(), 4u);
  // The printed entries are off by ≤ 5e-7, so the angle and the axis are off by ~1e-6.
  EXPECT_NEAR(a[3], std::numbers::pi / 6, 2e-6);
  expect_near_all({a[0], a[1], a[2]}, {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)}, 2e-6, "axis");
}

TEST(ConvertInvalid, zeroAxis) {
  expect_one_line_error({{"convert", "--from", "axis-angle", "--to", "quat", "0", "0", "0", "1"}, "", 1,
                         {"axis has zero length", "(input: \"0 0 0 1\")"}});
}

TEST(ConvertInvalid, unknownSequenceOrRepresentation) {
  expect_one_line_error({{"convert", "--from", "euler:ZZX", "--to", "quat", "1", "2", "3"}, "", 2,
                         {"euler:ZZX", "two consecutive rotations about the same axis"}});
  expect_one_line_error({{"convert", "--from", "quat", "--to", "euler:ABC", "1", "0", "0", "0"}, "", 2,
                         {"euler:ABC", "is not an axis letter"}});
  expect_one_line_error({{"convert", "--from", "euler:ZXz", "--to", "quat", "1", "2", "3"}, "", 2,
                         {"mixes upper case"}});
  expect_one_line_error({{"convert", "--from", "quaternion", "--to", "matrix", "1", "0", "0", "0"}, "", 2,
                         {"unknown representation \"quaternion\"", "quat, matrix, axis-angle, rotvec or euler:SEQ"}});
  expect_one_line_error({{"convert", "--from", "quat", "--to", "euler", "1", "0", "0", "0"}, "", 2,
                         {"unknown representation \"euler\""}});
}

TEST(ConvertInvalid, unknownOptionIsNotTakenForAValue) {
  expect_one_line_error({with(kQuatToMatrix, {"--degree", "1", "0", "0", "0"}), "", 2, {"unknown option --degree"}});
}

TEST(ConvertInvalid, streamModeGivesTheLineNumberAndKeepsTheLinesBefore) {
  const Result r = run(kQuatToMatrix, "1 0 0 0\n0 0 0 1\n1 0 0\n0 1 0 0\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(line_count(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("line 3: quat takes 4 values (w x y z), got 3 (input: \"1 0 0\")"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "1 0 0 0 1 0 0 0 1\n-1 0 0 0 -1 0 0 0 1\n");  // converted before the bad line
  for (const Invalid& c : std::vector<Invalid>{
           {kQuatToMatrix, "1 0 0 0\nnan 0 0 0\n", 1, {"line 2: \"nan\" is not finite"}},
           {kQuatToMatrix, "1 0 0 0\n\n# skipped\n1 0\n", 1, {"line 4: quat takes 4 values", "got 2"}},  // blank and # lines are skipped, but counted
           {kQuatToMatrix, "0 0 0 0\n", 1, {"line 1: quaternion is zero"}},
           {{"convert", "--from", "matrix", "--to", "quat"}, "1 0 0 0 1 0 0 0 1\n2 0 0 0 1 0 0 0 1\n", 1,
            {"line 2: not a rotation matrix"}},
           {{"convert", "--from", "axis-angle", "--to", "quat"}, "0 0 1 1\n0 0 0 1\n", 1,
            {"line 2: axis has zero length"}},
       })
    expect_one_line_error(c);
}

// ---- opcount ---------------------------------------------------------------------------------

TEST(Opcount, jsonReproducesTheLectureFiguresFromTheCountedCode) {
  const Result r = run({"opcount", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json list = nlohmann::json::parse(r.out);
  ASSERT_TRUE(list.is_array());
  const auto find = [&](const std::string& op, const std::string& rep) -> nlohmann::json {
    for (const auto& o : list)
      if (o["operation"] == op && o["representation"] == rep) return o;
    ADD_FAILURE() << "no row " << op << " " << rep;
    return nlohmann::json::object();
  };
  for (const auto& o : list) {
    // Exactly the documented keys: operation counts, or memory entries (C23).
    std::vector<std::string> keys;
    for (auto it = o.begin(); it != o.end(); ++it) keys.push_back(it.key());
    std::sort(keys.begin(), keys.end());
    if (o["operation"] == "memory")
      EXPECT_EQ(keys, (std::vector<std::string>{"bytes", "lecture", "operation", "other_bytes", "representation", "scalar",
                                                "scalar_bytes", "scalars", "type"}));
    else
      EXPECT_EQ(keys, (std::vector<std::string>{"add", "div", "lecture", "mul", "operation", "representation", "sqrt", "trig"}));
  }
  // Memory (C23), measured with sizeof: the lecture's numbers of scalars, in every IEEE scalar.
  const auto memory = [&](const std::string& rep, const std::string& scalar) -> nlohmann::json {
    for (const auto& o : list)
      if (o["operation"] == "memory" && o["representation"] == rep && o["scalar"] == scalar) return o;
    ADD_FAILURE() << "no memory entry " << rep << " " << scalar;
    return nlohmann::json::object();
  };
  for (const char* scalar : {"float", "double", "long-double"}) {
    EXPECT_EQ(memory("matrix", scalar)["scalars"], 9) << scalar;
    EXPECT_EQ(memory("quaternion", scalar)["scalars"], 4) << scalar;
    EXPECT_EQ(memory("axis-angle", scalar)["scalars"], 4) << scalar;
    EXPECT_EQ(memory("rotvec", scalar)["scalars"], 3) << scalar;
    EXPECT_EQ(memory("euler", scalar)["scalars"], 3) << scalar;
    EXPECT_EQ(memory("matrix", scalar)["lecture"]["numbers"], 9) << scalar;
    EXPECT_EQ(memory("quaternion", scalar)["other_bytes"], 0) << scalar;
  }
  EXPECT_EQ(memory("quaternion", "double")["bytes"], 4 * sizeof(double));
  EXPECT_EQ(memory("matrix", "float")["bytes"], 9 * sizeof(float));
  const auto expect_counts = [&](const std::string& op, const std::string& rep, int mul, int add) {
    const nlohmann::json o = find(op, rep);
    EXPECT_EQ(o["mul"], mul) << op << " " << rep;
    EXPECT_EQ(o["add"], add) << op << " " << rep;
    EXPECT_EQ(o["div"], 0) << op << " " << rep;
    EXPECT_EQ(o["sqrt"], 0) << op << " " << rep;
    EXPECT_EQ(o["trig"], 0) << op << " " << rep;
    EXPECT_EQ(o["lecture"], nlohmann::json::parse("{\"mul\": " + std::to_string(mul) + ", \"add\": " + std::to_string(add) + "}"));
  };
  expect_counts("compose", "matrix", 27, 18);     // C24
  expect_counts("compose", "quaternion", 16, 12);  // C24
  expect_counts("rotate", "matrix", 9, 6);         // C25
  // The other vector rotations are present with the lecture's figures beside them (C25).
  EXPECT_EQ(find("rotate", "quaternion-sandwich")["lecture"]["mul"], 21);
  EXPECT_EQ(find("rotate", "quaternion-fast")["lecture"]["add"], 18);
  EXPECT_EQ(find("rotate", "axis-angle")["lecture"]["trig"], 2);
  EXPECT_EQ(find("rotate", "axis-angle")["trig"], 2);  // sin θ and sin(θ/2)
  // Rows the lecture gives no figure for carry lecture: null.
  EXPECT_TRUE(find("convert", "quaternion-to-matrix")["lecture"].is_null());
  EXPECT_TRUE(find("slerp", "quaternion")["lecture"].is_null());
}

TEST(Opcount, textNamesEveryDifferenceFromTheLecture) {
  const Result r = run({"opcount"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Where the measured counts differ from the lecture"), std::string::npos);
  EXPECT_NE(r.out.find("rotate by quaternion-sandwich differs from the lecture"), std::string::npos);
  EXPECT_NE(r.out.find("two full Hamilton products"), std::string::npos);
}

}  // namespace

// The exit status is the same for every subcommand (main.cpp): 0 ok, 1 a failing check or bad
// values, 2 usage; an unknown command names itself; --version names the build.
TEST(ExitStatus, usageErrorsAre2AndNameWhatWasWrong) {
  const Result unknown = run({"frobnicate"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'frobnicate'"), std::string::npos) << unknown.err;
  const Result unknown_study = run({"study", "nosuch"});
  EXPECT_EQ(unknown_study.exit_code, 2);
  EXPECT_NE(unknown_study.err.find("unknown command 'nosuch'"), std::string::npos) << unknown_study.err;
  const Result missing = run({"convert", "--to", "euler:ZXZ", "1", "0", "0", "0"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--from is required"), std::string::npos) << missing.err;
  const Result range = run({"prove", "--cases", "0", "C1"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_NE(range.err.find("--cases"), std::string::npos) << range.err;
  const Result bad_value = run({"convert", "--from", "quat", "--to", "matrix", "0", "0", "0", "0"});
  EXPECT_EQ(bad_value.exit_code, 1) << bad_value.err;
  const Result version = run({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("rotcheck "), std::string::npos) << version.out;
  EXPECT_NE(version.out.find("(git "), std::string::npos) << version.out;
}

// An interrupted rerun keeps the previous complete results (StagedOutput): the partial outputs
// go to OUT/partial-accuracy-<time>/ with a file INTERRUPTED, and the exit status is 130.
TEST(StagedOutput, anInterruptedRerunKeepsThePreviousResults) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / ("rotcheck_staged_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Result first = run({"study", "accuracy", "--preset", "quick", "--only", "slerp", "--out", dir.string()});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string before = slurp(dir / "accuracy.csv");
  ASSERT_GT(before.size(), 100u);
  // Ctrl-C once the run is under way (its staging folder exists), then its exit status: a
  // fixed delay instead sent it, on a slow first start, before the study had begun.
  const std::string cmd = "sh -c '\"$0\" study accuracy --preset default --no-progress --out \"$1\" > /dev/null 2>&1 & p=$!; i=0; "
                          "while [ $i -lt 600 ] && ! ls -d \"$1\"/.staging-accuracy-* > /dev/null 2>&1; do sleep 0.1; i=$((i+1)); done; "
                          "sleep 0.5; kill -INT $p; wait $p' '" ROTCHECK_BINARY "' '" + dir.string() + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(slurp(dir / "accuracy.csv"), before) << "the interrupted run replaced the previous accuracy.csv";
  int partial = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_NE(n.rfind(".staging-", 0), 0u) << "staging folder left behind: " << n;
    if (n.rfind("partial-accuracy-", 0) == 0) {
      ++partial;
      EXPECT_TRUE(fs::exists(e.path() / "INTERRUPTED")) << n;
    }
  }
  EXPECT_EQ(partial, 1);
  fs::remove_all(dir);
}

// Stream mode: blank and '#' lines are skipped; --keep-going reports every bad line and converts
// the rest; an angle whose rotation is lost to rounding is refused.
TEST(ConvertStream, keepGoingReportsEveryBadLineAndConvertsTheRest) {
  const Result r = run({"convert", "--from", "quat", "--to", "axis-angle", "--keep-going"}, "1 0 0 0\n\n# a comment\n0 0 0 0\n0 1 0 0\nfoo\n");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "1 0 0 0\n1 0 0 3.1415926535897931\n");
  EXPECT_NE(r.err.find("line 4: quaternion is zero"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 6: quat takes 4 values"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 bad line(s) of 6"), std::string::npos) << r.err;
  const Result plain = run({"convert", "--from", "quat", "--to", "axis-angle"}, "# header\n\n1 0 0 0\n");
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out, "1 0 0 0\n");
}

TEST(ConvertInvalid, anAngleWhoseRotationIsLostToRoundingIsRefused) {
  const Result r = run({"convert", "--from", "euler:ZXZ", "--to", "quat", "1e308", "0", "0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("angle 1e+308 rad is too large"), std::string::npos) << r.err;
  const Result deg = run({"convert", "--from", "axis-angle", "--to", "quat", "--degrees", "0", "0", "1", "1e20"});
  EXPECT_EQ(deg.exit_code, 1);
  EXPECT_NE(deg.err.find("deg is too large"), std::string::npos) << deg.err;
  const Result ok = run({"convert", "--from", "axis-angle", "--to", "quat", "0", "0", "1", "1e6"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

// The issue's sequence: a finished drift folder, then an interrupted long rerun into it.
TEST(StagedOutput, anInterruptedDriftRerunKeepsTheFinishedDriftCsv) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / ("rotcheck_staged_drift_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Result first = run({"study", "drift", "--preset", "quick", "--no-progress", "--out", dir.string()});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string csv = slurp(dir / "drift.csv"), fits = slurp(dir / "drift_fits.csv");
  const std::string cmd = "timeout --preserve-status -s INT 1 '" ROTCHECK_BINARY "' study drift --steps 1000000 --seeds 2 --no-progress --out '" +
                          dir.string() + "' > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(slurp(dir / "drift.csv"), csv);
  EXPECT_EQ(slurp(dir / "drift_fits.csv"), fits);
  fs::remove_all(dir);
}

TEST(ExitStatus, aReportWithoutItsStudyFolderIsAUsageErrorAndWritesNothing) {
  namespace fs = std::filesystem;
  const fs::path out = fs::path(::testing::TempDir()) / ("rotcheck_report_none_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const Result r = run({"report", "--in", "/nonexistent/rotcheck-studies", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the study folder --in /nonexistent/rotcheck-studies does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "index.html"));
}

// Every --help shows each option's default: an option that takes a value (its line has a
// type such as TEXT, INT, UINT, FLOAT) prints "TYPE=default" or says REQUIRED. The usage
// line of convert names the VALUES it reads after its options.
TEST(Help, everyOptionShowsItsDefaultOrIsRequired) {
  const std::vector<std::vector<std::string>> commands = {
      {},          {"study", "drift"}, {"study", "accuracy"}, {"study", "lecture"}, {"study", "blend"}, {"study", "merge"},
      {"convert"}, {"opcount"},        {"blend"},             {"report"},           {"prove"},          {"peers"},
      {"readme"},  {"mean"},           {"align"},             {"resample"}};
  const std::regex option(R"(^  (-[A-Za-z],)?--[A-Za-z0-9-]+ ([A-Z]+)(\S*)(.*)$)");
  int checked = 0;
  for (auto args : commands) {
    std::string name = "rotcheck";
    for (const auto& a : args) name += " " + a;
    args.push_back("--help");
    const Result r = run(args);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_match(line, m, option)) continue;
      ++checked;
      // The option's part of the line ends where two spaces start its description.
      const std::string spec = line.substr(2, line.find("  ", 2) - 2);
      const bool has_default = spec.find('=') != std::string::npos;
      const bool required = m[4].str().find("REQUIRED") != std::string::npos;
      EXPECT_TRUE(has_default || required) << name << " --help: no default shown: " << line;
    }
  }
  EXPECT_GT(checked, 30);
  const Result convert = run({"convert", "--help"});
  EXPECT_NE(convert.out.find("convert [OPTIONS] [VALUES...]"), std::string::npos) << convert.out.substr(0, 300);
}

namespace {

// ---- rotcheck mean / rotcheck align (fit.cpp) ----------------------------------------------------

std::vector<double> first_numbers(const Result& r) {
  const auto ls = lines(r.out);
  return ls.empty() ? std::vector<double>{} : numbers(ls.front());
}

// Identity (weight 3) and a quarter turn about z given as −q (weight 1): the chordal mean turns
// about z by atan2(1, 3), the geodesic mean by the weighted mean angle π/8.
TEST(Mean, rotationsAboutOneAxis) {
  const std::string input = "# w x y z weight\n1 0 0 0 3\n\n-0.70710678118654757 0 0 -0.70710678118654757 1\n";
  const Result c = run({"mean"}, input);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::vector<double> q = first_numbers(c);
  ASSERT_EQ(q.size(), 4u) << c.out;
  const double half = std::atan2(1.0, 3.0) / 2;
  EXPECT_NEAR(q[0], std::cos(half), 4 * kEps);
  EXPECT_NEAR(q[3], std::sin(half), 4 * kEps);
  EXPECT_EQ(q[1], 0.0);
  EXPECT_EQ(q[2], 0.0);
  EXPECT_TRUE(c.err.empty()) << c.err;
  const Result g = run({"mean", "--geodesic", "--json"}, input);
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto j = nlohmann::json::parse(g.out);
  EXPECT_EQ(j["method"], "geodesic");
  EXPECT_EQ(j["rotations"], 2);
  EXPECT_TRUE(j["unique"].get<bool>());
  EXPECT_NEAR(j["quaternion"][0].get<double>(), std::cos(std::numbers::pi / 16), 8 * kEps);
  EXPECT_NEAR(j["quaternion"][3].get<double>(), std::sin(std::numbers::pi / 16), 8 * kEps);
}

// Two half turns about perpendicular axes: every rotation in their plane is a mean; said so.
TEST(Mean, notUniqueIsSaidSo) {
  const Result r = run({"mean"}, "0 1 0 0\n0 0 1 0\n");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("not unique"), std::string::npos) << r.err;
}

TEST(Mean, badInputIsOneLineError) {
  expect_one_line_error({{"mean"}, "", 1, {"mean: no rotations on standard input"}});
  expect_one_line_error({{"mean"}, "# only a comment\n\n", 1, {"mean: no rotations"}});
  expect_one_line_error({{"mean"}, "1 0 0 0\n0 0 0 0\n", 1, {"mean: line 2: quaternion is zero", "(input: \"0 0 0 0\")"}});
  expect_one_line_error({{"mean"}, "1 0 inf 0\n", 1, {"line 1", "\"inf\" is not finite"}});
  expect_one_line_error({{"mean"}, "1 0 nan 0\n", 1, {"line 1", "\"nan\" is not finite"}});
  expect_one_line_error({{"mean"}, "1 0 0\n", 1, {"line 1", "expected 4 values (w x y z)", "got 3"}});
  expect_one_line_error({{"mean"}, "1 0 0 0 -2\n", 1, {"line 1", "the weight is negative"}});
  expect_one_line_error({{"mean"}, "1 0 0 0 0\n", 1, {"mean: every weight is zero"}});
  expect_one_line_error({{"mean"}, "1 0 x 0\n", 1, {"\"x\" is not a number"}});
}

// The issue's acceptance case: b = (−1, 2^-40, 0), 9.1e-13 rad from antiparallel to a = (1, 0, 0).
// The rotation from b to a turns about −z by π − atan(2^-40): q = (sin(atan(δ)/2), 0, 0,
// −cos(atan(δ)/2)), i.e. w = 2^-41 (to a relative 2^-81) and z = −1 (to 2^-83). The textbook
// normalize(1 + a·b, a × b) loses w in the cancellation of 1 + a·b (an error of ~u/δ relative
// to w); required here: within 16ε absolute (properties/support/tolerances.hpp,
// rotation_between: 15.2ε), and never NaN.
TEST(Align, nearlyAntiparallelPairIsAccurate) {
  const double delta = std::ldexp(1.0, -40);
  char line[128];
  std::snprintf(line, sizeof line, "1 0 0 -1 %.17g 0\n", delta);
  const Result r = run({"align"}, line);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> q = first_numbers(r);
  ASSERT_EQ(q.size(), 4u) << r.out;
  std::printf("[ measured ] align 2^-40 rad from antiparallel: w error %.3g eps (relative %.3g eps), z error %.3g eps\n",
              std::abs(q[0] - delta / 2) / kEps, std::abs(q[0] - delta / 2) / (delta / 2) / kEps, std::abs(q[3] + 1) / kEps);
  EXPECT_LE(std::abs(q[0] - delta / 2), 16 * kEps);
  EXPECT_LE(std::abs(q[0] - delta / 2), 16 * kEps * (delta / 2));  // here even relative to w
  EXPECT_EQ(q[1], 0.0);
  EXPECT_EQ(q[2], 0.0);
  EXPECT_LE(std::abs(q[3] + 1), 16 * kEps);
  EXPECT_NE(r.err.find("one pair"), std::string::npos) << r.err;  // a single pair: rotation about a free
}

TEST(Align, exactlyAntiparallelSaysSo) {
  const Result r = run({"align", "--json"}, "1 2 3 -2 -4 -6\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["degenerate"], "antiparallel");
  EXPECT_EQ(j["quaternion"][0].get<double>(), 0.0);  // a half turn
  const double ax = j["quaternion"][1], ay = j["quaternion"][2], az = j["quaternion"][3];
  EXPECT_LE(std::abs(ax * 1 + ay * 2 + az * 3), 16 * kEps);  // about an axis ⟂ a
  EXPECT_NE(r.err.find("exactly antiparallel"), std::string::npos) << r.err;
  const Result text = run({"align"}, "1 2 3 -2 -4 -6\n");
  EXPECT_EQ(lines(text.out).size(), 1u);
  EXPECT_EQ(text.out.find("nan"), std::string::npos) << text.out;
}

// Two coplanar pairs (not degenerate) of a quarter turn about z, weighted; and collinear pairs.
TEST(Align, knownRotationAndCollinearSets) {
  const Result r = run({"align"}, "0 1 0 1 0 0 2\n-1 0 0 0 1 0 0.5\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> q = first_numbers(r);
  ASSERT_EQ(q.size(), 4u);
  EXPECT_NEAR(q[0], std::sqrt(0.5), 8 * kEps);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 8 * kEps);
  EXPECT_TRUE(r.err.empty()) << r.err;
  const Result c = run({"align"}, "0 0 1 1 0 0\n0 0 -2 -2 0 0\n");
  EXPECT_EQ(c.exit_code, 0);
  EXPECT_NE(c.err.find("lie on one line"), std::string::npos) << c.err;
}

TEST(Align, badInputIsOneLineError) {
  expect_one_line_error({{"align"}, "", 1, {"align: no vector pairs on standard input", "at least one is needed"}});
  expect_one_line_error({{"align"}, "0 0 0 1 0 0\n", 1, {"align: line 1: the target vector a is zero"}});
  expect_one_line_error({{"align"}, "1 0 0 1 0 0\n1 0 0 0 0 0\n", 1, {"align: line 2: the source vector b is zero", "(input: \"1 0 0 0 0 0\")"}});
  expect_one_line_error({{"align"}, "1 0 0 nan 1 0\n", 1, {"line 1", "\"nan\" is not finite"}});
  expect_one_line_error({{"align"}, "1 0 0 1e999 1 0\n", 1, {"line 1", "out of the range of double"}});
  expect_one_line_error({{"align"}, "1 0 0 1 0\n", 1, {"line 1", "expected 6 values", "got 5"}});
  expect_one_line_error({{"align"}, "1 0 0 1 0 0 -1\n", 1, {"the weight is negative"}});
  expect_one_line_error({{"align"}, "1 0 0 1 0 0 0\n", 1, {"align: every weight is zero"}});
}

}  // namespace

#include <rot/bvh.hpp>
#include <rot/distance.hpp>

namespace {

// ---- rotcheck resample (resample.cpp) -------------------------------------------------------------
// Every method on a real clip (CMU 131_01, 994 frames at 120 Hz) with K = 4: the output has
// the input's frame count, frame time and skeleton, the key frames (0, 4, ..., and the last)
// exactly as read, and the frames in between near the true ones: the median joint error below
// 1 degree (a sanity bound; the maximum is printed, not bounded: in the clip itself RThumb
// turns by 179.4 degrees between frames 242 and 243, a capture glitch that no interpolation of
// the keys can follow).
TEST(Resample, keysAreKeptAndTheRestIsRebuilt) {
  const std::string in = std::string(ROT_MOCAP_DIR) + "/131_01.bvh";
  const rot::Clip truth = rot::read_bvh(in);
  for (const std::string method : {"euler", "slerp", "squad", "spline"}) {
    const std::string out = (std::filesystem::path(::testing::TempDir()) / ("resample_" + method + ".bvh")).string();
    const Result r = run({"resample", in, "--keep-every", "4", "--method", method, "--out", out});
    ASSERT_EQ(r.exit_code, 0) << method << ": " << r.err;
    const rot::Clip c = rot::read_bvh(out);
    std::filesystem::remove(out);
    ASSERT_EQ(c.frame_count, truth.frame_count);
    EXPECT_EQ(c.frame_time, truth.frame_time);
    ASSERT_EQ(c.skeleton.channel_count, truth.skeleton.channel_count);
    double worst = 0;
    std::vector<double> errors;
    for (std::size_t f = 0; f < c.frame_count; ++f) {
      const bool key = f % 4 == 0 || f + 1 == c.frame_count;
      for (const rot::Joint& j : c.skeleton.joints) {
        if (!rot::has_rotation(j)) continue;
        const rot::Quaternion<double> a = rot::local_rotation<double>(j, c.frame(f)), b = rot::local_rotation<double>(j, truth.frame(f));
        const double deg = rot::angular_distance(a, b) * 180 / std::numbers::pi;
        if (key) {
          for (std::size_t k = 0; k < j.channels.size(); ++k)
            ASSERT_EQ(c.frame(f)[j.first_channel + k], truth.frame(f)[j.first_channel + k]) << method << " key frame " << f << " " << j.name;
        }
        worst = std::max(worst, deg);
        if (!key) errors.push_back(deg);
      }
    }
    std::sort(errors.begin(), errors.end());
    const double median = errors[errors.size() / 2], p95 = errors[errors.size() * 95 / 100];
    std::printf("[ measured ] resample 131_01 K=4 %s: joint error median %.3g deg, p95 %.3g deg, max %.3g deg\n", method.c_str(), median, p95, worst);
    EXPECT_LT(median, 1.0) << method;
  }
}

TEST(Resample, badArgumentsAreUsageErrors) {
  const std::string in = std::string(ROT_MOCAP_DIR) + "/131_01.bvh";
  // An output path in the test's temporary folder (never a device: the output is renamed into place).
  const std::string out = (std::filesystem::path(::testing::TempDir()) / "resample_bad_arguments.bvh").string();
  const Result m = run({"resample", in, "--keep-every", "4", "--method", "cubic", "--out", out});
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("unknown --method \"cubic\""), std::string::npos) << m.err;
  const Result k = run({"resample", in, "--keep-every", "0", "--out", out});
  EXPECT_EQ(k.exit_code, 2);
  EXPECT_NE(k.err.find("--keep-every must be at least 1"), std::string::npos) << k.err;
  const Result f = run({"resample", "/nonexistent.bvh", "--out", out});
  EXPECT_EQ(f.exit_code, 1);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace

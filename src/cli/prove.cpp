// rotcheck prove CLAIM | --list | --all [--json] [--cases N] [--seed S] [--evidence DIR]
//
// The proof by example of each lecture claim C1–C29 (the claim list is linked from the README):
// - runs the property tests behind the claim — the built property executables
//   (build/<preset>/properties/rot_properties_*), as subprocesses with --gtest_filter, so that
//   rotcheck itself never compiles RapidCheck or the multiprecision laws — and reads their
//   output: pass/fail, the number of cases ("OK, passed N tests"), and for a counter-example
//   claim the shrunk counterexample;
// - reads the study outputs of --evidence DIR (default: where `make report` writes them);
// - decides each verdict by the claim's rule (claims.cpp, ledger.hpp): nothing here or there
//   types a verdict or a study figure;
// - prints two or three worked instances computed here in double with rot and the lecture's
//   formulas as written (src/lecture/forms.hpp) (illustrations).
// Exit status 0 when every law gave its expected result (laws pass, counter-examples are found
// for their stated reason), 1 otherwise; a claim the evidence contradicts is a verdict, not an
// error.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <rot/rot.hpp>

#include "lecture/forms.hpp"
#include "commands.hpp"
#include "costs.hpp"
#include "counts_text.hpp"
#include "ledger.hpp"
#include "subprocess.hpp"

#ifndef ROT_PROPERTIES_DIR
#define ROT_PROPERTIES_DIR ""
#endif
#ifndef ROT_DEFAULT_EVIDENCE_DIR
#define ROT_DEFAULT_EVIDENCE_DIR "build/studies"
#endif

namespace rotcheck::cli {
namespace {

namespace fs = std::filesystem;
using Q = rot::Quaternion<double>;
using V = rot::Vec3<double>;
using M = rot::Mat3<double>;
constexpr double kPi = std::numbers::pi;

// ---- running the property executables ----------------------------------------------------
struct TestRun {  // one gtest test instance, e.g. CounterExamples/double.multiplicationCommutes
  std::string status;  // "OK", "FAILED", "SKIPPED", "NOT RUN"
  bool rc = false;     // a RapidCheck property (printed a verdict line)
  bool falsified = false;
  int cases = 0;
  std::string output;  // everything the test printed
  std::string rc_report;  // from "OK, passed" / "Falsifiable after" to the end of the test
};

struct Runner {
  fs::path dir;
  std::optional<int> cases;
  std::optional<unsigned long long> seed;
  std::map<std::string, fs::path> exe_of;  // "Suite.property" -> executable
  std::map<std::string, TestRun> runs;     // "Suite/type.property" -> result
  std::set<std::string> missing;           // "Suite.property" found in no executable

  void discover() {
    if (dir.empty() || !fs::is_directory(dir))
      throw std::runtime_error("prove: the property executables' folder '" + dir.string() +
                               "' does not exist: build the properties (cmake --build BUILD --target rot_properties_algebra ...) "
                               "or set ROT_PROPERTIES_DIR to build/<preset>/properties");
    std::vector<fs::path> exes;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("rot_properties_", 0) == 0 && n.find('.') == std::string::npos && n.find('[') == std::string::npos &&
          e.is_regular_file() && access(e.path().c_str(), X_OK) == 0)
        exes.push_back(e.path());
    }
    std::sort(exes.begin(), exes.end());
    for (const auto& exe : exes) {
      int st = 0;
      const std::string out = capture_output({exe.string(), "--gtest_list_tests"}, "", Stderr::merge, "prove", st);
      std::istringstream in(out);
      std::string line, suite;
      while (std::getline(in, line)) {
        if (line.empty() || line.rfind("Running main", 0) == 0) continue;
        if (line[0] != ' ') {
          suite = line.substr(0, line.find('.'));
          suite = suite.substr(0, suite.find('/'));  // typed suite: drop "/double"
        } else {
          std::string name = line.substr(2);
          name = name.substr(0, name.find(' '));
          exe_of.emplace(suite + "." + name, exe);
        }
      }
    }
    if (exe_of.empty())
      throw std::runtime_error("prove: no property executable (rot_properties_*) in '" + dir.string() +
                               "': build them or set ROT_PROPERTIES_DIR");
  }

  // Runs the given "Suite.property" tests, one process per executable.
  void run(const std::vector<std::string>& tests) {
    std::map<fs::path, std::vector<std::string>> by_exe;
    for (const auto& t : tests) {
      const auto it = exe_of.find(t);
      if (it == exe_of.end()) {  // reported as unexpected evidence, the other claims still run
        missing.insert(t);
        continue;
      }
      const std::string suite = t.substr(0, t.find('.')), prop = t.substr(t.find('.') + 1);
      // Typed suites are "Suite/type.prop"; plain ones "Suite.prop".
      by_exe[it->second].push_back(suite + "/*." + prop + ":" + t);
    }
    std::string rc_params;
    if (const char* env = std::getenv("RC_PARAMS")) rc_params = env;
    if (cases) rc_params += fmt::format(" max_success={}", *cases);
    if (seed) rc_params += fmt::format(" seed={}", *seed);
    for (const auto& [exe, filters] : by_exe) {
      std::string filter;
      for (const auto& f : filters) filter += (filter.empty() ? "" : ":") + f;
      int st = 0;
      const std::string out = capture_output({exe.string(), "--gtest_color=no", "--gtest_filter=" + filter}, rc_params, Stderr::merge, "prove", st);
      parse(out, exe, st);
    }
  }

  void parse(const std::string& out, const fs::path& exe, int status) {
    std::istringstream in(out);
    std::string line, current;
    TestRun run;
    static const std::regex passed(R"(^OK, passed (\d+) tests)"), falsified(R"(^Falsifiable after (\d+) tests)"),
        gave_up(R"(^Gave up after (\d+) tests)");
    bool in_report = false;
    while (std::getline(in, line)) {
      if (line.rfind("[ RUN      ] ", 0) == 0) {
        current = line.substr(13);
        run = TestRun{};
        in_report = false;
        continue;
      }
      if (current.empty()) continue;
      for (const char* tag : {"[       OK ] ", "[  FAILED  ] ", "[  SKIPPED ] "}) {
        if (line.rfind(tag, 0) == 0 && line.substr(13).rfind(current, 0) == 0) {
          std::string s = tag;
          run.status = s.find("OK") != std::string::npos ? "OK" : s.find("FAILED") != std::string::npos ? "FAILED" : "SKIPPED";
          runs[current] = run;
          current.clear();
          break;
        }
      }
      if (current.empty()) continue;
      std::smatch m;
      if (std::regex_search(line, m, passed)) {
        run.rc = true, run.cases += std::stoi(m[1]), in_report = true;
      } else if (std::regex_search(line, m, falsified)) {
        run.rc = true, run.falsified = true, run.cases += std::stoi(m[1]), in_report = true;
      } else if (std::regex_search(line, m, gave_up)) {
        run.rc = true, run.cases += std::stoi(m[1]), in_report = true;
      }
      run.output += line + "\n";
      if (in_report) run.rc_report += line + "\n";
    }
    if (!current.empty()) {  // the executable died inside a test
      run.status = "FAILED";
      run.output += fmt::format("({} stopped inside this test, wait status {})\n", exe.filename().string(), status);
      runs[current] = run;
    }
  }

  // The instances of "Suite.property" over the scalar types.
  std::vector<std::pair<std::string, const TestRun*>> instances(const std::string& t) const {
    const std::string suite = t.substr(0, t.find('.')), prop = t.substr(t.find('.') + 1);
    std::vector<std::pair<std::string, const TestRun*>> v;
    for (const auto& [name, r] : runs) {
      const auto dot = name.rfind('.');
      if (dot == std::string::npos || name.substr(dot + 1) != prop) continue;
      const std::string s = name.substr(0, dot);
      if (s == suite || s.rfind(suite + "/", 0) == 0) v.emplace_back(name, &r);
    }
    return v;
  }
};

// The outcome of one "Suite.property" over its scalar instances.
using ledger::LawOutcome;

LawOutcome summarize(const Runner& r, const std::string& test, const std::string& kind) {
  LawOutcome e;
  e.name = test;
  e.kind = kind;
  e.expected = true;
  const auto inst = r.instances(test);
  int ok = 0, skipped = 0, failed = 0, falsified = 0;
  std::vector<std::string> types;
  for (const auto& [name, run] : inst) {
    const std::string type = name.find('/') != std::string::npos ? name.substr(name.find('/') + 1, name.rfind('.') - name.find('/') - 1) : "";
    if (run->status == "SKIPPED") {
      ++skipped;
      continue;
    }
    e.cases += run->rc ? run->cases : 1;
    if (run->status == "OK") {
      ++ok;
      types.push_back(type.empty() ? "double" : type);
    } else {
      ++failed;
      if (e.failure.empty()) e.failure = name + ":\n" + run->output;
    }
    if (run->falsified) {
      ++falsified;
      // Show the double instance when there is one (readable type names), else the first.
      if (run->status == "OK" && (e.counterexample.empty() || type == "double")) e.counterexample = "[" + type + "] " + run->rc_report;
    }
  }
  // Canonical order of scalar types: float, double, long double, then multiprecision.
  const auto rank = [](const std::string& t) {
    static const std::vector<std::string> order{"float", "double", "long_double", "cpp_bin_float_50", "mpfr_256"};
    const auto it = std::find(order.begin(), order.end(), t);
    return static_cast<int>(it - order.begin());
  };
  std::sort(types.begin(), types.end(), [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  std::string list;
  for (const auto& t : types) list += (list.empty() ? "" : ", ") + t;
  if (r.missing.count(test)) {
    e.expected = false;
    e.detail = "NOT FOUND in the property executables of " + r.dir.string() + " (renamed, or the properties are not rebuilt)";
    return e;
  }
  if (inst.empty() || ok == 0) {
    e.expected = false;
    e.detail = inst.empty() ? "did not run" : fmt::format("FAILED for {} of {} scalar types", failed, failed + ok);
  } else if (failed) {
    e.expected = false;
    e.detail = fmt::format("FAILED for {} of {} scalar types (passed: {})", failed, failed + ok, list);
  } else if (kind == "counterexample") {
    e.detail = fmt::format("expected to be falsified: counterexample found in {}", list);
  } else if (kind == "known-answer") {
    e.detail = fmt::format("known-answer regression, passed in {}", list);
  } else {
    e.detail = fmt::format("passed in {}", list);
  }
  if (skipped) e.detail += skipped == 1 ? std::string("; MPFR-256 runs in the thorough profile only") : fmt::format("; {} skipped", skipped);
  return e;
}

// ---- worked instances -------------------------------------------------------------------
std::string fq(const Q& q) { return fmt::format("({:.6g}, {:.6g}, {:.6g}, {:.6g})", q.w, q.x, q.y, q.z); }
std::string fv(const V& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }
std::string fc(std::complex<double> z) { return fmt::format("{:.6g} {} {:.6g}i", z.real(), z.imag() < 0 ? "-" : "+", std::fabs(z.imag())); }
std::string fm(const M& m) {
  return fmt::format("[[{:.4g}, {:.4g}, {:.4g}], [{:.4g}, {:.4g}, {:.4g}], [{:.4g}, {:.4g}, {:.4g}]]", m.m[0][0], m.m[0][1], m.m[0][2],
                     m.m[1][0], m.m[1][1], m.m[1][2], m.m[2][0], m.m[2][1], m.m[2][2]);
}
double max_diff(const M& a, const M& b) {
  double d = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d = std::max(d, std::fabs(a.m[i][j] - b.m[i][j]));
  return d;
}
Q about(const V& axis, double angle) { return rot::from_axis_angle_unit(axis / rot::norm(axis), angle); }
const V kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

rot::EulerAngles<double> euler(const char* seq, double a, double b, double c) {
  rot::EulerAngles<double> e;
  e.a = a, e.b = b, e.c = c, e.seq = rot::parse_euler_sequence(seq);
  return e;
}

const Q kQ0 = rot::normalize(Q{1, 2, 3, 4});

// Returns the worked instances of a claim as lines of text.
std::vector<std::string> worked(const std::string& id) {
  std::vector<std::string> w;
  if (id == "C1") {
    const auto e = euler("ZXZ", 0.3, 0.5, 0.7);
    const M direct = rot::compose(rot::compose(rot::to_matrix(about(kZ, 0.3)), rot::to_matrix(about(kX, 0.5))), rot::to_matrix(about(kZ, 0.7)));
    w.push_back(fmt::format("ZXZ (psi, theta, phi) = (0.3, 0.5, 0.7): to_matrix = {}; Rz(0.3) Rx(0.5) Rz(0.7) differs by {:.2g}", fm(rot::to_matrix(e)),
                            max_diff(rot::to_matrix(e), direct)));
    const auto back = rot::to_euler(rot::to_matrix(e), e.seq);
    w.push_back(fmt::format("to_euler of that matrix: ({:.17g}, {:.17g}, {:.17g})", back.a, back.b, back.c));
  } else if (id == "C2" || id == "C20") {
    const auto e0 = euler("ZXZ", -2.0, 0.4, 1.5), e1 = euler("ZXZ", 2.5, 2.4, -2.0);
    const Q q0 = rot::to_quaternion(e0), q1 = rot::to_quaternion(e1);
    if (id == "C2") {
      const Q mid = rot::to_quaternion(rot::lerp_euler(e0, e1, 0.5)), geo = rot::slerp(q0, q1, 0.5);
      w.push_back(fmt::format("ZXZ (-2.0, 0.4, 1.5) -> (2.5, 2.4, -2.0): the Euler midpoint is {:.4f} rad from the SLERP midpoint (the ends are {:.4f} rad apart)",
                              rot::angular_distance(mid, geo), rot::angular_distance(q0, q1)));
      const auto a0 = euler("ZXZ", 0, 0.4, 0), a1 = euler("ZXZ", 0, 1.2, 0);
      w.push_back(fmt::format("only the nutation changing, ZXZ (0, 0.4, 0) -> (0, 1.2, 0): {:.2g} rad (a geodesic in this special case)",
                              rot::angular_distance(rot::to_quaternion(rot::lerp_euler(a0, a1, 0.5)),
                                                    rot::slerp(rot::to_quaternion(a0), rot::to_quaternion(a1), 0.5))));
    } else {
      std::string sl, eu;
      for (int i = 0; i < 4; ++i) {
        const double t0 = i / 4.0, t1 = (i + 1) / 4.0;
        sl += fmt::format(" {:.6f}", rot::angular_distance(rot::slerp(q0, q1, t0), rot::slerp(q0, q1, t1)));
        eu += fmt::format(" {:.6f}", rot::angular_distance(rot::to_quaternion(rot::lerp_euler(e0, e1, t0)), rot::to_quaternion(rot::lerp_euler(e0, e1, t1))));
      }
      w.push_back("angle turned in each quarter of t, ZXZ (-2.0, 0.4, 1.5) -> (2.5, 2.4, -2.0): SLERP" + sl + " rad; Euler lerp" + eu + " rad");
      const auto a1 = rot::to_axis_angle(rot::accurate_relative_rotation(q0, rot::slerp(q0, q1, 0.25)));
      const auto a2 = rot::to_axis_angle(rot::accurate_relative_rotation(q0, rot::slerp(q0, q1, 0.75)));
      w.push_back(fmt::format("axis of q0* s(t): t = 0.25 {}, t = 0.75 {} (fixed)", fv(a1.axis), fv(a2.axis)));
    }
  } else if (id == "C3") {
    const M a = rot::to_matrix(euler("ZXZ", 0.3, 0, 0.5)), b = rot::to_matrix(euler("ZXZ", 0.8, 0, 0));
    w.push_back(fmt::format("ZXZ at theta = 0: R(0.3, 0, 0.5) and R(0.8, 0, 0) differ by {:.2g} (only psi + phi = 0.8 matters)", max_diff(a, b)));
    const auto e = rot::to_euler(a, rot::parse_euler_sequence("ZXZ"));
    w.push_back(fmt::format("to_euler(R(0.3, 0, 0.5)) = ({:.6g}, {:.6g}, {:.6g}), gimbal_lock = {}", e.a, e.b, e.c, e.gimbal_lock));
  } else if (id == "C4" || id == "C28") {
    const M m = rot::to_matrix(euler("ZXZ", 0.3, 0, 0.5));
    const Q q = rot::to_quaternion(m);
    w.push_back(fmt::format("a rotation at ZXZ lock (theta = 0, psi + phi = 0.8): quaternion {}, matrix -> quaternion -> matrix differs by {:.2g}", fq(q),
                            max_diff(rot::to_matrix(q), m)));
    const Q p = rot::to_quaternion(euler("ZXZ", 0.3, 1e-9, 0.5)), n = rot::to_quaternion(euler("ZXZ", 0.3, -1e-9, 0.5));
    const auto ep = rot::to_euler(p, rot::parse_euler_sequence("ZXZ")), en = rot::to_euler(n, rot::parse_euler_sequence("ZXZ"));
    w.push_back(fmt::format("two rotations {:.2g} rad apart near the lock: quaternions {} and {}; their ZXZ angles ({:.4f}, {:.2g}, {:.4f}) and ({:.4f}, {:.2g}, {:.4f})",
                            rot::angular_distance(p, n), fq(p), fq(n), ep.a, ep.b, ep.c, en.a, en.b, en.c));
  } else if (id == "C5") {
    const M half = rot::lerp_matrix(M::identity(), rot::to_matrix(about(kX, kPi)), 0.5);
    w.push_back(fmt::format("lerp_matrix(I, Rx(pi), 1/2) = {}: det {:.3g}, orthogonality defect {:.3g}", fm(half), rot::determinant(half),
                            rot::orthogonality_defect(half)));
    const M quarter = rot::lerp_matrix(M::identity(), rot::to_matrix(about(kZ, kPi / 2)), 0.5);
    w.push_back(fmt::format("lerp_matrix(I, Rz(pi/2), 1/2): det {:.6g}, orthogonality defect {:.6g}", rot::determinant(quarter),
                            rot::orthogonality_defect(quarter)));
  } else if (id == "C6" || id == "C7") {
    const std::complex<double> z{3, 4}, w2{1, -2}, i{0, 1};
    w.push_back(fmt::format("z = {}: Re {}, Im {}, conj {}; i^2 = {}", fc(z), z.real(), z.imag(), fc(std::conj(z)), fc(i * i)));
    w.push_back(fmt::format("z w = ({}) ({}) = {}; (xu - yv) + i(xv + yu) = {}", fc(z), fc(w2), fc(z * w2),
                            fc({z.real() * w2.real() - z.imag() * w2.imag(), z.real() * w2.imag() + z.imag() * w2.real()})));
  } else if (id == "C8") {
    const std::complex<double> z{-1, 1};
    w.push_back(fmt::format("z = {}: r = {:.17g}, theta = {:.17g} (3 pi/4 = {:.17g}); r e^(i theta) = {}", fc(z), std::abs(z), std::arg(z), 3 * kPi / 4,
                            fc(std::polar(std::abs(z), std::arg(z)))));
  } else if (id == "C9") {
    const std::complex<double> z{2, 1};
    const auto r = rot::rotate2d(rot::rotation2d(kPi / 2), z);
    w.push_back(fmt::format("e^(i pi/2) (2 + 1i) = {} (expected -1 + 2i), |z| = {:.17g} -> {:.17g}", fc(r), std::abs(z), std::abs(r)));
  } else if (id == "C10" || id == "C11") {
    const Q i{0, 1, 0, 0}, j{0, 0, 1, 0}, k{0, 0, 0, 1};
    if (id == "C10") {
      w.push_back(fmt::format("i^2 = {}, j^2 = {}, k^2 = {}, ijk = {}", fq(i * i), fq(j * j), fq(k * k), fq(i * j * k)));
    } else {
      w.push_back(fmt::format("ij = {} = k, ji = {} = -k; jk = {}, kj = {}; ki = {}, ik = {}", fq(i * j), fq(j * i), fq(j * k), fq(k * j), fq(k * i), fq(i * k)));
      const Q p{1, 2, 3, 4}, q{5, 6, 7, 8}, s{3, 4, 6, 8};
      w.push_back(fmt::format("p = {}, q = {}: pq - qp = {}, 2 V x V' = {}; with a parallel vector part s = {}: ps - sp = {}", fq(p), fq(q), fq(p * q - q * p),
                              fv(2.0 * rot::cross(p.vec(), q.vec())), fq(s), fq(p * s - s * p)));
    }
  } else if (id == "C12") {
    const Q p{1, 2, 3, 4}, q{5, 6, 7, 8};
    const V a = p.vec(), b = q.vec();
    const V vec = p.w * b + q.w * a + rot::cross(a, b);
    w.push_back(fmt::format("Q = {}, Q' = {}: Hamilton product {}; aa' - V.V' + aV' + a'V + V x V' = ({}, {}, {}, {})", fq(p), fq(q), fq(p * q),
                            p.w * q.w - rot::dot(a, b), vec.x, vec.y, vec.z));
  } else if (id == "C13" || id == "C14") {
    const Q p{1, 2, 3, 4}, q{5, 6, 7, 8};
    if (id == "C13") {
      const Q vq{0, 2, 3, 4};
      w.push_back(fmt::format("Q = {}: Q* = {}, QQ* = {}, a^2 + |V|^2 = {}", fq(p), fq(rot::conjugate(p)), fq(p * rot::conjugate(p)), 1 + 4 + 9 + 16));
      w.push_back(fmt::format("but the quaternion square of V = {} is {} = -|V|^2: V^2 in the formula means V.V", fq(vq), fq(vq * vq)));
      w.push_back(fmt::format("Q/|Q| = {}, norm {:.17g}", fq(rot::normalize(p)), rot::norm(rot::normalize(p))));
    } else {
      w.push_back(fmt::format("Q = {}: Q^-1 = {} (Q*/30), Q Q^-1 = {}", fq(p), fq(rot::inverse(p)), fq(p * rot::inverse(p))));
      w.push_back(fmt::format("(QQ')^-1 = {}, Q'^-1 Q^-1 = {}", fq(rot::inverse(Q(p * q))), fq(rot::inverse(q) * rot::inverse(p))));
    }
  } else if (id == "C15") {
    const Q p{1, 2, 3, 4};
    const double n = rot::norm(p), vn = rot::norm(p.vec()), phi = std::atan2(vn, p.w);
    const V N = (1.0 / vn) * p.vec();
    w.push_back(fmt::format("Q = {}: |Q| = {:.17g}, Phi = {:.17g}, N = {}; |Q| (cos Phi + sin Phi N) = {}", fq(p), n, phi, fv(N),
                            fq(Q{n * std::cos(phi), n * std::sin(phi) * N.x, n * std::sin(phi) * N.y, n * std::sin(phi) * N.z})));
  } else if (id == "C16") {
    const Q q = about(kZ, kPi / 2);
    w.push_back(fmt::format("Phi = pi/4, N = z: q = {}; q (0, x) q* = {} (x turned by 2 Phi = 90 deg to y); -q gives {}", fq(q), fv(lecture::rotate_sandwich(q, kX)),
                            fv(lecture::rotate_sandwich(Q{-q.w, -q.x, -q.y, -q.z}, kX))));
  } else if (id == "C17") {
    const Q q1 = about(kX, kPi / 2), q2 = about(kZ, kPi / 2);
    const V v = kY;
    w.push_back(fmt::format("Q1 = 90 deg about x, Q2 = 90 deg about z, v = y: Q2 (Q1 v) = {}; (Q2 Q1) v = {}; (Q1 Q2) v = {}", fv(rot::rotate(q2, rot::rotate(q1, v))),
                            fv(rot::rotate(Q(q2 * q1), v)), fv(rot::rotate(Q(q1 * q2), v))));
    w.push_back(fmt::format("R2 R1 v = {}", fv(rot::compose(rot::to_matrix(q2), rot::to_matrix(q1)) * v)));
  } else if (id == "C18") {
    const Q q = Q::identity(), r = about(kZ, kPi / 2);
    w.push_back(fmt::format("q = 1, r = 90 deg about z: slerp_power(q, r, 1/2) = {} (45 deg), slerp = {}", fq(lecture::slerp_power(q, r, 0.5)), fq(rot::slerp(q, r, 0.5))));
    const Q rn{-r.w, -r.x, -r.y, -r.z};
    const Q literal = rot::pow(Q(rn * rot::inverse(q)), 0.5) * q;
    w.push_back(fmt::format("with r -> -r (the same rotation, q.r < 0) the literal (r q^-1)^t q at t = 1/2 is {}: a {:.1f} deg rotation, the long arc (shortest: 45 deg)",
                            fq(literal), rot::rotation_angle(literal) * 180 / kPi));
  } else if (id == "C19") {
    // The acos form's trouble: q.r = cos(theta/2 of the rotation) rounds to 1 for rotations
    // closer than ~2e-8 rad in double, so theta = acos(1) = 0 and the form returns q.
    const Q r = about(kX, 1e-8);
    const double truth = rot::angular_distance(Q::identity(), rot::slerp(Q::identity(), r, 0.5));
    const double err = rot::angular_distance(lecture::slerp_sine(Q::identity(), r, 0.5), rot::slerp(Q::identity(), r, 0.5));
    w.push_back(fmt::format("q = 1, r = 1e-8 rad about x: q.r = {:.17g}, so acos gives theta = {:.3g}; the sine form at t = 1/2 is {:.3g} rad off (rot::slerp's midpoint is {:.3g} rad from q: {:.0f}% error)",
                            rot::dot(Q::identity(), r), std::acos(rot::dot(Q::identity(), r)), err, truth, 100 * err / truth));
    const Q r2 = about(V{1, 2, 3}, 2.0);
    w.push_back(fmt::format("endpoints 2 rad apart: sine form vs power form at t = 0.3: {:.2g} rad", rot::angular_distance(lecture::slerp_sine(Q::identity(), r2, 0.3),
                                                                                                              lecture::slerp_power(Q::identity(), r2, 0.3))));
  } else if (id == "C21") {
    const Q q = kQ0;
    const Q s = rot::slerp(q, q, 0.3), s2 = lecture::slerp_sine(q, q, 0.3), s3 = rot::slerp(q, Q{-q.w, -q.x, -q.y, -q.z}, 0.3);
    w.push_back(fmt::format("q = {}: slerp(q, q, 0.3) = {} (bitwise equal: {}); slerp_sine(q, q, 0.3) equal: {}; slerp(q, -q, 0.3) equal: {}", fq(q), fq(s), s == q,
                            s2 == q, s3 == q));
  } else if (id == "C22") {
    const auto e0 = euler("ZYX", 170 * kPi / 180, 0, 0), e1 = euler("ZYX", -170 * kPi / 180, 0, 0);
    const Q mid = rot::to_quaternion(rot::lerp_euler(e0, e1, 0.5));
    const Q geo = rot::slerp(rot::to_quaternion(e0), rot::to_quaternion(e1), 0.5);
    w.push_back(fmt::format("a joint turning from yaw 170 deg to -170 deg (20 deg apart): the Euler blend at 1/2 is yaw {:.1f} deg, {:.1f} deg from SLERP's",
                            rot::to_euler(mid, e0.seq).a * 180 / kPi, rot::angular_distance(mid, geo) * 180 / kPi));
  } else if (id == "C23") {
    w.push_back(fmt::format("sizeof in double: Mat3 {} B = {} numbers, Quaternion {} B = {}, AxisAngle {} B = {}, RotationVector {} B = {}, EulerAngles {} B (3 angles + sequence)",
                            sizeof(M), sizeof(M) / sizeof(double), sizeof(Q), sizeof(Q) / sizeof(double), sizeof(rot::AxisAngle<double>),
                            sizeof(rot::AxisAngle<double>) / sizeof(double), sizeof(rot::RotationVector<double>),
                            sizeof(rot::RotationVector<double>) / sizeof(double), sizeof(rot::EulerAngles<double>)));
    w.push_back("using a rotation vector (to_quaternion, Counted<double>): " + counts_text(measure_costs().rotvec_to_q));
  } else if (id == "C24" || id == "C27") {
    const Costs c = measure_costs();
    w.push_back("compose, measured on Counted<double>: matrix " + counts_text(c.compose_m) + " (lecture 27 + 18), quaternion " + counts_text(c.compose_q) +
                " (lecture 16 + 12)");
    if (id == "C27")
      w.push_back("rotate a vector: matrix " + counts_text(c.rotate_m) + ", quaternion (fast form) " + counts_text(c.rotate_fast) + "; the speed: make bench (studies/bench/README.md)");
  } else if (id == "C25") {
    const Costs c = measure_costs();
    w.push_back("rotate, measured on Counted<double>: matrix " + counts_text(c.rotate_m) + " (lecture 9 + 6)");
    w.push_back("quaternion: q (0, v) q* as written " + counts_text(c.rotate_sandwich) + ", the fast form " + counts_text(c.rotate_fast) + " (lecture 21 + 18)");
    w.push_back("axis-angle (Rodrigues, axis renormalized per call) " + counts_text(c.rotate_aa) + " (lecture 23 + 16 + 2 sin/cos); rotcheck opcount explains each");
  } else if (id == "C29") {
    const Q a = about(kZ, 179.9 * kPi / 180), b = about(kZ, 180.1 * kPi / 180);
    const Q sa = rot::slerp(Q::identity(), a, 0.5), sb = rot::slerp(Q::identity(), b, 0.5);
    w.push_back(fmt::format("from the identity to 179.9 deg and to 180.1 deg about z (0.2 deg apart): SLERP midpoints {} and {}, {:.1f} deg apart", fq(sa), fq(sb),
                            rot::angular_distance(sa, sb) * 180 / kPi));
  }
  return w;
}

// ---- one claim's entry ----------------------------------------------------------------
std::map<std::string, LawOutcome> outcomes(const ledger::Claim& c, const Runner& r) {
  std::map<std::string, LawOutcome> m;
  for (const auto& t : c.laws) m[t] = summarize(r, t, "law");
  for (const auto& t : c.counterexamples) m[t] = summarize(r, t, "counterexample");
  for (const auto& t : c.known_answers) m[t] = summarize(r, t, "known-answer");
  return m;
}

std::string prop_name(const LawOutcome& l) { return l.kind == "counterexample" ? l.name + " (expected falsified)" : l.name; }

void print_list() {
  for (const auto& c : ledger::claims()) {
    std::printf("%-4s %s\n", c.id.c_str(), c.text.c_str());
    std::string props;
    for (const auto& t : c.laws) props += " " + t + ";";
    for (const auto& t : c.counterexamples) props += " " + t + " (expected falsified);";
    for (const auto& t : c.known_answers) props += " " + t + ";";
    if (!props.empty()) std::printf("     properties:%s\n", props.c_str());
    for (const auto& f : c.inputs) std::printf("     study output: %s (%s)\n", f.c_str(), c.command.c_str());
    if (props.empty() && c.inputs.empty()) std::printf("     measured by rotcheck prove %s itself (%s)\n", c.id.c_str(), c.command.c_str());
    std::printf("     rule: %s\n", c.rule.c_str());
  }
}

void print_entry(const ledger::Entry& e, const std::vector<std::string>& instances, bool verbose) {
  const auto& c = *e.claim;
  std::printf("%s  %s\n", c.id.c_str(), c.text.c_str());
  std::printf("  verdict: %s%s\n", ledger::to_string(e.verdict).c_str(), e.laws_as_expected ? "" : "  (a law did not give its expected result)");
  std::printf("  rule: %s\n", c.rule.c_str());
  if (!e.text.empty()) std::printf("  %s\n", e.text.c_str());
  for (const auto& l : e.laws) {
    std::printf("  property %s: %d cases, %s\n", prop_name(l).c_str(), l.cases, l.detail.c_str());
    if (verbose && !l.counterexample.empty()) {
      std::printf("    shrunk counterexample %s", l.counterexample.c_str());
      if (l.counterexample.back() != '\n') std::printf("\n");
    }
    if (verbose && !l.failure.empty()) std::printf("    --- output of the failure ---\n%s", l.failure.c_str());
  }
  if (verbose)
    for (const auto& n : e.numbers) std::printf("  number: %s = %.17g (%s, %s)\n", n.name.c_str(), n.value, n.source.c_str(), n.row.c_str());
  if (!instances.empty()) {
    std::printf("  worked instances (double, rot and lecture::):\n");
    for (const auto& w : instances) std::printf("    - %s\n", w.c_str());
  }
  if (!c.command.empty()) std::printf("  evidence from: %s\n", c.command.c_str());
}

}  // namespace

void add_prove_command(CLI::App& app, Context& ctx) {
  struct Options {
    std::string claim;
    bool list = false, all = false, json = false;
    int cases = 0;
    long long seed = 20261214;  // fixed, so that the output is reproducible
    std::string evidence = ROT_DEFAULT_EVIDENCE_DIR;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("prove", "Run the properties behind a lecture claim (C1-C29) and print the verdict with worked instances");
  cmd->add_option("claim", opt->claim, "the claim, e.g. C11");
  cmd->add_flag("--list", opt->list, "list C1-C29 with the properties or studies behind each");
  cmd->add_flag("--all", opt->all, "prove every claim");
  cmd->add_flag("--json", opt->json, "print the claims.json list instead of text: per claim the verdict, the rule, every number used with its source file and row");
  cmd->add_option("--evidence", opt->evidence, "the folder of study outputs the rules read (drift_fits.csv, accuracy.csv, bench.json, ...)")
      ->capture_default_str();
  cmd->add_option("--cases", opt->cases, "RapidCheck cases per property and scalar type (RC_PARAMS max_success; 10000 or more is the thorough profile, MPFR-256 included)")
      ->default_str("100 (RapidCheck's)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", opt->seed, "RapidCheck seed (fixed, so that the output is reproducible)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt, &ctx] {
    const int modes = (opt->list ? 1 : 0) + (opt->all ? 1 : 0) + (opt->claim.empty() ? 0 : 1);
    if (modes != 1) throw usage_error("prove: give exactly one of CLAIM (e.g. C11), --list or --all");
    if (opt->list) {
      print_list();
      return;
    }
    std::vector<const ledger::Claim*> todo;
    if (opt->all) {
      for (const auto& c : ledger::claims()) todo.push_back(&c);
    } else {
      const ledger::Claim* c = ledger::find_claim(opt->claim);
      if (!c) throw usage_error("prove: unknown claim '" + opt->claim + "': the lecture's claims are C1 to C29 (rotcheck prove --list)");
      todo.push_back(c);
    }
    Runner r;
    const char* env = std::getenv("ROT_PROPERTIES_DIR");
    r.dir = env && *env ? fs::path(env) : fs::path(ROT_PROPERTIES_DIR);
    if (opt->cases > 0) r.cases = opt->cases;
    r.seed = static_cast<unsigned long long>(opt->seed);
    std::vector<std::string> tests;
    std::set<std::string> seen;
    for (const ledger::Claim* c : todo)
      for (const auto& t : ledger::all_tests(*c))
        if (seen.insert(t).second) tests.push_back(t);
    if (!tests.empty()) {
      r.discover();
      r.run(tests);
    }
    // The study outputs: a missing folder is not an error (every claim that reads one is then
    // "not measured"), but it is said once on stderr.
    const rot::reports::Dataset data = rot::reports::load_dataset(opt->evidence);
    if (!fs::is_directory(opt->evidence))
      std::fprintf(stderr, "prove: the evidence folder %s does not exist: the claims that read study outputs are not measured (make report writes them)\n",
                   opt->evidence.c_str());
    nlohmann::json out = nlohmann::json::array();
    bool all_expected = true;
    for (const ledger::Claim* c : todo) {
      const ledger::Entry e = ledger::decide(*c, data, outcomes(*c, r));
      all_expected = all_expected && e.laws_as_expected;
      std::vector<std::string> instances;
      try {
        instances = worked(c->id);
      } catch (const std::exception& ex) {
        instances.push_back(std::string("worked instance failed: ") + ex.what());
        all_expected = false;
      }
      if (opt->json) {
        auto j = ledger::to_json(e, opt->evidence);
        j["worked_instances"] = instances;
        out.push_back(std::move(j));
      } else {
        print_entry(e, instances, !opt->all || !e.laws_as_expected);
        if (opt->all) std::printf("\n");
      }
    }
    if (opt->json) std::printf("%s\n", out.dump(1).c_str());
    else if (opt->all) {
      std::printf("%zu claims; %s\n", todo.size(), all_expected ? "every law gave its expected result" : "SOME LAWS DID NOT GIVE THEIR EXPECTED RESULT (see above)");
    }
    ctx.exit_code = all_expected ? 0 : 1;
  });
}

}  // namespace rotcheck::cli

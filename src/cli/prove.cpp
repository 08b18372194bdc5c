// rotcheck prove CLAIM | --list | --all [--json] [--cases N] [--seed S]
//
// The proof by example of each lecture claim C1–C29 (/work/shared/lecture-claims.md):
// - runs the property tests behind the claim — the built property executables
//   (build/<preset>/properties/rot_properties_*), as subprocesses with --gtest_filter, so that
//   rotcheck itself never compiles RapidCheck or the multiprecision laws — and reads their
//   output: pass/fail, the number of cases ("OK, passed N tests"), and for a counter-example
//   claim the shrunk counterexample;
// - prints two or three worked instances computed here with rot in double;
// - for claims that no property can check (cost, speed, stability, animation), cites the study
//   or command that measures them; the numbers of a study are quoted from its README (prove
//   never reruns a study).
// Exit status 0 when every verdict is the one the suite expects (laws pass, counter-examples are
// found), 1 otherwise.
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

#include "commands.hpp"
#include "counts_text.hpp"
#include "subprocess.hpp"

#ifndef ROT_PROPERTIES_DIR
#define ROT_PROPERTIES_DIR ""
#endif

namespace rotcheck::cli {
namespace {

namespace fs = std::filesystem;
using Q = rot::Quaternion<double>;
using V = rot::Vec3<double>;
using M = rot::Mat3<double>;
constexpr double kPi = std::numbers::pi;

// ---- the claim table --------------------------------------------------------------------
struct StudyRef {
  std::string name;    // e.g. "studies/drift/README.md"
  std::string detail;  // the figure quoted from it
};

struct Claim {
  std::string id, text;
  std::string verdict;        // the verdict the suite expects
  std::string qualification;  // why, and the limits
  std::vector<std::string> laws;             // "Suite.property": must pass for every scalar type
  std::vector<std::string> counterexamples;  // "Suite.property": expected falsified (the test passes when falsified)
  std::vector<std::string> known_answers;    // "Suite.test": fixed cases (Regressions)
  std::vector<StudyRef> studies;
  std::string command;  // what reproduces the evidence beyond `rotcheck prove`
};

const std::vector<Claim>& claims() {
  static const std::vector<Claim> table = {
      {"C1", "A rotation is three successive rotations: precession about Oz, nutation about the line of nodes Ou, spin about Oz' (intrinsic z-x-z).",
       "holds", "R(psi, theta, phi) = Rz(psi) Rx(theta) Rz(phi) for intrinsic ZXZ (conventions.hpp); the angles are unique only away from theta = 0, pi (C3).",
       {"EulerAngles.eulerAnglesComposeTheThreeRotations", "EulerAngles.eulerMatrixEulerReturnsTheAngles",
        "EulerAngles.eulerAnglesAreInRangeAndReproduceTheRotation"}, {}, {}, {}, ""},
      {"C2", "Interpolating the three Euler angles linearly gives a path that is not quite the geodesic.",
       "holds-with-qualification",
       "True, but 'not quite' understates it: between the lecture study's two ZXZ orientations the rotated axis leaves the SLERP arc by up to 1.98 rad, and on motion capture the Euler blend is up to 180 deg off at the root; it is the geodesic only in special cases (one angle changing).",
       {}, {"CounterExamples.linearEulerInterpolationIsTheGeodesic"}, {},
       {{"studies/lecture/README.md", "c2-path: the two rotated axes separate by up to 1.98 rad mid-way (same ends)"}},
       "rotcheck study lecture --out DIR"},
      {"C3", "Gimbal lock: when the nutation brings one rotation axis onto another, one degree of freedom is lost.",
       "holds", "At the singular middle angle R(a, theta*, c) depends only on a +- c; the Jacobian has rank 2 there and its smallest singular value vanishes like d/sqrt(2) (d the distance to lock).",
       {"GimbalLock.atGimbalLockOnlyTheCombinationMatters", "GimbalLock.eulerJacobianLosesRankOnlyAtLock",
        "GimbalLock.matrixToEulerAtLockIsFlaggedAndReproducesTheRotation"},
       {}, {"Regressions.taitBryanAtLockReproducesTheRotation"},
       {{"studies/lecture/README.md", "gimbal.csv: sigma_min/d = 0.7071068 at d = 1e-12 for ZXZ and ZYX (closed form 1/sqrt 2); sigma_min = 0 exactly at b = 0 (ZXZ)"}},
       "rotcheck study lecture --out DIR"},
      {"C4", "A 3x3 rotation matrix has no gimbal lock.",
       "holds", "The matrix is not a 3-parameter chart: 9 numbers with 6 constraints, every rotation (those where Euler angles lock included) has one matrix and converts back; the price is the redundancy (C5, C26: drift off the group).",
       {"Conversions.matrixToQuaternionToMatrixIsIdentity", "Conversions.quaternionToMatrixToQuaternionIsIdentity",
        "Rotation.matrixIsOrthonormalWithDeterminantOne", "EulerAngles.eulerAnglesAreInRangeAndReproduceTheRotation"},
       {}, {"Regressions.matrixToQuaternionAtTraceMinusOne"}, {}, ""},
      {"C5", "Interpolating the 9 entries of two rotation matrices does not give orthonormal matrices, and in some cases also loses a degree of freedom.",
       "holds", "The half-way blend of the identity and a half turn is singular (det 0); the quarter-turn blend has det 1/2.",
       {}, {"CounterExamples.elementwiseMatrixBlendStaysOrthonormal"}, {"Regressions.counterexampleC5HalfTurnBlendIsSingular"},
       {{"studies/lecture/README.md", "c5-matrix-lerp: the half-turn blend has det = 0 at t = 1/2 and an orthonormality defect of sqrt 2; the quarter-turn blend det >= 1/2"}},
       "rotcheck study lecture --out DIR"},
      {"C6", "z = x + iy with i^2 = -1; real part, imaginary part, conjugate x - iy.", "holds", "",
       {"ComplexNumbers.productMatchesTheFormula"}, {}, {}, {}, ""},
      {"C7", "Equality, sum, difference, scalar product and product zw = (xu - yv) + i(xv + yu).", "holds", "",
       {"ComplexNumbers.productMatchesTheFormula"}, {}, {}, {}, ""},
      {"C8", "Every z has a polar form r(cos theta + i sin theta) = r e^{i theta}, r >= 0.", "holds",
       "theta is defined modulo 2 pi, and arbitrary for z = 0.",
       {"ComplexNumbers.polarFormReconstructsZ"}, {}, {}, {}, ""},
      {"C9", "Multiplying z by e^{i theta} rotates P(z) by theta about the origin.", "holds", "",
       {"ComplexNumbers.multiplicationByUnitComplexRotates", "ComplexNumbers.rotationAnglesAdd"}, {},
       {"Regressions.rotation2dOfMinusTwoPiIsWithinTheTrigBudget"}, {}, ""},
      {"C10", "A quaternion is a + bi + cj + dk with i^2 = j^2 = k^2 = ijk = -1.", "holds", "",
       {"QuaternionAlgebra.hamiltonTableHolds"}, {}, {}, {}, ""},
      {"C11", "ij = k, jk = i, ki = j, ji = -k, kj = -i, ik = -j; the product is not commutative.",
       "holds", "pq - qp = 2 V x V': quaternions commute exactly when their vector parts are parallel (rotations about one axis).",
       {"QuaternionAlgebra.hamiltonTableHolds", "QuaternionAlgebra.commutatorIsTwiceTheCrossProduct"},
       {"CounterExamples.multiplicationCommutes"}, {"Regressions.counterexampleC11ijIsNotji"}, {}, ""},
      {"C12", "Product formula: QQ' = aa' - V.V' + aV' + a'V + V x V'.", "holds", "",
       {"QuaternionAlgebra.productMatchesLectureFormula", "QuaternionAlgebra.productIsAssociative",
        "QuaternionAlgebra.productDistributesOverSum", "QuaternionAlgebra.accurateCrossIsAccurateForNearlyParallelVectors"},
       {}, {}, {}, ""},
      {"C13", "Conjugate Q* = a - V; |Q|^2 = QQ* = a^2 + V^2; quaternions of norm 1 are unit.",
       "holds-with-qualification",
       "V^2 must be read as V.V = |V|^2: the quaternion square of the pure quaternion V is -|V|^2 (see the worked instance).",
       {"QuaternionAlgebra.normIsMultiplicative", "QuaternionAlgebra.normNeitherOverflowsNorUnderflows",
        "QuaternionAlgebra.conjugateLawsHold", "QuaternionAlgebra.normalizeGivesTheUnitQuaternion"},
       {}, {}, {}, ""},
      {"C14", "Inverse Q^-1 = Q*/|Q|^2, Q** = Q, (Q + Q')* = Q* + Q'*, (QQ')* = Q'*Q*, (QQ')^-1 = Q'^-1 Q^-1.",
       "holds", "For Q != 0 (zero has no inverse; rot::inverse throws).",
       {"QuaternionAlgebra.conjugateLawsHold", "QuaternionAlgebra.inverseLawsHold"}, {}, {}, {}, ""},
      {"C15", "A quaternion of norm q can be written q(cos Phi + sin Phi N) with N a unit vector.", "holds",
       "N is arbitrary when the vector part is 0 (Phi = 0 or pi).",
       {"Rotation.quaternionOfHalfAngleRotatesByTheAngle", "Conversions.axisAngleRoundTripReturnsTheRotation"},
       {}, {"Regressions.axisAngleNearZeroAndPiKeepsItsDigits"}, {}, ""},
      {"C16", "For a unit quaternion, (cos Phi + sin Phi N)(0 + U)(cos Phi + sin Phi N)* rotates U by 2 Phi about N.",
       "holds-with-qualification",
       "(cos Phi, N sin Phi) represents the rotation, but so does its negative: unit quaternions cover each rotation twice (q and -q rotate every vector identically).",
       {"Rotation.rotationFormsAgreeAndPreserveNorm", "Rotation.negatedQuaternionIsTheSameRotation",
        "Rotation.quaternionOfHalfAngleRotatesByTheAngle", "Rotation.matrixIsOrthonormalWithDeterminantOne",
        "Conversions.rodriguesMatchesTheRotation"},
       {}, {}, {}, ""},
      {"C17", "Applying R1 (quaternion Q1) then R2 (Q2) gives the rotation Q2 Q1.", "holds",
       "With the Hamilton product and active rotations (conventions.hpp); under the JPL convention the order is reversed.",
       {"Rotation.compositionAppliesTheRightFactorFirst"}, {}, {}, {}, ""},
      {"C18", "s(t) = (r q^-1)^t q interpolates from s(0) = q to s(1) = r, with q^t = [cos t theta, u sin t theta].",
       "holds-with-qualification",
       "Written literally it takes the long arc when q.r < 0 (r must be replaced by -r for the shortest path, as rot::slerp_power does); and the power form is less accurate (6.0u in double) than rot::slerp (3.3u).",
       {"Slerp.slerpMatchesTheGeodesic", "Slerp.slerpHasExactEndpoints", "Slerp.powerAndSineFormsAgree"},
       {}, {"Regressions.expOfLogIsTheQuaternion", "Regressions.logNearMinusOneIsFiniteAndAccurate"},
       {{"studies/accuracy/README.md", "slerp power form max 5.96u in double (uniform), library slerp 3.29u"}},
       "rotcheck study accuracy --only slerp --out DIR"},
      {"C19", "Equivalently s(t) = (sin((1-t) theta) q + sin(t theta) r) / sin theta, cos theta = q.r.",
       "holds-with-qualification",
       "Equal in exact arithmetic, but theta = acos(q.r) has an absolute floor of ~sqrt(2u): when q.r rounds to 1 (rotations closer than ~2e-8 rad in double) the form returns q, a 100% error of the interpolated angle (worked instance); up to 3.0e8 u in double in the accuracy study; and 0/0 at theta = 0 (C21).",
       {"Slerp.powerAndSineFormsAgree"}, {}, {"Regressions.slerpOfNearlyEqualQuaternionsIsAccurate"},
       {{"studies/accuracy/README.md", "slerp sine-acos: 3.01e+08 u in double (near-identical), against 3.29u for the library's slerp"}},
       "rotcheck study accuracy --only slerp --out DIR"},
      {"C20", "As t goes from 0 to 1, s(t) turns about a fixed axis at constant speed.", "holds", "",
       {"Slerp.slerpTurnsAboutAFixedAxisAtConstantSpeed", "Rotation.angularDistanceIsAccurateRelativeToTheAngle"}, {}, {},
       {{"studies/lecture/README.md", "c20-speed: SLERP 2.7580 rad per unit t, constant to 6e-14 relative; Euler lerp 2.74 to 7.73 (max/min 2.82); NLERP max/min 1.68"}},
       "rotcheck study lecture --out DIR"},
      {"C21", "If q0 = q1 then theta = 0 and s(t) = q0 for every t (the formula divides by sin theta = 0).",
       "holds-with-qualification",
       "The limit is q0 and rot's slerp, slerp_sine and slerp_power return q0 exactly (also for q1 = -q0); but nearly equal endpoints need care too: the acos sine form returns q0 whenever q0.q1 rounds to 1 (rotations closer than ~2e-8 rad in double), a 100% error of the interpolated angle (C19).",
       {"Slerp.slerpHasExactEndpoints", "Slerp.slerpMatchesTheGeodesic"}, {},
       {"Regressions.slerpOfNearlyEqualQuaternionsIsAccurate", "Regressions.slerpOfAntipodalQuaternionsStaysPut"}, {}, ""},
      {"C22", "In pose blending, interpolating Euler angles makes visible artefacts (the right arm) that quaternion interpolation avoids.",
       "holds-with-qualification",
       "On CMU motion capture the Euler blend leaves the shortest path by up to 180 deg at the root and by 25-40 deg on the right arm; but SLERP itself jumps when the two source orientations are nearly antipodal (Hips up to 21 400 deg/s).",
       {}, {}, {},
       {{"studies/blend/README.md", "weight 0.5: Hips up to 179.9-180.0 deg from SLERP, RightShoulder 26-40 deg, RightElbow 25-32 deg, RightWrist 20-33 deg; SLERP flips when the roots are ~180 deg apart"}},
       "rotcheck study blend --out DIR"},
      {"C23", "Memory: rotation matrix 9 numbers, quaternion 4, axis-angle 4, or 3 as axis x angle at the cost of renormalising before use.",
       "holds",
       "Sizes measured with sizeof (rot's types hold exactly those numbers). The 3-number rotation vector keeps full relative accuracy from 1e-300 to pi; its cost of use is the norm |v| (a sqrt), the divisions of the renormalisation and sin/cos, per conversion (counted).",
       {"Conversions.rotationVectorRoundTripReturnsTheRotation"}, {}, {}, {}, "rotcheck opcount"},
      {"C24", "Composition cost: matrices 27 mul + 18 add (45); quaternions 16 mul + 12 add (28).", "holds", "",
       {}, {}, {}, {}, "rotcheck opcount"},
      {"C25", "Rotating a vector: matrix 9 mul + 6 add (15); quaternion 21 mul + 18 add (39); axis-angle 23 mul + 16 add + 2 sin/cos (41).",
       "holds-with-qualification", "",  // the qualification is measured (worked instances)
       {}, {}, {}, {}, "rotcheck opcount"},
      {"C26", "Operations on quaternions are numerically more stable than on matrices.", "does-not-hold",
       "Drift study, N = 1e6 compositions of small random rotations, angle error (RMS of 3 seeds): unnormalized, matrices drift about 3x LESS than quaternions (double 3.57e-14 vs 1.14e-13 rad, float 2.03e-5 vs 6.82e-5); renormalized every step they are equal within the seed scatter (double 8.92e-14 vs 7.59e-14). What is true is narrower: the quaternion stays near the group (norm defect 1.7e-14 in double) while the unnormalized matrix's orthogonality defect grows linearly (3.5e-11), so the error of a rotated vector is 1.0e-11 (matrix) vs 1.0e-13 (quaternion).",
       {}, {}, {},
       {{"studies/drift/README.md", "last default run (commit 2d6cacb): unnormalized angle error at N = 1e6 double matrix 3.57e-14, quaternion 1.14e-13; float 2.03e-5 / 6.82e-5; exact:1 double 8.92e-14 / 7.59e-14; rotated-vector error 1.0e-11 / 1.0e-13"}},
       "rotcheck study drift --out DIR"},
      {"C27", "Quaternions are faster than matrices.", "holds-with-qualification",
       "Faster to compose, slower to apply. Measured (make bench, rot at -O2, double, median ns per operation over independent inputs): composing two rotations 4.0 ns as quaternions vs 7.5 ns as matrices (1.9x faster), as the operation counts say (28 vs 45, rotcheck opcount); rotating a vector 3.5 ns by a matrix vs 4.7 ns by a quaternion in the fast form (1.35x slower) and 7.3 ns as the sandwich q v q* (2.1x slower), again as counted (15 vs 30 vs 56). Converting between the two costs 5.8 ns (quaternion to matrix) and 15.9 ns (matrix to quaternion). So a chain of compositions applied to many vectors is cheapest composed as quaternions and converted once to a matrix. Times are this machine's; the ratios are the claim.",
       {}, {}, {},
       {{"studies/bench/README.md", "make bench of 2026-12-15 01:14 UTC (git 70089ac), -O2, double throughput: quat_mul 4.0 ns, mat_mul 7.5, mat_vec 3.5, quat_rotate_fast 4.7, quat_rotate_sandwich 7.3, quat_to_mat 5.8, mat_to_quat 15.9; the report's Cost section shows the numbers of its own bench.json"}},
       "make bench"},
      {"C28", "Quaternions avoid gimbal lock.", "holds-with-qualification",
       "The unit-quaternion parametrization has no singular point (every rotation, those at Euler lock included, converts to a quaternion and back exactly); the price is the double cover q = -q, and any 3-angle readout taken from a quaternion (to_euler) still locks.",
       {"GimbalLock.eulerJacobianLosesRankOnlyAtLock", "GimbalLock.matrixToEulerAtLockIsFlaggedAndReproducesTheRotation",
        "Conversions.quaternionToMatrixToQuaternionIsIdentity"},
       {}, {}, {}, ""},
      {"C29", "Quaternions are useful for interpolating between two rotations.", "holds-with-qualification",
       "SLERP follows the geodesic at constant speed (C20), where Euler and matrix blends do not (C2, C5); but the shortest path is ambiguous for nearly antipodal endpoints, where the blend jumps (worked instance; blend study: Hips up to 21 400 deg/s).",
       {"Slerp.slerpTurnsAboutAFixedAxisAtConstantSpeed", "Slerp.slerpMatchesTheGeodesic", "Slerp.slerpIsSymmetric"}, {}, {},
       {{"studies/lecture/README.md", "SLERP speed constant to 6e-14 relative, Euler lerp max/min 2.82"},
        {"studies/blend/README.md", "Euler blend up to 180 deg off SLERP at the root; SLERP flips for near-antipodal roots"}},
       "rotcheck study blend --out DIR"},
  };
  return table;
}

const Claim* find_claim(const std::string& id) {
  std::string up = id;
  for (auto& ch : up) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  for (const auto& c : claims())
    if (c.id == up) return &c;
  return nullptr;
}

std::vector<std::string> all_tests(const Claim& c) {
  std::vector<std::string> v = c.laws;
  v.insert(v.end(), c.counterexamples.begin(), c.counterexamples.end());
  v.insert(v.end(), c.known_answers.begin(), c.known_answers.end());
  return v;
}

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

// The evidence of one "Suite.property" over its scalar instances.
struct Evidence {
  std::string name;
  int cases = 0;
  bool expected = true;  // laws passed / counter-examples found
  std::string detail;
  std::string counterexample;  // the shrunk one (first falsified instance)
  std::string failure;         // output of an unexpected failure
};

Evidence summarize(const Runner& r, const std::string& test, const std::string& kind) {
  Evidence e;
  e.name = test;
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

using C = rot::Counted<double>;
template <class F>
rot::OpCounts count(F&& f) {
  rot::CountScope scope;
  [[maybe_unused]] const auto r = f();
  return scope.counts();
}
rot::Quaternion<C> liftq(const Q& q) { return {q.w, q.x, q.y, q.z}; }
rot::Vec3<C> liftv(const V& v) { return {v.x, v.y, v.z}; }
rot::Mat3<C> liftm(const M& m) {
  rot::Mat3<C> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
  return r;
}
const Q kQ0 = rot::normalize(Q{1, 2, 3, 4}), kQ1 = rot::normalize(Q{-5, 1, 7, 2});
const V kV{0.25, -1.5, 2.0};

struct Costs {
  rot::OpCounts compose_m, compose_q, rotate_m, rotate_sandwich, rotate_fast, rotate_aa, rotvec_to_q;
};
Costs measure_costs() {
  Costs c;
  const auto q0 = liftq(kQ0), q1 = liftq(kQ1);
  const auto m0 = liftm(rot::to_matrix(kQ0)), m1 = liftm(rot::to_matrix(kQ1));
  const auto v = liftv(kV);
  c.compose_m = count([&] { return rot::compose(m0, m1); });
  c.compose_q = count([&] { return rot::compose(q0, q1); });
  c.rotate_m = count([&] { return rot::rotate(m0, v); });
  c.rotate_sandwich = count([&] { return rot::rotate_sandwich(q0, v); });
  c.rotate_fast = count([&] { return rot::rotate_fast(q0, v); });
  const auto aa = rot::to_axis_angle(q0);
  c.rotate_aa = count([&] { return rot::rotate(aa, v); });
  const auto rv = rot::to_rotation_vector(q0);
  c.rotvec_to_q = count([&] { return rot::to_quaternion(rv); });
  return c;
}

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
    w.push_back(fmt::format("Phi = pi/4, N = z: q = {}; q (0, x) q* = {} (x turned by 2 Phi = 90 deg to y); -q gives {}", fq(q), fv(rot::rotate_sandwich(q, kX)),
                            fv(rot::rotate_sandwich(Q{-q.w, -q.x, -q.y, -q.z}, kX))));
  } else if (id == "C17") {
    const Q q1 = about(kX, kPi / 2), q2 = about(kZ, kPi / 2);
    const V v = kY;
    w.push_back(fmt::format("Q1 = 90 deg about x, Q2 = 90 deg about z, v = y: Q2 (Q1 v) = {}; (Q2 Q1) v = {}; (Q1 Q2) v = {}", fv(rot::rotate(q2, rot::rotate(q1, v))),
                            fv(rot::rotate(Q(q2 * q1), v)), fv(rot::rotate(Q(q1 * q2), v))));
    w.push_back(fmt::format("R2 R1 v = {}", fv(rot::compose(rot::to_matrix(q2), rot::to_matrix(q1)) * v)));
  } else if (id == "C18") {
    const Q q = Q::identity(), r = about(kZ, kPi / 2);
    w.push_back(fmt::format("q = 1, r = 90 deg about z: slerp_power(q, r, 1/2) = {} (45 deg), slerp = {}", fq(rot::slerp_power(q, r, 0.5)), fq(rot::slerp(q, r, 0.5))));
    const Q rn{-r.w, -r.x, -r.y, -r.z};
    const Q literal = rot::pow(Q(rn * rot::inverse(q)), 0.5) * q;
    w.push_back(fmt::format("with r -> -r (the same rotation, q.r < 0) the literal (r q^-1)^t q at t = 1/2 is {}: a {:.1f} deg rotation, the long arc (shortest: 45 deg)",
                            fq(literal), rot::rotation_angle(literal) * 180 / kPi));
  } else if (id == "C19") {
    // The acos form's trouble: q.r = cos(theta/2 of the rotation) rounds to 1 for rotations
    // closer than ~2e-8 rad in double, so theta = acos(1) = 0 and the form returns q.
    const Q r = about(kX, 1e-8);
    const double truth = rot::angular_distance(Q::identity(), rot::slerp(Q::identity(), r, 0.5));
    const double err = rot::angular_distance(rot::slerp_sine(Q::identity(), r, 0.5), rot::slerp(Q::identity(), r, 0.5));
    w.push_back(fmt::format("q = 1, r = 1e-8 rad about x: q.r = {:.17g}, so acos gives theta = {:.3g}; the sine form at t = 1/2 is {:.3g} rad off (rot::slerp's midpoint is {:.3g} rad from q: {:.0f}% error)",
                            rot::dot(Q::identity(), r), std::acos(rot::dot(Q::identity(), r)), err, truth, 100 * err / truth));
    const Q r2 = about(V{1, 2, 3}, 2.0);
    w.push_back(fmt::format("endpoints 2 rad apart: sine form vs power form at t = 0.3: {:.2g} rad", rot::angular_distance(rot::slerp_sine(Q::identity(), r2, 0.3),
                                                                                                              rot::slerp_power(Q::identity(), r2, 0.3))));
  } else if (id == "C21") {
    const Q q = kQ0;
    const Q s = rot::slerp(q, q, 0.3), s2 = rot::slerp_sine(q, q, 0.3), s3 = rot::slerp(q, Q{-q.w, -q.x, -q.y, -q.z}, 0.3);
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

// ---- one claim's verdict ----------------------------------------------------------------
struct Result {
  const Claim* claim;
  std::string verdict, qualification;
  bool expected = true;
  std::vector<Evidence> evidence;
  std::vector<std::string> instances;
};

Result prove_one(const Claim& c, const Runner& r) {
  Result res{&c, c.verdict, c.qualification, true, {}, {}};
  for (const auto& t : c.laws) res.evidence.push_back(summarize(r, t, "law"));
  for (const auto& t : c.counterexamples) res.evidence.push_back(summarize(r, t, "counterexample"));
  for (const auto& t : c.known_answers) res.evidence.push_back(summarize(r, t, "known-answer"));
  try {
    res.instances = worked(c.id);
  } catch (const std::exception& e) {
    res.instances.push_back(std::string("worked instance failed: ") + e.what());
    res.expected = false;
  }
  if (c.id == "C24" || c.id == "C25") {
    const Costs k = measure_costs();
    auto is = [](const rot::OpCounts& n, int mul, int add) { return n.mul == mul && n.add == add && n.div == 0 && n.sqrt == 0 && n.trig == 0; };
    if (c.id == "C24") {
      if (!is(k.compose_m, 27, 18) || !is(k.compose_q, 16, 12)) {
        res.verdict = "does-not-hold", res.expected = false;
        res.qualification = "measured compose: matrix " + counts_text(k.compose_m) + ", quaternion " + counts_text(k.compose_q);
      }
    } else {
      res.qualification = std::string(is(k.rotate_m, 9, 6) ? "The matrix figure is exact (9 mul + 6 add). " : "Matrix measured " + counts_text(k.rotate_m) + ". ") +
                          "The quaternion's 21 + 18 matches neither form: q (0, v) q* as written costs " + counts_text(k.rotate_sandwich) +
                          ", the fast form t = 2 u x v, v + w t + u x t " + counts_text(k.rotate_fast) +
                          " (cheaper than the lecture says, still dearer than the matrix); axis-angle (Rodrigues with the axis renormalized) " +
                          counts_text(k.rotate_aa) + " against 23 + 16 + 2 sin/cos.";
    }
  }
  for (const auto& e : res.evidence)
    if (!e.expected) res.expected = false;
  if (!res.expected && res.verdict == c.verdict) {
    res.verdict = "does-not-hold";
    std::string which;
    for (const auto& e : res.evidence)
      if (!e.expected) which += (which.empty() ? "" : ", ") + e.name;
    res.qualification = "UNEXPECTED: " + (which.empty() ? std::string("a worked instance failed") : which + " did not give the expected result") +
                        " - the library (or the law) is wrong; see rotcheck prove " + c.id + " for the output. Expected verdict: " + c.verdict;
  }
  return res;
}

std::string prop_name(const std::string& t, const Claim& c) {
  for (const auto& x : c.counterexamples)
    if (x == t) return t + " (expected falsified)";
  return t;
}

void print_list() {
  for (const auto& c : claims()) {
    std::printf("%-4s %s\n", c.id.c_str(), c.text.c_str());
    const auto tests = all_tests(c);
    if (!tests.empty()) {
      std::printf("     properties:");
      for (const auto& t : tests) std::printf(" %s;", prop_name(t, c).c_str());
      std::printf("\n");
    }
    for (const auto& s : c.studies) std::printf("     study: %s\n", s.name.c_str());
    if (tests.empty()) {
      if (c.id == "C24" || c.id == "C25") std::printf("     no property: counted by rotcheck prove %s itself and by rotcheck opcount\n", c.id.c_str());
      else if (c.id == "C27") std::printf("     no property: measured by make bench (studies/bench/README.md), counted by rotcheck opcount\n");
      else std::printf("     no property: %s\n", c.command.c_str());
    } else if (c.id == "C23") {
      std::printf("     also: sizeof of the rot types, printed by rotcheck prove C23\n");
    }
  }
}

void print_result(const Result& r, bool verbose) {
  const Claim& c = *r.claim;
  std::printf("%s  %s\n", c.id.c_str(), c.text.c_str());
  std::printf("  verdict: %s%s\n", r.verdict.c_str(), r.expected ? "" : "  (NOT the verdict the suite expects)");
  if (!r.qualification.empty()) std::printf("  %s\n", r.qualification.c_str());
  for (const auto& e : r.evidence) {
    std::printf("  property %s: %d cases, %s\n", prop_name(e.name, c).c_str(), e.cases, e.detail.c_str());
    if (verbose && !e.counterexample.empty()) {
      std::printf("    shrunk counterexample %s", e.counterexample.c_str());
      if (e.counterexample.back() != '\n') std::printf("\n");
    }
    if (verbose && !e.failure.empty()) std::printf("    --- output of the failure ---\n%s", e.failure.c_str());
  }
  for (const auto& s : c.studies) std::printf("  study %s: %s\n", s.name.c_str(), s.detail.c_str());
  if (!r.instances.empty()) {
    std::printf("  worked instances (rot, double):\n");
    for (const auto& w : r.instances) std::printf("    - %s\n", w.c_str());
  }
  if (!c.command.empty()) std::printf("  more: %s\n", c.command.c_str());
}

nlohmann::json to_json(const Result& r) {
  const Claim& c = *r.claim;
  nlohmann::json ev = nlohmann::json::array();
  for (const auto& e : r.evidence) {
    std::string detail = e.detail;
    if (!e.counterexample.empty()) {
      // The last non-empty line of RapidCheck's report: the law's own explanation.
      std::istringstream in(e.counterexample);
      std::string line, last;
      while (std::getline(in, line))
        if (!line.empty() && line.rfind("/", 0) != 0 && line.rfind("RC_", 0) != 0) last = line;
      detail += "; e.g. " + last;
    }
    ev.push_back({{"kind", "property"}, {"name", prop_name(e.name, c)}, {"cases", e.cases}, {"detail", detail}});
  }
  for (const auto& s : c.studies) ev.push_back({{"kind", "study"}, {"name", s.name}, {"detail", s.detail}});
  // Sizes and operation counts are measured by prove itself: they are the evidence of C23–C25
  // and C27. Elsewhere the worked instances only illustrate (printed by `rotcheck prove CLAIM`).
  if (c.id == "C23" || c.id == "C24" || c.id == "C25" || c.id == "C27")
    for (const auto& w : r.instances) ev.push_back({{"kind", "measurement"}, {"name", "rotcheck prove " + c.id}, {"detail", w}});
  return {{"claim", c.id},
          {"text", c.text},
          {"verdict", r.verdict},
          {"qualification", r.qualification},
          {"expected", r.expected},
          {"evidence", ev},
          {"command", "rotcheck prove " + c.id}};
}

}  // namespace

void add_prove_command(CLI::App& app, Context& ctx) {
  struct Options {
    std::string claim;
    bool list = false, all = false, json = false;
    int cases = 0;
    long long seed = -1;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("prove", "Run the properties behind a lecture claim (C1-C29) and print the verdict with worked instances");
  cmd->add_option("claim", opt->claim, "the claim, e.g. C11");
  cmd->add_flag("--list", opt->list, "list C1-C29 with the properties or studies behind each");
  cmd->add_flag("--all", opt->all, "prove every claim");
  cmd->add_flag("--json", opt->json, "print the claims.json list (API.md) instead of text");
  cmd->add_option("--cases", opt->cases, "RapidCheck cases per property and scalar type (RC_PARAMS max_success; default RapidCheck's 100; 10000 or more is the thorough profile, MPFR-256 included)")
      ->check(CLI::Range(1, 100000000));
  cmd->add_option("--seed", opt->seed, "RapidCheck seed (default 20261214, so that the output is reproducible)")->check(CLI::NonNegativeNumber);
  cmd->callback([opt, &ctx] {
    const int modes = (opt->list ? 1 : 0) + (opt->all ? 1 : 0) + (opt->claim.empty() ? 0 : 1);
    if (modes != 1) throw usage_error("prove: give exactly one of CLAIM (e.g. C11), --list or --all");
    if (opt->list) {
      print_list();
      return;
    }
    std::vector<const Claim*> todo;
    if (opt->all) {
      for (const auto& c : claims()) todo.push_back(&c);
    } else {
      const Claim* c = find_claim(opt->claim);
      if (!c) throw usage_error("prove: unknown claim '" + opt->claim + "': the lecture's claims are C1 to C29 (rotcheck prove --list)");
      todo.push_back(c);
    }
    Runner r;
    const char* env = std::getenv("ROT_PROPERTIES_DIR");
    r.dir = env && *env ? fs::path(env) : fs::path(ROT_PROPERTIES_DIR);
    if (opt->cases > 0) r.cases = opt->cases;
    r.seed = opt->seed >= 0 ? static_cast<unsigned long long>(opt->seed) : 20261214ULL;
    std::vector<std::string> tests;
    std::set<std::string> seen;
    for (const Claim* c : todo)
      for (const auto& t : all_tests(*c))
        if (seen.insert(t).second) tests.push_back(t);
    if (!tests.empty()) {
      r.discover();
      r.run(tests);
    }
    nlohmann::json out = nlohmann::json::array();
    bool all_expected = true;
    for (const Claim* c : todo) {
      const Result res = prove_one(*c, r);
      all_expected = all_expected && res.expected;
      if (opt->json) out.push_back(to_json(res));
      else {
        print_result(res, !opt->all || !res.expected);
        if (opt->all) std::printf("\n");
      }
    }
    if (opt->json) std::printf("%s\n", out.dump(1).c_str());
    else if (opt->all) {
      std::printf("%zu claims; %s\n", todo.size(), all_expected ? "every verdict is the one the suite expects" : "SOME VERDICTS ARE NOT THE EXPECTED ONES (see above)");
    }
    ctx.exit_code = all_expected ? 0 : 1;
  });
}

}  // namespace rotcheck::cli

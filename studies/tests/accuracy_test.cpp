// The accuracy study's own invariants, on its quick preset (label study, seconds):
// it runs, the library's algorithms never return NaN or throw, double errors stay within the
// goal (within 2u of the floor) for the operations that meet it, the naive algorithms are visibly worse near their
// singularity, and the same seed gives the same bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "accuracy/accuracy.hpp"
#include "accuracy/mp.hpp"
#include "accuracy/naive.hpp"
#include "accuracy/ops.hpp"

namespace acc = rot_study::accuracy;

namespace {

// One quick run shared by the tests below (it is the expensive part).
const acc::Result& quick() {
  static const acc::Result r = [] {
    acc::Config c = acc::preset_config("quick");
    return acc::run(c);
  }();
  return r;
}

double value(const acc::Result& r, const std::string& scalar, const std::string& op, const std::string& alg,
             const std::string& regime, const std::string& metric) {
  for (const auto& row : r.rows)
    if (row.scalar == scalar && row.operation == op && row.algorithm == alg && row.regime == regime &&
        row.metric == metric)
      return row.value;
  ADD_FAILURE() << "no row " << scalar << " " << op << " " << alg << " " << regime << " " << metric;
  return NAN;
}

// The largest max_u of a sweep over all distances.
double sweep_max(const acc::Result& r, const std::string& scalar, const std::string& op, const std::string& alg,
                 const std::string& singularity) {
  double m = -1;
  for (const auto& row : r.sweep)
    if (row.scalar == scalar && row.operation == op && row.algorithm == alg && row.singularity == singularity &&
        row.metric == "max_u")
      m = std::max(m, std::isnan(row.value) ? std::numeric_limits<double>::infinity() : row.value);
  EXPECT_GE(m, 0) << "no sweep " << scalar << " " << op << " " << alg << " " << singularity;
  return m;
}

}  // namespace

TEST(AccuracyStudy, quickPresetCoversEveryOperationScalarAndRegime) {
  const acc::Result& r = quick();
  EXPECT_FALSE(r.interrupted);
  // 24 non-Euler operations (ops_conversions.cpp) + normalize (ops_peers.cpp, beside
  // peers_normalize) + 4 × 12 intrinsic Euler ones + 10 peers_ comparisons (ops_peers.cpp).
  EXPECT_EQ(r.operations, 24u + 1u + 48u + 10u);
  EXPECT_EQ(r.inputs_per_operation, 600u);
  std::set<std::string> ops, scalars;
  for (const auto& row : r.rows) {
    ops.insert(row.operation);
    scalars.insert(row.scalar);
  }
  EXPECT_EQ(ops.size(), r.operations);
  EXPECT_EQ(scalars, (std::set<std::string>{"float", "double", "long-double"}));
  // Every regime of every operation got inputs.
  for (const auto& row : r.rows)
    if (row.metric == "count") {
      EXPECT_GT(row.value, 0) << row.operation << " " << row.regime;
    }
  EXPECT_FALSE(r.sweep.empty());
}

TEST(AccuracyStudy, libraryAlgorithmsNeverReturnNanOrThrow) {
  for (const auto& row : quick().rows) {
    if (row.algorithm.rfind("naive", 0) == 0) continue;
    if (row.algorithm == "eigen" || row.algorithm == "glm") continue;  // peers: accuracy_peers_test.cpp
    if (row.metric == "nan_count" || row.metric == "throw_count") {
      EXPECT_EQ(row.value, 0) << row.scalar << " " << row.operation << " " << row.algorithm << " " << row.regime
                              << " " << row.metric;
    }
  }
}

// The goal in double (within 2u of the correctly rounded floor, issue 19): asserted for every
// library operation that meets it in the default run (README.md lists them); the others are
// reported on stdout, not asserted.
TEST(AccuracyStudy, doubleErrorsMeetTheGoalWhereTheLibraryMeetsIt) {
  const acc::Result& r = quick();
  std::size_t met = 0;
  for (const auto& g : r.goals) {
    if (g.met) {
      ++met;
      continue;
    }
    std::printf("[ goal not met ] %s %s: %.3g u in %s, %llu NaN\n", g.operation.c_str(), g.algorithm.c_str(),
                g.worst_u, g.worst_regime.c_str(), static_cast<unsigned long long>(g.nan_count));
  }
  // These operations meet the goal in every regime of the last recorded double run at 10^5
  // inputs (studies/bench/last-run/accuracy.json, git 5c0a679: 64 of 72, and
  // matrix_to_quaternion and matrix_to_axis_angle since the exact pivot sum of this commit's
  // to_quaternion(Mat3)); the quick run's inputs are a prefix of those streams, so they meet
  // it here too — a regression fails. rotate_quaternion (new) and rotate_rodrigues meet it
  // since the compensated rotations (compensated.hpp), at 10^6 inputs in double too (0.84u and
  // 1.28u), and slerp since its weights and blend are compensated (slerp.hpp). Not met
  // there, printed above and not asserted: the formulas as written, outside the library
  // (src/lecture/forms.hpp): lecture::rotate_sandwich and lecture::rotate_fast (issue 19), and
  // the lecture's literal SLERP forms lecture::slerp_sine and lecture::slerp_power, kept as
  // the claims' counter-examples (C18, C19). compose_quaternion (added with compose_matrix and
  // normalize, the kernels) meets it since the compensated Hamilton product
  // (compensated.hpp, hamilton); the plain product, lecture::hamilton, was 4.0u at 10^5 inputs
  // in double against a floor of 1.58u.
  std::set<std::pair<std::string, std::string>> expected_met;
  for (const char* op : {"quaternion_to_matrix", "matrix_to_quaternion", "quaternion_to_axis_angle",
                         "axis_angle_to_quaternion", "quaternion_to_rotation_vector", "rotation_vector_to_quaternion",
                         "matrix_to_axis_angle", "axis_angle_to_matrix", "matrix_to_rotation_vector",
                         "rotation_vector_to_matrix", "quaternion_log", "quaternion_exp", "angular_distance_quaternion",
                         "angular_distance_matrix", "rotation_angle_quaternion", "rotation_angle_matrix", "rotate_matrix",
                         "rotate_quaternion", "rotate_rodrigues", "slerp", "compose_quaternion", "compose_matrix",
                         "normalize"})
    expected_met.insert({op, "rot"});
  expected_met.insert({"quaternion_to_matrix", "unit"});
  for (const char* seq : {"XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"})
    for (const char* fam : {"euler_to_matrix_", "euler_to_quaternion_", "matrix_to_euler_", "quaternion_to_euler_"})
      expected_met.insert({std::string(fam) + seq, "rot"});
  std::size_t asserted = 0;
  for (const auto& g : r.goals)
    if (expected_met.count({g.operation, g.algorithm})) {
      ++asserted;
      EXPECT_TRUE(g.met) << g.operation << " " << g.algorithm << ": " << g.worst_u << " u in " << g.worst_regime
                         << " (floor " << g.floor_u << " u)";
    }
  EXPECT_EQ(asserted, expected_met.size());
  EXPECT_GE(met, expected_met.size());
}

// The formulas as written (the lecture's sandwich, sine and power forms, the peers' plain
// rotation), which live outside the library in src/lecture/forms.hpp, are measured and listed
// with the goal, each with its reason naming its lecture:: function, but not counted in it:
// held / held_met count the others, and every library operation that shares a job with one
// of them (rotate_quaternion, slerp's rot) is held to the goal.
TEST(AccuracyStudy, formsKeptAsWrittenAreListedButNotHeldToTheGoal) {
  const acc::Result& r = quick();
  std::set<std::pair<std::string, std::string>> as_written;
  std::size_t held = 0, held_met = 0;
  for (const auto& g : r.goals) {
    if (g.as_written.empty()) {
      ++held;
      held_met += g.met ? 1 : 0;
    } else {
      as_written.insert({g.operation, g.algorithm});
      EXPECT_EQ(g.as_written.rfind("lecture::", 0), 0u) << g.operation << " " << g.algorithm << ": " << g.as_written;
    }
  }
  const std::set<std::pair<std::string, std::string>> expected{
      {"rotate_sandwich", "rot"}, {"rotate_fast", "rot"}, {"slerp", "sine-acos"}, {"slerp", "power"}};
  EXPECT_EQ(as_written, expected);
  EXPECT_EQ(r.held, held);
  EXPECT_EQ(r.held_met, held_met);
  EXPECT_EQ(r.held + as_written.size(), r.goals.size());
  for (const auto& g : r.goals) {
    if ((g.operation == "rotate_quaternion" || g.operation == "slerp") && g.algorithm == "rot") {
      EXPECT_TRUE(g.as_written.empty()) << g.operation;
    }
  }
}

// Errors per regime are sane in every scalar: the library's uniform-regime errors are a few u.
TEST(AccuracyStudy, uniformErrorsAreAFewUInEveryScalar) {
  for (const std::string s : {"float", "double", "long-double"}) {
    // Shepperd's quaternion from a matrix: a few roundings per component; the bound 8u allows
    // the square root (0.5u), the pivot sum (3u) and the division (1u) with margin.
    EXPECT_LE(value(quick(), s, "matrix_to_quaternion", "rot", "uniform", "max_u"), 8) << s;
    EXPECT_LE(value(quick(), s, "quaternion_to_matrix", "rot", "uniform", "max_u"), 8) << s;
  }
}

TEST(AccuracyStudy, naiveAlgorithmsAreVisiblyWorseNearTheirSingularity) {
  const acc::Result& r = quick();
  struct Case {
    const char *op, *naive, *singularity;
  };
  const Case cases[] = {{"angular_distance_quaternion", "naive-acos", "zero"},
                        {"rotation_angle_quaternion", "naive-acos", "zero"},
                        {"rotation_angle_matrix", "naive-acos", "zero"},
                        {"rotation_angle_matrix", "naive-acos", "pi"},
                        {"matrix_to_quaternion", "naive-trace", "pi"},
                        {"matrix_to_axis_angle", "naive-trace", "pi"},
                        {"quaternion_to_axis_angle", "naive-acos", "zero"},
                        {"quaternion_to_euler_ZYX", "naive-asin", "gimbal"},
                        {"matrix_to_euler_ZXZ", "naive-asin", "gimbal"},
                        {"slerp", "sine-acos", "zero"}};
  for (const std::string s : {"float", "double", "long-double"})
    for (const Case& c : cases) {
      const double lib = sweep_max(r, s, c.op, "rot", c.singularity);
      const double naive = sweep_max(r, s, c.op, c.naive, c.singularity);
      // "Visibly worse": at least 100× the library's largest error on the same sweep (the
      // naive errors grow like u/d or √u; the library's stay at a few u).
      EXPECT_GT(naive, 100 * std::max(lib, 1.0)) << s << " " << c.op << " " << c.naive << " near " << c.singularity
                                                 << ": naive " << naive << " u, rot " << lib << " u";
    }
}

TEST(AccuracyStudy, sameSeedGivesTheSameBytesWhateverTheThreads) {
  acc::Config c = acc::preset_config("quick");
  c.only = "slerp";
  c.samples = 300;
  c.threads = 1;
  const acc::Result a = acc::run(c);
  c.threads = 3;
  const acc::Result b = acc::run(c);
  EXPECT_EQ(acc::accuracy_csv(a), acc::accuracy_csv(b));
  EXPECT_EQ(acc::sweep_csv(a), acc::sweep_csv(b));
  c.seed = 2;
  const acc::Result other = acc::run(c);
  EXPECT_NE(acc::accuracy_csv(a), acc::accuracy_csv(other));
}

TEST(AccuracyStudy, badConfigurationIsRefusedBeforeAnyWork) {
  EXPECT_THROW(acc::preset_config("huge"), std::invalid_argument);
  acc::Config c = acc::preset_config("quick");
  c.scalars = {"half"};
  EXPECT_THROW(acc::run(c), std::invalid_argument);
  c = acc::preset_config("quick");
  c.only = "no-such-operation";
  EXPECT_THROW(acc::run(c), std::invalid_argument);
  c = acc::preset_config("quick");
  c.sweep_sequences = {"zxz"};
  EXPECT_THROW(acc::run(c), std::invalid_argument);
}

// The metrics themselves, on known answers.
TEST(AccuracyMetrics, geodesicAngleIsTheRotationAngleBetween) {
  using rot_study::Mp;
  const rot::Quaternion<Mp> a = rot::Quaternion<Mp>::identity();
  const Mp angle = Mp(1) / Mp(1000000);
  const rot::Quaternion<Mp> b = rot::from_axis_angle_unit(rot::Vec3<Mp>{Mp(0), Mp(0), Mp(1)}, angle);
  EXPECT_NEAR(acc::geodesic(a, b), 1e-6, 1e-18);
  EXPECT_NEAR(acc::geodesic(a, rot::Quaternion<Mp>(-b)), 1e-6, 1e-18);  // q ≡ −q
  EXPECT_NEAR(acc::geodesic(rot::to_matrix(a), rot::to_matrix(b)), 1e-6, 1e-18);
  const rot::Quaternion<Mp> c = rot::from_axis_angle_unit(rot::Vec3<Mp>{Mp(1), Mp(0), Mp(0)}, Mp(2));
  EXPECT_NEAR(acc::geodesic(a, c), 2.0, 1e-15);
  EXPECT_NEAR(acc::geodesic(rot::to_matrix(a), rot::to_matrix(c)), 2.0, 1e-15);
  EXPECT_NEAR(acc::angle_error(Mp(3), Mp(-3)), 2 * M_PI - 6, 1e-15);  // circular
}

// The reference's atan2 (mp.hpp: a double seed and one series correction) against MPFR's
// correctly rounded mpfr_atan2 on the same 259-bit operands. Bound: the seed is within 2^-50
// of θ, so the truncated series is exact to 2^-352; the remaining error is the rounding of
// ~10 operations at 259 bits, each ≤ 2^-259 relative, i.e. ≤ 16·2^-259·|θ| (measured ≤ 8).
// The cases: every quadrant, both operands of every relative size (the exponent difference
// up to 1200, beyond double's range), operands that round up to a power of two in double
// (the carry into the exponent that a first version got wrong: reference Euler angles off by
// up to 2e-4 rad near gimbal lock), the branch cut near ±π, exact zeros of both signs, and
// infinities.
TEST(AccuracyMetrics, referenceAtan2AgreesWithMpfrAtan2) {
  using rot_study::Mp;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Mp third = Mp(1) / Mp(3);
  auto check = [](const Mp& y, const Mp& x) {
    const Mp got = atan2(y, x);  // found by ADL: the overload in mp.hpp
    Mp want;
    mpfr_atan2(want.backend().data(), y.backend().data(), x.backend().data(), MPFR_RNDN);
    if (want == Mp(0)) {
      EXPECT_EQ(got, Mp(0));
      EXPECT_EQ(mpfr_signbit(got.backend().data()), mpfr_signbit(want.backend().data()));
      return;
    }
    const Mp bound = Mp(Mp(16) * abs(want) * Mp(ldexp(Mp(1), -259)));
    EXPECT_LE(abs(Mp(got - want)), bound)
        << "atan2(" << y.str(25) << ", " << x.str(25) << "): " << got.str(30) << " vs " << want.str(30);
  };
  for (int n = 0; n < 20000; ++n) {
    Mp y = Mp(Mp(unit(rng)) * third), x = Mp(Mp(unit(rng)) + Mp(unit(rng)) * Mp(1e-30));
    if (n % 5 == 0) y = Mp(ldexp(y, -static_cast<int>(rng() % 1200)));
    if (n % 7 == 0) x = Mp(ldexp(x, -static_cast<int>(rng() % 1200)));
    check(y, x);
  }
  const Mp tiny = ldexp(Mp(1), -70);
  for (const double s : {1.0, -1.0}) {
    for (const int k : {0, -1, -30, -57, 5}) {
      const Mp below = ldexp(Mp(Mp(1) - tiny), k);  // rounds up to 2^k in double
      check(Mp(s * below), Mp(ldexp(Mp(1), -28)));
      check(Mp(ldexp(Mp(1), -28)), Mp(s * below));
      check(Mp(s * below), Mp(-below));
      check(Mp(s * tiny), Mp(-below));  // next to the cut at ±π
    }
  }
  const Mp zero(0), inf = std::numeric_limits<Mp>::infinity();
  for (const Mp& y : {zero, Mp(-zero), Mp(1), Mp(-1), inf})
    for (const Mp& x : {zero, Mp(-zero), Mp(1), Mp(-1)}) check(y, x);
}

// The reference's sin and cos (mp.hpp: sin_cos with a one-entry cache) are bit-for-bit
// MPFR's correctly rounded mpfr_sin and mpfr_cos, whatever the order of the calls.
TEST(AccuracyMetrics, referenceSinCosAreMpfrsCorrectlyRoundedValues) {
  using rot_study::Mp;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  auto mpfr = [](int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t), const Mp& x) {
    Mp r;
    f(r.backend().data(), x.backend().data(), MPFR_RNDN);
    return r;
  };
  for (int n = 0; n < 2000; ++n) {
    const Mp a = Mp(Mp(angle(rng)) / Mp(3)), b = Mp(Mp(angle(rng)) / Mp(7));
    switch (n % 4) {
      case 0:  // the library's order: cos then sin of the same angle
        EXPECT_EQ(cos(a), mpfr(mpfr_cos, a));
        EXPECT_EQ(sin(a), mpfr(mpfr_sin, a));
        break;
      case 1:  // interleaved: the cached sine belongs to another angle
        EXPECT_EQ(cos(a), mpfr(mpfr_cos, a));
        EXPECT_EQ(sin(b), mpfr(mpfr_sin, b));
        EXPECT_EQ(sin(a), mpfr(mpfr_sin, a));
        break;
      case 2:
        EXPECT_EQ(sin(a), mpfr(mpfr_sin, a));
        EXPECT_EQ(cos(a), mpfr(mpfr_cos, a));
        break;
      default: {  // −0 after +0: the cache must not answer sin(−0) = +0
        EXPECT_EQ(cos(Mp(0)), Mp(1));
        const Mp s = sin(Mp(-Mp(0)));
        EXPECT_NE(mpfr_signbit(s.backend().data()), 0);
      }
    }
  }
}

// The naive formulas are right away from their singularities (otherwise the comparison would
// be against a wrong formula): round trip of random rotations in double.
TEST(AccuracyNaive, naiveFormulasAreCorrectAwayFromSingularities) {
  std::mt19937_64 rng(7);
  const auto all = rot::all_euler_sequences();
  for (int n = 0; n < 200; ++n) {
    const rot::Quaternion<double> q = rot::random_rotation<double>(rng);
    const rot::Mat3<double> m = rot::to_matrix(q);
    for (std::size_t k = 0; k < 12; ++k) {
      const rot::EulerAngles<double> e = rot_study::naive::to_euler_asin(m, all[k]);
      // 1e-9 rad: far below any formula error, far above the conditioning loss of random
      // rotations (the middle angle is at least ~1e-4 from lock in 200 draws).
      EXPECT_LT(rot::angular_distance(rot::to_quaternion(e), q), 1e-9) << rot::to_string(all[k]);
    }
    EXPECT_LT(rot::angular_distance(rot_study::naive::to_quaternion_trace(m), q), 1e-9);
    const rot::AxisAngle<double> aa = rot::to_axis_angle(q);
    EXPECT_LT(rot::angular_distance(rot::to_quaternion(rot_study::naive::to_axis_angle_acos(q)), q), 1e-7);
    EXPECT_LT(rot::angular_distance(rot::to_quaternion(rot_study::naive::to_axis_angle_trace(m)), q), 1e-7);
    EXPECT_LT(rot::angular_distance(rot_study::naive::to_matrix_1mcos(aa), m), 1e-12);
    EXPECT_NEAR(rot_study::naive::angular_distance_acos(q, rot::Quaternion<double>::identity()),
                rot::rotation_angle(q), 1e-7);
  }
}

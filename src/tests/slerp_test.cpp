// Known answers for interpolation (slerp.hpp): exact endpoints, q0 = q1 (C21), antipodal
// endpoints, the shortest path, accuracy of the library slerp and of the lecture's two forms
// (C18, C19) against a 600-bit evaluation, NLERP, and the matrix counter-example (C5).
//
// Tolerance of slerp, per component (components ≤ 1), in u of the type under test
// (kSlerp = 10), for both paths of slerp.hpp. Chords: x = tan(Ω/2) = √(ρ²/σ²) has a relative
// error ≤ 4u, which moves Ω = 2·atan(x) and k = 1/sin Ω = (1 + x²)/(2x) together so that
// each coefficient sin(·)·k changes by ≤ 1·(4u + atan's 1u); acos path (|q0·q1| < 0.7): the
// dot's ≤ 2u absolute moves Ω = acos(d) by ≤ 2u/sin Ω ≤ 2.9u, and each coefficient
// sin(·)/sin Ω by ≤ |t cot tΩ − cot Ω|·2.9u ≤ 1.3·2.9u ≤ 3.8u. Each coefficient then
// carries ≤ 3.5u of its own (the sine 1u, its argument 0.5u, k's own roundings ≤ 2u, the
// product 0.5u), and the blend a q0 + b q1 adds 2 roundings: 3.5 + 5 + 2 ≈ 10. For
// cpp_bin_float_50 (the former sinc path, Ω by atan2 of the scaled norms) add Boost's
// sin/atan2 error (function_error_u).
#include <rot/rot.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "lecture/forms.hpp"
#include "mp_oracle.hpp"
#include "scalar_types.hpp"

namespace {

using rot_test::mp;
using rot_test::to_mp;
namespace oracle = rot_test::oracle;

constexpr double kSlerp = 10;

template <class S>
double slerp_tolerance() {
  return kSlerp + 2 * (rot_test::function_error_u<S>() - 1.0);
}

// The oracle: SLERP in the power form q0 (q0⁻¹ r)^t (r = ±q1, the shorter arc) by exp and
// log written out in mp (~532 bits, mp_oracle.hpp) on the exact S inputs — not the library's
// sine form with its chords — more precise than every type under test, MPFR-256 included.
template <class S>
rot::Quaternion<mp> exact_slerp(const rot::Quaternion<S>& q0, const rot::Quaternion<S>& q1, const mp& t) {
  return oracle::slerp(to_mp(q0), to_mp(q1), t);
}

template <class S>
class Slerp : public ::testing::Test {};
TYPED_TEST_SUITE(Slerp, rot_test::ScalarTypes, rot_test::ScalarNames);

template <class S>
std::vector<S> test_ts() {
  return {S(S(1) / S(3)), S(S(1) / S(2)), S(S(9) / S(10)), S(S(1) / S(1000))};
}

TYPED_TEST(Slerp, endpointsAreExactAndTheShortestPathIsTaken) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20; ++i) {
    const Q q0 = rot::random_rotation<S>(rng), q1 = rot::random_rotation<S>(rng);
    const Q r = rot::dot(q0, q1) < S(0) ? Q(-q1) : q1;
    EXPECT_EQ(rot::slerp(q0, q1, S(0)), q0);
    EXPECT_EQ(rot::slerp(q0, q1, S(1)), r);
    EXPECT_EQ(rot::nlerp(q0, q1, S(0)), q0);
    EXPECT_EQ(rot::nlerp(q0, q1, S(1)), r);
    // q1 and −q1 are the same rotation and give the same path, bit for bit.
    for (const S& t : test_ts<S>()) {
      EXPECT_EQ(rot::slerp(q0, q1, t), rot::slerp(q0, Q(-q1), t));
      EXPECT_EQ(lecture::slerp_sine(q0, q1, t), lecture::slerp_sine(q0, Q(-q1), t));
      EXPECT_EQ(lecture::slerp_power(q0, q1, t), lecture::slerp_power(q0, Q(-q1), t));
      EXPECT_EQ(rot::nlerp(q0, q1, t), rot::nlerp(q0, Q(-q1), t));
      // The path is the shorter one: every point is within the endpoints' distance.
      EXPECT_LE(rot::angular_distance(q0, rot::slerp(q0, q1, t)),
                S(rot::angular_distance(q0, q1) * S(S(1) + S(16) * rot::epsilon<S>())));
    }
  }
}

// C21: q0 = q1 gives s(t) = q0 for every t, exactly, in all three forms; q1 = −q0 is the
// same rotation: the same. NLERP normalizes the blend (≤ 4u: a norm and a division).
TYPED_TEST(Slerp, equalEndpointsGiveTheEndpointForEveryT) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  std::mt19937_64 rng(21);
  for (int i = 0; i < 20; ++i) {
    const Q q = rot::random_rotation<S>(rng);
    for (const S& t : {S(S(1) / S(3)), S(S(1) / S(2)), S(2), S(-1)}) {
      EXPECT_EQ(rot::slerp(q, q, t), q);
      EXPECT_EQ(rot::slerp(q, Q(-q), t), q);
      EXPECT_EQ(lecture::slerp_sine(q, q, t), q);
      EXPECT_EQ(lecture::slerp_sine(q, Q(-q), t), q);
      EXPECT_EQ(lecture::slerp_power(q, q, t), q);
      EXPECT_EQ(lecture::slerp_power(q, Q(-q), t), q);
      EXPECT_LE(rot_test::abs_err_u(rot::nlerp(q, q, t), to_mp(q)), 4.0);  // one normalization
    }
  }
}

// Antipodal on S³ is the same rotation (handled above); rotations a half turn apart are
// orthogonal on S³ (q0·q1 = 0): the path is a quarter circle with no special case.
TYPED_TEST(Slerp, halfTurnApartInterpolatesAQuarterCircle) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  const Q id = Q::identity(), half_x{S(0), S(1), S(0), S(0)};
  const mp h = mp(oracle::pi() / mp(4));
  const rot::Quaternion<mp> mid{mp(cos(h)), mp(sin(h)), mp(0), mp(0)};
  EXPECT_LE(rot_test::abs_err_u(rot::slerp(id, half_x, S(S(1) / S(2))), mid), slerp_tolerance<S>());
  EXPECT_LE(rot_test::abs_err_u(lecture::slerp_sine(id, half_x, S(S(1) / S(2))), mid), slerp_tolerance<S>());
  EXPECT_LE(rot_test::abs_err_u(lecture::slerp_power(id, half_x, S(S(1) / S(2))), mid), slerp_tolerance<S>());
  EXPECT_LE(rot_test::abs_err_u(rot::nlerp(id, half_x, S(S(1) / S(2))), mid), 4.0);
}

// Accuracy against the 600-bit oracle, for endpoints 1 … 1e-12 apart on S³ (and 1e-30 for
// the wider types), t in {1/3, 1/2, 9/10, 1/1000}.
TYPED_TEST(Slerp, accurateAgainstMpfrAtEverySeparation) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  std::mt19937_64 rng(31);
  std::vector<double> separations = {1.5, 1.0, 1e-2, 1e-4, 1e-8, 1e-12};
  if (std::numeric_limits<S>::digits > 53) separations.push_back(1e-30);
  double worst = 0, worst_unit = 0, worst_sine = 0, worst_power = 0, worst_sine_small = 0;
  for (double sep : separations) {
    for (int i = 0; i < 20; ++i) {
      const Q q0 = rot::random_rotation<S>(rng);
      const rot::Vec3<S> n = rot::random_unit_vector<S>(rng);
      // q1 = q0 · exp(sep/2 · n): sep is the rotation angle, sep/2 the angle on S³.
      const Q q1 = rot_test::from_mp<S>(oracle::mul(to_mp(q0), oracle::quaternion(to_mp(n), mp(sep))));
      for (const S& t : test_ts<S>()) {
        const rot::Quaternion<mp> exact = exact_slerp(q0, q1, mp(to_mp(t)));
        const Q s = rot::slerp(q0, q1, t);
        const double e = rot_test::abs_err_u(s, exact);
        EXPECT_LE(e, slerp_tolerance<S>()) << "sep " << sep;
        worst = std::max(worst, e);
        const double unit = static_cast<double>(mp(abs(mp(oracle::qnorm(to_mp(s)) - mp(1))) / to_mp(rot_test::unit_roundoff<S>())));
        EXPECT_LE(unit, slerp_tolerance<S>());
        worst_unit = std::max(worst_unit, unit);
        // The lecture's forms, measured (asserted where their analysis bounds them).
        const double es = rot_test::abs_err_u(lecture::slerp_sine(q0, q1, t), exact);
        const double ep = rot_test::abs_err_u(lecture::slerp_power(q0, q1, t), exact);
        if (sep >= 1e-2) {
          worst_sine = std::max(worst_sine, es);
          worst_power = std::max(worst_power, ep);
        } else {
          worst_sine_small = std::max(worst_sine_small, es);
        }
        // NLERP agrees with SLERP at the midpoint (both are on the same great circle and
        // symmetric): to slerp's tolerance plus the normalization's 4u.
        if (t == S(S(1) / S(2))) {
          EXPECT_LE(rot_test::abs_err_u(rot::nlerp(q0, q1, t), exact), slerp_tolerance<S>() + 4);
        }
      }
    }
  }
  const std::string name = rot_test::scalar_name<S>();
  rot_test::report_measured("slerp, max component err", name, worst);
  rot_test::report_measured("slerp, max |norm - 1|", name, worst_unit);
  rot_test::report_measured("slerp_sine (C19) at separations >= 1e-2, max component err", name, worst_sine);
  rot_test::report_measured("slerp_power (C18) at separations >= 1e-2, max component err", name, worst_power);
  rot_test::report_measured("slerp_sine (C19) at separations < 1e-2, max component err", name, worst_sine_small);
}

// The lecture's sine form with θ = acos(q·r) cannot resolve angles below √(2u): in double at
// 1e-10 apart q·r rounds to 1 and the form returns q0, an error of ~t·1e-10/2 ≈ 2e5 u, where
// the library slerp stays within kSlerp. Asserted so that the comparison is real.
TEST(SlerpForms, sineFormHasTheAcosFloorAndSlerpDoesNot) {
  using S = double;
  using Q = rot::Quaternion<S>;
  std::mt19937_64 rng(41);
  const Q q0 = rot::random_rotation<S>(rng);
  const Q q1 = rot_test::from_mp<S>(oracle::mul(to_mp(q0), oracle::quaternion(to_mp(rot::Vec3<S>{S(0), S(0), S(1)}), mp(1e-10))));
  const rot::Quaternion<mp> exact = exact_slerp(q0, q1, mp(0.5));
  const double sine = rot_test::abs_err_u(lecture::slerp_sine(q0, q1, 0.5), exact);
  const double ours = rot_test::abs_err_u(rot::slerp(q0, q1, 0.5), exact);
  rot_test::report_measured("slerp_sine at 1e-10 apart", "double", sine);
  rot_test::report_measured("slerp at 1e-10 apart", "double", ours);
  EXPECT_GT(sine, 1000.0);
  EXPECT_LE(ours, kSlerp);
}

// C5: element-wise interpolation of matrices is not a rotation — half-way between the
// identity and the half turn about x it is diag(1, 0, 0), singular, exactly.
TYPED_TEST(Slerp, elementWiseMatrixBlendIsNotARotation) {
  using S = TypeParam;
  const rot::Mat3<S> half_x{{{S(1), S(0), S(0)}, {S(0), S(-1), S(0)}, {S(0), S(0), S(-1)}}};
  const rot::Mat3<S> mid = rot::lerp_matrix(rot::Mat3<S>::identity(), half_x, S(S(1) / S(2)));
  EXPECT_EQ(mid, (rot::Mat3<S>{{{S(1), S(0), S(0)}, {S(0), S(0), S(0)}, {S(0), S(0), S(0)}}}));
  EXPECT_EQ(rot::determinant(mid), S(0));
}

using rot_test::message_of;

// slerp's two paths for float and double (slerp.hpp): acos(|q0·q1|) below 0.7, the chords
// from 0.7 up. Pairs whose |q0·q1| straddles the switch, and t inside and outside [0, 1]
// (extrapolation), all within the bound of both paths against the 600-bit oracle; and q1
// against −q1 (the shortest-path sign) gives the same bits on either side.
TYPED_TEST(Slerp, bothPathsAreAccurateAcrossTheirSwitch) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  std::mt19937_64 rng(71);
  std::uniform_real_distribution<double> offset(-1e-3, 1e-3);
  int below = 0, above = 0;
  double worst = 0;
  for (int i = 0; i < 400; ++i) {
    const Q q0 = rot::random_rotation<S>(rng);
    const rot::Vec3<S> n = rot::random_unit_vector<S>(rng);
    // q0·q1 = cos(angle/2) = 0.7 + offset.
    const mp angle = mp(2) * acos(mp(0.7 + offset(rng)));
    const Q q1 = rot_test::from_mp<S>(oracle::mul(to_mp(q0), oracle::quaternion(to_mp(n), angle)));
    (std::abs(double(rot::dot(q0, q1))) < 0.7 ? below : above)++;
    for (const S& t : {S(S(1) / S(3)), S(S(9) / S(10)), S(-0.5), S(1.5)}) {
      const rot::Quaternion<mp> exact = exact_slerp(q0, q1, mp(to_mp(t)));
      const double e = rot_test::abs_err_u(rot::slerp(q0, q1, t), exact);
      EXPECT_LE(e, slerp_tolerance<S>()) << "q0.q1 " << double(rot::dot(q0, q1)) << " t " << double(t);
      worst = std::max(worst, e);
      EXPECT_EQ(rot::slerp(q0, q1, t), rot::slerp(q0, Q(-q1), t));
    }
  }
  EXPECT_GT(below, 100);
  EXPECT_GT(above, 100);
  rot_test::report_measured("slerp at |q0.q1| = 0.7 +- 1e-3 (both paths), max component err", rot_test::scalar_name<S>(), worst);
}

// Inputs so close that their chords' squares underflow (|q0 − q1|² below min/ε, subnormal
// or 0) take the scaled path: the result keeps full relative accuracy in the tiny component,
// t·δ, and q1 = q0 is exact (C21; with the unscaled path ρ = 0 gives k = ∞ and NaN — seen
// to fail with the threshold set to 0). A subnormal ρ² alone would not hurt (for tiny Ω
// sin(tΩ)·k → t whatever x is: this passes with the threshold at denorm_min too). And huge
// finite components, whose |w| + |x| + |y| + |z| overflows the fast finiteness check, are
// not rejected.
template <class S>
void check_underflowing_chords_and_huge_components() {
  using Q = rot::Quaternion<S>;
  const int digits = std::numeric_limits<S>::digits, emin = std::numeric_limits<S>::min_exponent;
  // δ with δ² subnormal (2^(emin − 1 − digits/2): a few bits left) and with δ² underflowing
  // to 0 (2^(emin/2 − digits)); q1 = (1, δ, 0, 0) is unit to rounding (1 + δ²/2 → 1).
  for (const int e : {(emin - 1 - digits / 2) / 2, emin / 2 - digits}) {
    const S delta = std::ldexp(S(0.7234567), e);  // not a power of two: δ² is inexact
    const Q q0 = Q::identity(), q1{S(1), delta, S(0), S(0)};
    for (const S& t : {S(S(1) / S(3)), S(S(1) / S(2)), S(S(9) / S(10))}) {
      const Q s = rot::slerp(q0, q1, t);
      EXPECT_EQ(s.w, S(1));
      const double rel = static_cast<double>(abs(mp(mp(to_mp(s.x)) / mp(to_mp(t) * to_mp(delta)) - mp(1))) /
                                             to_mp(rot_test::unit_roundoff<S>()));
      EXPECT_LE(rel, slerp_tolerance<S>()) << "delta 2^" << e << ", t " << double(t);
    }
  }
  const S huge = std::numeric_limits<S>::max() / S(2);
  const Q h{huge, huge, huge, S(0)};
  EXPECT_NO_THROW(rot::slerp(h, h, S(S(1) / S(2))));
  EXPECT_EQ(rot::slerp(h, h, S(S(1) / S(2))), h);  // C21: q1 = q0 gives q0
  EXPECT_NO_THROW(rot::normalize(h));
}
TYPED_TEST(Slerp, underflowingChordsAndHugeComponentsAreHandled) {
  if constexpr (std::is_floating_point_v<TypeParam>)
    check_underflowing_chords_and_huge_components<TypeParam>();
  else
    GTEST_SKIP() << "the IEEE types' exponent range only";
}

TYPED_TEST(Slerp, invalidInputsThrowNamingTheProblem) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  const Q zero{S(0), S(0), S(0), S(0)}, id = Q::identity();
  const S nan = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(message_of([&] { rot::slerp(zero, id, S(0)); }), "slerp: quaternion is zero");
  EXPECT_EQ(message_of([&] { rot::slerp(id, Q{nan, S(0), S(0), S(0)}, S(0)); }), "slerp: quaternion has a non-finite component");
  EXPECT_EQ(message_of([&] { rot::slerp(id, id, nan); }), "slerp: parameter t is not finite");
  EXPECT_EQ(message_of([&] { lecture::slerp_power(id, zero, S(1)); }), "slerp_power: quaternion is zero");
  EXPECT_EQ(message_of([&] { lecture::slerp_sine(id, id, std::numeric_limits<S>::infinity()); }), "slerp_sine: parameter t is not finite");
  EXPECT_EQ(message_of([&] { rot::nlerp(zero, id, S(1)); }), "nlerp: quaternion is zero");
}

// A finite t so large that t·Ω overflows (|t| near the largest finite value) made sin(±∞) and
// a NaN result; pow's |q|^t and t·φ likewise. Each now throws, naming t; a large t whose
// products are finite still returns a finite quaternion. Every IEEE type (the others have no
// overflow at these magnitudes).
TYPED_TEST(Slerp, aTSoLargeThatTheAngleOverflowsThrowsInsteadOfNaN) {
  using S = TypeParam;
  if constexpr (!std::is_floating_point_v<S>) {
    GTEST_SKIP() << "the IEEE types' exponent range only";
  } else {
    using Q = rot::Quaternion<S>;
    const Q id = Q::identity();
    // q1 at Ω = 1.5 from the identity (the acos path; the chords path has Ω ≤ 0.8, where
    // t·Ω cannot overflow for a finite t).
    const S h = S(1.5);
    const Q q1{S(std::cos(h)), S(std::sin(h)), S(0), S(0)};
    const S big = std::numeric_limits<S>::max();
    const std::string slerp_msg = "slerp: parameter t is too large: t times the angle between the quaternions overflows";
    for (const S t : {big, S(-big)}) {
      EXPECT_EQ(message_of([&] { rot::slerp(id, q1, t); }), slerp_msg) << double(t);
      EXPECT_EQ(message_of([&] { lecture::slerp_sine(id, q1, t); }),
                "slerp_sine: parameter t is too large: t times the angle between the quaternions overflows")
          << double(t);
      EXPECT_EQ(message_of([&] { lecture::slerp_power(id, q1, t); }).rfind("pow: exponent t is too large", 0), 0u)
          << double(t);
    }
    EXPECT_EQ(message_of([&] { rot::pow(Q{S(2), S(0), S(0), S(1)}, S(1e6)); }),
              "pow: exponent t is too large: |q|^t overflows");
    for (const S t : {S(1e6), S(-1e6)}) {
      const Q s = rot::slerp(id, q1, t);
      EXPECT_TRUE(rot::is_finite(s.w) && rot::is_finite(s.x) && rot::is_finite(s.y) && rot::is_finite(s.z));
    }
  }
}

}  // namespace

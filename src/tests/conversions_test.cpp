// Known answers for the conversions between quaternion, matrix, axis-angle and rotation
// vector (convert.hpp), exp/log/pow (quaternion_exp.hpp) and 2D complex rotations
// (complex2d.hpp): quarter and half turns about each axis in every representation, the
// special angles 0, tiny, small, π − small and π, and round trips against MPFR-256.
//
// The special angles, per type (stated once, used by every test below):
//   double, long double, cpp_bin_float_50, mpfr_256:  0, 1e-300, 1e-8, π − 1e-8, π;
//   float:  0, 1e-30, 1e-4, π − 1e-4, π  (1e-300 is not a float; 1e-30 is a normal float as
//           1e-300 is a normal double, and 1e-4 is, like 1e-8 in double, just below the
//           √(2u) floor where acos-based conversions lose all their digits);
//   double also the subnormals 1e-310 and denorm_min (no NaN, angle kept).
//
// Tolerances (units of u = ε/2 of the type under test), derived from the operation counts,
// with sin, cos, atan2 and sqrt each faithful to ≤ 1u (glibc, MPFR; Boost's cpp_bin_float
// functions are within 1–2u) and each product or sum ≤ 1u:
//   kAngleRoundTrip = 8: axis-angle → quaternion → axis-angle. sin(θ/2), cos(θ/2) ≤ 1u each;
//     s·n ≤ 1u; the axis is unit only to 2u (normalization); |V| ≤ 2u (scaled norm); atan2
//     ≤ 1u. The angle's relative error is bounded by the sum, 1+1+1+2+2+1 = 8u (the errors
//     of s and c enter atan2 with weight sin·cos/(θ/2) ≤ 1).
//   kComponent = 4: a quaternion or matrix component against MPFR of the same inputs, abs
//     (components ≤ 1): a sin or cos (1u), a product by the axis (1u), up to 2u from the
//     axis normalization. Rodrigues' entries: 1 − b(n_j²+n_k²) has ≤ 4 roundings of terms
//     ≤ 2 in size: 4u·... we state kMatrix = 8 for them.
//   kRelative = 8: the vector part (or the rotation vector) relative to its own size against
//     MPFR of the same inputs — the accuracy the small-angle regime must keep; same budget as
//     kAngleRoundTrip.
#include <rot/rot.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "lecture/forms.hpp"
#include "mp_oracle.hpp"
#include "scalar_types.hpp"

namespace {

using rot_test::mp;
using rot_test::to_mp;
namespace oracle = rot_test::oracle;

constexpr double kAngleRoundTrip = 8;
constexpr double kComponent = 4;
constexpr double kMatrix = 8;
constexpr double kRelative = 8;

template <class S>
std::vector<S> special_angles() {
  const bool is_float = std::is_same_v<S, float>;
  const S tiny = is_float ? S(1e-30f) : S(1e-300);
  const S small = is_float ? S(1e-4f) : S(1e-8);
  return {S(0), tiny, small, S(rot::pi<S>() - small), rot::pi<S>()};
}

template <class S>
rot::Vec3<S> test_axis() {
  return rot::Vec3<S>{S(1), S(-2), S(3)} / rot::norm(rot::Vec3<S>{S(1), S(-2), S(3)});
}

template <class S>
class Conversions : public ::testing::Test {};
TYPED_TEST_SUITE(Conversions, rot_test::ScalarTypes, rot_test::ScalarNames);

// ---- quarter and half turns about each axis, in every representation ----------------

TYPED_TEST(Conversions, halfTurnsAreExactBetweenQuaternionAndMatrix) {
  using S = TypeParam;
  for (int axis = 0; axis < 3; ++axis) {
    rot::Quaternion<S> q{S(0), S(0), S(0), S(0)};
    (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = S(1);
    rot::Mat3<S> m;  // diag with +1 on the axis, −1 elsewhere
    for (int i = 0; i < 3; ++i) m.m[i][i] = i == axis ? S(1) : S(-1);
    EXPECT_EQ(rot::to_matrix(q), m) << "axis " << axis;
    EXPECT_EQ(rot::to_quaternion(m), q) << "axis " << axis;
    // Axis-angle and rotation vector of the half turn: the axis exactly, the angle
    // 2·atan2(1, 0) = π to ≤ 1u (atan2 faithful, the doubling exact).
    const rot::AxisAngle<S> aa = rot::to_axis_angle(q);
    rot::Vec3<S> e{S(0), S(0), S(0)};
    (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = S(1);
    EXPECT_EQ(aa.axis, e);
    EXPECT_LE(rot_test::rel_err_u(aa.angle, oracle::pi()), 2.0);
    const rot::RotationVector<S> rv = rot::to_rotation_vector(m);
    EXPECT_LE(rot_test::vec_rel_err_u(rv.v, to_mp(e) * oracle::pi()), 2.0);
  }
}

TYPED_TEST(Conversions, quarterTurnsInEveryRepresentation) {
  using S = TypeParam;
  using V = rot::Vec3<S>;
  const V ex{S(1), S(0), S(0)}, ey{S(0), S(1), S(0)}, ez{S(0), S(0), S(1)};
  const V axes[3] = {ex, ey, ez};
  // A quarter turn about axis k maps e_{k+1} to e_{k+2} (right-hand rule, active).
  for (int k = 0; k < 3; ++k) {
    const V a = axes[k], from = axes[(k + 1) % 3], to = axes[(k + 2) % 3];
    const rot::AxisAngle<S> aa{a, S(rot::pi<S>() / S(2))};
    const rot::RotationVector<S> rv{S(rot::pi<S>() / S(2)) * a};
    const rot::Quaternion<S> q = rot::to_quaternion(aa);
    // Expected quaternion (cos π/4, sin π/4 a), from MPFR.
    const mp h = mp(oracle::pi() / mp(4));
    const rot::Quaternion<mp> q_exact = rot::Quaternion<mp>::from_parts(mp(cos(h)), mp(sin(h)) * to_mp(a));
    EXPECT_LE(rot_test::abs_err_u(q, q_exact), kComponent);
    EXPECT_LE(rot_test::abs_err_u(rot::to_quaternion(rv), q_exact), kComponent);
    // Rotating `from` gives `to` in every representation (abs error ≤ kMatrix u: one
    // conversion plus a rotation of a unit vector).
    const rot::Vec3<mp> to_exact = to_mp(to);
    EXPECT_LE(rot_test::abs_err_u(rot::rotate(aa, from), to_exact), kMatrix) << k;
    EXPECT_LE(rot_test::abs_err_u(rot::rotate(rv, from), to_exact), kMatrix) << k;
    EXPECT_LE(rot_test::abs_err_u(lecture::rotate_sandwich(q, from), to_exact), kMatrix) << k;
    EXPECT_LE(rot_test::abs_err_u(lecture::rotate_fast(q, from), to_exact), kMatrix) << k;
    EXPECT_LE(rot_test::abs_err_u(rot::rotate(rot::to_matrix(aa), from), to_exact), kMatrix) << k;
    EXPECT_LE(rot_test::abs_err_u(rot::rotate(rot::to_matrix(rv), from), to_exact), kMatrix) << k;
    EXPECT_LE(rot_test::abs_err_u(rot::rotate(rot::to_matrix(q), from), to_exact), kMatrix) << k;
    // And back: the matrix's axis-angle is the axis and π/2.
    const rot::AxisAngle<S> back = rot::to_axis_angle(rot::to_matrix(aa));
    EXPECT_LE(rot_test::abs_err_u(back.axis, to_mp(a)), kComponent);
    EXPECT_LE(rot_test::rel_err_u(back.angle, mp(oracle::pi() / mp(2))), kAngleRoundTrip);
  }
}

// ---- special angles ------------------------------------------------------------------

TYPED_TEST(Conversions, specialAnglesSurviveEveryRoundTrip) {
  using S = TypeParam;
  const rot::Vec3<S> n = test_axis<S>();
  const std::string name = rot_test::scalar_name<S>();
  double worst_angle = 0, worst_rel = 0, worst_mat = 0;
  for (const S& theta : special_angles<S>()) {
    const std::string at = "angle " + rot::detail::short_number(theta);
    const rot::AxisAngle<S> aa{n, theta};
    const rot::Quaternion<S> q = rot::to_quaternion(aa);
    const rot::Quaternion<mp> q_mp = oracle::quaternion(to_mp(n), to_mp(theta));
    if (theta == S(0)) {  // the identity, exactly, in every representation
      EXPECT_EQ(q, rot::Quaternion<S>::identity());
      EXPECT_EQ(rot::to_axis_angle(q), (rot::AxisAngle<S>{{S(1), S(0), S(0)}, S(0)}));
      EXPECT_EQ(rot::to_rotation_vector(q).v, (rot::Vec3<S>{S(0), S(0), S(0)}));
      EXPECT_EQ(rot::to_matrix(aa), rot::Mat3<S>::identity());
      EXPECT_EQ(rot::to_matrix(rot::RotationVector<S>{}), rot::Mat3<S>::identity());
      EXPECT_EQ(rot::to_quaternion(rot::RotationVector<S>{}), rot::Quaternion<S>::identity());
      continue;
    }
    // Quaternion: components and the vector part relative to its size.
    EXPECT_LE(rot_test::abs_err_u(q, q_mp), kComponent) << at;
    const double vrel = rot_test::vec_rel_err_u(q.vec(), q_mp.vec());
    EXPECT_LE(vrel, kRelative) << at;
    worst_rel = std::max(worst_rel, vrel);
    // Quaternion → axis-angle returns θ and the axis — or, where θ as rounded lies above π
    // (float's π is 3.14159274 > π), the same rotation as 2π − θ about −n: conversions
    // return angles in [0, π]. At θ = π itself either sign of the axis is right.
    const mp theta_mp = to_mp(theta);
    const bool above_pi = theta_mp > oracle::pi();
    const mp theta_canon = above_pi ? mp(mp(2) * oracle::pi() - theta_mp) : theta_mp;
    const rot::Vec3<mp> n_canon = above_pi ? rot::Vec3<mp>(-to_mp(n)) : to_mp(n);
    const bool at_pi = theta == rot::pi<S>();
    const rot::AxisAngle<S> aa2 = rot::to_axis_angle(q);
    const double ae = rot_test::rel_err_u(aa2.angle, theta_canon);
    EXPECT_LE(ae, kAngleRoundTrip) << at;
    worst_angle = std::max(worst_angle, ae);
    double axis_err = rot_test::abs_err_u(aa2.axis, n_canon);
    if (at_pi) axis_err = std::min(axis_err, rot_test::abs_err_u(aa2.axis, rot::Vec3<mp>(-n_canon)));
    EXPECT_LE(axis_err, kRelative) << at;
    // Rotation vector: from the axis-angle θ·(n/|n|) — the axis is renormalized (≤ 3u:
    // the scaled norm ≤ 2u and the division 1u) and multiplied (1u): ≤ 4u; through the
    // quaternion and back, relative to |v| = θ (up to the sign ambiguity at π).
    const rot::RotationVector<S> rv = rot::to_rotation_vector(aa);
    const rot::Vec3<mp> rv_exact = theta_mp * to_mp(n);
    if (!above_pi) {
      EXPECT_LE(rot_test::vec_rel_err_u(rv.v, rv_exact), 4.0) << at;
    }
    const rot::RotationVector<S> rv2 = rot::to_rotation_vector(rot::to_quaternion(rv));
    double rve = rot_test::vec_rel_err_u(rv2.v, theta_canon * n_canon);
    if (at_pi) rve = std::min(rve, rot_test::vec_rel_err_u(rv2.v, theta_canon * rot::Vec3<mp>(-n_canon)));
    EXPECT_LE(rve, kAngleRoundTrip + 4) << at;  // round trip plus the rv's own 4u
    worst_angle = std::max(worst_angle, rve);
    const rot::Quaternion<S> qr = rot::to_quaternion(rv);
    EXPECT_LE(rot_test::vec_rel_err_u(qr.vec(), oracle::vec(oracle::quaternion(to_mp(rv.v)))),
              kRelative) << at;
    // Matrices (from axis-angle and from rotation vector, both through the quaternion, the
    // lecture's Rodrigues form, and from the
    // quaternion) against MPFR of the same inputs.
    const rot::Mat3<S> m = rot::to_matrix(aa);
    // The oracle: Rodrigues' formula about n/|n| in mp (not the library's quaternion route).
    const rot::Mat3<mp> m_exact = oracle::matrix(to_mp(n), theta_mp);
    const double me = rot_test::abs_err_u(m, m_exact);
    EXPECT_LE(me, kMatrix) << at;
    EXPECT_LE(rot_test::abs_err_u(rot::to_matrix(rv), oracle::matrix(to_mp(rv.v))), kMatrix) << at;
    // The matrix of the rounded q, by the textbook quaternion → matrix formula.
    EXPECT_LE(rot_test::abs_err_u(rot::to_matrix(q), oracle::matrix(to_mp(q))), kMatrix) << at;
    // Rodrigues' form as the lecture writes it: 1 − b(n_j² + n_k²) with b ≤ 2 cancels near
    // π; its entries carry up to 2·(3u) from b·(…) plus the subtraction: ≤ 2·kMatrix.
    EXPECT_LE(rot_test::abs_err_u(rot::to_matrix_rodrigues(aa), m_exact), 2 * kMatrix) << at;
    EXPECT_LE(rot_test::abs_err_u(rot::to_matrix_rodrigues(rv), oracle::matrix(to_mp(rv.v))), 2 * kMatrix) << at;
    worst_mat = std::max(worst_mat, me);
    // Matrix → axis-angle: θ back, relative to θ (tiny angles included: Shepperd's w pivot
    // divides the skew entries, which are θ n to full relative accuracy).
    const rot::AxisAngle<S> aa3 = rot::to_axis_angle(m);
    EXPECT_LE(rot_test::rel_err_u(aa3.angle, theta_canon), kAngleRoundTrip + kMatrix) << at;
    // Rotating a vector by the axis-angle (Rodrigues) against MPFR.
    const rot::Vec3<S> v{S(3), S(-1), S(2)};
    EXPECT_LE(rot_test::abs_err_u(rot::rotate(aa, v), oracle::rotate(to_mp(n), theta_mp, to_mp(v)), oracle::norm(to_mp(v))), kMatrix) << at;
  }
  rot_test::report_measured("axis-angle/rotvec round-trip angle, max rel err", name, worst_angle);
  rot_test::report_measured("quaternion vector part from axis-angle, max rel err", name, worst_rel);
  rot_test::report_measured("to_matrix(AxisAngle), max abs err", name, worst_mat);
}

TYPED_TEST(Conversions, subnormalAnglesGiveNoNaN) {
  using S = TypeParam;
  if constexpr (std::is_floating_point_v<S>) {
    const rot::Vec3<S> n = test_axis<S>();
    const S dmin = std::numeric_limits<S>::denorm_min();
    for (const S& theta : {dmin, S(dmin * S(1024)), S(std::numeric_limits<S>::min() / S(2))}) {
      const rot::Quaternion<S> q = rot::to_quaternion(rot::AxisAngle<S>{n, theta});
      EXPECT_EQ(q.w, S(1));
      const rot::AxisAngle<S> aa = rot::to_axis_angle(q);
      EXPECT_TRUE(rot::is_finite(aa.angle) && rot::is_finite(aa.axis.x));
      if (theta > dmin) {  // denorm_min/2 rounds to 0 in q: lost
        EXPECT_GT(aa.angle, S(0));
      }
      const rot::RotationVector<S> rv = rot::to_rotation_vector(q);
      EXPECT_TRUE(rot::is_finite(rv.v.x) && rot::is_finite(rv.v.y) && rot::is_finite(rv.v.z));
      const rot::Mat3<S> m = rot::to_matrix(rot::RotationVector<S>{theta * n});
      EXPECT_EQ(m.m[0][0], S(1));
      EXPECT_TRUE(rot::is_finite(m.m[1][0]));
      const rot::Quaternion<S> l = rot::log(q);
      EXPECT_TRUE(rot::is_finite(l.x));
      // Above the subnormal range (min/2 is subnormal; 1e-300 is tested for relative
      // accuracy elsewhere) the angle is kept to within the subnormal's absolute spacing.
      EXPECT_LE(std::abs(static_cast<double>(aa.angle - theta)), 64 * static_cast<double>(dmin) + 8 * static_cast<double>(theta) * 1.2e-16);
    }
  }
}

TYPED_TEST(Conversions, longRotationVectorsAndAnglesAreReducedToAtMostPi) {
  using S = TypeParam;
  const rot::Vec3<S> n = test_axis<S>();
  // 3π/2 about n is π/2 about −n.
  const S three_half_pi = S(S(3) * rot::pi<S>() / S(2));
  const rot::AxisAngle<S> aa = rot::to_axis_angle(rot::RotationVector<S>{three_half_pi * n});
  EXPECT_LE(rot_test::rel_err_u(aa.angle, mp(oracle::pi() / mp(2))), 16.0);  // 3π/2 rounded, then 2π − it: ~3u·3π/2 / (π/2) plus the round trip
  EXPECT_LE(rot_test::abs_err_u(aa.axis, to_mp(rot::Vec3<S>(-n))), kRelative);
  const rot::RotationVector<S> rv = rot::to_rotation_vector(rot::AxisAngle<S>{n, three_half_pi});
  EXPECT_LE(rot_test::vec_rel_err_u(rv.v, mp(oracle::pi() / mp(2)) * to_mp(rot::Vec3<S>(-n))), 16.0);
}

TYPED_TEST(Conversions, composeAndInverseOfAxisAngleAndRotationVector) {
  using S = TypeParam;
  const rot::Vec3<S> z{S(0), S(0), S(1)}, x{S(1), S(0), S(0)};
  const S quarter = S(rot::pi<S>() / S(2));
  // Two quarter turns about z are a half turn about z.
  const rot::AxisAngle<S> half = rot::compose(rot::AxisAngle<S>{z, quarter}, rot::AxisAngle<S>{z, quarter});
  EXPECT_LE(rot_test::rel_err_u(half.angle, oracle::pi()), kAngleRoundTrip);
  // At the half turn either sign of the axis is right (w = cos²(π/4) − sin²(π/4) rounds to
  // ±tiny, and the sign of w picks the representative).
  EXPECT_LE(std::min(rot_test::abs_err_u(half.axis, to_mp(z)), rot_test::abs_err_u(half.axis, to_mp(rot::Vec3<S>(-z)))),
            kComponent);
  // b first, then a (C17): quarter about x, then quarter about z maps e_y → e_z → e_z... check
  // by rotating: compose(a, b)(v) = a(b(v)).
  const rot::AxisAngle<S> a{z, quarter}, b{x, quarter};
  const rot::Vec3<S> v{S(0), S(1), S(0)};
  const rot::Vec3<S> ab = rot::rotate(rot::compose(a, b), v);
  const rot::Vec3<S> a_of_b = rot::rotate(a, rot::rotate(b, v));
  EXPECT_LE(rot_test::abs_err_u(ab, to_mp(a_of_b)), 2 * kMatrix);
  // Inverse: composing with the inverse is the identity.
  const rot::RotationVector<S> r{S(S(1) / S(3)) * rot::Vec3<S>{S(1), S(2), S(2)}};
  const rot::RotationVector<S> id = rot::compose(r, rot::inverse(r));
  EXPECT_LE(rot_test::abs_err_u(id.v, rot::Vec3<mp>{}), kMatrix);
  const rot::AxisAngle<S> ia = rot::inverse(a);
  EXPECT_EQ(ia.axis, rot::Vec3<S>(-z));
  EXPECT_EQ(ia.angle, a.angle);
}

// ---- exp, log, pow ---------------------------------------------------------------------

TYPED_TEST(Conversions, expLogPowKnownAnswers) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  EXPECT_EQ(rot::exp(Q{S(0), S(0), S(0), S(0)}), Q::identity());
  EXPECT_EQ(rot::log(Q::identity()), (Q{S(0), S(0), S(0), S(0)}));
  // log(−1) = π i by the documented convention; exp(π i) = −1 to 1u.
  const Q lm = rot::log(Q{S(-1), S(0), S(0), S(0)});
  EXPECT_EQ(lm, (Q{S(0), rot::pi<S>(), S(0), S(0)}));
  EXPECT_LE(rot_test::abs_err_u(rot::exp(lm), rot::Quaternion<mp>{mp(-1), mp(0), mp(0), mp(0)}), kComponent);
  // pow(q, 0) = 1 exactly; pow(q, 1) = q; pow(q, ½)² = q; log(exp(p)) = p for |V| < π.
  const Q q = rot::to_quaternion(rot::AxisAngle<S>{test_axis<S>(), S(S(2) / S(3))});
  EXPECT_EQ(rot::pow(q, S(0)), Q::identity());
  const rot::Quaternion<mp> q_mp = to_mp(q);
  EXPECT_LE(rot_test::abs_err_u(rot::pow(q, S(1)), q_mp), kMatrix);
  const Q root = rot::pow(q, S(1) / S(2));
  EXPECT_LE(rot_test::abs_err_u(Q(root * root), q_mp), 2 * kMatrix);
  const Q p{S(1) / S(4), S(S(1) / S(10)), S(S(-2) / S(10)), S(S(3) / S(10))};  // non-unit exp
  const Q lp = rot::log(rot::exp(p));
  EXPECT_LE(rot_test::abs_err_u(lp, to_mp(p)), 2 * kMatrix);
  // A general (non-unit) quaternion: |log q| scalar part is ln|q|.
  const Q big{S(3), S(0), S(4), S(0)};  // |q| = 5, angle atan2(4, 3)
  const Q lb = rot::log(big);
  EXPECT_LE(rot_test::abs_err_u(lb.w, mp(log(mp(5)))), std::max(kComponent, rot_test::function_error_u<S>()));  // |q| = 5 exactly: log's own error
  EXPECT_LE(rot_test::abs_err_u(lb.y, mp(atan2(mp(4), mp(3)))), kComponent);
  // exp, log and pow against MPFR at the special angles: relative accuracy of the vector
  // part (the rotation vector / 2) for tiny angles.
  for (const S& theta : special_angles<S>()) {
    if (theta == S(0)) continue;
    const Q u = rot::to_quaternion(rot::AxisAngle<S>{test_axis<S>(), theta});
    const rot::Quaternion<mp> u_mp = to_mp(u);
    EXPECT_LE(rot_test::vec_rel_err_u(rot::log(u).vec(), oracle::vec(oracle::log(u_mp))), kRelative) << static_cast<double>(theta);
    EXPECT_LE(rot_test::vec_rel_err_u(rot::pow(u, S(1) / S(3)).vec(), oracle::vec(oracle::pow(u_mp, mp(1) / mp(3)))),
              kRelative + 2) << static_cast<double>(theta);  // plus 1/3 rounded (≤1u) times φ
    const Q small_log = Q::from_parts(S(0), S(theta / S(2)) * test_axis<S>());
    EXPECT_LE(rot_test::vec_rel_err_u(rot::exp(small_log).vec(), oracle::vec(oracle::exp(to_mp(small_log)))), kRelative) << static_cast<double>(theta);
  }
}

// ---- invalid input ---------------------------------------------------------------------

using rot_test::message_of;

TYPED_TEST(Conversions, invalidInputsThrowNamingTheProblem) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  const Q zero{S(0), S(0), S(0), S(0)};
  const S nan = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(message_of([&] { rot::to_axis_angle(zero); }), "to_axis_angle(Quaternion): quaternion is zero");
  EXPECT_EQ(message_of([&] { rot::to_rotation_vector(Q{nan, S(0), S(0), S(0)}); }),
            "to_rotation_vector(Quaternion): quaternion has a non-finite component");
  EXPECT_EQ(message_of([&] { rot::log(zero); }), "log: quaternion is zero");
  EXPECT_EQ(message_of([&] { rot::to_quaternion(rot::AxisAngle<S>{{S(0), S(0), S(0)}, S(1)}); }),
            "to_quaternion(AxisAngle): axis is zero but the angle is not");
  EXPECT_EQ(message_of([&] { rot::to_matrix(rot::AxisAngle<S>{{S(1), S(0), S(0)}, nan}); }),
            "to_matrix(AxisAngle): angle is not finite");
  EXPECT_EQ(message_of([&] { rot::to_matrix(rot::RotationVector<S>{{S(0), nan, S(0)}}); }),
            "to_matrix(RotationVector): rotation vector has a non-finite component");
  rot::Mat3<S> m;
  m.m[1][2] = std::numeric_limits<S>::infinity();
  EXPECT_EQ(message_of([&] { rot::to_axis_angle(m); }), "to_axis_angle(Mat3): matrix entry (1, 2) is not finite");
  EXPECT_EQ(message_of([&] { rot::pow(Q::identity(), nan); }), "pow: exponent is not finite");
}

// ---- 2D rotations by unit complex numbers (C6–C9) ----------------------------------------

TYPED_TEST(Conversions, complexNumbersRotateThePlane) {
  using S = TypeParam;
  using C = std::complex<S>;
  // e^{iπ/2} maps 1 to i and i to −1 (C9), to kComponent u.
  const C quarter = rot::rotation2d(S(rot::pi<S>() / S(2)));
  const C one{S(1), S(0)}, i{S(0), S(1)};
  const C r1 = rot::rotate2d(quarter, one), r2 = rot::rotate2d(quarter, i);
  EXPECT_LE(rot_test::abs_err_u(r1.real(), mp(0)), kComponent);
  EXPECT_LE(rot_test::abs_err_u(r1.imag(), mp(1)), kComponent);
  EXPECT_LE(rot_test::abs_err_u(r2.real(), mp(-1)), kComponent);
  EXPECT_LE(rot_test::abs_err_u(r2.imag(), mp(0)), kComponent);
  // Angles add under composition; angle2d reads it back.
  const C a = rot::rotation2d(S(S(1) / S(3))), b = rot::rotation2d(S(S(1) / S(2)));
  EXPECT_LE(rot_test::abs_err_u(rot::angle2d(rot::compose2d(a, b)), mp(mp(1) / mp(3) + mp(1) / mp(2))), kMatrix);
  // The product formula of C7 on small integers, exactly: (1 + 2i)(3 + 4i) = −5 + 10i.
  EXPECT_EQ(rot::rotate2d(C{S(1), S(2)}, C{S(3), S(4)}), (C{S(-5), S(10)}));
}

}  // namespace

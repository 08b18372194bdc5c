// Known answers for distances (distance.hpp) and orthonormalization (orthonormalize.hpp):
// the geodesic angle between rotations 1e-12 apart against MPFR-256, relative to the angle;
// the nearest rotation and Gram–Schmidt; the messages of invalid input.
//
// Tolerance of angular_distance, relative to the angle, in u of the type under test
// (kDistance = 6): the relative rotation's parts are each computed by Dot2 (Ogita, Rump &
// Oishi 2005), as accurate as twice the working precision and then rounded: ≤ 1u + cond·γ²
// with cond ≈ 1/θ ≤ 1e12 and γ² ≈ (4u)², which is < 0.01u in double (and smaller in the
// wider types; float at 1e-12 apart has no non-zero distance to measure, see below). The
// norm of the vector part ≤ 2u, the atan2 ≤ 1u, the doubling exact: ≤ 1 + 2 + 1 = 4u, and
// 2 more for the scalar part's rounding entering atan2 (≤ 1u) and the sums' last rounding.
// For cpp_bin_float_50 the atan2 is Boost's (≤ 6.3u measured): kDistance + function error.
#include <rot/rot.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "mp_oracle.hpp"
#include "scalar_types.hpp"

namespace {

using rot_test::mp;
using rot_test::to_mp;
namespace oracle = rot_test::oracle;

constexpr double kDistance = 6;

template <class S>
double distance_tolerance() {
  return kDistance + rot_test::function_error_u<S>() - 1.0;
}

// The exact distance between the rotations of the given (rounded, not exactly unit) inputs:
// normalized in 600 bits, then twice the angle on S³ by Kahan's formula: 4·atan2(|a − b|,
// |a + b|) with the closer sign (a different formula from the one under test). The oracle
// needs more than 256 bits: its normalization error (~2^-600) must stay far below u·θ of the
// widest type under test (MPFR-256 at θ = 1e-30: 1e-77 · 1e-30); with 256 bits it was the
// oracle, not the code, that lost 1e30 u there.
using mp_hi = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<181>,
                                            boost::multiprecision::et_off>;
template <class S>
rot::Quaternion<mp_hi> to_hi(const rot::Quaternion<S>& q) {
  return {mp_hi(to_mp(q.w)), mp_hi(to_mp(q.x)), mp_hi(to_mp(q.y)), mp_hi(to_mp(q.z))};
}
template <class S>
rot::Mat3<mp_hi> to_hi(const rot::Mat3<S>& m) {
  rot::Mat3<mp_hi> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = mp_hi(to_mp(m.m[i][j]));
  return r;
}
// Written out in mp_hi, no library function evaluated there.
mp_hi dot_hi(const rot::Quaternion<mp_hi>& a, const rot::Quaternion<mp_hi>& b) { return mp_hi(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z); }
rot::Quaternion<mp_hi> scaled_hi(const mp_hi& s, const rot::Quaternion<mp_hi>& q) { return {mp_hi(s * q.w), mp_hi(s * q.x), mp_hi(s * q.y), mp_hi(s * q.z)}; }
rot::Quaternion<mp_hi> normalized(const rot::Quaternion<mp_hi>& q) { return scaled_hi(mp_hi(1 / sqrt(dot_hi(q, q))), q); }
mp exact_distance(const rot::Quaternion<mp_hi>& a0, const rot::Quaternion<mp_hi>& b0) {
  const rot::Quaternion<mp_hi> a = normalized(a0);
  rot::Quaternion<mp_hi> b = normalized(b0);
  if (dot_hi(a, b) < mp_hi(0)) b = scaled_hi(mp_hi(-1), b);
  const rot::Quaternion<mp_hi> d{mp_hi(a.w - b.w), mp_hi(a.x - b.x), mp_hi(a.y - b.y), mp_hi(a.z - b.z)};
  const rot::Quaternion<mp_hi> s{mp_hi(a.w + b.w), mp_hi(a.x + b.x), mp_hi(a.y + b.y), mp_hi(a.z + b.z)};
  return mp(mp_hi(mp_hi(4) * atan2(sqrt(dot_hi(d, d)), sqrt(dot_hi(s, s)))));
}

template <class S>
class Distance : public ::testing::Test {};
TYPED_TEST_SUITE(Distance, rot_test::ScalarTypes, rot_test::ScalarNames);

TYPED_TEST(Distance, quarterAndHalfTurnsAreAtTheirAngles) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  const Q id = Q::identity();
  const Q half_x{S(0), S(1), S(0), S(0)};
  EXPECT_LE(rot_test::rel_err_u(rot::angular_distance(id, half_x), oracle::pi()), distance_tolerance<S>());
  EXPECT_EQ(rot::angular_distance(half_x, Q(-half_x)), S(0));  // q ≡ −q, exactly
  EXPECT_EQ(rot::angular_distance(id, id), S(0));
  const S quarter = S(rot::pi<S>() / S(2));
  for (int k = 0; k < 3; ++k) {
    rot::Vec3<S> a{S(0), S(0), S(0)};
    (k == 0 ? a.x : k == 1 ? a.y : a.z) = S(1);
    const Q q = rot::from_axis_angle_unit(a, quarter);
    EXPECT_LE(rot_test::rel_err_u(rot::angular_distance(id, q), mp(oracle::pi() / mp(2))), distance_tolerance<S>() + 2);
    EXPECT_LE(rot_test::rel_err_u(rot::rotation_angle(q), mp(oracle::pi() / mp(2))), distance_tolerance<S>() + 2);
    const rot::Mat3<S> m = rot::to_matrix(q);
    EXPECT_LE(rot_test::rel_err_u(rot::rotation_angle(m), mp(oracle::pi() / mp(2))), distance_tolerance<S>() + 4);
    EXPECT_LE(rot_test::rel_err_u(rot::angular_distance(rot::Mat3<S>::identity(), m), mp(oracle::pi() / mp(2))),
              distance_tolerance<S>() + 4);  // + the matrix's own ≤ 4u entries (quarter turn)
  }
  // An exact half-turn matrix: angle π.
  const rot::Mat3<S> hz{{{S(-1), S(0), S(0)}, {S(0), S(-1), S(0)}, {S(0), S(0), S(1)}}};
  EXPECT_LE(rot_test::rel_err_u(rot::angular_distance(rot::Mat3<S>::identity(), hz), oracle::pi()), distance_tolerance<S>());
  EXPECT_LE(rot_test::rel_err_u(rot::rotation_angle(hz), oracle::pi()), distance_tolerance<S>());
  EXPECT_TRUE(rot::same_rotation(half_x, Q(-half_x)));
  EXPECT_FALSE(rot::same_rotation(half_x, id));
}

// Pairs of rotations 1e-1 … 1e-12 apart (and, for the wider types, 1e-16 and 1e-30): q0
// uniform random, q1 = q0 · exp(δ n / 2) rounded to S from 256 bits. The oracle is the
// exact distance of the two rounded inputs. Also with the inputs scaled by 3 and by 1e-3
// (non-unit: the distance is between their rotations) and with q1 negated.
TYPED_TEST(Distance, closeRotationsKeepRelativeAccuracyAgainstMpfr) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  std::mt19937_64 rng(20261214);
  std::vector<double> separations = {1e-1, 1e-4, 1e-8, 1e-12};
  if (std::numeric_limits<S>::digits > 53) separations.insert(separations.end(), {1e-16, 1e-30});
  double worst = 0, worst_at_1e12 = 0, worst_matrix = 0;
  int measured = 0;
  for (double delta : separations) {
    for (int trial = 0; trial < 50; ++trial) {
      const Q q0 = rot::random_rotation<S>(rng);
      const rot::Vec3<S> n = rot::random_unit_vector<S>(rng);
      const rot::Quaternion<mp> step = oracle::quaternion(to_mp(n), mp(delta));
      const Q q1 = rot_test::from_mp<S>(oracle::mul(to_mp(q0), step));
      for (int variant = 0; variant < 4; ++variant) {
        const S c = variant == 1 ? S(3) : variant == 2 ? S(S(1) / S(1000)) : S(1);
        const Q a = c * q0;
        const Q b = variant == 3 ? Q(-q1) : Q(c * q1);
        const mp exact = exact_distance(to_hi(a), to_hi(b));
        const S got = rot::angular_distance(a, b);
        if (exact == mp(0)) {  // q1 rounded to q0 (float at 1e-12): the distance must be 0
          EXPECT_EQ(got, S(0));
          continue;
        }
        const double e = rot_test::rel_err_u(got, exact);
        EXPECT_LE(e, distance_tolerance<S>()) << "delta " << delta << " variant " << variant;
        worst = std::max(worst, e);
        if (delta == 1e-12) worst_at_1e12 = std::max(worst_at_1e12, e);
        ++measured;
      }
      // Matrices: the oracle is the distance of the polar factors of the rounded matrices
      // (their rotations; oracle::nearest_rotation, by Jacobi's eigen-decomposition of MᵀM,
      // not the library's Newton iteration), the angle of P0ᵀP1 by atan2 of its axial vector
      // and trace, in mp. Relative error ≤ kDistance plus the
      // matrices' non-orthogonality, which enters the skew part only at O(u·θ) (the
      // symmetric part of each matrix's polar factor H cancels from the skew part to first
      // order): + 4u.
      const rot::Mat3<S> m0 = rot::to_matrix(q0), m1 = rot::to_matrix(q1);
      const mp exact_m = oracle::angular_distance(oracle::nearest_rotation(rot_test::to_mp(m0)), oracle::nearest_rotation(rot_test::to_mp(m1)));
      if (exact_m == mp(0)) continue;
      const double em = rot_test::rel_err_u(rot::angular_distance(m0, m1), exact_m);
      EXPECT_LE(em, distance_tolerance<S>() + 4) << "matrix, delta " << delta;
      worst_matrix = std::max(worst_matrix, em);
    }
  }
  const std::string name = rot_test::scalar_name<S>();
  rot_test::report_measured("angular_distance(quaternion), max rel err over all separations (1e-1..1e-12; 1e-16, 1e-30 for the wider types)", name, worst);
  rot_test::report_measured("angular_distance(quaternion) at 1e-12 apart, max rel err", name, worst_at_1e12);
  rot_test::report_measured("angular_distance(matrix), max rel err", name, worst_matrix);
  EXPECT_GT(measured, 0);
}

// The alternatives the design rejected, measured in double at 1e-12 apart (printed for the
// report, asserted only to be as bad as the analysis says, so that the comparison is real):
// 2·acos(|q0·q1|) has an absolute error ~√u; Kahan's 2·atan2(|q0 − q1|, |q0 + q1|) on the
// rounded inputs ignores that they are not exactly unit (relative error ~u/θ); normalizing
// first in double adds a rounding of ~u to each component (again ~u/θ).
TEST(DistanceAlternatives, rejectedFormulasLoseRelativeAccuracyAt1e12) {
  using S = double;
  using Q = rot::Quaternion<S>;
  std::mt19937_64 rng(7);
  double acos_worst = 0, kahan_worst = 0, normalized_worst = 0, ours = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Q q0 = rot::random_rotation<S>(rng);
    const rot::Vec3<S> n = rot::random_unit_vector<S>(rng);
    const Q q1 = rot_test::from_mp<S>(oracle::mul(to_mp(q0), oracle::quaternion(to_mp(n), mp(1e-12))));
    const mp exact = exact_distance(to_hi(q0), to_hi(q1));
    const S d = rot::dot(q0, q1);
    acos_worst = std::max(acos_worst, rot_test::rel_err_u(S(2 * std::acos(std::min(1.0, std::abs(d)))), exact));
    const Q b = d < 0 ? Q(-q1) : q1;
    kahan_worst = std::max(kahan_worst, rot_test::rel_err_u(S(4 * std::atan2(rot::norm(Q(q0 - b)), rot::norm(Q(q0 + b)))), exact));
    const Q na = rot::normalize(q0), nb = rot::normalize(b);
    normalized_worst = std::max(normalized_worst, rot_test::rel_err_u(S(4 * std::atan2(rot::norm(Q(na - nb)), rot::norm(Q(na + nb)))), exact));
    ours = std::max(ours, rot_test::rel_err_u(rot::angular_distance(q0, q1), exact));
  }
  rot_test::report_measured("rejected 2 acos|q0.q1| at 1e-12, max rel err", "double", acos_worst);
  rot_test::report_measured("rejected 4 atan2(|q0-q1|,|q0+q1|) at 1e-12, max rel err", "double", kahan_worst);
  rot_test::report_measured("rejected normalize-then-Kahan at 1e-12, max rel err", "double", normalized_worst);
  rot_test::report_measured("angular_distance at 1e-12, max rel err", "double", ours);
  EXPECT_GT(kahan_worst, 100.0);  // ~u/θ = 1e12·… in u: orders of magnitude above ours
  EXPECT_GT(normalized_worst, 100.0);
  EXPECT_LE(ours, kDistance);
}

// ---- orthonormalization --------------------------------------------------------------

template <class S>
rot::Mat3<S> perturbed(const rot::Mat3<S>& m, std::mt19937_64& rng, const S& size) {
  rot::Mat3<S> r = m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = S(r.m[i][j] + size * S(S(2) * rot::uniform_01<S>(rng) - S(1)));
  return r;
}

// Orthonormality after either method, ‖RᵀR − I‖_F ≤ kOrthonormal u: each entry of RᵀR is a
// 3-term dot product of unit-length columns (≤ 3u each, γ₃), the columns themselves unit to
// ~2u (a sqrt and a division), 9 entries in the Frobenius norm (×3): (3 + 2·2)·3 ≈ 21 → 24.
constexpr double kOrthonormal = 24;

TYPED_TEST(Distance, nearestRotationAndGramSchmidtRestoreARotation) {
  using S = TypeParam;
  std::mt19937_64 rng(99);
  const S u = rot_test::unit_roundoff<S>();
  const S size = S(S(1) / S(1000));
  double worst_polar = 0, worst_gs = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const rot::Mat3<S> r = rot::to_matrix(rot::random_rotation<S>(rng));
    const rot::Mat3<S> m = perturbed(r, rng, size);
    const rot::Mat3<S> p = rot::nearest_rotation(m);
    const rot::Mat3<S> g = rot::gram_schmidt(m);
    const double dp = static_cast<double>(S(rot::orthogonality_defect(p) / u));
    const double dg = static_cast<double>(S(rot::orthogonality_defect(g) / u));
    EXPECT_LE(dp, kOrthonormal);
    EXPECT_LE(dg, kOrthonormal);
    EXPECT_GT(rot::determinant(p), S(0));
    EXPECT_GT(rot::determinant(g), S(0));
    worst_polar = std::max(worst_polar, dp);
    worst_gs = std::max(worst_gs, dg);
    // The polar factor against the oracle's M (MᵀM)^{-1/2} (Jacobi, not the library's Newton
    // iteration): entries within kOrthonormal u (the polar factor is well-conditioned for a
    // matrix near a rotation: its condition is ~1/σ_min ≈ 1).
    EXPECT_LE(rot_test::abs_err_u(p, oracle::nearest_rotation(to_mp(m))), kOrthonormal);
    // Gram–Schmidt keeps the direction of column 0.
    const rot::Vec3<S> c0 = m.col(0);
    EXPECT_LE(rot_test::abs_err_u(g.col(0), to_mp(rot::Vec3<S>(c0 / rot::norm(c0)))), 4.0);
  }
  rot_test::report_measured("nearest_rotation orthogonality defect (1e-3 perturbation), max", rot_test::scalar_name<S>(), worst_polar);
  rot_test::report_measured("gram_schmidt orthogonality defect (1e-3 perturbation), max", rot_test::scalar_name<S>(), worst_gs);
  // Known answers: the polar factor of a positive diagonal matrix is I, of R·H (H
  // symmetric positive definite) is R; scaling does not matter.
  const rot::Mat3<S> d{{{S(2), S(0), S(0)}, {S(0), S(3), S(0)}, {S(0), S(0), S(4)}}};
  EXPECT_LE(rot_test::abs_err_u(rot::nearest_rotation(d), to_mp(rot::Mat3<S>::identity())), kOrthonormal);
  const rot::Mat3<S> rz{{{S(0), S(-1), S(0)}, {S(1), S(0), S(0)}, {S(0), S(0), S(1)}}};  // quarter turn about z
  const rot::Mat3<S> h{{{S(2), S(1), S(0)}, {S(1), S(3), S(1)}, {S(0), S(1), S(4)}}};     // SPD
  EXPECT_LE(rot_test::abs_err_u(rot::nearest_rotation(rot::Mat3<S>(rz * h)), to_mp(rz)), kOrthonormal);
  EXPECT_LE(rot_test::abs_err_u(rot::nearest_rotation(rot::Mat3<S>(S(1000) * rz)), to_mp(rz)), kOrthonormal);
  EXPECT_EQ(rot::gram_schmidt(rz), rz);  // already orthonormal with exact entries: unchanged
  EXPECT_EQ(rot::rotation_defect(rz), S(0));
}

using rot_test::message_of;

TYPED_TEST(Distance, invalidInputsThrowNamingTheProblem) {
  using S = TypeParam;
  using Q = rot::Quaternion<S>;
  using M = rot::Mat3<S>;
  const Q zero{S(0), S(0), S(0), S(0)};
  const S nan = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(message_of([&] { rot::angular_distance(zero, Q::identity()); }), "angular_distance: quaternion is zero");
  EXPECT_EQ(message_of([&] { rot::angular_distance(Q::identity(), Q{S(1), nan, S(0), S(0)}); }),
            "angular_distance: quaternion has a non-finite component");
  const M reflection{{{S(1), S(0), S(0)}, {S(0), S(1), S(0)}, {S(0), S(0), S(-1)}}};
  EXPECT_EQ(message_of([&] { rot::nearest_rotation(reflection); }),
            "nearest_rotation: determinant is negative (det = -1, a reflection), no nearest rotation");
  const M singular{{{S(1), S(2), S(3)}, {S(2), S(4), S(6)}, {S(0), S(0), S(1)}}};
  EXPECT_EQ(message_of([&] { rot::nearest_rotation(singular); }).rfind("nearest_rotation: matrix is singular", 0), 0u);
  EXPECT_EQ(message_of([&] { rot::nearest_rotation(M::zero()); }), "nearest_rotation: matrix is zero (no rotation)");
  M with_nan;
  with_nan.m[2][0] = nan;
  EXPECT_EQ(message_of([&] { rot::nearest_rotation(with_nan); }), "nearest_rotation: matrix entry (2, 0) is not finite");
  EXPECT_EQ(message_of([&] { rot::gram_schmidt(singular); }),
            "gram_schmidt: columns are linearly dependent (no rotation)");
  EXPECT_EQ(message_of([&] { rot::gram_schmidt(reflection); }),
            "gram_schmidt: columns are left-handed (det < 0, a reflection)");
  const S tol = S(S(1) / S(1000000));
  const M sheared{{{S(1), S(1) / S(10), S(0)}, {S(0), S(1), S(0)}, {S(0), S(0), S(1)}}};
  EXPECT_EQ(message_of([&] { rot::require_rotation(sheared, tol, "rotcheck convert"); }),
            "rotcheck convert: matrix is not orthonormal (|R^T R - I|_F = 0.142 exceeds the tolerance 1e-06)");
  EXPECT_EQ(message_of([&] { rot::require_rotation(with_nan, tol, "input"); }), "input: matrix entry (2, 0) is not finite");
  EXPECT_EQ(message_of([&] { rot::require_rotation(M::identity(), tol, "input"); }), "(no exception)");
  // A reflection is orthonormal; its determinant names the problem.
  EXPECT_EQ(message_of([&] { rot::require_rotation(reflection, tol, "input"); }),
            "input: matrix determinant is -1, not 1 (tolerance 1e-06); it is a reflection");
}

}  // namespace

// Rotation laws (C15–C17): norm preservation, the four ways of rotating a vector agree,
// composition order against matrices, q ≡ −q, the angle 2Φ, R orthonormal with det +1.
#pragma once

#include <rot/axis_angle.hpp>
#include <rot/distance.hpp>
#include <rot/convert.hpp>
#include <rot/matrix.hpp>
#include <rot/orthonormalize.hpp>
#include <rot/quaternion.hpp>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"

namespace rot_props::rotation {

using rot::Mat3;
using rot::Quaternion;
using rot::Vec3;

// |q|² − 1 of the generated input, measured exactly: non-unit inputs rotate with a known
// extra error (tolerances.hpp, unit_defect_*).
template <class S>
double unit_defect_eps(const Quaternion<S>& q) {
  return ref::in_u<S>(abs(ref::norm2(ref::promote(q)) - 1));
}

// C16: v' = q(0 + v)q* rotates v — the sandwich, the cheap form, the matrix and Rodrigues
// all agree with the oracle, and |v'| = |v| (norm preservation).
template <class S, class Impl = RotImpl>
void rotationFormsAgreeAndPreserveNorm() {
  const auto q = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(q.regime);
  const ref::V exact = ref::rotate(ref::promote(q.q), ref::promote(v.v));
  const ref::O nv = ref::vnorm(ref::promote(v.v));
  if (nv == 0) {  // the zero vector: every form gives zero, exactly
    RC_TAG("zero vector");
    const Vec3<S> zero{};
    require(Impl::rotate_sandwich(q.q, v.v) == zero && Impl::rotate_fast(q.q, v.v) == zero && Impl::rotate(q.q, v.v) == zero &&
                Vec3<S>(Impl::to_matrix(q.q) * v.v) == zero,
            "a rotation of the zero vector is not 0");
    return;
  }
  const double defect = unit_defect_eps(q.q);
  require_within<S>(ref::in_u<S>(ref::diff(Impl::rotate_sandwich(q.q, v.v), exact) / nv), tol::rotate_sandwich + tol::unit_defect_sandwich * defect, "rotate_sandwich");
  require_within<S>(ref::in_u<S>(ref::diff(Impl::rotate_fast(q.q, v.v), exact) / nv), tol::rotate_fast + tol::unit_defect_fast * defect, "rotate_fast");
  require_within<S>(ref::in_u<S>(ref::diff(Impl::rotate(q.q, v.v), exact) / nv), tol::rotate_compensated<S>() + tol::unit_defect_fast * defect,
                    "rotate(q, v)");
  const Mat3<S> r = Impl::to_matrix(q.q);
  require_within<S>(ref::in_u<S>(ref::diff(Vec3<S>(r * v.v), exact) / nv), tol::matrix_rotate, "R v");
  require_within<S>(ref::in_u<S>(ref::diff(Impl::rotate(r, v.v), exact) / nv), tol::matrix_rotate, "rotate(R, v)");
  // |Rv| = |v|: implied by the above to within the same bound; checked directly as well.
  const ref::O n_out = ref::vnorm(ref::promote(Impl::rotate(q.q, v.v)));
  require_within<S>(ref::in_u<S>(abs(n_out - nv) / nv), 1.8 * (tol::rotate_fast + tol::unit_defect_fast * defect), "|q v q*| - |v|");
}

// C17: applying Q1 then Q2 is the rotation Q2·Q1, and its matrix is R2·R1 (in that order).
template <class S, class Impl = RotImpl>
void compositionAppliesTheRightFactorFirst() {
  const auto q1 = *gen_rotation<S>(), q2 = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(q1.regime);
  const ref::Q Q1 = ref::promote(q1.q), Q2 = ref::promote(q2.q);
  const ref::M exact = ref::mmul(ref::matrix(Q2), ref::matrix(Q1));
  // The quaternion product: to_matrix(Q2 Q1) = R2 R1 (exact matrix product of the oracle).
  const Quaternion<S> q21 = Impl::compose(q2.q, q1.q);
  const double d1 = unit_defect_eps(q1.q), d2 = unit_defect_eps(q2.q);
  // compose's product error (2ε) moves to_matrix by ≤ 2·2ε·2 (∂R/∂q ≤ 2 per component,
  // two components per entry), plus to_matrix's own error; the inputs' non-unit parts
  // are divided out by to_matrix (exact normalization in the oracle is the same).
  require_within<S>(ref::in_u<S>(ref::diff(Impl::to_matrix(q21), exact)), tol::to_matrix + 4 * tol::product, "to_matrix(compose(q2, q1))");
  // The matrix product in the library's order.
  const Mat3<S> r21 = Impl::compose(Impl::to_matrix(q2.q), Impl::to_matrix(q1.q));
  // Each entry: 3-term sums (γ_3 = 1.5ε) and both factors' entry errors through unit rows
  // (√3·4.5ε each).
  require_within<S>(ref::in_u<S>(ref::diff(r21, exact)), 1.5 + 2 * 1.74 * tol::to_matrix, "compose(R2, R1)");
  require(Impl::compose(Impl::to_matrix(q2.q), Impl::to_matrix(q1.q)) == Mat3<S>(Impl::to_matrix(q2.q) * Impl::to_matrix(q1.q)), "compose(A, B) != A*B");
  // Rotating twice equals rotating by the composition.
  const ref::O nv = ref::vnorm(ref::promote(v.v));
  const Vec3<S> twice = Impl::rotate(q2.q, Impl::rotate(q1.q, v.v));
  if (nv == 0) {  // the zero vector stays zero, exactly
    require(twice == Vec3<S>{}, "rotate(q2, rotate(q1, 0)) != 0");
    return;
  }
  const ref::V ev = ref::mvec(exact, ref::promote(v.v));
  require_within<S>(ref::in_u<S>(ref::diff(twice, ev) / nv), 2 * tol::rotate_fast + tol::unit_defect_fast * (d1 + d2) + 0.01, "rotate(q2, rotate(q1, v))");
}

// C16: q and −q are the same rotation — the same matrix and the same rotated vector, exactly.
template <class S, class Impl = RotImpl>
void negatedQuaternionIsTheSameRotation() {
  const auto q = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(q.regime);
  const Quaternion<S> m = -q.q;
  require(Impl::to_matrix(m) == Impl::to_matrix(q.q), "to_matrix(-q) != to_matrix(q)");
  require(Impl::rotate_fast(m, v.v) == Impl::rotate_fast(q.q, v.v), "rotate_fast(-q) != rotate_fast(q)");
  require(Impl::rotate_sandwich(m, v.v) == Impl::rotate_sandwich(q.q, v.v), "rotate_sandwich(-q) != rotate_sandwich(q)");
}

// C15, C16: (cos Φ, sin Φ N) rotates by 2Φ about N: from_axis_angle_unit(N, θ) is
// (cos θ/2, sin θ/2 N), and its matrix is the oracle's elementary rotation about N.
template <class S, class Impl = RotImpl>
void quaternionOfHalfAngleRotatesByTheAngle() {
  const auto a = *gen_angle<S>();
  const Ints4 ai = *gen_axis_ints(4);
  RC_TAG(a.regime);
  const Vec3<S> n = unit_of(Vec3<S>{S(ai.a), S(ai.b), S(ai.c)});
  const Quaternion<S> q = Impl::from_axis_angle_unit(n, a.angle);
  const ref::O half = rot_props::promote(a.angle) / 2;
  const ref::V N = ref::promote(n);
  const ref::Q exact{cos(half), sin(half) * N.x, sin(half) * N.y, sin(half) * N.z};
  require_within<S>(ref::in_u<S>(ref::diff(q, exact)), tol::from_axis_angle + tol::trig<S>(static_cast<double>(a.angle) / 2), "from_axis_angle_unit");
  // The rotation of a vector perpendicular to N turns it by θ: cos θ = v·Rv/|v|², and
  // sin θ N = v × Rv / |v|² (oracle, from the library's rotation of the exact input).
  const ref::V p = ref::vcross(N, ref::V{N.y + 1, N.z - 2, N.x + 3});
  const ref::O np = ref::vnorm(p);
  if (np == 0) return;
  const Vec3<S> v{static_cast<S>(p.x), static_cast<S>(p.y), static_cast<S>(p.z)};
  const ref::V V = ref::promote(v), RV = ref::promote(Impl::rotate(q, v));
  const ref::O nV2 = ref::vdot(V, V);
  const ref::O c = ref::vdot(V, RV) / nV2;
  const ref::O s = ref::vdot(ref::vcross(V, RV), ref::unit(ref::Q{0, N.x, N.y, N.z}).vec().x == 0 ? N : N) / nV2;
  const ref::O t = 2 * half;
  // The rotated vector's error (rotate_fast + defect of q, |q|²−1 ≤ 2·from_axis_angle),
  // plus v's own rounding off the plane ⟂ N (ε/2 relative, which changes c and s by ≤ ε).
  const double bound = tol::rotate_fast + tol::unit_defect_fast * unit_defect_eps(q) + 1.0;
  require_within<S>(ref::in_u<S>(abs(c - cos(t))), bound, "cos of the rotation angle");
  require_within<S>(ref::in_u<S>(abs(s - sin(t))), bound, "sin of the rotation angle");
}

// C16: the unit form (to_matrix_unit, no division by |q|²) of a unit quaternion is its
// rotation matrix to within rounding plus the input's own norm defect |q|² − 1 (a uniform
// scale of the matrix), in every regime of the rotation generator.
template <class S, class Impl = RotImpl>
void unitMatrixFormIsAccurate() {
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const double bound = tol::to_matrix_unit + unit_defect_eps(q.q);
  require_within<S>(ref::in_u<S>(ref::diff(Impl::to_matrix_unit(q.q), ref::matrix(ref::promote(q.q)))), bound, "to_matrix_unit(q)");
}

// C16: the rotation matrix of any non-zero q is orthonormal with determinant +1, and equals
// the oracle's matrix of q/|q| (to_matrix divides by |q|²).
template <class S, class Impl = RotImpl>
void matrixIsOrthonormalWithDeterminantOne() {
  const bool unit = *rc::gen::arbitrary<bool>();
  Quaternion<S> q;
  std::string regime;
  if (unit) {
    const auto r = *gen_rotation<S>();
    q = r.q;
    regime = r.regime;
  } else {
    const auto r = *gen_quaternion<S>(squarable_exponent_max<S>());
    if (r.q == Quaternion<S>{S(0), S(0), S(0), S(0)}) return;
    q = r.q;
    regime = "non-unit " + r.regime;
  }
  RC_TAG(regime);
  const Mat3<S> r = Impl::to_matrix(q);
  const ref::M R = ref::promote(r);
  require_within<S>(ref::in_u<S>(ref::diff(r, ref::matrix(ref::promote(q)))), tol::to_matrix, "to_matrix(q)");
  ref::M rtr = ref::mmul(ref::M{{{R.m[0][0], R.m[1][0], R.m[2][0]}, {R.m[0][1], R.m[1][1], R.m[2][1]}, {R.m[0][2], R.m[1][2], R.m[2][2]}}}, R);
  ref::O f = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const ref::O d = rtr.m[i][j] - (i == j ? 1 : 0);
      f += d * d;
    }
  require_within<S>(ref::in_u<S>(sqrt(f)), tol::orthogonality, "||R^T R - I||_F");
  const ref::O det = R.m[0][0] * (R.m[1][1] * R.m[2][2] - R.m[1][2] * R.m[2][1]) - R.m[0][1] * (R.m[1][0] * R.m[2][2] - R.m[1][2] * R.m[2][0]) +
                     R.m[0][2] * (R.m[1][0] * R.m[2][1] - R.m[1][1] * R.m[2][0]);
  require_within<S>(ref::in_u<S>(abs(det - 1)), tol::determinant, "det R - 1");
  // The library's own transpose is the inverse, exactly a transpose.
  const Mat3<S> t = Impl::inverse(r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) require(t.m[i][j] == r.m[j][i], "inverse(R) is not R^T");
}

// The geodesic distance between rotations (C20's speed, C29): angular_distance(a, b) is the
// angle of a* b in [0, π] (q ≡ −q), accurate relative to itself even for rotations 1e-12
// apart or closer (an acos of the dot product, or the plain product a* b, is not); the matrix
// rotation_angle agrees with the quaternion's.
template <class S, class Impl = RotImpl>
void angularDistanceIsAccurateRelativeToTheAngle() {
  const auto a = *gen_rotation<S>();
  const bool close = *rc::gen::arbitrary<bool>();
  Quaternion<S> b;
  std::string regime;
  if (close) {
    const auto d = *gen_rotation_tiny<S>();
    b = unit_of(Quaternion<S>(a.q * d.q));
    regime = "nearly identical rotations";
  } else {
    const auto r = *gen_rotation<S>();
    b = r.q;
    regime = r.regime;
  }
  if (*rc::gen::arbitrary<bool>()) b = -b;
  RC_TAG(regime);
  const ref::O exact = ref::distance(ref::promote(a.q), ref::promote(b));
  const S got = Impl::angular_distance(a.q, b);
  const ref::O g = rot_props::promote(got);
  require(rot::is_finite(got) && g >= 0, "angular_distance NaN or negative");
  if (exact == 0) {
    require(g <= 4 * rot_props::promote(std::numeric_limits<S>::epsilon()), "angular_distance of equal rotations is not ~0");
  } else {
    const double floor = ref::in_u<S>(ref::O(1)) == 0 ? 0.0 : static_cast<double>(rot_props::promote(std::numeric_limits<S>::epsilon()) / exact);
    require_within<S>(ref::in_u<S>(abs(g - exact) / exact), tol::angular_distance_for<S>() + tol::angular_distance_floor * std::min(floor, 1e300), "angular_distance relative");
  }
  const ref::O angle = ref::angle(ref::promote(a.q));
  require_within<S>(ref::in_u<S>(abs(rot_props::promote(S(Impl::rotation_angle(Impl::to_matrix(a.q)))) - angle)), tol::matrix_rotation_angle, "rotation_angle(R)");
  if (angle != 0)
    require_within<S>(ref::in_u<S>(abs(rot_props::promote(S(Impl::rotation_angle(a.q))) - angle) / angle), tol::axis_angle_angle_for<S>(), "rotation_angle(q) relative");
}

// ---- re-orthonormalization (orthonormalize.hpp) ----------------------------------------------
template <class S>
struct MatrixCase {
  Mat3<S> m;
  std::string regime;
  std::string recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const MatrixCase<S>& c) {
  os << c.regime << " [" << c.recipe << "] M = (";
  for (int i = 0; i < 3; ++i) os << (i ? "; " : "") << show_scalar(c.m.m[i][0]) << ", " << show_scalar(c.m.m[i][1]) << ", " << show_scalar(c.m.m[i][2]);
  return os << ")";
}

// A matrix near a rotation: the oracle's matrix of a generated rotation, rounded to S, plus
// a perturbation k/128·2^-e per entry (|k| ≤ 128) — none (a rounded rotation), drift
// (e from digits/2 to digits + 4) or a large perturbation (e from 3 to 12, ≤ 1/8 per entry,
// ‖E‖_F ≤ 3/8, so σ_min ≥ 5/8 and det > 0) — times 2^j, |j| ≤ 4.
template <class S>
rc::Gen<MatrixCase<S>> gen_matrix_near_rotation() {
  return rc::gen::exec([] {
    const auto r = *gen_rotation<S>();
    const int kind = *rc::gen::weightedElement<int>({{1, 0}, {2, 1}, {3, 2}});
    const int digits = std::numeric_limits<S>::digits;
    const int e = kind == 1 ? *rc::gen::inRange(digits / 2, digits + 5) : *rc::gen::inRange(3, 13);
    const int j = *rc::gen::inRange(-4, 5);
    const ref::M R = ref::matrix(ref::promote(r.q));
    Mat3<S> m;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int k = kind == 0 ? 0 : *rc::gen::inRange(-128, 129);
        m.m[a][b] = ldexp_s(S(static_cast<S>(R.m[a][b]) + ldexp_s(S(k), -7 - e)), j);
      }
    const char* regime = kind == 0 ? "rounded rotation" : kind == 1 ? "drifted rotation (perturbation ~ sqrt(eps) or less)" : "perturbed rotation (up to 1/8 per entry)";
    return MatrixCase<S>{m, regime, r.recipe + " e=" + std::to_string(e) + " scale 2^" + std::to_string(j)};
  });
}

inline ref::O mdet(const ref::M& a) {
  return a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) - a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
         a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]);
}
inline ref::M mtranspose(const ref::M& a) {
  return ref::M{{{a.m[0][0], a.m[1][0], a.m[2][0]}, {a.m[0][1], a.m[1][1], a.m[2][1]}, {a.m[0][2], a.m[1][2], a.m[2][2]}}};
}
// ‖AᵀA − I‖_F and ‖A − B‖²_F in the oracle.
inline ref::O orthogonality_defect(const ref::M& a) {
  const ref::M g = ref::mmul(mtranspose(a), a);
  ref::O f = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f += (g.m[i][j] - (i == j ? 1 : 0)) * (g.m[i][j] - (i == j ? 1 : 0));
  return sqrt(f);
}
inline ref::O frobenius2(const ref::M& a, const ref::M& b) {
  ref::O f = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f += (a.m[i][j] - b.m[i][j]) * (a.m[i][j] - b.m[i][j]);
  return f;
}
// The oracle's orthogonal polar factor of M (det M > 0: the nearest rotation), by the plain
// Newton iteration X ← (X + X^{−T})/2 in 532 bits (Higham 1986), X^{−T} = cof(X)/det X, until
// the step is below 1e-140; independent of the library's scaled iteration in S.
inline ref::M oracle_polar_factor(const ref::M& m) {
  ref::M x = m;
  for (int k = 0; k < 200; ++k) {
    const ref::V c0{x.m[0][0], x.m[1][0], x.m[2][0]}, c1{x.m[0][1], x.m[1][1], x.m[2][1]}, c2{x.m[0][2], x.m[1][2], x.m[2][2]};
    const ref::O d = mdet(x);
    const ref::V i0 = ref::vscale(1 / d, ref::vcross(c1, c2)), i1 = ref::vscale(1 / d, ref::vcross(c2, c0)), i2 = ref::vscale(1 / d, ref::vcross(c0, c1));
    const ref::M inv_t{{{i0.x, i1.x, i2.x}, {i0.y, i1.y, i2.y}, {i0.z, i1.z, i2.z}}};
    ref::M next;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) next.m[i][j] = (x.m[i][j] + inv_t.m[i][j]) / 2;
    const ref::O step = ref::mdiff(next, x);
    x = next;
    if (step < ref::O(1e-140)) break;
  }
  return x;
}
// σ_min and σ_mid of M from the oracle: the polar factor's H = QᵀM, whose eigenvalues are
// the singular values; σ_min + σ_mid ≥ tr H − λ_max(H) ≥ tr H − ‖H‖_F.
inline ref::O two_smallest_singular_values_bound(const ref::M& m, const ref::M& q) {
  const ref::M h = ref::mmul(mtranspose(q), m);
  ref::O f = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f += h.m[i][j] * h.m[i][j];
  return h.m[0][0] + h.m[1][1] + h.m[2][2] - sqrt(f);
}

// nearest_rotation(M) is the rotation nearest to M in the Frobenius norm: orthonormal with
// det +1, no rotation of a random sample near it (angles 2^-3 down to where the gain
// φ²(σ_min + σ_mid) is still 10⁴ε) is closer to M, and it is the oracle's polar factor, within
// a bound scaled by the factor's conditioning 2/(σ_min + σ_mid) (tolerances.hpp).
template <class S, class Impl = RotImpl>
void nearestRotationIsTheClosestRotation() {
  const auto c = *gen_matrix_near_rotation<S>();
  RC_TAG(c.regime);
  const ref::M M = ref::promote(c.m);
  const Mat3<S> q = Impl::nearest_rotation(c.m);
  const ref::M Q = ref::promote(q);
  require_within<S>(ref::in_u<S>(orthogonality_defect(Q)), tol::nearest_rotation_orthogonality, "nearest_rotation(M): ||Q^T Q - I||_F");
  require_within<S>(ref::in_u<S>(abs(mdet(Q) - 1)), tol::nearest_rotation_determinant, "nearest_rotation(M): det Q - 1");
  const ref::O f0 = frobenius2(M, Q);
  const int j_max = std::max(3, static_cast<int>(-std::log2(1e4 * static_cast<double>(std::numeric_limits<S>::epsilon())) / 2));
  for (int i = 0; i < 6; ++i) {
    const Ints4 a = *gen_axis_ints(4);
    const ref::O phi = ldexp(ref::O(1), -*rc::gen::inRange(3, j_max + 1));
    const ref::V n = ref::vscale(1 / ref::vnorm(ref::V{ref::O(a.a), ref::O(a.b), ref::O(a.c)}), ref::V{ref::O(a.a), ref::O(a.b), ref::O(a.c)});
    const ref::M turn = ref::matrix(ref::Q{cos(phi / 2), sin(phi / 2) * n.x, sin(phi / 2) * n.y, sin(phi / 2) * n.z});
    require(frobenius2(M, ref::mmul(Q, turn)) > f0, "nearest_rotation(M): a nearby rotation is closer to M");
  }
  const ref::M P = oracle_polar_factor(M);
  const ref::O scale = sqrt(frobenius2(M, ref::M{{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}}) / 3);  // ‖M‖_F/√3: the scale of the singular values
  const double conditioning = static_cast<double>(2 * scale / two_smallest_singular_values_bound(M, P));
  require_within<S>(ref::in_u<S>(ref::mdiff(Q, P)), tol::nearest_rotation * conditioning, "nearest_rotation(M) against the oracle's polar factor");
}

// gram_schmidt(M) orthonormalizes the columns in the order 0, 1, 2: orthonormal with det +1
// (M here has det > 0), column 0 is c0/|c0|, and each column is the oracle's classical
// Gram–Schmidt column (exact arithmetic), within a bound growing with |c_k|/|r_k| (r_k the
// part of c_k orthogonal to the previous columns; tolerances.hpp).
template <class S, class Impl = RotImpl>
void gramSchmidtOrthonormalizesTheColumnsInOrder() {
  const auto c = *gen_matrix_near_rotation<S>();
  RC_TAG(c.regime);
  const ref::M M = ref::promote(c.m);
  const Mat3<S> g = Impl::gram_schmidt(c.m);
  const ref::M G = ref::promote(g);
  require_within<S>(ref::in_u<S>(orthogonality_defect(G)), tol::gram_schmidt_orthogonality, "gram_schmidt(M): ||Q^T Q - I||_F");
  require_within<S>(ref::in_u<S>(abs(mdet(G) - 1)), tol::gram_schmidt_determinant, "gram_schmidt(M): det Q - 1");
  // The exact Gram–Schmidt columns.
  const ref::V c0{M.m[0][0], M.m[1][0], M.m[2][0]}, c1{M.m[0][1], M.m[1][1], M.m[2][1]}, c2{M.m[0][2], M.m[1][2], M.m[2][2]};
  const ref::V e0 = ref::vscale(1 / ref::vnorm(c0), c0);
  const ref::V r1 = ref::vadd(c1, ref::vscale(-ref::vdot(e0, c1), e0));
  const ref::V e1 = ref::vscale(1 / ref::vnorm(r1), r1);
  const ref::V r2 = ref::vadd(ref::vadd(c2, ref::vscale(-ref::vdot(e0, c2), e0)), ref::vscale(-ref::vdot(e1, c2), e1));
  const ref::V e2 = ref::vscale(1 / ref::vnorm(r2), r2);
  const double k1 = static_cast<double>(ref::vnorm(c1) / ref::vnorm(r1)), k2 = static_cast<double>(ref::vnorm(c2) / ref::vnorm(r2));
  const ref::V col[3] = {ref::V{G.m[0][0], G.m[1][0], G.m[2][0]}, ref::V{G.m[0][1], G.m[1][1], G.m[2][1]}, ref::V{G.m[0][2], G.m[1][2], G.m[2][2]}};
  auto vdiff = [](const ref::V& a, const ref::V& b) { return std::max({abs(a.x - b.x), abs(a.y - b.y), abs(a.z - b.z)}); };
  require_within<S>(ref::in_u<S>(vdiff(col[0], e0)), tol::gram_schmidt_column0, "gram_schmidt(M): column 0 against c0/|c0|");
  const double column1 = tol::gram_schmidt_column0 + tol::gram_schmidt_rejection * k1;
  require_within<S>(ref::in_u<S>(vdiff(col[1], e1)), column1, "gram_schmidt(M): column 1 against the exact Gram-Schmidt");
  const double column2 = tol::gram_schmidt_column0 + (tol::gram_schmidt_rejection + 1.74 * column1) * k2;
  require_within<S>(ref::in_u<S>(vdiff(col[2], e2)), column2, "gram_schmidt(M): column 2 against the exact Gram-Schmidt");
}

}  // namespace rot_props::rotation

// Rotation laws (C15–C17): norm preservation, the four ways of rotating a vector agree,
// composition order against matrices, q ≡ −q, the angle 2Φ, R orthonormal with det +1.
#pragma once

#include <rot/axis_angle.hpp>
#include <rot/distance.hpp>
#include <rot/convert.hpp>
#include <rot/matrix.hpp>
#include <rot/quaternion.hpp>

#include "../support/generators.hpp"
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
template <class S>
void rotationFormsAgreeAndPreserveNorm() {
  const auto q = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(q.regime);
  const ref::V exact = ref::rotate(ref::promote(q.q), ref::promote(v.v));
  const ref::O nv = ref::vnorm(ref::promote(v.v));
  if (nv == 0) return;
  const double defect = unit_defect_eps(q.q);
  require_within<S>(ref::in_u<S>(ref::diff(rot::rotate_sandwich(q.q, v.v), exact) / nv), tol::rotate_sandwich + tol::unit_defect_sandwich * defect, "rotate_sandwich");
  require_within<S>(ref::in_u<S>(ref::diff(rot::rotate_fast(q.q, v.v), exact) / nv), tol::rotate_fast + tol::unit_defect_fast * defect, "rotate_fast");
  require_within<S>(ref::in_u<S>(ref::diff(rot::rotate(q.q, v.v), exact) / nv), tol::rotate_fast + tol::unit_defect_fast * defect, "rotate(q, v)");
  const Mat3<S> r = rot::to_matrix(q.q);
  require_within<S>(ref::in_u<S>(ref::diff(Vec3<S>(r * v.v), exact) / nv), tol::matrix_rotate, "R v");
  require_within<S>(ref::in_u<S>(ref::diff(rot::rotate(r, v.v), exact) / nv), tol::matrix_rotate, "rotate(R, v)");
  // |Rv| = |v|: implied by the above to within the same bound; checked directly as well.
  const ref::O n_out = ref::vnorm(ref::promote(rot::rotate(q.q, v.v)));
  require_within<S>(ref::in_u<S>(abs(n_out - nv) / nv), 1.8 * (tol::rotate_fast + tol::unit_defect_fast * defect), "|q v q*| - |v|");
}

// C17: applying Q1 then Q2 is the rotation Q2·Q1, and its matrix is R2·R1 (in that order).
template <class S>
void compositionAppliesTheRightFactorFirst() {
  const auto q1 = *gen_rotation<S>(), q2 = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(q1.regime);
  const ref::Q Q1 = ref::promote(q1.q), Q2 = ref::promote(q2.q);
  const ref::M exact = ref::mmul(ref::matrix(Q2), ref::matrix(Q1));
  // The quaternion product: to_matrix(Q2 Q1) = R2 R1 (exact matrix product of the oracle).
  const Quaternion<S> q21 = rot::compose(q2.q, q1.q);
  const double d1 = unit_defect_eps(q1.q), d2 = unit_defect_eps(q2.q);
  // compose's product error (2ε) moves to_matrix by ≤ 2·2ε·2 (∂R/∂q ≤ 2 per component,
  // two components per entry), plus to_matrix's own error; the inputs' non-unit parts
  // are divided out by to_matrix (exact normalization in the oracle is the same).
  require_within<S>(ref::in_u<S>(ref::diff(rot::to_matrix(q21), exact)), tol::to_matrix + 4 * tol::product, "to_matrix(compose(q2, q1))");
  // The matrix product in the library's order.
  const Mat3<S> r21 = rot::compose(rot::to_matrix(q2.q), rot::to_matrix(q1.q));
  // Each entry: 3-term sums (γ_3 = 1.5ε) and both factors' entry errors through unit rows
  // (√3·4.5ε each).
  require_within<S>(ref::in_u<S>(ref::diff(r21, exact)), 1.5 + 2 * 1.74 * tol::to_matrix, "compose(R2, R1)");
  require(rot::compose(rot::to_matrix(q2.q), rot::to_matrix(q1.q)) == Mat3<S>(rot::to_matrix(q2.q) * rot::to_matrix(q1.q)), "compose(A, B) != A*B");
  // Rotating twice equals rotating by the composition.
  const ref::O nv = ref::vnorm(ref::promote(v.v));
  if (nv == 0) return;
  const ref::V ev = ref::mvec(exact, ref::promote(v.v));
  const Vec3<S> twice = rot::rotate(q2.q, rot::rotate(q1.q, v.v));
  require_within<S>(ref::in_u<S>(ref::diff(twice, ev) / nv), 2 * tol::rotate_fast + tol::unit_defect_fast * (d1 + d2) + 0.01, "rotate(q2, rotate(q1, v))");
}

// C16: q and −q are the same rotation — the same matrix and the same rotated vector, exactly.
template <class S>
void negatedQuaternionIsTheSameRotation() {
  const auto q = *gen_rotation<S>();
  const auto v = *gen_vector<S>();
  RC_TAG(q.regime);
  const Quaternion<S> m = -q.q;
  require(rot::to_matrix(m) == rot::to_matrix(q.q), "to_matrix(-q) != to_matrix(q)");
  require(rot::rotate_fast(m, v.v) == rot::rotate_fast(q.q, v.v), "rotate_fast(-q) != rotate_fast(q)");
  require(rot::rotate_sandwich(m, v.v) == rot::rotate_sandwich(q.q, v.v), "rotate_sandwich(-q) != rotate_sandwich(q)");
}

// C15, C16: (cos Φ, sin Φ N) rotates by 2Φ about N: from_axis_angle_unit(N, θ) is
// (cos θ/2, sin θ/2 N), and its matrix is the oracle's elementary rotation about N.
template <class S>
void quaternionOfHalfAngleRotatesByTheAngle() {
  const auto a = *gen_angle<S>();
  const Ints4 ai = *gen_axis_ints(4);
  RC_TAG(a.regime);
  const Vec3<S> n = unit_of(Vec3<S>{S(ai.a), S(ai.b), S(ai.c)});
  const Quaternion<S> q = rot::from_axis_angle_unit(n, a.angle);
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
  const ref::V V = ref::promote(v), RV = ref::promote(rot::rotate(q, v));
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

// C16: the rotation matrix of any non-zero q is orthonormal with determinant +1, and equals
// the oracle's matrix of q/|q| (to_matrix divides by |q|²).
template <class S>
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
  const Mat3<S> r = rot::to_matrix(q);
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
  const Mat3<S> t = rot::inverse(r);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) require(t.m[i][j] == r.m[j][i], "inverse(R) is not R^T");
}

// The geodesic distance between rotations (C20's speed, C29): angular_distance(a, b) is the
// angle of a* b in [0, π] (q ≡ −q), accurate relative to itself even for rotations 1e-12
// apart or closer (an acos of the dot product, or the plain product a* b, is not); the matrix
// rotation_angle agrees with the quaternion's.
template <class S>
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
  const S got = rot::angular_distance(a.q, b);
  const ref::O g = rot_props::promote(got);
  require(rot::is_finite(got) && g >= 0, "angular_distance NaN or negative");
  if (exact == 0) {
    require(g <= 4 * rot_props::promote(std::numeric_limits<S>::epsilon()), "angular_distance of equal rotations is not ~0");
  } else {
    const double floor = ref::in_u<S>(ref::O(1)) == 0 ? 0.0 : static_cast<double>(rot_props::promote(std::numeric_limits<S>::epsilon()) / exact);
    require_within<S>(ref::in_u<S>(abs(g - exact) / exact), tol::angular_distance_for<S>() + tol::angular_distance_floor * std::min(floor, 1e300), "angular_distance relative");
  }
  const ref::O angle = ref::angle(ref::promote(a.q));
  require_within<S>(ref::in_u<S>(abs(rot_props::promote(S(rot::rotation_angle(rot::to_matrix(a.q)))) - angle)), tol::matrix_rotation_angle, "rotation_angle(R)");
  if (angle != 0)
    require_within<S>(ref::in_u<S>(abs(rot_props::promote(S(rot::rotation_angle(a.q))) - angle) / angle), tol::axis_angle_angle_for<S>(), "rotation_angle(q) relative");
}

}  // namespace rot_props::rotation

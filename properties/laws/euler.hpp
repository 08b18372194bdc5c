// Euler angles (C1, C3, C28): Euler → matrix → Euler away from gimbal lock, every sequence
// (12 axis patterns × intrinsic/extrinsic), the stated ranges, and the gimbal-lock
// degeneracy: R(a, θ*, c) depends on a ± c only, the Jacobian loses rank at θ* with the
// smallest singular value vanishing like the distance, and matrix → Euler → matrix still
// reproduces the rotation at lock, flagged.
#pragma once

#include <rot/euler.hpp>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"

namespace rot_props::euler {

using rot::EulerAngles;
using rot::EulerSequence;
using rot::Mat3;
using rot::Quaternion;

inline rc::Gen<EulerSequence> gen_sequence() {
  return rc::gen::map(gen_pick(0, 23), [](int i) { return rot::all_euler_sequences()[static_cast<std::size_t>(i)]; });
}

// The oracle matrix of Euler angles (conventions.hpp): intrinsic ABC = R_A(a) R_B(b) R_C(c),
// extrinsic abc = R_C(c) R_B(b) R_A(a).
inline ref::M euler_matrix(const EulerSequence& seq, const ref::O& a, const ref::O& b, const ref::O& c) {
  const ref::M A = ref::axis_rotation(seq.axes[0], a), B = ref::axis_rotation(seq.axes[1], b), C = ref::axis_rotation(seq.axes[2], c);
  return seq.intrinsic ? ref::mmul(ref::mmul(A, B), C) : ref::mmul(ref::mmul(C, B), A);
}

// The singular middle angles in the oracle: {0, π} (proper) or {−π/2, π/2} (Tait–Bryan).
inline ref::O lock_angle(const EulerSequence& seq, int which) {
  if (rot::is_proper(seq)) return which == 0 ? ref::O(0) : ref::pi();
  return which == 0 ? -ref::pi() / 2 : ref::pi() / 2;
}

// Distance of the middle angle b from the nearer lock.
inline ref::O lock_distance(const EulerSequence& seq, const ref::O& b) {
  const ref::O d0 = abs(b - lock_angle(seq, 0)), d1 = abs(b - lock_angle(seq, 1));
  return d0 < d1 ? d0 : d1;
}

inline ref::O wrap(const ref::O& x) {
  const ref::O two_pi = 2 * ref::pi();
  return x - two_pi * round(x / two_pi);
}

template <class S>
struct EulerCase {
  EulerAngles<S> e;
  std::string regime;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const EulerCase<S>& c) {
  return os << c.regime << " " << rot::to_string(c.e.seq) << " (" << show_scalar(c.e.a) << ", " << show_scalar(c.e.b) << ", " << show_scalar(c.e.c) << ")";
}

// Angles k/2^12 (first and third in (−π, π)); the middle angle in one of three regimes:
// generic interior, exactly at lock (the singular value rounded to S), within 1e-10 of lock
// (offset k/256·2^-e, e ≥ 34, float e ≥ 14), or at a moderate distance 2^-e, e in [4, 20].
template <class S>
rc::Gen<EulerCase<S>> gen_euler(bool allow_lock) {
  return rc::gen::exec([allow_lock] {
    const EulerSequence seq = *gen_sequence();
    const S a = ldexp_s(S(*gen_symmetric(12867)), -12);
    const S c = ldexp_s(S(*gen_symmetric(12867)), -12);
    const int kind = allow_lock ? *rc::gen::weightedElement<int>({{3, 0}, {1, 1}, {1, 2}, {1, 3}}) : *rc::gen::weightedElement<int>({{3, 0}, {1, 3}});
    const int which = *gen_pick(0, 1);
    const S lock = static_cast<S>(lock_angle(seq, which));
    const S inward = (rot::is_proper(seq) ? (which == 0 ? S(1) : S(-1)) : (which == 0 ? S(1) : S(-1)));
    S b;
    std::string regime;
    if (kind == 0) {  // interior: lock + (1/8 + k/4096·(π − 1/4)) inward... simply a fraction of the range
      const int k = *rc::gen::inRange(1, 4096);
      const S width = rot::is_proper(seq) ? pi_s<S>() : pi_s<S>();
      b = S(lock + inward * S(S(1) / S(8) + S(S(k) / S(4096)) * S(width - S(1) / S(4))));
      regime = "middle angle generic";
    } else if (kind == 1) {
      b = lock;
      regime = "at gimbal lock";
    } else if (kind == 2) {
      // From 2^-34 (float: 2^-14, as 2^-34 is below half an ulp of pi/2 and pi) down past an
      // ulp of the lock; an offset that rounds to the lock in S is labelled so.
      const int e = *gen_pick(std::min(34, std::numeric_limits<S>::digits - 10), std::numeric_limits<S>::digits + 9);
      const int k = *gen_pick(1, 255);
      b = S(lock + inward * ldexp_s(S(k) / S(256), -e));
      regime = b == lock ? "at gimbal lock" : "within 1e-10 of gimbal lock";
    } else {
      const int e = *rc::gen::inRange(4, 21);
      b = S(lock + inward * ldexp_s(S(1), -e));
      regime = "near gimbal lock (2^-4..2^-20)";
    }
    EulerAngles<S> out;
    out.a = a;
    out.b = b;
    out.c = c;
    out.seq = seq;
    return EulerCase<S>{out, regime};
  });
}

template <class S>
double trig3(const EulerAngles<S>& e) {
  return tol::trig<S>(static_cast<double>(e.a)) + tol::trig<S>(static_cast<double>(e.b)) + tol::trig<S>(static_cast<double>(e.c));
}

// C1: the three successive rotations give the oracle's matrix, in the order of conventions.hpp,
// and to_quaternion gives the same rotation.
template <class S, class Impl = RotImpl>
void eulerAnglesComposeTheThreeRotations() {
  const auto c = *gen_euler<S>(true);
  RC_TAG(c.regime);
  RC_TAG(rot::to_string(c.e.seq));
  const ref::M exact = euler_matrix(c.e.seq, rot_props::promote(c.e.a), rot_props::promote(c.e.b), rot_props::promote(c.e.c));
  const double bound = tol::euler_forward + 2 * trig3(c.e);
  require_within<S>(ref::in_u<S>(ref::diff(Impl::to_matrix(c.e), exact)), bound, "to_matrix(EulerAngles)");
  require_within<S>(ref::in_u<S>(ref::diff(Impl::to_matrix(Impl::to_quaternion(c.e)), exact)), bound + tol::to_matrix + 4 * tol::product, "to_matrix(to_quaternion(EulerAngles))");
}

// C1: Euler → matrix → Euler returns the same angles away from gimbal lock, within the
// backward bound over the conditioning sin(distance to lock); the quaternion path as well.
template <class S, class Impl = RotImpl>
void eulerMatrixEulerReturnsTheAngles() {
  const auto c = *gen_euler<S>(false);
  RC_TAG(c.regime);
  const ref::O dist = lock_distance(c.e.seq, rot_props::promote(c.e.b));
  const double cond = static_cast<double>(1 / sin(dist));
  const double bound = (tol::euler_angles + 2 * trig3(c.e)) * cond;
  for (int path = 0; path < 2; ++path) {
    const EulerAngles<S> back = path == 0 ? Impl::to_euler(Impl::to_matrix(c.e), c.e.seq) : Impl::to_euler(Impl::to_quaternion(c.e), c.e.seq);
    const char* name = path == 0 ? "to_euler(to_matrix(e))" : "to_euler(to_quaternion(e))";
    require(!back.gimbal_lock, std::string(name) + " flagged gimbal lock away from it");
    require(back.seq == c.e.seq, "to_euler changed the sequence");
    require_within<S>(ref::in_u<S>(abs(wrap(rot_props::promote(back.a) - rot_props::promote(c.e.a)))), bound, std::string(name) + " first angle");
    require_within<S>(ref::in_u<S>(abs(rot_props::promote(back.b) - rot_props::promote(c.e.b))), bound, std::string(name) + " middle angle");
    require_within<S>(ref::in_u<S>(abs(wrap(rot_props::promote(back.c) - rot_props::promote(c.e.c)))), bound, std::string(name) + " third angle");
  }
}

// conventions.hpp ranges, and matrix → Euler → matrix reproduces every rotation (all regimes).
template <class S, class Impl = RotImpl>
void eulerAnglesAreInRangeAndReproduceTheRotation() {
  const auto q = *gen_rotation<S>();
  const EulerSequence seq = *gen_sequence();
  RC_TAG(q.regime);
  const EulerAngles<S> e = Impl::to_euler(q.q, seq);
  RC_CLASSIFY(e.gimbal_lock, "flagged gimbal lock");
  const ref::O pi = ref::pi();
  const ref::O a = rot_props::promote(e.a), b = rot_props::promote(e.b), c = rot_props::promote(e.c);
  const ref::O pis = rot_props::promote(pi_s<S>());
  const ref::O hi = pis > pi ? pis : pi;
  // (−π, π] in S: an outer angle may be −fl(π) (API.md, euler), so the test is ≥ −max(π, fl(π)).
  require(a >= -hi && a <= hi && c >= -hi && c <= hi, "first/third angle outside [-pi, pi]");
  if (rot::is_proper(seq)) require(b >= 0 && b <= hi, "proper middle angle outside [0, pi]");
  else require(b >= -hi / 2 && b <= hi / 2, "Tait-Bryan middle angle outside [-pi/2, pi/2]");
  const ref::M exact = ref::matrix(ref::promote(q.q));
  require_within<S>(ref::in_u<S>(ref::diff(Impl::to_matrix(e), exact)), tol::euler_backward + 2 * trig3(e), "to_matrix(to_euler(q))");
}

// C3, C28: at the singular middle angle θ*, R(a, θ*, c) depends only on a ± c: shifting a by
// d and c by ∓d leaves the library's matrix unchanged (to rounding).
template <class S, class Impl = RotImpl>
void atGimbalLockOnlyTheCombinationMatters() {
  const EulerSequence seq = *gen_sequence();
  const int which = *gen_pick(0, 1);
  RC_TAG(rot::to_string(seq));
  RC_TAG(rot::is_proper(seq) ? (which == 0 ? "lock at middle angle 0" : "lock at middle angle pi") : (which == 0 ? "lock at middle angle -pi/2" : "lock at middle angle pi/2"));
  const S a = ldexp_s(S(*gen_symmetric(6000)), -12), c = ldexp_s(S(*gen_symmetric(6000)), -12);
  const S d = ldexp_s(S(*gen_symmetric(6000)), -12);
  const S b = static_cast<S>(lock_angle(seq, which));
  // Which combination is invariant, from the oracle at the exact θ*.
  const ref::O A = rot_props::promote(a), C = rot_props::promote(c), D = rot_props::promote(d), B = lock_angle(seq, which);
  const ref::M m0 = euler_matrix(seq, A, B, C);
  const bool sum_invariant = ref::mdiff(euler_matrix(seq, A + D, B, C - D), m0) < ref::mdiff(euler_matrix(seq, A + D, B, C + D), m0);
  const ref::M other = euler_matrix(seq, A + D, B, sum_invariant ? C - D : C + D);
  require(ref::mdiff(other, m0) < ref::O(1e-100), "oracle: R(a, lock, c) does not depend on a +- c only");
  EulerAngles<S> e0, e1;
  e0.seq = e1.seq = seq;
  e0.a = a; e0.b = b; e0.c = c;
  e1.a = S(a + d); e1.b = b; e1.c = sum_invariant ? S(c - d) : S(c + d);
  // Each matrix within the forward bound of the oracle at the rounded angles; θ* rounded to
  // S is ε/2·|θ*| off the lock, which moves R by ≤ that times |d|·2.
  const double bound = 2 * (tol::euler_forward + 2 * (trig3(e0) + trig3(e1)) / 2) + 2 * 2 * std::abs(static_cast<double>(d)) + 4;
  require_within<S>(ref::in_u<S>(ref::diff(Impl::to_matrix(e1), ref::promote(Impl::to_matrix(e0)))), bound, "R(a + d, lock, c -+ d) vs R(a, lock, c)");
}

// The 3×3 Jacobian of an angles → rotation map (columns: the angular velocity of each angle,
// ω_i = axial(Rᵀ ∂R/∂angle_i)), by central differences in the oracle's precision; matrix_of
// maps (a, b, c) to the matrix.
template <class MatrixOf>
std::array<ref::V, 3> euler_jacobian(const MatrixOf& matrix_of, const ref::O& a, const ref::O& b, const ref::O& c) {
  const ref::O h = ref::O(1e-60);
  const ref::M r = matrix_of(a, b, c);
  const ref::M rt{{{r.m[0][0], r.m[1][0], r.m[2][0]}, {r.m[0][1], r.m[1][1], r.m[2][1]}, {r.m[0][2], r.m[1][2], r.m[2][2]}}};
  std::array<ref::V, 3> j;
  for (int i = 0; i < 3; ++i) {
    const ref::O da = i == 0 ? h : ref::O(0), db = i == 1 ? h : ref::O(0), dc = i == 2 ? h : ref::O(0);
    const ref::M p = matrix_of(a + da, b + db, c + dc), m = matrix_of(a - da, b - db, c - dc);
    ref::M d;
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y) d.m[x][y] = (p.m[x][y] - m.m[x][y]) / (2 * h);
    const ref::M w = ref::mmul(rt, d);
    j[static_cast<std::size_t>(i)] = ref::V{(w.m[2][1] - w.m[1][2]) / 2, (w.m[0][2] - w.m[2][0]) / 2, (w.m[1][0] - w.m[0][1]) / 2};
  }
  return j;
}

// Singular values of a 3×3 matrix with columns j: square roots of the eigenvalues of JᵀJ
// (symmetric; trigonometric solution of the characteristic cubic), ascending.
inline std::array<ref::O, 3> singular_values(const std::array<ref::V, 3>& j) {
  ref::O g[3][3];
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) g[x][y] = ref::vdot(j[static_cast<std::size_t>(x)], j[static_cast<std::size_t>(y)]);
  const ref::O p1 = g[0][1] * g[0][1] + g[0][2] * g[0][2] + g[1][2] * g[1][2];
  const ref::O q = (g[0][0] + g[1][1] + g[2][2]) / 3;
  const ref::O p2 = (g[0][0] - q) * (g[0][0] - q) + (g[1][1] - q) * (g[1][1] - q) + (g[2][2] - q) * (g[2][2] - q) + 2 * p1;
  const ref::O p = sqrt(p2 / 6);
  ref::O bm[3][3];
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) bm[x][y] = (g[x][y] - (x == y ? q : ref::O(0))) / p;
  const ref::O detb = bm[0][0] * (bm[1][1] * bm[2][2] - bm[1][2] * bm[2][1]) - bm[0][1] * (bm[1][0] * bm[2][2] - bm[1][2] * bm[2][0]) +
                      bm[0][2] * (bm[1][0] * bm[2][1] - bm[1][1] * bm[2][0]);
  ref::O r = detb / 2;
  if (r < -1) r = -1;
  if (r > 1) r = 1;
  const ref::O phi = acos(r) / 3;
  const ref::O e1 = q + 2 * p * cos(phi), e3 = q + 2 * p * cos(phi + 2 * ref::pi() / 3);
  const ref::O e2 = 3 * q - e1 - e3;
  auto s = [](const ref::O& x) { return x > 0 ? sqrt(x) : ref::O(0); };
  return {s(e3), s(e2), s(e1)};
}

// C3, C28: the Euler-angle Jacobian has rank 2 at lock (σ_min = 0, σ_2 > 0) and rank 3
// elsewhere, with σ_min vanishing like the distance δ to lock: σ_min(δ)/σ_min(δ/2) → 2.
// The map is the library's own to_matrix(EulerAngles), evaluated in the oracle's type (the
// library is scalar-generic), so that the central differences at h = 1e-60 resolve it (that
// it is the oracle's map is eulerAnglesComposeTheThreeRotations). The unit quaternion map has no such point: its angular
// velocity Jacobian is 2·I for every q (the columns 2 q*·(q·(0, e_i)) = 2 e_i).
template <class S, class Impl = RotImpl>
void eulerJacobianLosesRankOnlyAtLock() {
  const EulerSequence seq = *gen_sequence();
  const int which = *gen_pick(0, 1);
  const int e = *rc::gen::inRange(8, 30);
  RC_TAG(rot::to_string(seq));
  RC_TAG(rot::is_proper(seq) ? (which == 0 ? "lock at middle angle 0" : "lock at middle angle pi") : (which == 0 ? "lock at middle angle -pi/2" : "lock at middle angle pi/2"));
  const ref::O a = ref::O(*gen_symmetric(12867)) / 4096, c = ref::O(*gen_symmetric(12867)) / 4096;
  const ref::O lock = lock_angle(seq, which);
  const ref::O inward = (which == 0) ? ref::O(1) : ref::O(-1);
  const ref::O delta = ldexp(ref::O(1), -e);
  auto matrix_of = [&seq](const ref::O& x, const ref::O& y, const ref::O& z) {
    EulerAngles<ref::O> angles;
    angles.seq = seq;
    angles.a = x;
    angles.b = y;
    angles.c = z;
    return ref::M(Impl::to_matrix(angles));
  };
  const auto s0 = singular_values(euler_jacobian(matrix_of, a, lock, c));
  require(s0[0] < ref::O(1e-50), "Jacobian is not rank-deficient at lock");
  require(s0[1] > ref::O(0.5), "Jacobian lost more than one rank at lock");
  const auto s1 = singular_values(euler_jacobian(matrix_of, a, lock + inward * delta, c));
  const auto s2 = singular_values(euler_jacobian(matrix_of, a, lock + inward * delta / 2, c));
  require(s1[0] > 0, "Jacobian rank-deficient away from lock");
  const ref::O ratio = s1[0] / s2[0];
  require(abs(ratio - 2) < ref::O(1e-2), "sigma_min does not vanish linearly with the distance to lock");
  // σ_min/δ is bounded away from 0 and ∞ (between 1/2 and 1 for unit-vector columns).
  const ref::O slope = s1[0] / delta;
  require(slope > ref::O(0.4) && slope < ref::O(1.01), "sigma_min / distance is not of order 1");
  // The quaternion parametrization: tangent directions q·(0, e_i)/2 rotate at unit rate.
  const auto rq = *gen_rotation<S>();
  const ref::Q Q = ref::unit(ref::promote(rq.q));
  for (int i = 0; i < 3; ++i) {
    ref::Q t{0, 0, 0, 0};
    (i == 0 ? t.x : i == 1 ? t.y : t.z) = 1;
    const ref::Q w = ref::scale(ref::O(2), ref::mul(ref::conj(Q), ref::mul(Q, t)));
    require(abs(ref::vnorm(ref::V{w.x, w.y, w.z}) - 2) < ref::O(1e-100), "quaternion map Jacobian is not 2I");
  }
}

// C3, C28: matrix → Euler → matrix reproduces the rotation at gimbal lock, with the lock
// flagged, the middle angle exactly singular and the third angle 0 (dm_control#555: 180° off
// for ZYX/XZY/YZX; nalgebra#1482: wrong sign at lock; kornia#3993: atan2(0, 0)).
template <class S, class Impl = RotImpl>
void matrixToEulerAtLockIsFlaggedAndReproducesTheRotation() {
  const EulerSequence seq = *gen_sequence();
  const int which = *gen_pick(0, 1);
  const bool exact_lock = *rc::gen::weightedElement<bool>({{2, true}, {1, false}});
  RC_TAG(rot::to_string(seq));
  RC_TAG(exact_lock ? "at gimbal lock" : "within 1e-10 of gimbal lock");
  RC_TAG(rot::is_proper(seq) ? (which == 0 ? "lock at middle angle 0" : "lock at middle angle pi") : (which == 0 ? "lock at middle angle -pi/2" : "lock at middle angle pi/2"));
  const ref::O a = ref::O(*gen_symmetric(12867)) / 4096, c = ref::O(*gen_symmetric(12867)) / 4096;
  const ref::O inward = (which == 0) ? ref::O(1) : ref::O(-1);
  const ref::O offset = exact_lock ? ref::O(0) : ldexp(ref::O(*rc::gen::inRange(1, 256)), -8 - *rc::gen::inRange(34, 60));
  const ref::M exact = euler_matrix(seq, a, lock_angle(seq, which) + inward * offset, c);
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = static_cast<S>(exact.m[i][j]);
  const EulerAngles<S> e = Impl::to_euler(r, seq);
  const double offset_u = ref::in_u<S>(offset);
  if (exact_lock) {
    require(e.gimbal_lock, "gimbal lock not flagged at lock");
  }
  if (e.gimbal_lock) {
    require(e.c == S(0), "third angle is not 0 at lock");
    const auto sing = rot::euler_middle_singular<S>(seq);
    require(e.b == sing[0] || e.b == sing[1], "middle angle at lock is not the singular value");
  }
  // Reproduced rotation: the backward bound, plus at a flagged lock the neglected offset
  // (its effect on R is ≤ 2·offset).
  const double bound = tol::euler_backward + 2 * trig3(e) + (e.gimbal_lock ? 2 * offset_u : 0.0);
  require_within<S>(ref::in_u<S>(ref::diff(Impl::to_matrix(e), exact)), bound + 0.5, "to_matrix(to_euler(R)) at lock");
}

// lerp_euler(e0, e1, t) blends each angle, (1 − t)·e0 + t·e1 (the lecture's C2 blend, which is
// not the geodesic: CounterExamples), for t = k/1024: each angle within 1ε of the sizes of its
// two terms, exactly e0 at t = 0 and e1 at t = 1, the sequence kept; two different sequences
// are rejected.
template <class S, class Impl = RotImpl>
void lerpEulerBlendsEachAngle() {
  const auto c0 = *gen_euler<S>(true), c1 = *gen_euler<S>(true);
  EulerAngles<S> e1 = c1.e;
  e1.seq = c0.e.seq;
  const int k = *rc::gen::inRange(0, 1025);
  const S t = ldexp_s(S(k), -10);
  RC_TAG(k == 0 ? "t = 0" : k == 1024 ? "t = 1" : "0 < t < 1");
  const EulerAngles<S> m = Impl::lerp_euler(c0.e, e1, t);
  require(m.seq == c0.e.seq, "lerp_euler changed the sequence");
  const ref::O T = rot_props::promote(t), U = 1 - T;
  const S* got[3] = {&m.a, &m.b, &m.c};
  const S* x0[3] = {&c0.e.a, &c0.e.b, &c0.e.c};
  const S* x1[3] = {&e1.a, &e1.b, &e1.c};
  for (int i = 0; i < 3; ++i) {
    const ref::O a0 = rot_props::promote(*x0[i]), a1 = rot_props::promote(*x1[i]);
    const ref::O exact = U * a0 + T * a1, size = abs(U * a0) + abs(T * a1);
    const ref::O err = abs(rot_props::promote(*got[i]) - exact);
    if (size == 0) require(err == 0, "lerp_euler: angle blend of zeros is not 0");
    else require_within<S>(ref::in_u<S>(err / size), tol::lerp_euler, "lerp_euler: angle against (1 - t) a0 + t a1");
  }
  if (k == 0) require(m.a == c0.e.a && m.b == c0.e.b && m.c == c0.e.c, "lerp_euler(e0, e1, 0) != e0");
  if (k == 1024) require(m.a == e1.a && m.b == e1.b && m.c == e1.c, "lerp_euler(e0, e1, 1) != e1");
  EulerAngles<S> other = e1;
  const auto all = rot::all_euler_sequences();
  const std::size_t pick = static_cast<std::size_t>(*rc::gen::inRange(0, 24));
  other.seq = all[pick] == c0.e.seq ? all[(pick + 1) % 24] : all[pick];
  bool threw = false;
  try {
    (void)Impl::lerp_euler(c0.e, other, t);
  } catch (const rot::invalid_rotation&) {
    threw = true;
  }
  require(threw, "lerp_euler accepted two different sequences");
}

}  // namespace rot_props::euler

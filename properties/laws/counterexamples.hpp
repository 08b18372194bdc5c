// The lecture's counter-examples, written as the (false) laws they refute. Each is expected
// to be falsified: the suite passes only when RapidCheck finds a counterexample for the
// stated reason, and prints the shrunk one. The reason is a tag in the failure message
// ("[C11 counterexample]", ...), written only for a finite result that breaks the claim by
// the stated margin; an exception, a NaN or an infinity fails with another message, so that
// ROT_EXPECT_FALSIFIED does not count it (law_power_test.cpp shows that it does not).
#pragma once

#include <rot/euler.hpp>
#include <rot/slerp.hpp>

#include <sstream>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"
#include "euler.hpp"

namespace rot_props::counterexamples {

using rot::Quaternion;

template <class S>
bool finite_q(const Quaternion<S>& q) {
  return rot::is_finite(q.w) && rot::is_finite(q.x) && rot::is_finite(q.y) && rot::is_finite(q.z);
}

// C11 (false law): quaternion multiplication commutes. Shrinks to two basis units, e.g. ij ≠ ji.
// The counterexample: finite products (exact on these small integers) with pq − qp equal to
// 2 V×V' and not zero.
template <class S, class Impl = RotImpl>
void multiplicationCommutes() {
  const auto p = *gen_quaternion<S>(0, false), q = *gen_quaternion<S>(0, false);
  const Quaternion<S> pq = Impl::mul(p.q, q.q), qp = Impl::mul(q.q, p.q);
  require(finite_q(pq) && finite_q(qp), "pq or qp is not finite (not a counterexample to C11)");
  if (!(pq == qp)) {
    const rot::Vec3<S> c = rot::cross(p.q.vec(), q.q.vec());
    const Quaternion<S> commutator = pq - qp;
    require(commutator == Quaternion<S>{S(0), S(2) * c.x, S(2) * c.y, S(2) * c.z}, "pq - qp != 2 V x V' (a wrong product, not the counterexample to C11)");
    std::ostringstream os;
    os << "[C11 counterexample] pq = " << show_q(pq) << " but qp = " << show_q(qp) << ": pq - qp = 2 V x V' = 2 " << show_v(c) << " != 0";
    RC_FAIL(os.str());
  }
}

// C5 (false law): blending the 9 entries of two rotation matrices gives a rotation matrix.
// The half-way blend of a half turn and the identity is singular. The counterexample: a finite
// blend whose orthogonality defect exceeds 4× the defect a rounded rotation matrix may have
// (tol::orthogonality).
template <class S, class Impl = RotImpl>
void elementwiseMatrixBlendStaysOrthonormal() {
  const auto q0 = *gen_rotation<S>(), q1 = *gen_rotation<S>();
  const S t = ldexp_s(S(*rc::gen::inRange(0, 1025)), -10);
  const rot::Mat3<S> m = Impl::lerp_matrix(Impl::to_matrix(q0.q), Impl::to_matrix(q1.q), t);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) require(rot::is_finite(m.m[i][j]), "the blend has a non-finite entry (not a counterexample to C5)");
  const ref::M M = ref::promote(m);
  ref::M mtm = ref::mmul(ref::M{{{M.m[0][0], M.m[1][0], M.m[2][0]}, {M.m[0][1], M.m[1][1], M.m[2][1]}, {M.m[0][2], M.m[1][2], M.m[2][2]}}}, M);
  ref::O f = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f += (mtm.m[i][j] - (i == j ? 1 : 0)) * (mtm.m[i][j] - (i == j ? 1 : 0));
  const double defect = ref::in_u<S>(sqrt(f));  // ‖MᵀM − I‖_F of the blend, in the oracle
  const ref::O det = M.m[0][0] * (M.m[1][1] * M.m[2][2] - M.m[1][2] * M.m[2][1]) - M.m[0][1] * (M.m[1][0] * M.m[2][2] - M.m[1][2] * M.m[2][0]) +
                     M.m[0][2] * (M.m[1][0] * M.m[2][1] - M.m[1][1] * M.m[2][0]);
  if (defect > 4 * tol::orthogonality) {
    std::ostringstream os;
    os << "[C5 counterexample] (1-t) R0 + t R1 at t = " << show_scalar(t) << " has orthogonality defect " << defect << " eps > 4 x " << tol::orthogonality
       << " eps and det " << static_cast<double>(det) << " (the blend leaves SO(3)" << (abs(det) < ref::O(1e-6) ? ", and here loses a degree of freedom: singular)" : ")");
    RC_FAIL(os.str());
  }
}

// C2 (false law): interpolating the three Euler angles linearly follows the geodesic — the
// half-way Euler blend equals the SLERP midpoint. The counterexample: a finite Euler midpoint
// whose rotation is more than 4·tol::slerp from the geodesic midpoint (both computed within
// tol::slerp-scale errors, so the gap is not rounding).
template <class S, class Impl = RotImpl>
void linearEulerInterpolationIsTheGeodesic() {
  const auto c0 = *euler::gen_euler<S>(false), c1 = *euler::gen_euler<S>(false);
  rot::EulerAngles<S> e1 = c1.e;
  e1.seq = c0.e.seq;
  const rot::EulerAngles<S> mid = Impl::lerp_euler(c0.e, e1, S(1) / S(2));
  require(rot::is_finite(mid.a) && rot::is_finite(mid.b) && rot::is_finite(mid.c), "the Euler midpoint is not finite (not a counterexample to C2)");
  const Quaternion<S> q0 = Impl::to_quaternion(c0.e), q1 = Impl::to_quaternion(e1);
  const Quaternion<S> geo = Impl::slerp(q0, q1, S(1) / S(2));
  const Quaternion<S> qm = Impl::to_quaternion(mid);
  require(finite_q(geo) && finite_q(qm), "a midpoint quaternion is not finite (not a counterexample to C2)");
  const ref::O d = ref::distance(ref::promote(qm), ref::promote(geo));
  if (ref::in_u<S>(d) > 4 * tol::slerp) {
    std::ostringstream os;
    os << "[C2 counterexample] Euler midpoint " << rot::to_string(c0.e.seq) << " (" << show_scalar(mid.a) << ", " << show_scalar(mid.b) << ", " << show_scalar(mid.c)
       << ") is " << static_cast<double>(d) << " rad from the geodesic midpoint (> 4 x " << tol::slerp << " eps)";
    RC_FAIL(os.str());
  }
}

}  // namespace rot_props::counterexamples

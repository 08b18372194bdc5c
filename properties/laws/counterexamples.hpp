// The lecture's counter-examples, written as the (false) laws they refute. Each is expected
// to be falsified: the suite passes only when RapidCheck finds a counterexample, and prints
// the shrunk one.
#pragma once

#include <rot/euler.hpp>
#include <rot/slerp.hpp>

#include <sstream>

#include "../support/generators.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"
#include "euler.hpp"

namespace rot_props::counterexamples {

using rot::Quaternion;

// C11 (false law): quaternion multiplication commutes. Shrinks to two basis units, e.g. ij ≠ ji.
template <class S>
void multiplicationCommutes() {
  const auto p = *gen_quaternion<S>(0, false), q = *gen_quaternion<S>(0, false);
  const Quaternion<S> pq = p.q * q.q, qp = q.q * p.q;
  if (!(pq == qp)) {
    const rot::Vec3<S> c = rot::cross(p.q.vec(), q.q.vec());
    std::ostringstream os;
    os << "pq = " << show_q(pq) << " but qp = " << show_q(qp) << ": pq - qp = 2 V x V' = 2 " << show_v(c) << " != 0 (C11)";
    RC_FAIL(os.str());
  }
}

// C5 (false law): blending the 9 entries of two rotation matrices gives a rotation matrix.
// The half-way blend of a half turn and the identity is singular.
template <class S>
void elementwiseMatrixBlendStaysOrthonormal() {
  const auto q0 = *gen_rotation<S>(), q1 = *gen_rotation<S>();
  const S t = ldexp_s(S(*rc::gen::inRange(0, 1025)), -10);
  const rot::Mat3<S> m = rot::lerp_matrix(rot::to_matrix(q0.q), rot::to_matrix(q1.q), t);
  const double defect = ref::in_u<S>(ref::O(rot_props::promote(S(rot::orthogonality_defect(m)))));
  const ref::M M = ref::promote(m);
  const ref::O det = M.m[0][0] * (M.m[1][1] * M.m[2][2] - M.m[1][2] * M.m[2][1]) - M.m[0][1] * (M.m[1][0] * M.m[2][2] - M.m[1][2] * M.m[2][0]) +
                     M.m[0][2] * (M.m[1][0] * M.m[2][1] - M.m[1][1] * M.m[2][0]);
  if (!(defect <= 4 * tol::orthogonality)) {
    std::ostringstream os;
    os << "(1-t) R0 + t R1 at t = " << show_scalar(t) << " has orthogonality defect " << defect << " eps and det " << static_cast<double>(det)
       << " (C5: the blend leaves SO(3)" << (abs(det) < ref::O(1e-6) ? ", and here loses a degree of freedom: singular)" : ")");
    RC_FAIL(os.str());
  }
}

// C2 (false law): interpolating the three Euler angles linearly follows the geodesic — the
// half-way Euler blend equals the SLERP midpoint.
template <class S>
void linearEulerInterpolationIsTheGeodesic() {
  const auto c0 = *euler::gen_euler<S>(false), c1 = *euler::gen_euler<S>(false);
  rot::EulerAngles<S> e1 = c1.e;
  e1.seq = c0.e.seq;
  const rot::EulerAngles<S> mid = rot::lerp_euler(c0.e, e1, S(1) / S(2));
  const Quaternion<S> q0 = rot::to_quaternion(c0.e), q1 = rot::to_quaternion(e1);
  const Quaternion<S> geo = rot::slerp(q0, q1, S(1) / S(2));
  const ref::O d = ref::distance(ref::promote(rot::to_quaternion(mid)), ref::promote(geo));
  if (!(ref::in_u<S>(d) <= 4 * tol::slerp)) {
    std::ostringstream os;
    os << "Euler midpoint " << rot::to_string(c0.e.seq) << " (" << show_scalar(mid.a) << ", " << show_scalar(mid.b) << ", " << show_scalar(mid.c)
       << ") is " << static_cast<double>(d) << " rad from the geodesic midpoint (C2)";
    RC_FAIL(os.str());
  }
}

}  // namespace rot_props::counterexamples

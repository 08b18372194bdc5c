// Conversions between representations: every round trip returns the same rotation within a
// bound derived in tolerances.hpp, over every regime (angle 0, tiny, near π, exactly π,
// w = ±0, quarter turns), and the accurate conversions keep their relative accuracy near 0.
#pragma once

#include <rot/axis_angle.hpp>
#include <rot/convert.hpp>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"

namespace rot_props::conversions {

using rot::Mat3;
using rot::Quaternion;
using rot::Vec3;

inline const char* pivot_name(const ref::Q& q) {
  const ref::O a[4] = {abs(q.w), abs(q.x), abs(q.y), abs(q.z)};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (a[i] > a[k]) k = i;
  static const char* names[4] = {"Shepperd pivot w", "Shepperd pivot x", "Shepperd pivot y", "Shepperd pivot z"};
  return names[k];
}

// C16, C4: quaternion → matrix → quaternion returns ±q/|q|, with the canonical w ≥ 0
// (pytorch3d#1703), through every branch of Shepperd's method (trace −1 and negative traces:
// graphene#287, rbdl#107).
template <class S, class Impl = RotImpl>
void quaternionToMatrixToQuaternionIsIdentity() {
  const auto q = *gen_rotation<S>();
  const ref::Q Q = ref::promote(q.q);
  RC_TAG(q.regime);
  RC_TAG(pivot_name(Q));
  const Quaternion<S> back = Impl::to_quaternion(Impl::to_matrix(q.q));
  require(!(back.w < S(0)), "to_quaternion returned w < 0");
  require_within<S>(ref::in_u<S>(ref::diff_up_to_sign(back, ref::unit(Q))), tol::quaternion_round_trip, "to_quaternion(to_matrix(q))");
}

// C4: matrix → quaternion → matrix reproduces a rotation matrix.
template <class S, class Impl = RotImpl>
void matrixToQuaternionToMatrixIsIdentity() {
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const ref::M exact = ref::matrix(ref::promote(q.q));
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = static_cast<S>(exact.m[i][j]);
  const Mat3<S> back = Impl::to_matrix(Impl::to_quaternion(r));
  require_within<S>(ref::in_u<S>(ref::diff(back, ref::promote(r))), tol::matrix_round_trip, "to_matrix(to_quaternion(R))");
}

// C15, C16: q = |q|(cos Φ + sin Φ N) — to_axis_angle gives N and 2Φ ∈ [0, π] with the angle
// accurate relative to itself (tiny angles keep their digits: no acos; glm#638, #820), and
// back to the same rotation; angles above π are reduced (ceres#66).
template <class S, class Impl = RotImpl>
void axisAngleRoundTripReturnsTheRotation() {
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const ref::Q Q = ref::promote(q.q);
  const rot::AxisAngle<S> aa = Impl::to_axis_angle(q.q);
  const ref::O exact = ref::angle(Q);
  const ref::O got = rot_props::promote(aa.angle);
  // [0, π] in S: π rounded to S may lie above π (float, long double), and is allowed.
  const ref::O pi_hi = std::max(ref::pi(), rot_props::promote(pi_s<S>()));
  require(rot::is_finite(aa.angle) && got >= 0 && got <= pi_hi, "angle outside [0, pi] or NaN");
  if (exact == 0) {
    require(aa.angle == S(0), "angle of the identity is not 0");
  } else {
    require_within<S>(ref::in_u<S>(abs(got - exact) / exact), tol::axis_angle_angle_for<S>(), "to_axis_angle angle");
    // The exact axis, of the representative with w ≥ 0.
    const ref::Q P = Q.w < 0 ? ref::scale(ref::O(-1), Q) : Q;
    const ref::V n = ref::vscale(1 / ref::vnorm(ref::V{P.x, P.y, P.z}), ref::V{P.x, P.y, P.z});
    // At exactly π (w = ±0) the axis is defined up to sign.
    ref::O err = ref::diff(aa.axis, n);
    if (P.w == 0) err = std::min(err, ref::diff(aa.axis, ref::vscale(ref::O(-1), n)));
    require_within<S>(ref::in_u<S>(err), tol::axis_angle_axis, "to_axis_angle axis");
  }
  const Quaternion<S> back = Impl::to_quaternion(aa);
  const double th = static_cast<double>(aa.angle);
  // Back: the angle's relative error through sin, cos of θ/2 (≤ 3.55ε·θ/2), the axis
  // (3ε), the trig budget of θ/2 and the products (u).
  const double bound = tol::axis_angle_angle * th / 2 + tol::axis_angle_axis + tol::trig<S>(th / 2) + 0.5;
  require_within<S>(ref::in_u<S>(ref::diff_up_to_sign(back, ref::unit(Q))), bound, "to_quaternion(to_axis_angle(q))");
}

// C23: the rotation vector θN keeps full relative accuracy down to θ = 1e-300 and up to π,
// and round-trips to the same rotation.
template <class S, class Impl = RotImpl>
void rotationVectorRoundTripReturnsTheRotation() {
  const auto q = *gen_rotation<S>();
  RC_TAG(q.regime);
  const ref::Q Q = ref::promote(q.q);
  const rot::RotationVector<S> rv = Impl::to_rotation_vector(q.q);
  const ref::Q P = Q.w < 0 ? ref::scale(ref::O(-1), Q) : Q;
  const ref::V vp{P.x, P.y, P.z};
  const ref::O nv = ref::vnorm(vp);
  const ref::O theta = ref::angle(Q);
  if (nv == 0) {
    require(rv.v == Vec3<S>{}, "rotation vector of the identity is not 0");
  } else {
    const ref::V exact = ref::vscale(theta / nv, vp);
    ref::O err = ref::diff(rv.v, exact);
    if (P.w == 0) err = std::min(err, ref::diff(rv.v, ref::vscale(ref::O(-1), exact)));
    require_within<S>(ref::in_u<S>(err / theta), tol::rotation_vector, "to_rotation_vector relative");
  }
  const Quaternion<S> back = Impl::to_quaternion(rv);
  const double th = static_cast<double>(theta);
  // |v| (2.5ε), sin(θ/2)/θ (trig budget + u), ·v (u): the vector part relative to |V|
  // carries the rotation vector's 7.5ε plus 4.5ε + trig; w = cos(θ/2) carries θ's absolute
  // error (7.5ε·θ) times sin(θ/2)/2 plus trig.
  const ref::O vpart = ref::vnorm(ref::V{ref::unit(Q).x, ref::unit(Q).y, ref::unit(Q).z});
  const double bound = (tol::rotation_vector + 4.5 + tol::trig<S>(th / 2)) * static_cast<double>(vpart) + tol::rotation_vector * th / 2 + tol::trig<S>(th / 2);
  require_within<S>(ref::in_u<S>(ref::diff_up_to_sign(back, ref::unit(Q))), bound, "to_quaternion(to_rotation_vector(q))");
}

// C16, C25: Rodrigues' formula agrees with the oracle's rotation, with off-diagonal entries
// accurate relative to the angle for tiny angles (ceres#135: a wrong sign in the small-angle
// branch is invisible in absolute terms), and rotate(AxisAngle, v) agrees as well.
template <class S, class Impl = RotImpl>
void rodriguesMatchesTheRotation() {
  const auto a = *gen_angle<S>();
  const Ints4 ai = *gen_axis_ints(4);
  const auto v = *gen_vector<S>();
  RC_TAG(a.regime);
  const Vec3<S> n = unit_of(Vec3<S>{S(ai.a), S(ai.b), S(ai.c)});
  const ref::V N0 = ref::promote(n);
  const ref::V N = ref::vscale(1 / ref::vnorm(N0), N0);
  const ref::O t = rot_props::promote(a.angle);
  const ref::M exact = ref::matrix(ref::Q{cos(t / 2), sin(t / 2) * N.x, sin(t / 2) * N.y, sin(t / 2) * N.z});
  const Mat3<S> r = Impl::to_matrix(rot::AxisAngle<S>{n, a.angle});
  const double th = std::abs(static_cast<double>(a.angle));
  const double bound = tol::rodrigues + tol::trig<S>(th) + 2 * tol::trig<S>(th / 2);
  const ref::O scale = abs(t) < 1 ? abs(t) : ref::O(1);  // in the oracle: θ can be below double's range
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const ref::O d = abs(rot_props::promote(r.m[i][j]) - exact.m[i][j]);
      if (i == j) {
        require_within<S>(ref::in_u<S>(d), bound, "Rodrigues diagonal");
      } else if (scale > 0) {
        require_within<S>(ref::in_u<S>(d / scale), bound, "Rodrigues off-diagonal relative to min(theta, 1)");
      } else {
        require(d == 0, "Rodrigues off-diagonal of the zero angle is not 0");
      }
    }
  // The rotation vector form of the same rotation.
  const Mat3<S> rv = Impl::to_matrix(rot::RotationVector<S>{Vec3<S>{S(a.angle * n.x), S(a.angle * n.y), S(a.angle * n.z)}});
  require_within<S>(ref::in_u<S>(ref::diff(rv, exact)), bound + 2 * tol::trig<S>(th), "to_matrix(RotationVector)");
  const ref::O nv = ref::vnorm(ref::promote(v.v));
  const Vec3<S> rotated = Impl::rotate(rot::AxisAngle<S>{n, a.angle}, v.v);
  if (nv == 0) {  // the zero vector stays zero, exactly
    require(rotated == Vec3<S>{}, "rotate(AxisAngle, 0) != 0");
    return;
  }
  const ref::V ev = ref::mvec(exact, ref::promote(v.v));
  const double compensated = tol::rodrigues_compensated<S>();
  require_within<S>(ref::in_u<S>(ref::diff(rotated, ev) / nv), compensated >= 0 ? compensated : bound + tol::matrix_rotate,
                    "rotate(AxisAngle, v)");
}

}  // namespace rot_props::conversions

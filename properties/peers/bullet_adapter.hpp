// Bullet's LinearMath (btQuaternion, btMatrix3x3; libbullet-dev 3.24) under the adapter laws.
// btScalar is float in bullet.pc's build and double in bullet-float64.pc's
// (-DBT_USE_DOUBLE_PRECISION, /usr/include/bullet/LinearMath/btScalar.h:37); one build per
// executable (ecosystem.cmake).
//
// Conventions, read from /usr/include/bullet/LinearMath (checked in bullet_known_answers_test.cpp).
// The scalar code paths are the ones compiled: BT_USE_SSE_IN_API, which selects the SIMD
// variants below, is defined only on Apple (btScalar.h:219-222; commented out elsewhere, :135).
// - Storage x, y, z, w: btQuaternion(x, y, z, w) (btQuaternion.h:82) over btQuadWord's
//   m_floats[4] (btQuadWord.h:67); getW() is m_floats[3] (btQuaternion.h:614).
// - q1 * q2 is the Hamilton product, q2 applied first (btQuaternion.h:712-716, the scalar
//   path: w = w1w2 − x1x2 − y1y2 − z1z2, x = w1x2 + x1w2 + y1z2 − z1y2).
// - quatRotate(q, v) = q v q⁻¹ with inverse() the conjugate (btQuaternion.h:926, :497-504):
//   active, and exact only for unit q (no division by |q|²).
// - btMatrix3x3 stores rows (m_el[3], "each vector is a row", btMatrix3x3.h:52), the
//   nine-scalar constructor takes them row by row (btMatrix3x3.h:70); setRotation(q) scales by
//   2/|q|² (btMatrix3x3.h:215); getRotation (btMatrix3x3.h:420, the non-SIMD branch) is
//   Shepperd's: trace > 0, else the largest diagonal entry.
// - slerp(q1, q2, t) = q1.slerp(q2, t) (btQuaternion.h:577-605): shortest path (sign of
//   q1·q2 carried into the second weight); for |q1·q2|/(|q1||q2|) ≥ 1 − SIMD_EPSILON it
//   returns q1 unchanged, whatever t.
// - getEulerYPR(yaw, pitch, roll) (btMatrix3x3.h:526-545): yaw = atan2(m10, m00),
//   pitch = asin(−m20), roll = atan2(m21, m22), i.e. R = R_z(yaw) R_y(pitch) R_x(roll):
//   rot's intrinsic ZYX (yaw, pitch, roll), ranges [−π, π] × [−π/2, π/2] × [−π, π]. Its
//   comment ("around YXZ", "yaw around Y axis", :521-525) does not match the code.
#pragma once

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btQuaternion.h>

#include <string>
#include <type_traits>

#include "../rot_check/adapter.hpp"

namespace rot_peers {
inline std::string bullet_version() { return std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100); }
}  // namespace rot_peers

template <>
struct rot::check::adapter<btQuaternion> {
  using S = btScalar;
  using scalar = S;
  using Q = btQuaternion;
  static std::string name() { return std::is_same_v<S, float> ? "btQuaternion (float)" : "btQuaternion (double)"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(x, y, z, w); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const btVector3 r = quatRotate(q, btVector3(v[0], v[1], v[2]));
    return {r.x(), r.y(), r.z()};
  }
  static Q inverse(const Q& q) { return q.inverse(); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    const btMatrix3x3 m(q);  // m[row] is a row
    return {{{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    const btMatrix3x3 m(a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2]);
    Q q;
    m.getRotation(q);
    return q;
  }
  static Q slerp(const Q& a, const Q& b, S t) { return ::slerp(a, b, t); }
  static std::vector<rot::check::euler_convention> euler_conventions() {
    return {{rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, "getEulerYPR: atan2, asin, atan2 (btMatrix3x3.h:529-531)"}};
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence&) {
    S yaw, pitch, roll;
    btMatrix3x3(q).getEulerYPR(yaw, pitch, roll);
    return {yaw, pitch, roll};
  }
  // Optional capabilities (/usr/include/bullet/LinearMath/btQuaternion.h, scalar paths):
  // - getAngle() = 2 btAcos(w) (btQuaternion.h:468-472), "the angle [0, 2Pi]" of q itself
  //   (declared 2); btAcos clamps to [-1, 1] (btScalar.h:445-450 / :501-507).
  // - getAxis() (btQuaternion.h:486-493) = V/sqrt(1 - w^2), (1, 0, 0) when 1 - w^2 <
  //   10 SIMD_EPSILON. to_axis_angle = (getAngle(), getAxis()).
  // - btQuaternion(axis, angle) = setRotation (btQuaternion.h:89-93, :108-115):
  //   sin(angle/2)/|axis| times the axis, cos(angle/2).
  // - angleShortestPath(q) (btQuaternion.h:457-466) = 2 acos(|a.b| / sqrt(|a|^2 |b|^2)).
  // - normalized() (btQuaternion.h:442-445) = q / length().
  // No nlerp, no rotation vector: not declared. (getEulerZYX, btMatrix3x3.h, is a second
  // extraction of the same ZYX sequence as getEulerYPR; the interface takes one per sequence.)
  static S angle(const Q& q) { return q.getAngle(); }
  static constexpr double angle_range_in_pi = 2;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    const btVector3 n = q.getAxis();
    return {q.getAngle(), {n.x(), n.y(), n.z()}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) { return Q(btVector3(n[0], n[1], n[2]), angle); }
  static S angular_distance(const Q& a, const Q& b) { return a.angleShortestPath(b); }
  static Q normalize(const Q& q) { return q.normalized(); }
};

// tf2's LinearMath (tf2::Quaternion, tf2::Matrix3x3; libtf2-dev 0.7.6, ROS's fork of
// Bullet's LinearMath) under the adapter laws. tf2Scalar is double
// (/usr/include/tf2/LinearMath/Scalar.h:159). Header-only use: nothing of libtf2 is linked.
//
// Conventions, read from /usr/include/tf2/LinearMath (checked in tf2_known_answers_test.cpp):
// - Storage x, y, z, w: Quaternion(x, y, z, w) (Quaternion.h:38); getW() is m_floats[3]
//   (Quaternion.h:348).
// - q1 * q2 is the Hamilton product, q2 applied first (Quaternion.h:365-369).
// - quatRotate(q, v) = q v q⁻¹ with inverse() the conjugate (Quaternion.h:438-443, :259-262):
//   active.
// - Matrix3x3 stores rows (m_el[3], "each vector is a row", Matrix3x3.h:36); the nine-scalar
//   constructor takes them row by row (Matrix3x3.h:54); setRotation(q) scales by 2/|q|²
//   (Matrix3x3.h:148); getRotation is Shepperd's (Matrix3x3.h:245).
// - slerp (Quaternion.h:316-340): θ = angleShortestPath(q)/2 = acos(|q1·q2|/(|q1||q2|))
//   (Quaternion.h:220-228), the second endpoint negated when q1·q2 < 0: shortest path; for
//   θ == 0 exactly it returns q1.
// - getRPY(roll, pitch, yaw) = getEulerYPR(yaw, pitch, roll) (Matrix3x3.h:366-369, :294-359):
//   pitch = −asin(m20), roll = atan2(m21/cos, m22/cos), yaw = atan2(m10/cos, m00/cos), i.e.
//   R = R_z(yaw) R_y(pitch) R_x(roll): rot's intrinsic ZYX (yaw, pitch, roll), ranges
//   [−π, π] × [−π/2, π/2] × [−π, π]. For |m20| ≥ 1 (the lock) yaw = 0, pitch = ∓π/2 and
//   roll = atan2(m21, m22) (Matrix3x3.h:309-327).
#pragma once

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include <string>

#include "../rot_check/adapter.hpp"

#ifndef ROT_TF2_VERSION
#define ROT_TF2_VERSION "unknown"
#endif

template <>
struct rot::check::adapter<tf2::Quaternion> {
  using S = tf2Scalar;
  using scalar = S;
  using Q = tf2::Quaternion;
  static std::string name() { return "tf2::Quaternion"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(x, y, z, w); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const tf2::Vector3 r = tf2::quatRotate(q, tf2::Vector3(v[0], v[1], v[2]));
    return {r.x(), r.y(), r.z()};
  }
  static Q inverse(const Q& q) { return q.inverse(); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    const tf2::Matrix3x3 m(q);  // m[row] is a row
    return {{{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    const tf2::Matrix3x3 m(a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2]);
    Q q;
    m.getRotation(q);
    return q;
  }
  static Q slerp(const Q& a, const Q& b, S t) { return tf2::slerp(a, b, t); }
  static std::vector<rot::check::euler_convention> euler_conventions() {
    return {{rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, "getRPY: atan2, -asin, atan2 (Matrix3x3.h:294-359)"}};
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence&) {
    S roll, pitch, yaw;
    tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
    return {yaw, pitch, roll};
  }
  // Optional capabilities (/usr/include/tf2/LinearMath/Quaternion.h):
  // - getAngle() = 2 tf2Acos(w) (Quaternion.h:230-234), "the angle [0, 2Pi]" of q itself
  //   (declared 2); tf2Acos clamps to [-1, 1] (Scalar.h:182).
  // - getAxis() (Quaternion.h:249-256) = V/sqrt(1 - w^2), (1, 0, 0) when 1 - w^2 < 10 eps.
  //   to_axis_angle = (getAngle(), getAxis()), both of q itself.
  // - Quaternion(axis, angle) = setRotation (Quaternion.h:44-46, :63-70): sin(angle/2)/|axis|
  //   times the axis, cos(angle/2): the axis need not be unit.
  // - angleShortestPath(q) (Quaternion.h:220-228; free function :414-417) = 2 acos(|a.b| /
  //   sqrt(|a|^2 |b|^2)), in [0, pi].
  // - normalized() (Quaternion.h:206-209) = q / length().
  // No nlerp, no rotation vector: not declared.
  static S angle(const Q& q) { return q.getAngle(); }
  static constexpr double angle_range_in_pi = 2;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    const tf2::Vector3 n = q.getAxis();
    return {q.getAngle(), {n.x(), n.y(), n.z()}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) { return Q(tf2::Vector3(n[0], n[1], n[2]), angle); }
  static S angular_distance(const Q& a, const Q& b) { return tf2::angleShortestPath(a, b); }
  static Q normalize(const Q& q) { return q.normalized(); }
};

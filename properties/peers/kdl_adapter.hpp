// Orocos KDL 1.5.1's KDL::Rotation under the adapter laws. KDL is matrix-first: the type
// checked IS the rotation matrix (double data[9], /usr/include/kdl/frames.hpp:304), a
// quaternion goes in through Rotation::Quaternion(x, y, z, w) and comes out through
// GetQuaternion (frames.hpp:417-423). Links liborocos-kdl (those two, GetRPY, GetEulerZYZ
// and GetRotAngle are compiled).
//
// Conventions, read from /usr/include/kdl (checked in kdl_known_answers_test.cpp):
// - data[i*3 + j] is row i, column j (operator(), frames.inl:488-496); the nine-scalar
//   constructor Rotation(Xx, Yx, Zx, Xy, ...) takes rows (frames.inl:498-502; its names are
//   the columns' components: column 0 is the image of X); R * v acts on columns
//   (frames.inl:526-533), the active rotation of v (the comment at frames.hpp:290-296 reads
//   the same product passively, as the frame turned by −angle).
// - Rotation::Quaternion(x, y, z, w): x first, "the norm of (x,y,z,w) should be equal to 1"
//   (frames.hpp:417-419); GetQuaternion "the norm of (x,y,z,w) is 1" (:421-423). A
//   quaternion's sign does not survive the matrix: to_wxyz returns the sign GetQuaternion
//   picks.
// - compose(a, b) = a * b, the matrix product, b applied first (frames.hpp:328); inverse is
//   Inverse() (frames.hpp:334, the transpose, frames.inl:637-642).
// - KDL has no SLERP: slerp(a, b, t) here is a * Rot2(axis, t·angle) with
//   (axis, angle) = (a⁻¹ b).GetRotAngle(axis) (frames.hpp:370-387): the angle is in [0, π],
//   so the arc is the shorter one; for an angle below KDL::epsilon = 1e-7 (GetRotAngle's
//   default eps, utilities/utility.h:194-195) GetRotAngle returns 0 and the axis ±Z.
// - GetRPY(roll, pitch, yaw) (frames.hpp:437-455): "first rotate around X with roll, then
//   around the old Y with pitch, then around old Z with yaw": R = R_z(yaw) R_y(pitch) R_x(roll),
//   rot's intrinsic ZYX (yaw, pitch, roll), ranges [−π, π] × [−π/2, π/2] × [−π, π].
//   GetEulerZYZ(alpha, beta, gamma) (frames.hpp:400-415): R = R_z(α) R_y(β) R_z(γ), rot's
//   intrinsic ZYZ, ranges (−π, π] × [0, π] × (−π, π].
#pragma once

#include <kdl/frames.hpp>
#include <kdl/config.h>

#include <string>

#include "../rot_check/adapter.hpp"

template <>
struct rot::check::adapter<KDL::Rotation> {
  using S = double;
  using scalar = S;
  using Q = KDL::Rotation;
  static std::string name() { return "KDL::Rotation"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q::Quaternion(x, y, z, w); }
  static std::array<S, 4> to_wxyz(const Q& q) {
    S x, y, z, w;
    q.GetQuaternion(x, y, z, w);
    return {w, x, y, z};
  }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const KDL::Vector r = q * KDL::Vector(v[0], v[1], v[2]);
    return {r.x(), r.y(), r.z()};
  }
  static Q inverse(const Q& q) { return q.Inverse(); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    return {{{q(0, 0), q(0, 1), q(0, 2)}, {q(1, 0), q(1, 1), q(1, 2)}, {q(2, 0), q(2, 1), q(2, 2)}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    return Q(a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2]);
  }
  static Q slerp(const Q& a, const Q& b, S t) {
    KDL::Vector axis;
    const S angle = (a.Inverse() * b).GetRotAngle(axis);
    return a * Q::Rot2(axis, t * angle);
  }
  static std::vector<rot::check::euler_convention> euler_conventions() {
    return {{rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, "GetRPY (frames.hpp:437-455)"},
            {rot::parse_euler_sequence("ZYZ"), {{{-1, 1}, {0, 1}, {-1, 1}}}, "GetEulerZYZ (frames.hpp:400-415)"}};
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence& seq) {
    S a, b, c;
    if (seq == rot::parse_euler_sequence("ZYZ")) {
      q.GetEulerZYZ(a, b, c);
      return {a, b, c};
    }
    q.GetRPY(c, b, a);  // (roll, pitch, yaw)
    return {a, b, c};
  }
  // Optional capabilities (/usr/include/kdl/frames.hpp; compiled into liborocos-kdl,
  // frames.cpp):
  // - GetRotAngle(axis, eps) (frames.hpp:379-387): "the rotation angle ... between [0..PI]",
  //   the axis +-Z at angle 0, the one with positive Z-component at PI. angle and to_axis_angle.
  // - Rot(rotvec, angle) (frames.hpp:366-370): "not necessary to normalize rotvec"; the identity
  //   when its norm is too small. from_axis_angle.
  // - GetRot() (frames.hpp:375-377): "a vector with the direction of the equiv. axis and its
  //   norm is angle": to_rotation_vector.
  // No normalize (a matrix), no nlerp, no angular distance, no rotation-vector constructor
  // (Rot takes an axis and an angle).
  static S angle(const Q& q) {
    KDL::Vector n;
    return q.GetRotAngle(n);
  }
  static constexpr double angle_range_in_pi = 1;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    KDL::Vector n;
    const S a = q.GetRotAngle(n);
    return {a, {n.x(), n.y(), n.z()}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) { return Q::Rot(KDL::Vector(n[0], n[1], n[2]), angle); }
  static std::array<S, 3> to_rotation_vector(const Q& q) {
    const KDL::Vector v = q.GetRot();
    return {v.x(), v.y(), v.z()};
  }
};

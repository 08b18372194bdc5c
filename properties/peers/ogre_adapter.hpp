// OGRE 1.12's Ogre::Quaternion (float w, x, y, z, /usr/include/OGRE/OgreQuaternion.h:344;
// Real is float: OGRE_DOUBLE_PRECISION 0, OgreBuildSettings.h:33) with Ogre::Matrix3, under
// the adapter laws. The product, Inverse, Slerp and the matrix and Euler conversions are
// compiled into libOgreMain (OgreQuaternion.cpp, OgreMatrix3.cpp, not installed): the
// headers' statements are quoted, and what they leave open is established by
// ogre_known_answers_test.cpp, not assumed.
//
// Conventions, read from /usr/include/OGRE (checked in ogre_known_answers_test.cpp):
// - Members w, x, y, z (OgreQuaternion.h:344); Quaternion(w, x, y, z) is scalar first
//   (OgreQuaternion.h:69-74).
// - operator*(Quaternion) (OgreQuaternion.h:185): the order is not stated in the header; the
//   KAT shows the Hamilton product, the right factor applied first.
// - q * v "Rotation of a vector by a quaternion" (OgreQuaternion.h:224-225): active (KAT).
// - Inverse() "Apply to non-zero quaternion" (OgreQuaternion.h:219).
// - Matrix3 is m[row][col] ("mat[r][c]", OgreMatrix3.h:96-105, :309), the nine-scalar
//   constructor takes rows (:81-94), Matrix * vector acts on columns (:315-320), and the
//   elementary rotations are the active, right-handed ones (the RX, RY, RZ comment, :38-50).
//   FromRotationMatrix / ToRotationMatrix (OgreQuaternion.h:139-140).
// - Slerp(t, p, q, shortestPath = false) (OgreQuaternion.h:285-300): by default NOT the
//   shortest path ("torque-minimal (unless shortestPath=false)"). The adapter calls it as a
//   user does, with the default.
// - Matrix3::ToEulerAnglesZYX(yaw, pitch, roll) (OgreMatrix3.h:234-247): "The decomposition
//   is yaw*pitch*roll", i.e. R = R_z(yaw) R_y(pitch) R_x(roll), rot's intrinsic ZYX. The
//   header states no ranges; declared here are atan2's and asin's, [−π, π] × [−π/2, π/2] ×
//   [−π, π], and the law checks them.
#pragma once

#include <OGRE/OgreMatrix3.h>
#include <OGRE/OgreQuaternion.h>

#include <string>

#include "../rot_check/adapter.hpp"

namespace rot_peers {
inline std::string ogre_version() {
  return std::to_string(OGRE_VERSION_MAJOR) + "." + std::to_string(OGRE_VERSION_MINOR) + "." + std::to_string(OGRE_VERSION_PATCH);
}
}  // namespace rot_peers

template <>
struct rot::check::adapter<Ogre::Quaternion> {
  using S = Ogre::Real;
  using scalar = S;
  using Q = Ogre::Quaternion;
  static std::string name() { return "Ogre::Quaternion"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(w, x, y, z); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const Ogre::Vector3 r = q * Ogre::Vector3(v[0], v[1], v[2]);
    return {r.x, r.y, r.z};
  }
  static Q inverse(const Q& q) { return q.Inverse(); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    Ogre::Matrix3 m;
    q.ToRotationMatrix(m);  // m[row][col]
    return {{{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    Q q;
    q.FromRotationMatrix(Ogre::Matrix3(a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2]));
    return q;
  }
  static Q slerp(const Q& a, const Q& b, S t) { return Q::Slerp(t, a, b); }  // shortestPath = false, the default
  static std::vector<rot::check::euler_convention> euler_conventions() {
    return {{rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}},
             "Matrix3::ToEulerAnglesZYX: yaw*pitch*roll (OgreMatrix3.h:234); ranges not stated, atan2/asin assumed and checked"}};
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence&) {
    Ogre::Matrix3 m;
    q.ToRotationMatrix(m);
    Ogre::Radian yaw, pitch, roll;
    m.ToEulerAnglesZYX(yaw, pitch, roll);
    return {yaw.valueRadians(), pitch.valueRadians(), roll.valueRadians()};
  }
};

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
  // Matrix3::ToEulerAngles{XYZ, XZY, YXZ, YZX, ZXY, ZYX}(a, b, c) (OgreMatrix3.h:234-248): "The
  // decomposition is yaw*pitch*roll", the first angle about the first letter's axis, so
  // R = R_A(a) R_B(b) R_C(c): rot's intrinsic ABC (the KAT checks ZYX and XYZ). Ranges not
  // stated: atan2's and asin's declared, and checked by the law.
  static std::vector<rot::check::euler_convention> euler_conventions() {
    std::vector<rot::check::euler_convention> c;
    for (const char* seq : {"ZYX", "XYZ", "XZY", "YXZ", "YZX", "ZXY"})
      c.push_back({rot::parse_euler_sequence(seq), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}},
                   std::string("Matrix3::ToEulerAngles") + seq + ": yaw*pitch*roll (OgreMatrix3.h:234-248); ranges not stated, atan2/asin assumed and checked"});
    return c;
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence& seq) {
    Ogre::Matrix3 m;
    q.ToRotationMatrix(m);
    Ogre::Radian a, b, c;
    const std::string s = rot::to_string(seq);
    if (s == "XYZ") m.ToEulerAnglesXYZ(a, b, c);
    else if (s == "XZY") m.ToEulerAnglesXZY(a, b, c);
    else if (s == "YXZ") m.ToEulerAnglesYXZ(a, b, c);
    else if (s == "YZX") m.ToEulerAnglesYZX(a, b, c);
    else if (s == "ZXY") m.ToEulerAnglesZXY(a, b, c);
    else m.ToEulerAnglesZYX(a, b, c);
    return {a.valueRadians(), b.valueRadians(), c.valueRadians()};
  }
  // Optional capabilities (/usr/include/OGRE/OgreQuaternion.h; ToAngleAxis, FromAngleAxis and
  // nlerp are compiled into libOgreMain, not installed):
  // - ToAngleAxis(Radian&, Vector3&) (OgreQuaternion.h:145): no range stated: declared
  //   [0, 2π]. Used for angle and to_axis_angle.
  // - FromAngleAxis(Radian, Vector3) (OgreQuaternion.h:141-144), "roll around that vector by
  //   the specified radians".
  // - nlerp(t, p, q, shortestPath = false) (OgreQuaternion.h:320-335): "torque-minimal (unless
  //   shortestPath=false)": called as a user does, with the default: not the shortest path
  //   (declared false).
  // - normalise() (OgreQuaternion.h:213-218): 1.0f/Norm() * q, in place, Norm() =
  //   sqrt(w² + x² + y² + z²) (:211).
  static S angle(const Q& q) {
    Ogre::Radian a;
    Ogre::Vector3 n;
    q.ToAngleAxis(a, n);
    return a.valueRadians();
  }
  static constexpr double angle_range_in_pi = 2;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    Ogre::Radian a;
    Ogre::Vector3 n;
    q.ToAngleAxis(a, n);
    return {a.valueRadians(), {n.x, n.y, n.z}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) {
    Q q;
    q.FromAngleAxis(Ogre::Radian(angle), Ogre::Vector3(n[0], n[1], n[2]));
    return q;
  }
  static Q nlerp(const Q& a, const Q& b, S t) { return Q::nlerp(t, a, b); }  // shortestPath = false, the default
  static constexpr bool nlerp_shortest_path = false;
  static Q normalize(const Q& q) {
    Q c = q;
    c.normalise();
    return c;
  }
};

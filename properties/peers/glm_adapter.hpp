// glm's quaternions (glm::qua<T>: glm::quat, glm::dquat) under the adapter laws.
//
// Conventions of glm 0.9.9, translated here (not hidden in tolerances):
// - Storage order x, y, z, w (q[0] is x) unless GLM_FORCE_QUAT_DATA_WXYZ; the constructor
//   qua(w, x, y, z) is scalar first. to_wxyz reads the named members.
// - q1 * q2 is the Hamilton product (q2 applied first); q * v rotates v actively.
// - mat3_cast(q) is column-major: m[col][row]; to_matrix transposes the indexing to rot's
//   m[row][col]. quat_cast(mat3) reads it the same way (Shepperd's largest-component pivot).
// - slerp(x, y, a) (ext/quaternion_common.inl) takes the shortest path (negates y when
//   x·y < 0) and falls back to component-wise mix for x·y > 1 − ε, without renormalising;
//   glm::mix is the version without the shortest path (glm#901) and is not the one checked.
// - eulerAngles(q) returns (pitch, yaw, roll) = rotations about (x, y, z) with
//   R = R_z(roll) R_y(yaw) R_x(pitch) (the inverse of the quat(vec3) constructor): rot's
//   intrinsic ZYX with (a, b, c) = (roll, yaw, pitch). Ranges: roll and pitch by atan2 in
//   [−π, π], yaw by asin in [−π/2, π/2] (glm#569: the convention is undocumented).
#pragma once

#ifndef GLM_ENABLE_EXPERIMENTAL
#define GLM_ENABLE_EXPERIMENTAL  // glm/gtx/euler_angles.hpp (the extractEulerAngle* functions)
#endif
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <string>

#include "../rot_check/adapter.hpp"

namespace rot_peers {
inline std::string glm_version() {
  return std::to_string(GLM_VERSION_MAJOR) + "." + std::to_string(GLM_VERSION_MINOR) + "." + std::to_string(GLM_VERSION_PATCH) + "." +
         std::to_string(GLM_VERSION_REVISION);
}
}  // namespace rot_peers

template <class S>
struct rot::check::adapter<glm::qua<S, glm::defaultp>> {
  using scalar = S;
  using Q = glm::qua<S, glm::defaultp>;
  static std::string name() { return std::is_same_v<S, float> ? "glm::quat" : "glm::dquat"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(w, x, y, z); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const glm::vec<3, S, glm::defaultp> r = q * glm::vec<3, S, glm::defaultp>(v[0], v[1], v[2]);
    return {r.x, r.y, r.z};
  }
  static Q inverse(const Q& q) { return glm::inverse(q); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    const glm::mat<3, 3, S, glm::defaultp> m = glm::mat3_cast(q);  // m[col][row]
    return {{{m[0][0], m[1][0], m[2][0]}, {m[0][1], m[1][1], m[2][1]}, {m[0][2], m[1][2], m[2][2]}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    glm::mat<3, 3, S, glm::defaultp> m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[c][r] = a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    return glm::quat_cast(m);
  }
  static Q slerp(const Q& a, const Q& b, S t) { return glm::slerp(a, b, t); }
  // ZYX through eulerAngles(q) (the quaternion's own, above); the other eleven sequences through
  // gtx/euler_angles.hpp's extractEulerAngle<ABC>(mat4, t1, t2, t3) (euler_angles.hpp:236-329,
  // euler_angles.inl:697-900), "the (A * B * C) Euler angles from the rotation matrix": the
  // inverse of eulerAngleA(t1) * eulerAngleB(t2) * eulerAngleC(t3), glm's active elementary
  // rotations on column vectors, i.e. rot's intrinsic ABC with (a, b, c) = (t1, t2, t3)
  // (checked by a standalone program against glm's own forward product: all 12 return
  // (1/4, 1/8, 1/16) within 1 ulp). The matrix is mat4_cast(q). Ranges: Tait–Bryan, the outer
  // angles by atan2 in [−π, π], the middle one atan2(·, C2 ≥ 0) in [−π/2, π/2]; proper
  // (XZX, ...), the middle one atan2(S2 ≥ 0, ·) in [0, π] (e.g. euler_angles.inl:736-744).
  static std::vector<rot::check::euler_convention> euler_conventions() {
    std::vector<rot::check::euler_convention> c = {
        {rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, "glm eulerAngles: (roll, yaw, pitch); atan2, asin, atan2"}};
    for (const char* seq : {"XYZ", "YXZ", "XZY", "YZX", "ZXY"})
      c.push_back({rot::parse_euler_sequence(seq), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, std::string("glm extractEulerAngle") + seq + " (gtx/euler_angles.inl)"});
    for (const char* seq : {"XZX", "XYX", "YXY", "YZY", "ZYZ", "ZXZ"})
      c.push_back({rot::parse_euler_sequence(seq), {{{-1, 1}, {0, 1}, {-1, 1}}}, std::string("glm extractEulerAngle") + seq + " (gtx/euler_angles.inl)"});
    return c;
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence& seq) {
    const std::string n = rot::to_string(seq);
    if (n == "ZYX") {
      const glm::vec<3, S, glm::defaultp> e = glm::eulerAngles(q);  // (pitch x, yaw y, roll z)
      return {e.z, e.y, e.x};
    }
    const glm::mat<4, 4, S, glm::defaultp> m = glm::mat4_cast(q);
    S a = 0, b = 0, c = 0;
    if (n == "XYZ") glm::extractEulerAngleXYZ(m, a, b, c);
    else if (n == "YXZ") glm::extractEulerAngleYXZ(m, a, b, c);
    else if (n == "XZY") glm::extractEulerAngleXZY(m, a, b, c);
    else if (n == "YZX") glm::extractEulerAngleYZX(m, a, b, c);
    else if (n == "ZXY") glm::extractEulerAngleZXY(m, a, b, c);
    else if (n == "XZX") glm::extractEulerAngleXZX(m, a, b, c);
    else if (n == "XYX") glm::extractEulerAngleXYX(m, a, b, c);
    else if (n == "YXY") glm::extractEulerAngleYXY(m, a, b, c);
    else if (n == "YZY") glm::extractEulerAngleYZY(m, a, b, c);
    else if (n == "ZYZ") glm::extractEulerAngleZYZ(m, a, b, c);
    else if (n == "ZXZ") glm::extractEulerAngleZXZ(m, a, b, c);
    return {a, b, c};
  }
  // Optional capabilities (glm 0.9.9.8 headers, /usr/include/glm/ext):
  // - angle(q) (quaternion_trigonometric.inl:6-14): 2 asin(|V|) when |w| > cos(1/2), else
  //   2 acos(w): the angle of q itself, in [0, 2π] (declared 2).
  // - axis(q) (quaternion_trigonometric.inl:17-24): V/sqrt(1 − w²), (0, 0, 1) when 1 − w² ≤ 0.
  //   to_axis_angle = (angle(q), axis(q)), both of q itself (no sign folding).
  // - angleAxis(angle, axis) (quaternion_trigonometric.inl:27-33): (cos(a/2), sin(a/2) axis),
  //   "a normalized axis" (quaternion_trigonometric.hpp:50).
  // - normalize(q) (quaternion_geometric.inl:17-24): q/length(q), the identity for length ≤ 0.
  // - No nlerp: lerp(x, y, a) (quaternion_common.inl:28-38) is x(1 − a) + y a, neither
  //   normalized nor on the shorter arc; nlerp here is normalize(lerp(...)), as a user writes it
  //   (declared not shortest, as Irrlicht's).
  // Not declared: angular distance (none in glm), rotation vector (none; glm::log is the
  // quaternion logarithm).
  static S angle(const Q& q) { return glm::angle(q); }
  static constexpr double angle_range_in_pi = 2;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    const glm::vec<3, S, glm::defaultp> n = glm::axis(q);
    return {glm::angle(q), {n.x, n.y, n.z}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) { return glm::angleAxis(angle, glm::vec<3, S, glm::defaultp>(n[0], n[1], n[2])); }
  static Q normalize(const Q& q) { return glm::normalize(q); }
  static Q nlerp(const Q& a, const Q& b, S t) { return glm::normalize(glm::lerp(a, b, t)); }
  static constexpr bool nlerp_shortest_path = false;
};

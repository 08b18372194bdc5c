// rot's own quaternion under the adapter laws: the reference row of `rotcheck peers` and
// the worked example of an adapter (adapter.hpp). Conventions are rot's (conventions.hpp),
// which are the laws' own, so the adapter only translates types.
#pragma once

#include <rot/rot.hpp>

#include "adapter.hpp"

template <class S>
struct rot::check::adapter<rot::Quaternion<S>> {
  using scalar = S;
  using Q = rot::Quaternion<S>;
  static std::string name() { return "rot::Quaternion"; }
  static Q from_wxyz(S w, S x, S y, S z) { return {w, x, y, z}; }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static Q compose(const Q& a, const Q& b) { return rot::compose(a, b); }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const rot::Vec3<S> r = rot::rotate(q, rot::Vec3<S>{v[0], v[1], v[2]});
    return {r.x, r.y, r.z};
  }
  static Q inverse(const Q& q) { return rot::inverse(q); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    const rot::Mat3<S> m = rot::to_matrix(q);
    return {{{m.m[0][0], m.m[0][1], m.m[0][2]}, {m.m[1][0], m.m[1][1], m.m[1][2]}, {m.m[2][0], m.m[2][1], m.m[2][2]}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    rot::Mat3<S> m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m.m[i][j] = a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return rot::to_quaternion(m);
  }
  static Q slerp(const Q& a, const Q& b, S t) { return rot::slerp(a, b, t); }
  // Ranges (conventions.hpp): outer angles in (−π, π], middle [0, π] (proper) or
  // [−π/2, π/2] (Tait–Bryan).
  static std::vector<rot::check::euler_convention> euler_conventions() {
    return {{rot::parse_euler_sequence("ZXZ"), {{{-1, 1}, {0, 1}, {-1, 1}}}, "rot conventions.hpp"},
            {rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, "rot conventions.hpp"}};
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence& seq) {
    const rot::EulerAngles<S> e = rot::to_euler(q, seq);
    return {e.a, e.b, e.c};
  }
  // The optional capabilities (adapter.hpp), all declared: rotation_angle, 2 atan2(|V|, |w|)
  // in [0, π] (distance.hpp); to_axis_angle with w ≥ 0, angle in [0, π] (convert.hpp);
  // to_quaternion(AxisAngle) (convert.hpp, normalizes the axis); angular_distance from the
  // compensated a*b (distance.hpp); nlerp on the shorter arc (slerp.hpp); normalize
  // (quaternion.hpp); the rotation vector with |v| ≤ π and its exp (convert.hpp).
  static S angle(const Q& q) { return rot::rotation_angle(q); }
  static constexpr double angle_range_in_pi = 1;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    const rot::AxisAngle<S> a = rot::to_axis_angle(q);
    return {a.angle, {a.axis.x, a.axis.y, a.axis.z}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) { return rot::to_quaternion(rot::AxisAngle<S>{{n[0], n[1], n[2]}, angle}); }
  static S angular_distance(const Q& a, const Q& b) { return rot::angular_distance(a, b); }
  static Q nlerp(const Q& a, const Q& b, S t) { return rot::nlerp(a, b, t); }
  static constexpr bool nlerp_shortest_path = true;
  static Q normalize(const Q& q) { return rot::normalize(q); }
  static std::array<S, 3> to_rotation_vector(const Q& q) {
    const rot::RotationVector<S> r = rot::to_rotation_vector(q);
    return {r.v.x, r.v.y, r.v.z};
  }
  static Q from_rotation_vector(const std::array<S, 3>& v) { return rot::to_quaternion(rot::RotationVector<S>{{v[0], v[1], v[2]}}); }
};

// Eigen's Geometry module (Eigen::Quaternion<S>) under the adapter laws.
//
// Conventions of Eigen, translated here (not hidden in tolerances):
// - Storage order x, y, z, w (coeffs()); the constructor Quaternion(w, x, y, z) is scalar
//   first. to_wxyz reads w(), x(), y(), z().
// - q1 * q2 is the Hamilton product (q2 applied first); q * v rotates v actively
//   (Giesen's form, _transformVector); Matrix3 is indexed (row, col), acting on columns.
// - Quaternion(Matrix3) is Shepperd-like (trace > 0, else the largest diagonal).
// - slerp(t, other): shortest path (flips the sign of other's weight when q0·q1 < 0); for
//   |q0·q1| ≥ 1 − ε it falls back to the linear blend (1 − t) q0 + t q1 without
//   renormalising (known-bugs.md).
// - eulerAngles(a0, a1, a2) is a method of the rotation matrix: R = R_a0(e0) R_a1(e1) R_a2(e2),
//   i.e. rot's intrinsic sequence; the documented ranges are [0, π] × [−π, π] × [−π, π]
//   (Eigen GitLab #2617: the first angle is confined to [0, π], the others take up the
//   rest). Declared here: all twelve intrinsic sequences.
#pragma once

#include <Eigen/Geometry>

#include <string>

#include "../rot_check/adapter.hpp"

namespace rot_peers {
inline std::string eigen_version() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
}
}  // namespace rot_peers

template <class S>
struct rot::check::adapter<Eigen::Quaternion<S>> {
  using scalar = S;
  using Q = Eigen::Quaternion<S>;
  using M = Eigen::Matrix<S, 3, 3>;
  static std::string name() { return std::is_same_v<S, float> ? "Eigen::Quaternionf" : "Eigen::Quaterniond"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(w, x, y, z); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w(), q.x(), q.y(), q.z()}; }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const Eigen::Matrix<S, 3, 1> r = q * Eigen::Matrix<S, 3, 1>(v[0], v[1], v[2]);
    return {r(0), r(1), r(2)};
  }
  static Q inverse(const Q& q) { return q.inverse(); }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    const M m = q.toRotationMatrix();
    return {{{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    M m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = a[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return Q(m);
  }
  static Q slerp(const Q& a, const Q& b, S t) { return a.slerp(t, b); }
  static std::vector<rot::check::euler_convention> euler_conventions() {
    const std::array<std::array<double, 2>, 3> r{{{0, 1}, {-1, 1}, {-1, 1}}};
    const char* doc = "Eigen MatrixBase::eulerAngles: [0,pi]x[-pi,pi]x[-pi,pi]";
    // eulerAngles(a0, a1, a2) takes any of the twelve intrinsic sequences (EulerAngles.h:15-37,
    // "mat == AngleAxis(ea[0], a0) * AngleAxis(ea[1], a1) * AngleAxis(ea[2], a2)"): all declared.
    std::vector<rot::check::euler_convention> c;
    for (const char* seq : {"ZXZ", "ZYX", "XYZ", "XZY", "YXZ", "YZX", "ZXY", "XYX", "XZX", "YXY", "YZY", "ZYZ"})
      c.push_back({rot::parse_euler_sequence(seq), r, doc});
    return c;
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence& seq) {
    const Eigen::Matrix<S, 3, 1> e = q.toRotationMatrix().eulerAngles(seq.axes[0], seq.axes[1], seq.axes[2]);
    return {e(0), e(1), e(2)};  // intrinsic only (the conventions above)
  }
  // Optional capabilities (Eigen 3.4.0 headers, /usr/include/eigen3/Eigen/src/Geometry):
  // - AngleAxis(q) (AngleAxis.h:170-190): angle 2 atan2(|V|, |w|) in [0, π], axis V/±|V|
  //   (the sign of w folded into the axis), (1, 0, 0) for the identity; "implicitly
  //   normalizes the quaternion". Used for angle and to_axis_angle.
  // - Quaternion(AngleAxis) (Quaternion.h:561-569): (cos(θ/2), sin(θ/2) axis), the axis used
  //   as given (AngleAxis.h:80 stores it; the class requires it normalized).
  // - angularDistance (Quaternion.h:764-769): 2 atan2(|(a b*).vec|, |(a b*).w|), [0, π].
  // - normalized() (Quaternion.h:132): coeffs().normalized(), i.e. q/|q| with |q| = sqrt of
  //   the squared norm (no scaling).
  // - No rotation vector type: composed from AngleAxis as a user writes it, to_rotation_vector
  //   = angle() * axis() of AngleAxis(q) (so |v| ≤ π, AngleAxis.h:170-190), and
  //   from_rotation_vector = Quaternion(AngleAxis(|v|, v/|v|)) with |v| by stableNorm() (norm()
  //   underflows to 0 below ~1e-154 in double) and the identity for v = 0 (v/|v| is 0/0 there).
  // No nlerp in Eigen's Geometry module: not declared.
  static S angle(const Q& q) { return Eigen::AngleAxis<S>(q).angle(); }
  static constexpr double angle_range_in_pi = 1;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    const Eigen::AngleAxis<S> a(q);
    return {a.angle(), {a.axis()(0), a.axis()(1), a.axis()(2)}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) { return Q(Eigen::AngleAxis<S>(angle, Eigen::Matrix<S, 3, 1>(n[0], n[1], n[2]))); }
  static S angular_distance(const Q& a, const Q& b) { return a.angularDistance(b); }
  static Q normalize(const Q& q) { return q.normalized(); }
  static std::array<S, 3> to_rotation_vector(const Q& q) {
    const Eigen::AngleAxis<S> a(q);
    const Eigen::Matrix<S, 3, 1> v = a.angle() * a.axis();
    return {v(0), v(1), v(2)};
  }
  static Q from_rotation_vector(const std::array<S, 3>& r) {
    const Eigen::Matrix<S, 3, 1> v(r[0], r[1], r[2]);
    const S n = v.stableNorm();
    if (n == S(0)) return Q::Identity();
    return Q(Eigen::AngleAxis<S>(n, v / n));
  }
};

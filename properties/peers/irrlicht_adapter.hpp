// Irrlicht 1.8.5's irr::core::quaternion (f32 X, Y, Z, W) with irr::core::matrix4, under the
// adapter laws (float only: the class is f32 throughout). Header-only: all of it is inline in
// /usr/include/irrlicht/quaternion.h.
//
// Conventions, read from /usr/include/irrlicht (checked in irrlicht_known_answers_test.cpp):
// - Members X, Y, Z, W ("W real part", quaternion.h:179-182); quaternion(x, y, z, w) is
//   scalar last (quaternion.h:34).
// - a * b is NOT the Hamilton product a·b: operator* (quaternion.h:294-303) computes
//   X = b.W a.X + b.X a.W + b.Y a.Z − b.Z a.Y, the Hamilton product b·a (a applied first;
//   operator*= is other * this, :327). compose(a, b) here is b * a.
// - q * v (quaternion.h:634-646, "nVidia SDK implementation") is v + 2W(q×v) + 2q×(q×v): the
//   active rotation of a unit q.
// - makeInverse() negates X, Y, Z (quaternion.h:438-442): the inverse of a unit quaternion only.
// - matrix4 is M[row * 4 + col] (matrix4.h:69-79) acting on row vectors: rotateVect gives
//   v'_j = Σ_i v_i M(i, j) (matrix4.h:1101-1107). getMatrix (quaternion.h:349-377) writes
//   M(0, 1) = 2XY + 2ZW, i.e. the transpose of the column-vector matrix: rot's
//   m[r][c] = M(c, r). quaternion(matrix4) (:201, :234-290) reads the same layout.
// - slerp(q1, q2, time, threshold = 0.05) (quaternion.h:155-156, :531-552): shortest path by
//   negating q1 (not q2) when q1·q2 < 0; for q1·q2 > 1 − threshold (angles below ~36°) it
//   returns lerp(q1, q2, time) = (1 − t) q1 + t q2 (:523-527), not renormalised.
// - toEuler(euler) (quaternion.h:596-631): Z = atan2(2(XY + ZW), X² − Y² − Z² + W²),
//   X = atan2(2(YZ + XW), −X² − Y² + Z² + W²), Y = asin(2(YW − XZ)): R = R_z(Z) R_y(Y) R_x(X),
//   rot's intrinsic ZYX (euler.Z, euler.Y, euler.X), ranges [−π, π] × [−π/2, π/2] × [−π, π];
//   when 2(YW − XZ) is within 1e-6 of ±1 it sets X = 0, Y = ±π/2, Z = ∓2 atan2(X, W).
#pragma once

#include <irrlicht/matrix4.h>
#include <irrlicht/quaternion.h>

#include <string>

#include "../rot_check/adapter.hpp"

template <>
struct rot::check::adapter<irr::core::quaternion> {
  using S = irr::f32;
  using scalar = S;
  using Q = irr::core::quaternion;
  static std::string name() { return "irr::core::quaternion"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(x, y, z, w); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.W, q.X, q.Y, q.Z}; }
  static Q compose(const Q& a, const Q& b) { return b * a; }  // Irrlicht's b * a is Hamilton a·b
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const irr::core::vector3df r = q * irr::core::vector3df(v[0], v[1], v[2]);
    return {r.X, r.Y, r.Z};
  }
  static Q inverse(const Q& q) {
    Q i = q;
    return i.makeInverse();
  }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    irr::core::matrix4 m;
    q.getMatrix(m);  // row-vector convention: the transpose of rot's
    return {{{m(0, 0), m(1, 0), m(2, 0)}, {m(0, 1), m(1, 1), m(2, 1)}, {m(0, 2), m(1, 2), m(2, 2)}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    irr::core::matrix4 m;  // identity, then the transpose of a in the upper 3x3
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(c, r) = a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    return Q(m);
  }
  static Q slerp(const Q& a, const Q& b, S t) {
    Q out;
    return out.slerp(a, b, t);  // threshold = 0.05, the default
  }
  static std::vector<rot::check::euler_convention> euler_conventions() {
    return {{rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, "toEuler: atan2, asin, atan2 (quaternion.h:596-631)"}};
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence&) {
    irr::core::vector3df e;
    q.toEuler(e);
    return {e.Z, e.Y, e.X};
  }
  // Optional capabilities (/usr/include/irrlicht/quaternion.h, all inline):
  // - toAngleAxis(angle, axis) (quaternion.h:575-594): angle = 2 acosf(W) in [0, 2π] (declared
  //   2), axis = V/|V|; angle 0 and axis (0, 1, 0) when core::iszero(|V|) (|V| ≤ 1e-6,
  //   irrMath.h ROUNDING_ERROR_f32) or |W| > 1. Used for angle and to_axis_angle.
  // - fromAngleAxis(angle, axis) (quaternion.h:562-572): "axis must be unit length",
  //   (cos(angle/2), sin(angle/2) axis).
  // - normalize() (quaternion.h:510-519): n = |q|², returned as is when n == 1, else times
  //   reciprocal_squareroot(n) = 1/sqrt(n) (irrMath.h:503-527 without IRRLICHT_FAST_MATH).
  // - No nlerp: lerp(q1, q2, t) (quaternion.h:523-527) is (1 − t) q1 + t q2, neither
  //   normalized nor on the shorter arc; nlerp here is lerp then normalize(), as a user writes
  //   it (declared not shortest).
  static S angle(const Q& q) {
    S a;
    irr::core::vector3df n;
    q.toAngleAxis(a, n);
    return a;
  }
  static constexpr double angle_range_in_pi = 2;
  static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q) {
    S a;
    irr::core::vector3df n;
    q.toAngleAxis(a, n);
    return {a, {n.X, n.Y, n.Z}};
  }
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) {
    Q q;
    return q.fromAngleAxis(angle, irr::core::vector3df(n[0], n[1], n[2]));
  }
  static Q nlerp(const Q& a, const Q& b, S t) {
    Q q;
    q.lerp(a, b, t);
    return q.normalize();
  }
  static constexpr bool nlerp_shortest_path = false;
  static Q normalize(const Q& q) {
    Q c = q;
    return c.normalize();
  }
};

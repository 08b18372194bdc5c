// Assimp's math types (aiQuaterniont<TReal>: aiQuaternion is float unless ASSIMP_DOUBLE_PRECISION,
// /usr/include/assimp/defs.h:252-259; both float and double instantiated here) under the
// adapter laws. Header-only use: libassimp is not linked.
//
// Conventions, read from /usr/include/assimp (checked in assimp_known_answers_test.cpp):
// - Members w, x, y, z (quaternion.h:125); the constructor aiQuaterniont(w, x, y, z) is scalar
//   first (quaternion.h:68-69).
// - q1 * q2 is the Hamilton product, q2 applied first (quaternion.inl:280-286).
// - Rotate(v) = q v q* with Conjugate() (quaternion.inl:300-306, :290-296): active, exact only
//   for unit q. There is no inverse: inverse(q) here is the conjugate, which is the inverse of
//   a unit quaternion (quaternion.h:103).
// - aiMatrix3x3t is "*always* a row-major matrix" (matrix3x3.h:62-66): a1 a2 a3 is row 0, and
//   matrix * vector acts on columns (vector3.inl:57-63). GetMatrix() (quaternion.inl:170-183)
//   assumes a unit quaternion (1 − 2(y² + z²), no division by |q|²); the matrix constructor
//   (quaternion.inl:107-147) is Shepperd's: trace > 0, else the largest diagonal entry.
// - Interpolate(out, start, end, t) (quaternion.inl:222-259): shortest path (end negated when
//   cos θ < 0); for 1 − cos θ ≤ 0.0001 it returns the linear blend (1 − t) start + t end,
//   "because it's faster", without renormalising.
// - Euler angles: aiMatrix4x4t::Decompose(scaling, rotation, position) (matrix4x4.inl:416-465)
//   returns rotation = (x, y, z) angles with "M = Rz * Ry * Rx" (:422): rot's intrinsic ZYX
//   with (a, b, c) = (rotation.z, rotation.y, rotation.x); y = asin(−m20) in [−π/2, π/2],
//   x and z by atan2 in [−π, π]; for |cos y| ≤ ε (getEpsilon, MathFunctions.h:93) x = 0.
#pragma once

#include <assimp/types.h>

#include <string>
#include <type_traits>

#include "../rot_check/adapter.hpp"

#ifndef ROT_ASSIMP_VERSION
#define ROT_ASSIMP_VERSION "unknown"
#endif

template <class S>
struct rot::check::adapter<aiQuaterniont<S>> {
  using scalar = S;
  using Q = aiQuaterniont<S>;
  using M = aiMatrix3x3t<S>;
  static std::string name() { return std::is_same_v<S, float> ? "aiQuaterniont<float>" : "aiQuaterniont<double>"; }
  static Q from_wxyz(S w, S x, S y, S z) { return Q(w, x, y, z); }
  static std::array<S, 4> to_wxyz(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v) {
    const aiVector3t<S> r = q.Rotate(aiVector3t<S>(v[0], v[1], v[2]));
    return {r.x, r.y, r.z};
  }
  static Q inverse(const Q& q) {
    Q c = q;
    return c.Conjugate();
  }
  static std::array<std::array<S, 3>, 3> to_matrix(const Q& q) {
    const M m = q.GetMatrix();  // row-major: a = row 0
    return {{{m.a1, m.a2, m.a3}, {m.b1, m.b2, m.b3}, {m.c1, m.c2, m.c3}}};
  }
  static Q from_matrix(const std::array<std::array<S, 3>, 3>& a) {
    return Q(M(a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2]));
  }
  static Q slerp(const Q& a, const Q& b, S t) {
    Q out;
    Q::Interpolate(out, a, b, t);
    return out;
  }
  static std::vector<rot::check::euler_convention> euler_conventions() {
    return {{rot::parse_euler_sequence("ZYX"), {{{-1, 1}, {-0.5, 0.5}, {-1, 1}}}, "aiMatrix4x4t::Decompose: atan2, asin, atan2 (matrix4x4.inl:439-463)"}};
  }
  static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence&) {
    aiVector3t<S> scaling, angles, position;
    aiMatrix4x4t<S>(q.GetMatrix()).Decompose(scaling, angles, position);
    return {angles.z, angles.y, angles.x};
  }
  // Optional capabilities (/usr/include/assimp/quaternion.inl):
  // - aiQuaterniont(axis, angle) (quaternion.h:79, quaternion.inl:189-199): normalizes the
  //   axis (axis.Normalize()), then (cos(angle/2), sin(angle/2) axis).
  // - Normalize() (quaternion.inl:263-276): 1/sqrt(x² + y² + z² + w²) times each component, in
  //   place; the zero quaternion is left as is.
  // No angle or axis getter, no nlerp, no rotation vector: not declared.
  static Q from_axis_angle(const std::array<S, 3>& n, S angle) { return Q(aiVector3t<S>(n[0], n[1], n[2]), angle); }
  static Q normalize(const Q& q) {
    Q c = q;
    return c.Normalize();
  }
};

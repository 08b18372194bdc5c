// Ceres Solver 2.1's ceres/rotation.h under the adapter laws. Ceres is function-first: its
// quaternions are plain T[4] arrays, so the adapter's type is rot_peers::CeresQuat<T>, four
// scalars in Ceres' order; float and double (the functions are templates on T).
//
// Conventions, read from /usr/include/ceres/rotation.h (checked in ceres_known_answers_test.cpp):
// - q[0] is w: QuaternionProduct's zw[0] = z0w0 − z1w1 − z2w2 − z3w3 (rotation.h:559-568),
//   QuaternionToScaledRotation's R(0, 0) = aa + bb − cc − dd with a = q[0] (:470-492).
// - QuaternionProduct(z, w, zw) is the Hamilton product z·w, w applied first (rotation.h:200-204,
//   :559-568; "R(q1 * q2) = R(q1) * R(q2)", :151).
// - UnitQuaternionRotatePoint(q, pt, result): "result = R(q) * pt", "Assumes the quaternion
//   is unit norm" (rotation.h:176-188, :518-536): active. No inverse: inverse(q) here is the
//   conjugate (−x, −y, −z), the inverse of a unit quaternion.
// - QuaternionToRotation(q, R) writes R ROW MAJOR ("WARNING: The rotation matrix is ROW
//   MAJOR", rotation.h:165-170), normalised by |q|² (:502-515). RotationMatrixToQuaternion(R, q)
//   with a plain pointer reads R COLUMN major (rotation.h:99-103, :323-325): the two plain
//   pointer overloads disagree. from_matrix passes RowMajorAdapter3x3 (rotation.h:79) to read
//   rot's row-major matrix; the algorithm is Shoemake's (trace ≥ 0, else the largest diagonal,
//   :327-360).
// - Ceres has no SLERP: slerp(a, b, t) here is a·exp(t·log(a*·b')) with b' = ±b, a·b' ≥ 0
//   (the shorter arc: the sign choice is the adapter's), through QuaternionProduct,
//   QuaternionToAngleAxis ("must be a unit quaternion", rotation.h:90-97, angle in [−π, π],
//   :278-321) and AngleAxisToQuaternion (:249-275).
// - No Euler extraction: only EulerAnglesToRotationMatrix (degrees, R = Rz Ry Rx, :127-137).
#pragma once

#include <ceres/rotation.h>
#include <ceres/version.h>

#include <string>
#include <type_traits>

#include "../rot_check/adapter.hpp"

namespace rot_peers {
template <class T>
struct CeresQuat {
  T q[4];  // w, x, y, z, Ceres' order
};
}  // namespace rot_peers

template <class T>
struct rot::check::adapter<rot_peers::CeresQuat<T>> {
  using scalar = T;
  using Q = rot_peers::CeresQuat<T>;
  static std::string name() { return std::is_same_v<T, float> ? "ceres T[4] (float)" : "ceres T[4] (double)"; }
  static Q from_wxyz(T w, T x, T y, T z) { return Q{{w, x, y, z}}; }
  static std::array<T, 4> to_wxyz(const Q& q) { return {q.q[0], q.q[1], q.q[2], q.q[3]}; }
  static Q compose(const Q& a, const Q& b) {
    Q r;
    ceres::QuaternionProduct(a.q, b.q, r.q);
    return r;
  }
  static std::array<T, 3> rotate(const Q& q, const std::array<T, 3>& v) {
    T r[3];
    ceres::UnitQuaternionRotatePoint(q.q, v.data(), r);
    return {r[0], r[1], r[2]};
  }
  static Q inverse(const Q& q) { return Q{{q.q[0], -q.q[1], -q.q[2], -q.q[3]}}; }
  static std::array<std::array<T, 3>, 3> to_matrix(const Q& q) {
    T R[9];
    ceres::QuaternionToRotation(q.q, R);  // row major
    return {{{R[0], R[1], R[2]}, {R[3], R[4], R[5]}, {R[6], R[7], R[8]}}};
  }
  static Q from_matrix(const std::array<std::array<T, 3>, 3>& a) {
    const T R[9] = {a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2], a[2][0], a[2][1], a[2][2]};
    Q q;
    ceres::RotationMatrixToQuaternion(ceres::RowMajorAdapter3x3(R), q.q);
    return q;
  }
  static Q slerp(const Q& a, const Q& b, T t) {
    const T dot = a.q[0] * b.q[0] + a.q[1] * b.q[1] + a.q[2] * b.q[2] + a.q[3] * b.q[3];
    const Q bb = dot < T(0) ? Q{{-b.q[0], -b.q[1], -b.q[2], -b.q[3]}} : b;  // the shorter arc
    const Q d = compose(inverse(a), bb);
    T aa[3];
    ceres::QuaternionToAngleAxis(d.q, aa);
    for (T& x : aa) x *= t;
    Q step;
    ceres::AngleAxisToQuaternion(aa, step.q);
    return compose(a, step);
  }
  // Optional capabilities (/usr/include/ceres/rotation.h): Ceres' "angle-axis" is the rotation
  // vector (its norm is the angle, rotation.h:90-97).
  // - QuaternionToAngleAxis(q, aa) (rotation.h:278-321): "must be a unit quaternion", 2
  //   atan2(|V|, w) / |V| times V, with atan2(−|V|, −w) for w < 0 (so |aa| ≤ π), and 2V where
  //   |V|² is 0 (underflow included).
  // - AngleAxisToQuaternion(aa, q) (rotation.h:249-275): θ = sqrt(|aa|²), (cos(θ/2),
  //   sin(θ/2)/θ aa); for |aa|² = 0 (underflow included) (1, aa/2).
  static std::array<T, 3> to_rotation_vector(const Q& q) {
    T aa[3];
    ceres::QuaternionToAngleAxis(q.q, aa);
    return {aa[0], aa[1], aa[2]};
  }
  static Q from_rotation_vector(const std::array<T, 3>& v) {
    Q q;
    ceres::AngleAxisToQuaternion(v.data(), q.q);
    return q;
  }
};

// Boost.QVM (Boost 1.74, in libboost-dev) boost::qvm::quat<T> under the adapter laws, float
// and double, with boost::qvm::mat<T, 3, 3> and vec<T, 3>. Header-only.
//
// Conventions, read from /usr/include/boost/qvm (checked in qvm_known_answers_test.cpp):
// - quat<T> is T a[4] (quat.hpp:20-22) with a[0] the scalar: S(q) reads element 0, X, Y, Z
//   elements 1-3 (quat_access.hpp:114-117).
// - a * b is the Hamilton product a·b, b applied first (quat_operations.hpp:579-597:
//   r0 = a0b0 − a1b1 − a2b2 − a3b3, r1 = a0b1 + a1b0 + a2b3 − a3b2).
// - q * v (quat_vec_operations.hpp:26-52) is the matrix of q times v: active for unit q.
// - inverse(q) = conjugate / |q|², throwing zero_magnitude_error at 0 (quat_operations.hpp:440-458).
// - mat<T, R, C> is T a[R][C], a[row][col] (mat.hpp:23); convert_to<mat<T,3,3>>(q)
//   (gen/mat_operations3.hpp:1122-1157) writes (0, 1) = 2(bc − ad), the active column-vector
//   matrix, assuming |q| = 1; convert_to<quat<T>>(m) (quat_operations.hpp:124-171) is
//   Shepperd's (trace > 0, else the largest diagonal entry).
// - slerp(a, b, t) (quat_operations.hpp:712-729): θ = acos(a·b), a·scale + b·invscale for
//   a·b < 1, else normalized(a + (b − a) t). There is no sign flip: it follows the arc the
//   signs give (the longer one when a·b < 0; `sc` is set to one and never changed, :718).
// - No Euler-angle extraction.
#pragma once

#include <boost/qvm/gen/mat_operations3.hpp>
#include <boost/qvm/mat.hpp>
#include <boost/qvm/mat_access.hpp>
#include <boost/qvm/quat.hpp>
#include <boost/qvm/quat_access.hpp>
#include <boost/qvm/quat_operations.hpp>
#include <boost/qvm/quat_vec_operations.hpp>
#include <boost/qvm/vec.hpp>
#include <boost/version.hpp>

#include <string>
#include <type_traits>

#include "../rot_check/adapter.hpp"

namespace rot_peers {
inline std::string boost_version() {
  return std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." + std::to_string(BOOST_VERSION % 100);
}
}  // namespace rot_peers

template <class T>
struct rot::check::adapter<boost::qvm::quat<T>> {
  using scalar = T;
  using Q = boost::qvm::quat<T>;
  using M = boost::qvm::mat<T, 3, 3>;
  static std::string name() { return std::is_same_v<T, float> ? "boost::qvm::quat<float>" : "boost::qvm::quat<double>"; }
  static Q from_wxyz(T w, T x, T y, T z) { return Q{{w, x, y, z}}; }
  static std::array<T, 4> to_wxyz(const Q& q) { return {q.a[0], q.a[1], q.a[2], q.a[3]}; }
  static Q compose(const Q& a, const Q& b) { return a * b; }
  static std::array<T, 3> rotate(const Q& q, const std::array<T, 3>& v) {
    const boost::qvm::vec<T, 3> r = q * boost::qvm::vec<T, 3>{{v[0], v[1], v[2]}};
    return {r.a[0], r.a[1], r.a[2]};
  }
  static Q inverse(const Q& q) { return boost::qvm::inverse(q); }
  static std::array<std::array<T, 3>, 3> to_matrix(const Q& q) {
    const M m = boost::qvm::convert_to<M>(q);  // a[row][col]
    return {{{m.a[0][0], m.a[0][1], m.a[0][2]}, {m.a[1][0], m.a[1][1], m.a[1][2]}, {m.a[2][0], m.a[2][1], m.a[2][2]}}};
  }
  static Q from_matrix(const std::array<std::array<T, 3>, 3>& a) {
    M m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m.a[r][c] = a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    return boost::qvm::convert_to<Q>(m);
  }
  static Q slerp(const Q& a, const Q& b, T t) { return boost::qvm::slerp(a, b, t); }
  // Optional capabilities (/usr/include/boost/qvm/quat_operations.hpp):
  // - rot_quat(axis, angle) (quat_operations.hpp:977-980, rot_quat_ :918-933): the axis
  //   scaled by 1/sqrt(|axis|²), (cos(angle/2), sin(angle/2) axis).
  // - normalized(q) (quat_operations.hpp:635-653): q times 1/sqrt(|q|²).
  // No angle or axis getter, no nlerp, no rotation vector: not declared.
  static Q from_axis_angle(const std::array<T, 3>& n, T angle) {
    return boost::qvm::rot_quat(boost::qvm::vec<T, 3>{{n[0], n[1], n[2]}}, angle);
  }
  static Q normalize(const Q& q) { return boost::qvm::normalized(q); }
};

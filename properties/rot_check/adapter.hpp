// The adapter: what a user writes once so that the property suite checks their own
// quaternion type. Specialise rot::check::adapter<Q> with these static members (all
// quaternions are unit quaternions representing rotations; the scalar is S):
//
//   using scalar = S;                                          // float, double, ...
//   static std::string name();                                 // e.g. "Eigen::Quaterniond"
//   static Q from_wxyz(S w, S x, S y, S z);                    // construct, scalar first
//   static std::array<S, 4> to_wxyz(const Q& q);               // read back, scalar first
//   static Q compose(const Q& a, const Q& b);                  // b first, then a (Hamilton a·b)
//   static std::array<S, 3> rotate(const Q& q, const std::array<S, 3>& v);   // q v q*
//   static Q inverse(const Q& q);
//   static std::array<std::array<S, 3>, 3> to_matrix(const Q& q);            // m[row][col]
//   static Q from_matrix(const std::array<std::array<S, 3>, 3>& m);          // m[row][col]
//   static Q slerp(const Q& a, const Q& b, S t);               // t = 0 gives a, t = 1 gives b
//
// and, optionally, Euler-angle extraction for the sequences the type supports:
//
//   static std::vector<rot::check::euler_convention> euler_conventions();
//   static std::array<S, 3> to_euler(const Q& q, const rot::EulerSequence& seq);
//
// to_euler returns the angles (a, b, c) of seq in rot's convention (rot/conventions.hpp):
// intrinsic "ZYX" means R = R_z(a) R_y(b) R_x(c); extrinsic "xyz" means R = R_z(c) R_y(b) R_x(a).
// Each euler_convention names a sequence and the range the type promises for each angle,
// in units of π (Eigen's eulerAngles: {0, 1}, {-1, 1}, {-1, 1}).
//
// Conventions of the checks (the adapter translates the type's own into these, and its
// comment should say how — storage order, matrix layout, which arc slerp takes):
// Hamilton product ij = k, active rotations, right-handed frames, matrices act on column
// vectors. Quaternions are compared up to sign wherever the rotation is what matters (q ≡ −q).
// The properties are in laws.hpp; gtest.hpp registers them as GoogleTest tests.
#pragma once

#include <rot/euler.hpp>

#include <array>
#include <concepts>
#include <string>
#include <vector>

namespace rot::check {

template <class Q>
struct adapter;  // specialise for your type

// A declared Euler sequence and the promised range of each angle, [lo·π, hi·π].
struct euler_convention {
  rot::EulerSequence sequence;
  std::array<std::array<double, 2>, 3> range_in_pi;
  std::string note;  // where the range comes from (the type's documentation)
};

template <class Q>
concept adapted = requires(const Q& q, const std::array<typename adapter<Q>::scalar, 3>& v,
                           const std::array<std::array<typename adapter<Q>::scalar, 3>, 3>& m,
                           typename adapter<Q>::scalar s) {
  { adapter<Q>::name() } -> std::convertible_to<std::string>;
  { adapter<Q>::from_wxyz(s, s, s, s) } -> std::convertible_to<Q>;
  { adapter<Q>::to_wxyz(q) } -> std::convertible_to<std::array<typename adapter<Q>::scalar, 4>>;
  { adapter<Q>::compose(q, q) } -> std::convertible_to<Q>;
  { adapter<Q>::rotate(q, v) } -> std::convertible_to<std::array<typename adapter<Q>::scalar, 3>>;
  { adapter<Q>::inverse(q) } -> std::convertible_to<Q>;
  { adapter<Q>::to_matrix(q) } -> std::convertible_to<std::array<std::array<typename adapter<Q>::scalar, 3>, 3>>;
  { adapter<Q>::from_matrix(m) } -> std::convertible_to<Q>;
  { adapter<Q>::slerp(q, q, s) } -> std::convertible_to<Q>;
};

template <class Q>
concept adapted_with_euler = adapted<Q> && requires(const Q& q, const rot::EulerSequence& seq) {
  { adapter<Q>::euler_conventions() } -> std::convertible_to<std::vector<euler_convention>>;
  { adapter<Q>::to_euler(q, seq) } -> std::convertible_to<std::array<typename adapter<Q>::scalar, 3>>;
};

}  // namespace rot::check

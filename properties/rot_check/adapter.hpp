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
// and, each optional and declared by defining it (one concept each, below; the laws of an
// undeclared capability are listed as not-declared):
//
//   static S angle(const Q& q);                                // rotation angle of q
//   static constexpr double angle_range_in_pi = 1;             // angle in [0, π] (1) or [0, 2π] (2)
//   static std::pair<S, std::array<S, 3>> to_axis_angle(const Q& q);        // (angle, unit axis)
//   static Q from_axis_angle(const std::array<S, 3>& unit_axis, S angle);   // any angle
//   static S angular_distance(const Q& a, const Q& b);         // angle of a⁻¹b, in [0, π]
//   static Q nlerp(const Q& a, const Q& b, S t);               // normalize((1 − t) a + t b')
//   static constexpr bool nlerp_shortest_path = true;          // b' = ±b with a·b' ≥ 0, else b' = b
//   static Q normalize(const Q& q);                            // q/|q|, any non-zero q
//   static std::array<S, 3> to_rotation_vector(const Q& q);    // θ n, |θ n| ≤ π
//   static Q from_rotation_vector(const std::array<S, 3>& v);  // exp(v/2)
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
#include <utility>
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

// ---- optional capabilities (laws.hpp, after the mandatory laws and Euler) ---------------
template <class Q>
concept adapted_with_angle = adapted<Q> && requires(const Q& q) {
  { adapter<Q>::angle(q) } -> std::convertible_to<typename adapter<Q>::scalar>;
  { adapter<Q>::angle_range_in_pi } -> std::convertible_to<double>;
};
template <class Q>
concept adapted_with_to_axis_angle = adapted<Q> && requires(const Q& q) {
  { adapter<Q>::to_axis_angle(q) } -> std::convertible_to<std::pair<typename adapter<Q>::scalar, std::array<typename adapter<Q>::scalar, 3>>>;
};
template <class Q>
concept adapted_with_from_axis_angle = adapted<Q> && requires(const std::array<typename adapter<Q>::scalar, 3>& n, typename adapter<Q>::scalar s) {
  { adapter<Q>::from_axis_angle(n, s) } -> std::convertible_to<Q>;
};
template <class Q>
concept adapted_with_angular_distance = adapted<Q> && requires(const Q& q) {
  { adapter<Q>::angular_distance(q, q) } -> std::convertible_to<typename adapter<Q>::scalar>;
};
template <class Q>
concept adapted_with_nlerp = adapted<Q> && requires(const Q& q, typename adapter<Q>::scalar s) {
  { adapter<Q>::nlerp(q, q, s) } -> std::convertible_to<Q>;
  { adapter<Q>::nlerp_shortest_path } -> std::convertible_to<bool>;
};
template <class Q>
concept adapted_with_normalize = adapted<Q> && requires(const Q& q) {
  { adapter<Q>::normalize(q) } -> std::convertible_to<Q>;
};
template <class Q>
concept adapted_with_to_rotation_vector = adapted<Q> && requires(const Q& q) {
  { adapter<Q>::to_rotation_vector(q) } -> std::convertible_to<std::array<typename adapter<Q>::scalar, 3>>;
};
template <class Q>
concept adapted_with_from_rotation_vector = adapted<Q> && requires(const std::array<typename adapter<Q>::scalar, 3>& v) {
  { adapter<Q>::from_rotation_vector(v) } -> std::convertible_to<Q>;
};

}  // namespace rot::check

// The gate for the toy type: the adapter (what a user writes once) and one line per type.
#include <rot_check/gtest.hpp>

#include "toy_quaternion.hpp"

template <bool B>
struct rot::check::adapter<toy::Quat<B>> {
  using scalar = double;
  using Q = toy::Quat<B>;
  static std::string name() { return B ? "toy::Quat<with bug>" : "toy::Quat"; }
  static Q from_wxyz(double w, double x, double y, double z) { return {w, x, y, z}; }
  static std::array<double, 4> to_wxyz(const Q& q) { return {q.w, q.x, q.y, q.z}; }
  static Q compose(const Q& a, const Q& b) { return toy::compose(a, b); }
  static std::array<double, 3> rotate(const Q& q, const std::array<double, 3>& v) { return toy::rotate(q, v); }
  static Q inverse(const Q& q) { return toy::inverse(q); }
  static std::array<std::array<double, 3>, 3> to_matrix(const Q& q) { return toy::to_matrix(q); }
  static Q from_matrix(const std::array<std::array<double, 3>, 3>& m) { return toy::from_matrix<B>(m); }
  static Q slerp(const Q& a, const Q& b, double t) { return toy::slerp(a, b, t); }
};

ROT_CHECK_GTEST_SUITE(Toy, toy::Quat<false>);
ROT_CHECK_GTEST_SUITE(ToyWithBug, toy::Quat<true>);

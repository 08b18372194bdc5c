// Operation counts of the lecture's cost claims (C23–C25, C27), measured on Counted<double>
// over one fixed pair of rotations and one vector: the evidence `rotcheck prove` reads, and
// what it prints as worked instances.
#pragma once

#include <lecture/forms.hpp>
#include <rot/rot.hpp>

namespace rotcheck::cli {

struct Costs {
  rot::OpCounts compose_m, compose_q, rotate_m, rotate_sandwich, rotate_fast, rotate_aa, rotvec_to_q;
};

template <class F>
rot::OpCounts count_ops(F&& f) {
  rot::CountScope scope;
  [[maybe_unused]] const auto r = f();
  return scope.counts();
}

inline Costs measure_costs() {
  using Q = rot::Quaternion<double>;
  using C = rot::Counted<double>;
  const Q q0d = rot::normalize(Q{1, 2, 3, 4}), q1d = rot::normalize(Q{-5, 1, 7, 2});
  const auto liftq = [](const Q& q) { return rot::Quaternion<C>{q.w, q.x, q.y, q.z}; };
  const auto liftm = [](const rot::Mat3<double>& m) {
    rot::Mat3<C> r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m.m[i][j];
    return r;
  };
  Costs c;
  const auto q0 = liftq(q0d), q1 = liftq(q1d);
  const auto m0 = liftm(rot::to_matrix(q0d)), m1 = liftm(rot::to_matrix(q1d));
  const rot::Vec3<C> v{0.25, -1.5, 2.0};
  c.compose_m = count_ops([&] { return rot::compose(m0, m1); });
  // The Hamilton product as the lecture counts it: the plain form (rot::compose evaluates it
  // with compensated arithmetic in double, counted by rotcheck opcount as its own row).
  c.compose_q = count_ops([&] { return lecture::hamilton(q0, q1); });
  c.rotate_m = count_ops([&] { return rot::rotate(m0, v); });
  c.rotate_sandwich = count_ops([&] { return lecture::rotate_sandwich(q0, v); });
  c.rotate_fast = count_ops([&] { return lecture::rotate_fast(q0, v); });
  const auto aa = rot::to_axis_angle(q0);
  // Rodrigues' formula as the lecture counts it: the plain form (rotate(AxisAngle, v) evaluates
  // it with compensated arithmetic in double, counted by rotcheck opcount as its own row).
  c.rotate_aa = count_ops([&] { return rot::detail::rotate_rodrigues_plain(aa, v); });
  const auto rv = rot::to_rotation_vector(q0);
  c.rotvec_to_q = count_ops([&] { return rot::to_quaternion(rv); });
  return c;
}

}  // namespace rotcheck::cli

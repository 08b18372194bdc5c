// The implementation a law checks. Every law is a template `law<S, Impl = RotImpl>()` that calls
// the functions under test as `Impl::f(...)`; RotImpl, defined once here, forwards each to the
// library. A broken variant (properties/broken/) derives from RotImpl and hides one function
// with a deliberately wrong one, so that the law-power tests (law_power_test.cpp, label
// `law-power`) can show each law failing, for its own reason, against a realistic bug.
//
// The forwarders are static member function templates taking their arguments by const
// reference, as every rot function does; they return by value what rot returns, so the laws
// read exactly as before with `rot::` replaced by `Impl::`. The Hamilton product is `mul`
// (operator* in the library).
#pragma once

#include <lecture/forms.hpp>
#include <rot/rot.hpp>

#include <random>
#include <vector>

namespace rot_props {

struct RotImpl {
  // quaternion.hpp, vec3.hpp, distance.hpp
  template <class P, class Q> static auto mul(const P& p, const Q& q) { return p * q; }
  template <class... A> static auto compose(const A&... a) { return rot::compose(a...); }
  template <class... A> static auto conjugate(const A&... a) { return rot::conjugate(a...); }
  template <class... A> static auto inverse(const A&... a) { return rot::inverse(a...); }
  template <class... A> static auto norm(const A&... a) { return rot::norm(a...); }
  template <class... A> static auto squared_norm(const A&... a) { return rot::squared_norm(a...); }
  template <class... A> static auto normalize(const A&... a) { return rot::normalize(a...); }
  template <class... A> static auto rescale_first_order(const A&... a) { return rot::rescale_first_order(a...); }
  template <class... A> static auto accurate_cross(const A&... a) { return rot::accurate_cross(a...); }
  template <class... A> static auto from_axis_angle_unit(const A&... a) { return rot::from_axis_angle_unit(a...); }
  template <class... A> static auto rotate(const A&... a) { return rot::rotate(a...); }
  template <class... A> static auto rotate_fast(const A&... a) { return lecture::rotate_fast(a...); }
  template <class... A> static auto rotate_sandwich(const A&... a) { return lecture::rotate_sandwich(a...); }
  template <class... A> static auto angular_distance(const A&... a) { return rot::angular_distance(a...); }
  template <class... A> static auto rotation_angle(const A&... a) { return rot::rotation_angle(a...); }
  // complex2d.hpp
  template <class... A> static auto rotation2d(const A&... a) { return rot::rotation2d(a...); }
  template <class... A> static auto rotate2d(const A&... a) { return rot::rotate2d(a...); }
  template <class... A> static auto compose2d(const A&... a) { return rot::compose2d(a...); }
  template <class... A> static auto angle2d(const A&... a) { return rot::angle2d(a...); }
  // convert.hpp, axis_angle.hpp, euler.hpp
  template <class... A> static auto to_matrix(const A&... a) { return rot::to_matrix(a...); }
  template <class... A> static auto to_matrix_unit(const A&... a) { return rot::to_matrix_unit(a...); }
  template <class... A> static auto to_quaternion(const A&... a) { return rot::to_quaternion(a...); }
  template <class... A> static auto to_axis_angle(const A&... a) { return rot::to_axis_angle(a...); }
  template <class... A> static auto to_rotation_vector(const A&... a) { return rot::to_rotation_vector(a...); }
  template <class... A> static auto to_euler(const A&... a) { return rot::to_euler(a...); }
  template <class... A> static auto lerp_euler(const A&... a) { return rot::lerp_euler(a...); }
  // slerp.hpp
  template <class... A> static auto slerp(const A&... a) { return rot::slerp(a...); }
  template <class... A> static auto slerp_power(const A&... a) { return lecture::slerp_power(a...); }
  template <class... A> static auto slerp_sine(const A&... a) { return lecture::slerp_sine(a...); }
  template <class... A> static auto nlerp(const A&... a) { return rot::nlerp(a...); }
  template <class... A> static auto lerp_matrix(const A&... a) { return rot::lerp_matrix(a...); }
  // orthonormalize.hpp
  template <class... A> static auto nearest_rotation(const A&... a) { return rot::nearest_rotation(a...); }
  template <class... A> static auto gram_schmidt(const A&... a) { return rot::gram_schmidt(a...); }
  // align.hpp, mean.hpp, spline.hpp (vectors in, as the laws hold them)
  template <class... A> static auto rotation_between(const A&... a) { return rot::rotation_between(a...); }
  template <class S>
  static rot::Alignment<S> align_vectors(const std::vector<rot::Vec3<S>>& a, const std::vector<rot::Vec3<S>>& b, const std::vector<S>& w) {
    return rot::align_vectors<S>(a, b, w);
  }
  template <class S>
  static rot::RotationMean<S> chordal_mean(const std::vector<rot::Quaternion<S>>& q, const std::vector<S>& w) {
    return rot::chordal_mean<S>(q, w);
  }
  template <class S>
  static rot::RotationMean<S> geodesic_mean(const std::vector<rot::Quaternion<S>>& q, const std::vector<S>& w) {
    return rot::geodesic_mean<S>(q, w);
  }
  template <class S>
  static rot::Squad<S> make_squad(const std::vector<rot::Quaternion<S>>& keys) {
    return rot::make_squad<S>(keys);
  }
  template <class S>
  static rot::RotationSpline<S> make_rotation_spline(const std::vector<S>& times, const std::vector<rot::Quaternion<S>>& keys) {
    return rot::make_rotation_spline<S>(times, keys);
  }
  template <class... A> static auto evaluate(const A&... a) { return rot::evaluate(a...); }
  // random.hpp
  template <class S> static rot::Quaternion<S> random_rotation(std::mt19937_64& rng) { return rot::random_rotation<S>(rng); }
};

}  // namespace rot_props

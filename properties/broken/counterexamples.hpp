// Bad falsifiers for the lecture's counter-examples (laws/counterexamples.hpp): each makes
// the false law "fail" for a wrong reason — an exception, a NaN — or not at all (an
// implementation for which the claim happens to be true). None may be accepted as the
// counterexample (law_power_test.cpp).
#pragma once

#include <rot/rot.hpp>

#include <limits>

#include "../support/impl.hpp"

namespace rot_props::broken {

using rot::Mat3;
using rot::Quaternion;

template <class S>
S nan_of() {
  return std::numeric_limits<S>::quiet_NaN();
}

// C11: a product that throws / returns NaN; the commutative product without V×V'.
struct ProductThrows : RotImpl {
  template <class S>
  static Quaternion<S> mul(const Quaternion<S>&, const Quaternion<S>&) {
    throw rot::invalid_rotation("product: not implemented");
  }
};
struct ProductReturnsNaN : RotImpl {
  template <class S>
  static Quaternion<S> mul(const Quaternion<S>&, const Quaternion<S>&) {
    return {nan_of<S>(), nan_of<S>(), nan_of<S>(), nan_of<S>()};
  }
};

// C5: a blend that throws / returns NaN; the blend through quaternions (a rotation).
struct LerpMatrixThrows : RotImpl {
  template <class S>
  static Mat3<S> lerp_matrix(const Mat3<S>&, const Mat3<S>&, const S&) {
    throw rot::invalid_rotation("lerp_matrix: not implemented");
  }
};
struct LerpMatrixReturnsNaN : RotImpl {
  template <class S>
  static Mat3<S> lerp_matrix(const Mat3<S>& m0, const Mat3<S>& m1, const S& t) {
    Mat3<S> r = rot::lerp_matrix(m0, m1, t);
    r.m[1][1] = nan_of<S>();
    return r;
  }
};
struct LerpMatrixThroughQuaternions : RotImpl {
  template <class S>
  static Mat3<S> lerp_matrix(const Mat3<S>& m0, const Mat3<S>& m1, const S& t) {
    return rot::to_matrix(rot::slerp(rot::to_quaternion(m0), rot::to_quaternion(m1), t));
  }
};

// C2: an Euler blend that throws / returns NaN; the blend along the geodesic.
struct LerpEulerThrows : RotImpl {
  template <class S>
  static rot::EulerAngles<S> lerp_euler(const rot::EulerAngles<S>&, const rot::EulerAngles<S>&, const S&) {
    throw rot::invalid_rotation("lerp_euler: not implemented");
  }
};
struct LerpEulerReturnsNaN : RotImpl {
  template <class S>
  static rot::EulerAngles<S> lerp_euler(const rot::EulerAngles<S>& e0, const rot::EulerAngles<S>& e1, const S& t) {
    rot::EulerAngles<S> r = rot::lerp_euler(e0, e1, t);
    r.b = nan_of<S>();
    return r;
  }
};
struct LerpEulerAlongTheGeodesic : RotImpl {
  template <class S>
  static rot::EulerAngles<S> lerp_euler(const rot::EulerAngles<S>& e0, const rot::EulerAngles<S>& e1, const S& t) {
    return rot::to_euler(rot::slerp(rot::to_quaternion(e0), rot::to_quaternion(e1), t), e0.seq);
  }
};

}  // namespace rot_props::broken

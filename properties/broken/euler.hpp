// Broken Euler angles, each a realistic bug that a law of laws/euler.hpp must catch
// (law_power_test.cpp).
#pragma once

#include <rot/euler.hpp>

#include <cmath>
#include <utility>

#include "../support/impl.hpp"

namespace rot_props::broken {

using rot::EulerAngles;

// The intrinsic sequence read as the extrinsic one (and vice versa): R_C(c) R_B(b) R_A(a) for
// ABC (moble/quaternion#226, glm#569: convention confusion).
struct EulerIntrinsicReadAsExtrinsic : RotImpl {
  template <class S>
  static rot::Mat3<S> to_matrix(const EulerAngles<S>& e) {
    EulerAngles<S> f = e;
    f.seq.intrinsic = !e.seq.intrinsic;
    return rot::to_matrix(f);
  }
  using RotImpl::to_matrix;
};

// The middle angle's sign lost: R_A(a) R_B(−b) R_C(c).
struct EulerMiddleSignLost : RotImpl {
  template <class S>
  static rot::Mat3<S> to_matrix(const EulerAngles<S>& e) {
    EulerAngles<S> f = e;
    f.b = S(-e.b);
    return rot::to_matrix(f);
  }
  using RotImpl::to_matrix;
};

// The middle rotation by half its angle (a half-angle formula applied where the full angle is
// due): R_A(a) R_B(b/2) R_C(c).
struct EulerMiddleHalved : RotImpl {
  template <class S>
  static rot::Mat3<S> to_matrix(const EulerAngles<S>& e) {
    EulerAngles<S> f = e;
    f.b = S(e.b / S(2));
    return rot::to_matrix(f);
  }
  using RotImpl::to_matrix;
};

// to_euler returning the angles in the reverse order (c, b, a): the right rotation read as
// (yaw, pitch, roll) where (roll, pitch, yaw) is due.
struct ToEulerReversedOrder : RotImpl {
  template <class R>
  static auto to_euler(const R& r, const rot::EulerSequence& seq) {
    auto e = rot::to_euler(r, seq);
    std::swap(e.a, e.c);
    return e;
  }
};

// Eigen's eulerAngles() range (Eigen #2617): the first angle in [0, π], by taking the other
// branch (a + π, π − b, c + π) for Tait–Bryan or (a + π, −b, c + π) for proper sequences
// whenever a < 0: the same rotation, but the middle angle leaves the stated range.
struct ToEulerEigenRange : RotImpl {
  template <class R>
  static auto to_euler(const R& r, const rot::EulerSequence& seq) {
    auto e = rot::to_euler(r, seq);
    using S = decltype(e.a);
    if (e.a < S(0)) {
      const S pi = rot::pi<S>();
      e.a = S(e.a + pi);
      e.b = rot::is_proper(seq) ? S(-e.b) : S(pi - e.b);
      e.c = e.c > S(0) ? S(e.c - pi) : S(e.c + pi);
    }
    return e;
  }
};

// At gimbal lock, the first angle with the wrong sign (nalgebra#1482).
struct ToEulerLockSignWrong : RotImpl {
  template <class R>
  static auto to_euler(const R& r, const rot::EulerSequence& seq) {
    auto e = rot::to_euler(r, seq);
    if (e.gimbal_lock) e.a = -e.a;
    return e;
  }
};

// The blend weights swapped: t·e0 + (1 − t)·e1.
struct LerpEulerSwappedWeights : RotImpl {
  template <class S>
  static EulerAngles<S> lerp_euler(const EulerAngles<S>& e0, const EulerAngles<S>& e1, const S& t) {
    return rot::lerp_euler(e0, e1, S(S(1) - t));
  }
};

// lerp_euler that accepts two different sequences, blending the angles regardless.
struct LerpEulerIgnoresTheSequence : RotImpl {
  template <class S>
  static EulerAngles<S> lerp_euler(const EulerAngles<S>& e0, const EulerAngles<S>& e1, const S& t) {
    EulerAngles<S> f = e1;
    f.seq = e0.seq;
    return rot::lerp_euler(e0, f, t);
  }
};

}  // namespace rot_props::broken

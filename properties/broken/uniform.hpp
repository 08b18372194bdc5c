// Broken random rotations that the uniformity law (laws/uniform.hpp) must catch
// (law_power_test.cpp).
#pragma once

#include <rot/random.hpp>

#include <cmath>
#include <random>

#include "../support/impl.hpp"

namespace rot_props::broken {

using rot::Quaternion;

// Shoemake's method with u1 in place of √u1 and √(1 − u1) (the square roots forgotten): the
// point is no longer uniform on S³ (|w| is biased).
struct RandomRotationWithoutSquareRoots : RotImpl {
  template <class S>
  static Quaternion<S> random_rotation(std::mt19937_64& rng) {
    using std::cos;
    using std::sin;
    const S u1 = rot::uniform_01<S>(rng), u2 = rot::uniform_01<S>(rng), u3 = rot::uniform_01<S>(rng);
    const S r1 = S(S(1) - u1), r2 = u1;
    const S t1 = S(S(2) * rot::pi<S>() * u2), t2 = S(S(2) * rot::pi<S>() * u3);
    const Quaternion<S> q{S(r2 * S(cos(t2))), S(r1 * S(sin(t1))), S(r1 * S(cos(t1))), S(r2 * S(sin(t2)))};
    return rot::normalize(q);
  }
};

// Four uniforms in [−1, 1) normalized (the cube, not the ball): denser towards the cube's
// corners, so not uniform on S³.
struct RandomRotationFromTheCube : RotImpl {
  template <class S>
  static Quaternion<S> random_rotation(std::mt19937_64& rng) {
    auto u = [&rng] { return S(S(2) * rot::uniform_01<S>(rng) - S(1)); };
    const Quaternion<S> q{u(), u(), u(), u()};
    return rot::normalize(q);
  }
};

}  // namespace rot_props::broken

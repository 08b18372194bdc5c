// Broken interpolations, each a realistic bug that a law of laws/slerp.hpp must catch
// (law_power_test.cpp). Each derives from RotImpl and hides one function.
#pragma once

#include <rot/slerp.hpp>

#include <cmath>

#include "lecture/forms.hpp"
#include "../support/impl.hpp"

namespace rot_props::broken {

using rot::Quaternion;

namespace detail {
// The great-circle point from q0 towards r (no shortest-path choice), by the sine form with
// θ = 2·atan2(|q0 − r|, |q0 + r|) ∈ [0, π] (accurate for every θ, so that the bugs below are
// the only thing wrong).
template <class S>
Quaternion<S> arc_point(const Quaternion<S>& q0, const Quaternion<S>& r, const S& t) {
  using std::atan2;
  using std::sin;
  const S theta = S(S(2) * S(atan2(rot::norm(Quaternion<S>(q0 - r)), rot::norm(Quaternion<S>(q0 + r)))));
  if (theta == S(0)) return q0;
  const S st = sin(theta);
  const S a = S(S(sin(S(S(S(1) - t) * theta))) / st), b = S(S(sin(S(t * theta))) / st);
  return {S(a * q0.w + b * r.w), S(a * q0.x + b * r.x), S(a * q0.y + b * r.y), S(a * q0.z + b * r.z)};
}
}  // namespace detail

// glm#901's mix(): no shortest-path test, so for q0·q1 < 0 it takes the long way round.
struct SlerpLongWay : RotImpl {
  template <class S>
  static Quaternion<S> slerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    if (t == S(0)) return q0;
    if (t == S(1)) return q1;
    return detail::arc_point(q0, q1, t);
  }
};

// The lecture's power form used as the library's slerp: the right path, but s(1) = r q⁻¹ q
// rounded, not ±q1 (no exact endpoints).
struct SlerpWithoutExactEndpoints : RotImpl {
  template <class S>
  static Quaternion<S> slerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    return lecture::slerp_power(q0, q1, t);
  }
};

// NLERP passed off as SLERP: the same path, but not at constant speed.
struct SlerpIsNlerp : RotImpl {
  template <class S>
  static Quaternion<S> slerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    return rot::nlerp(q0, q1, t);
  }
};

// The shortest path decided by making q1 canonical (w ≥ 0) instead of by the sign of
// q0·q1 (the rotation-vector route, SciPy PR #17334's discussion): right when q0 has w ≥ 0,
// the long way otherwise — and not symmetric in q0, q1.
struct SlerpCanonicalEnd : RotImpl {
  template <class S>
  static Quaternion<S> slerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    const Quaternion<S> r = q1.w < S(0) ? Quaternion<S>(-q1) : q1;
    return detail::arc_point(q0, r, t);
  }
};

// "Always return q0": a sine form that bails out to q0 far too early (an ε-threshold on
// 1 − q·r taken as an angle threshold: |1 − q·r| < 1e-3), so every short arc stays put.
struct SineFormEarlyFallback : RotImpl {
  template <class S>
  static Quaternion<S> slerp_sine(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    using std::abs;
    if (abs(S(S(1) - S(abs(rot::dot(q0, q1))))) < S(1) / S(1000)) return q0;
    return lecture::slerp_sine(q0, q1, t);
  }
};

// The sine form always returning q0.
struct SineFormReturnsQ0 : RotImpl {
  template <class S>
  static Quaternion<S> slerp_sine(const Quaternion<S>& q0, const Quaternion<S>&, const S&) {
    return q0;
  }
};

// The sine form with the weights swapped: sin(tθ) q + sin((1−t)θ) r.
struct SineFormSwappedWeights : RotImpl {
  template <class S>
  static Quaternion<S> slerp_sine(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    return lecture::slerp_sine(q0, q1, S(S(1) - t));
  }
};

// The sine form without the shortest-path flip (the lecture's formula read literally).
struct SineFormLongWay : RotImpl {
  template <class S>
  static Quaternion<S> slerp_sine(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    return detail::arc_point(q0, q1, t);
  }
};

// The power form (q1 q0⁻¹)^t q0 with q1 as given (the long way when q0·q1 < 0).
struct PowerFormLongWay : RotImpl {
  template <class S>
  static Quaternion<S> slerp_power(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    if (q1 == q0) return q0;
    return Quaternion<S>(rot::pow(Quaternion<S>(q1 * rot::inverse(q0)), t) * q0);
  }
};

// The power form always returning q0.
struct PowerFormReturnsQ0 : RotImpl {
  template <class S>
  static Quaternion<S> slerp_power(const Quaternion<S>& q0, const Quaternion<S>&, const S&) {
    return q0;
  }
};

// The power form with the order of the relative rotation swapped: (q0⁻¹ r)^t q0 (right
// only when q0 and r commute).
struct PowerFormWrongOrder : RotImpl {
  template <class S>
  static Quaternion<S> slerp_power(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    const Quaternion<S> r = rot::dot(q0, q1) < S(0) ? Quaternion<S>(-q1) : q1;
    if (r == q0) return q0;
    return Quaternion<S>(rot::pow(Quaternion<S>(rot::inverse(q0) * r), t) * q0);
  }
};

// Eigen's pitfall: a lerp that is not renormalized ((1 − t) q0 + t r as is).
struct NlerpWithoutNormalization : RotImpl {
  template <class S>
  static Quaternion<S> nlerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    const Quaternion<S> r = rot::dot(q0, q1) < S(0) ? Quaternion<S>(-q1) : q1;
    if (t == S(0)) return q0;
    if (t == S(1)) return r;
    const S u = S(S(1) - t);
    return {S(u * q0.w + t * r.w), S(u * q0.x + t * r.x), S(u * q0.y + t * r.y), S(u * q0.z + t * r.z)};
  }
};

// NLERP without the shortest-path flip.
struct NlerpLongWay : RotImpl {
  template <class S>
  static Quaternion<S> nlerp(const Quaternion<S>& q0, const Quaternion<S>& q1, const S& t) {
    if (t == S(0)) return q0;
    if (t == S(1)) return q1;
    const S u = S(S(1) - t);
    return rot::normalize(Quaternion<S>{S(u * q0.w + t * q1.w), S(u * q0.x + t * q1.x), S(u * q0.y + t * q1.y), S(u * q0.z + t * q1.z)});
  }
};

}  // namespace rot_props::broken

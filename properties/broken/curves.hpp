// Broken rotations from vectors, means and curves, each a realistic bug that a law of
// laws/curves.hpp must catch (law_power_test.cpp). Each derives from RotImpl and hides one
// function.
#pragma once

#include <rot/align.hpp>
#include <rot/mean.hpp>
#include <rot/spline.hpp>

#include <vector>

#include "../support/impl.hpp"

namespace rot_props::broken {

using rot::Quaternion;
using rot::Vec3;

// The textbook minimal rotation normalize(|a||b| + a·b, a × b) with the plain cross product,
// guarded for the exactly antiparallel case (delegated to the library, flagged): off by
// ~u/angle near antiparallel, where the tiny component of b ⟂ a that sets the axis is lost
// in the cancellation of a × b.
struct RotationBetweenTextbook : RotImpl {
  template <class S>
  static rot::VectorRotation<S> rotation_between(const Vec3<S>& a, const Vec3<S>& b) {
    using std::sqrt;
    const rot::VectorRotation<S> guard = rot::rotation_between(a, b);
    if (guard.degenerate()) return guard;
    const Vec3<S> v = rot::cross(a, b);
    const Quaternion<S> q{S(rot::norm(a) * rot::norm(b) + rot::dot(a, b)), v.x, v.y, v.z};
    const S n = S(sqrt(rot::squared_norm(q)));
    return {Quaternion<S>{S(q.w / n), S(q.x / n), S(q.y / n), S(q.z / n)}, rot::AlignDegeneracy::none};
  }
};

// The exactly antiparallel case returned as the identity, unflagged (a "cannot happen" branch).
struct RotationBetweenAntiparallelIdentity : RotImpl {
  template <class S>
  static rot::VectorRotation<S> rotation_between(const Vec3<S>& a, const Vec3<S>& b) {
    rot::VectorRotation<S> r = rot::rotation_between(a, b);
    if (r.degenerate()) return {Quaternion<S>::identity(), rot::AlignDegeneracy::none};
    return r;
  }
};

// Davenport's K with z = Σ wᵢ aᵢ × bᵢ (the passive convention's sign mixed with the active
// quaternion): the inverse rotation's axis, the wrong rotation for every non-trivial R.
struct AlignWrongCrossSign : RotImpl {
  template <class S>
  static rot::Alignment<S> align_vectors(const std::vector<Vec3<S>>& a, const std::vector<Vec3<S>>& b, const std::vector<S>& w) {
    // Swapping the roles of a and b in the cross term is the same as aligning with R⁻¹'s axis:
    // computed here as the library's answer with its vector part negated (the transpose).
    rot::Alignment<S> r = rot::align_vectors<S>(a, b, w);
    r.q = Quaternion<S>{r.q.w, -r.q.x, -r.q.y, -r.q.z};
    return r;
  }
};

// Only the heaviest pair used (the minimal rotation between it): right for one pair, wrong
// for every set, and the degeneracy of a set never reported.
struct AlignFirstPairOnly : RotImpl {
  template <class S>
  static rot::Alignment<S> align_vectors(const std::vector<Vec3<S>>& a, const std::vector<Vec3<S>>& b, const std::vector<S>& w) {
    rot::Alignment<S> r = rot::align_vectors<S>(std::vector<Vec3<S>>{a[0]}, std::vector<Vec3<S>>{b[0]}, std::vector<S>{w[0]});
    if (a.size() > 1) r.degeneracy = rot::AlignDegeneracy::none;
    return r;
  }
};

// The mean as the normalized weighted sum of the quaternions as given: q and −q cancel
// instead of agreeing (the sign problem Markley et al. 2007 solve by the eigenvector).
struct MeanNaiveSum : RotImpl {
  template <class S>
  static rot::RotationMean<S> chordal_mean(const std::vector<Quaternion<S>>& q, const std::vector<S>& w) {
    Quaternion<S> s{S(0), S(0), S(0), S(0)};
    for (std::size_t i = 0; i < q.size(); ++i) s = s + w[i] * q[i];
    rot::RotationMean<S> r;
    r.q = (s.w == S(0) && s.x == S(0) && s.y == S(0) && s.z == S(0)) ? q[0] : rot::normalize(s);
    return r;
  }
};

// The sign-aligned normalized sum (signs made to agree with the first input): invariant, and
// close to the chordal mean, but not its eigenvector (off at third order in the spread).
struct MeanAlignedSum : RotImpl {
  template <class S>
  static rot::RotationMean<S> chordal_mean(const std::vector<Quaternion<S>>& q, const std::vector<S>& w) {
    Quaternion<S> s{S(0), S(0), S(0), S(0)};
    for (std::size_t i = 0; i < q.size(); ++i) s = s + w[i] * (rot::dot(q[i], q[0]) < S(0) ? Quaternion<S>(-q[i]) : q[i]);
    rot::RotationMean<S> r;
    r.q = rot::normalize(s);
    return r;
  }
};

// Weights ignored (every rotation counted once).
struct MeanIgnoresWeights : RotImpl {
  template <class S>
  static rot::RotationMean<S> chordal_mean(const std::vector<Quaternion<S>>& q, const std::vector<S>&) {
    return rot::chordal_mean<S>(q, std::vector<S>{});
  }
};

// The first input returned as the mean.
struct MeanIsFirstInput : RotImpl {
  template <class S>
  static rot::RotationMean<S> chordal_mean(const std::vector<Quaternion<S>>& q, const std::vector<S>&) {
    rot::RotationMean<S> r;
    r.q = rot::normalize(q[0]);
    return r;
  }
};

// The geodesic mean stopped after one Gauss–Newton step from the chordal mean (a fixed,
// small iteration count, as in several libraries).
struct GeodesicMeanOneStep : RotImpl {
  template <class S>
  static rot::RotationMean<S> geodesic_mean(const std::vector<Quaternion<S>>& q, const std::vector<S>& w) {
    rot::RotationMean<S> r = rot::geodesic_mean<S>(q, w, 1);
    r.unique = true;  // such libraries do not say that they stopped early
    return r;
  }
};
// The chordal mean passed off as the geodesic one.
struct GeodesicMeanIsChordal : RotImpl {
  template <class S>
  static rot::RotationMean<S> geodesic_mean(const std::vector<Quaternion<S>>& q, const std::vector<S>& w) {
    return rot::chordal_mean<S>(q, w);
  }
};

// Squad with the keys as control points (no tangents): piecewise SLERP-like, velocity jumps.
struct SquadWithoutTangents : RotImpl {
  template <class S>
  static rot::Squad<S> make_squad(const std::vector<Quaternion<S>>& keys) {
    rot::Squad<S> sq = rot::make_squad<S>(keys);
    sq.controls = sq.keys;
    return sq;
  }
};
// The control point's exponent with the wrong sign (+¼ instead of −¼).
struct SquadControlSign : RotImpl {
  template <class S>
  static rot::Squad<S> make_squad(const std::vector<Quaternion<S>>& keys) {
    rot::Squad<S> sq = rot::make_squad<S>(keys);
    for (std::size_t i = 0; i < sq.keys.size(); ++i) {
      // s = q exp(−X)  ⇒  q (q* s)* = q exp(X)
      const Quaternion<S> d = conjugate(sq.keys[i]) * sq.controls[i];
      sq.controls[i] = rot::normalize(Quaternion<S>(sq.keys[i] * conjugate(d)));
    }
    return sq;
  }
};
// The inner keys not made sign-continuous: a key given as −q makes its segments take the long
// way round (squad through q and −q on either side).
struct SquadWithoutSignContinuity : RotImpl {
  template <class S>
  static rot::Squad<S> make_squad(const std::vector<Quaternion<S>>& keys) {
    rot::Squad<S> sq = rot::make_squad<S>(keys);
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (rot::dot(sq.keys[i], keys[i]) < S(0)) {
        sq.keys[i] = -sq.keys[i];
        sq.controls[i] = -sq.controls[i];
      }
    // The control points as if the keys were given as they are (log of the long arcs).
    for (std::size_t i = 1; i + 1 < sq.keys.size(); ++i) {
      const Quaternion<S> inv = conjugate(sq.keys[i]);
      const Quaternion<S> lp = rot::log(Quaternion<S>(inv * sq.keys[i + 1])), lm = rot::log(Quaternion<S>(inv * sq.keys[i - 1]));
      const Quaternion<S> x{S(0), S(S(-1) / S(4)) * S(lp.x + lm.x), S(S(-1) / S(4)) * S(lp.y + lm.y), S(S(-1) / S(4)) * S(lp.z + lm.z)};
      sq.controls[i] = rot::normalize(Quaternion<S>(sq.keys[i] * rot::exp(x)));
    }
    return sq;
  }
};

// The previous key's log taken the other way round, log(qᵢ₋₁⁻¹qᵢ) for log(qᵢ⁻¹qᵢ₋₁): the
// control point leans along the path instead of cancelling, so even keys on one geodesic at
// equal steps leave it (and the velocity jumps).
struct SquadPreviousLogReversed : RotImpl {
  template <class S>
  static rot::Squad<S> make_squad(const std::vector<Quaternion<S>>& keys) {
    rot::Squad<S> sq = rot::make_squad<S>(keys);
    for (std::size_t i = 1; i + 1 < sq.keys.size(); ++i) {
      const Quaternion<S> lp = rot::log(Quaternion<S>(conjugate(sq.keys[i]) * sq.keys[i + 1]));
      const Quaternion<S> lm = rot::log(Quaternion<S>(conjugate(sq.keys[i - 1]) * sq.keys[i]));
      const Quaternion<S> x{S(0), S(S(-1) / S(4)) * S(lp.x + lm.x), S(S(-1) / S(4)) * S(lp.y + lm.y), S(S(-1) / S(4)) * S(lp.z + lm.z)};
      sq.controls[i] = rot::normalize(Quaternion<S>(sq.keys[i] * rot::exp(x)));
    }
    return sq;
  }
};

namespace detail {
// Rebuilds the spline's coefficients from given key rates (the library's Hermite segments).
template <class S>
void set_rates(rot::RotationSpline<S>& sp, const std::vector<Vec3<S>>& rates, bool with_inverse_jacobian = true) {
  sp.rates = rates;
  for (std::size_t i = 0; i + 1 < sp.keys.size(); ++i) {
    const Quaternion<S> l = rot::log(Quaternion<S>(conjugate(sp.keys[i]) * sp.keys[i + 1]));
    const Vec3<S> theta{S(S(2) * l.x), S(S(2) * l.y), S(S(2) * l.z)};
    const S h = S(sp.times[i + 1] - sp.times[i]);
    const Vec3<S> v = with_inverse_jacobian ? rot::detail::jacobian_times(theta, rates[i + 1], true) : rates[i + 1];
    sp.a[i] = (S(-2) * theta + h * Vec3<S>(rates[i] + v)) / S(S(h * h) * h);
    sp.b[i] = (S(3) * theta - h * Vec3<S>(S(2) * rates[i] + v)) / S(h * h);
    sp.c[i] = rates[i];
  }
}
}  // namespace detail

// Catmull–Rom-like rates (the mean of the neighbouring segments' θ/h) instead of the C² solve:
// C¹, but the acceleration jumps at the keys.
struct SplineCatmullRomRates : RotImpl {
  template <class S>
  static rot::RotationSpline<S> make_rotation_spline(const std::vector<S>& times, const std::vector<Quaternion<S>>& keys) {
    rot::RotationSpline<S> sp = rot::make_rotation_spline<S>(times, keys);
    std::vector<Vec3<S>> r = sp.rates;
    for (std::size_t i = 1; i + 1 < sp.keys.size(); ++i) {
      const Quaternion<S> l0 = rot::log(Quaternion<S>(conjugate(sp.keys[i - 1]) * sp.keys[i]));
      const Quaternion<S> l1 = rot::log(Quaternion<S>(conjugate(sp.keys[i]) * sp.keys[i + 1]));
      const S h0 = S(times[i] - times[i - 1]), h1 = S(times[i + 1] - times[i]);
      r[i] = Vec3<S>{S(l0.x / h0 + l1.x / h1), S(l0.y / h0 + l1.y / h1), S(l0.z / h0 + l1.z / h1)};  // (2θ/h)/2 each
    }
    detail::set_rates(sp, r);
    return sp;
  }
};
// The end tangent of each segment taken as the next key's rate itself (v = ωᵢ₊₁, no J⁻¹): the
// body-frame rate and the rotation-vector derivative confused; ω jumps at the keys.
struct SplineWithoutInverseJacobian : RotImpl {
  template <class S>
  static rot::RotationSpline<S> make_rotation_spline(const std::vector<S>& times, const std::vector<Quaternion<S>>& keys) {
    rot::RotationSpline<S> sp = rot::make_rotation_spline<S>(times, keys);
    detail::set_rates(sp, std::vector<Vec3<S>>(sp.rates), false);
    return sp;
  }
};
// The C² solve stopped after one fixed-point step (N evaluated at the initial rates θ/h only)
// and reported as converged: C¹, but the acceleration jumps by the change of N at the keys.
struct SplineOneIteration : RotImpl {
  template <class S>
  static rot::RotationSpline<S> make_rotation_spline(const std::vector<S>& times, const std::vector<Quaternion<S>>& keys) {
    rot::RotationSpline<S> sp = rot::make_rotation_spline<S>(std::span<const S>(times), std::span<const Quaternion<S>>(keys), 1);
    sp.converged = true;
    return sp;
  }
};
// Evaluation in the world frame, exp(p/2)·qᵢ instead of qᵢ·exp(p/2).
struct SplineWorldFrameEvaluation : RotImpl {
  template <class S>
  static rot::SplineSample<S> evaluate(const rot::RotationSpline<S>& sp, const S& t) {
    rot::SplineSample<S> s = rot::evaluate(sp, t);
    std::size_t i = 0;
    while (i + 2 < sp.times.size() && t >= sp.times[i + 1]) ++i;
    const S tau = S(t - sp.times[i]);
    if (tau == S(0) || t == sp.times.back()) return s;
    const Vec3<S> p = tau * Vec3<S>(tau * Vec3<S>(tau * sp.a[i] + sp.b[i]) + sp.c[i]);
    s.q = rot::normalize(Quaternion<S>(rot::exp(Quaternion<S>{S(0), S(p.x / S(2)), S(p.y / S(2)), S(p.z / S(2))}) * sp.keys[i]));
    return s;
  }
  template <class S>
  static Quaternion<S> evaluate(const rot::Squad<S>& sq, const S& u) {
    return rot::evaluate(sq, u);
  }
};

}  // namespace rot_props::broken

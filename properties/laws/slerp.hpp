// SLERP (C18–C21): exact endpoints, unit norm, accuracy against the oracle over every regime
// (nearly identical and antipodal endpoints included), the power and sine forms agree,
// constant speed about a fixed axis, the shorter arc, q0 = q1 without NaN, symmetry.
#pragma once

#include <rot/slerp.hpp>

#include "../support/generators.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"

namespace rot_props::slerp {

using rot::Quaternion;

template <class S>
struct SlerpCase {
  Quaternion<S> q0, q1;
  S t;
  std::string regime;
  std::string recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const SlerpCase<S>& c) {
  return os << c.regime << " [" << c.recipe << "] q0 = " << show_q(c.q0) << " q1 = " << show_q(c.q1) << " t = " << show_scalar(c.t);
}

// t = k/2^10 in [0, 1] (0 and 1 included), the endpoint pairs in the SLERP regimes: generic,
// identical, antipodal (q1 = −q0), nearly identical and nearly antipodal (q1 = ±q0·d with d
// a tiny rotation), and 90° apart in S³ (a half turn between the rotations).
template <class S>
rc::Gen<SlerpCase<S>> gen_slerp_case() {
  return rc::gen::exec([] {
    const auto a = *gen_rotation<S>();
    const int kind = *rc::gen::weightedElement<int>({{4, 0}, {1, 1}, {1, 2}, {2, 3}, {2, 4}, {1, 5}});
    const int k = *rc::gen::inRange(0, 1025);
    const S t = ldexp_s(S(k), -10);
    Quaternion<S> b;
    std::string regime, recipe = a.recipe;
    if (kind == 0) {
      const auto r = *gen_rotation<S>();
      b = r.q;
      regime = "generic endpoints";
      recipe += " / " + r.recipe;
    } else if (kind == 1) {
      b = a.q;
      regime = "identical endpoints";
    } else if (kind == 2) {
      b = -a.q;
      regime = "antipodal endpoints";
    } else {
      const auto d = *gen_rotation_tiny<S>();
      b = unit_of(Quaternion<S>(a.q * (d.q.w < S(0) ? Quaternion<S>(-d.q) : d.q)));
      if (kind == 4) b = -b;
      if (kind == 5) {  // 90° apart on S³: q1 = q0·(0, N), dot = 0 exactly in the oracle up to rounding
        const auto h = *gen_rotation_half_turn<S>();
        b = unit_of(Quaternion<S>(a.q * h.q));
      }
      regime = kind == 3 ? "nearly identical endpoints" : kind == 4 ? "nearly antipodal endpoints" : "endpoints 90 deg apart on S3";
      recipe += " / " + d.recipe;
    }
    return SlerpCase<S>{a.q, b, t, regime, recipe + " t=" + std::to_string(k) + "/1024"};
  });
}

// The oracle's dot q0·q1 is within rounding of 0: both arcs are equally short and the
// library may choose either.
template <class S>
bool arc_is_ambiguous(const ref::Q& A, const ref::Q& B) {
  return ref::in_u<S>(abs(ref::qdot(A, B))) <= 4.0;
}

// C18, C20, C21: slerp agrees with the oracle's q0 (q0* q1')^t on the shorter arc, for every
// regime, with no NaN (glm#901, qvm#20, hlslpp#68, scikit-robot#807, spatialmath#193).
template <class S>
void slerpMatchesTheGeodesic() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const ref::O T = rot_props::promote(c.t);
  const Quaternion<S> s = rot::slerp(c.q0, c.q1, c.t);
  require(rot::is_finite(s.w) && rot::is_finite(s.x) && rot::is_finite(s.y) && rot::is_finite(s.z), "slerp returned NaN/inf");
  ref::O err = ref::diff(s, ref::slerp(A, B, T));
  // Either arc, computed without the oracle's own shortest-path choice.
  if (arc_is_ambiguous<S>(A, B)) err = std::min(ref::diff(s, ref::slerp(A, B, T, false)), ref::diff(s, ref::slerp(A, ref::scale(ref::O(-1), B), T, false)));
  require_within<S>(ref::in_u<S>(err), tol::slerp, "slerp against the oracle");
  require_within<S>(ref::in_u<S>(abs(ref::norm(ref::promote(s)) - 1)), tol::slerp_norm, "|slerp| - 1");
}

// C18, C21: s(0) = q0 and s(1) = ±q1 exactly; s(t) = q0 for q1 = q0 (no 0/0).
template <class S>
void slerpHasExactEndpoints() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  require(rot::slerp(c.q0, c.q1, S(0)) == c.q0, "slerp(q0, q1, 0) != q0");
  const Quaternion<S> e = rot::slerp(c.q0, c.q1, S(1));
  require(e == c.q1 || e == Quaternion<S>(-c.q1), "slerp(q0, q1, 1) != +-q1");
  require(rot::slerp(c.q0, c.q0, c.t) == c.q0, "slerp(q, q, t) != q");
  const Quaternion<S> anti = rot::slerp(c.q0, Quaternion<S>(-c.q0), c.t);
  require(anti == c.q0, "slerp(q, -q, t) != q (the same rotation: shortest path is to stay)");
}

// C20: constant speed — d(s(t1), s(t2)) = |t2 − t1|·d(q0, q1) — about a fixed axis — the
// vector part of s(t) q0* is parallel to that of q1' q0* — along the shorter arc:
// s(t)·q0 ≥ 0, so the rotation angle travelled is ≤ π.
template <class S>
void slerpTurnsAboutAFixedAxisAtConstantSpeed() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const int k2 = *rc::gen::inRange(0, 1025);
  const S t2 = ldexp_s(S(k2), -10);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const ref::Q s1 = ref::promote(rot::slerp(c.q0, c.q1, c.t)), s2 = ref::promote(rot::slerp(c.q0, c.q1, t2));
  const ref::O total = ref::distance(A, B);
  const ref::O dt = abs(rot_props::promote(t2) - rot_props::promote(c.t));
  // The distance between two outputs, each within tol::slerp: ≤ 2·2·tol::slerp (the angle
  // is twice the S³ arc).
  require_within<S>(ref::in_u<S>(abs(ref::distance(s1, s2) - dt * total)), 4 * tol::slerp, "constant speed");
  if (!arc_is_ambiguous<S>(A, B)) require(ref::qdot(s1, A) >= -ref::O(tol::slerp) * rot_props::promote(std::numeric_limits<S>::epsilon()), "slerp left the shorter arc");
  // Fixed axis: |V(s q0*) × N| ≤ error of s (the vector part has length ≤ 1).
  const ref::Q Bp = ref::qdot(A, B) < 0 ? ref::scale(ref::O(-1), B) : B;
  const ref::Q rel = ref::mul(Bp, ref::conj(A));
  const ref::V N{rel.x, rel.y, rel.z};
  const ref::O nN = ref::vnorm(N);
  if (nN == 0 || arc_is_ambiguous<S>(A, B)) return;
  const ref::Q srel = ref::mul(s1, ref::conj(A));
  const ref::V cr = ref::vcross(ref::V{srel.x, srel.y, srel.z}, ref::vscale(1 / nN, N));
  require_within<S>(ref::in_u<S>(ref::vnorm(cr)), 2 * tol::slerp, "fixed axis");
}

// slerp(a, b, t) = slerp(b, a, 1 − t) (the same rotation: up to sign).
template <class S>
void slerpIsSymmetric() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  if (arc_is_ambiguous<S>(A, B)) return;
  const Quaternion<S> s = rot::slerp(c.q0, c.q1, c.t);
  const Quaternion<S> r = rot::slerp(c.q1, c.q0, S(S(1) - c.t));  // 1 − k/1024 is exact
  require_within<S>(ref::in_u<S>(ref::diff_up_to_sign(s, ref::promote(r))), 2 * tol::slerp, "slerp(a,b,t) vs slerp(b,a,1-t)");
}

// C18 = C19: the power form (r q⁻¹)^t q and the sine form agree with the geodesic, within the
// conditioning of their formulas (1/sin θ).
template <class S>
void powerAndSineFormsAgree() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  if (arc_is_ambiguous<S>(A, B)) return;
  const ref::Q exact = ref::slerp(A, B, rot_props::promote(c.t));
  const ref::O cth = abs(ref::qdot(A, B));
  const ref::O sth = sqrt(1 - std::min(cth * cth, ref::O(1)));
  const double inv_sin = sth == 0 ? 1e300 : static_cast<double>(1 / sth);
  const double bound = tol::slerp_form + tol::slerp_form_conditioning * std::min(inv_sin, 1e300);
  const Quaternion<S> p = rot::slerp_power(c.q0, c.q1, c.t), s = rot::slerp_sine(c.q0, c.q1, c.t);
  require(rot::is_finite(p.w) && rot::is_finite(s.w), "a lecture form returned NaN");
  // The sine form's acos cannot resolve θ below √(2u): for nearly identical endpoints
  // it falls back to q0 — an error of up to θ, allowed here by the 1/sin θ term.
  require_within<S>(ref::in_u<S>(ref::diff(p, exact)), bound, "slerp_power (C18)");
  require_within<S>(ref::in_u<S>(ref::diff(s, exact)), bound + static_cast<double>(ref::in_u<S>(acos(std::min(cth, ref::O(1))))), "slerp_sine (C19)");
}

}  // namespace rot_props::slerp

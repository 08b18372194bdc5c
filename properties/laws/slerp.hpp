// SLERP (C18–C21): exact endpoints, unit norm, accuracy against the oracle over every regime
// (nearly identical and antipodal endpoints included), the power and sine forms agree,
// constant speed about a fixed axis, the shorter arc, q0 = q1 without NaN, symmetry; NLERP.
// Every law takes the implementation under test as Impl (support/impl.hpp); in the 90°-apart
// regime, where either arc is the shorter to rounding, each law checks what holds on both.
#pragma once

#include <rot/slerp.hpp>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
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
// a tiny rotation, |V| ≤ 2^-20), 90° apart in S³ (a half turn between the rotations), and
// close endpoints: q1 = ±q0·d with |V| = k/256·2^-e, e from 4 to the scalar's digits, the
// angles between 10⁻¹ and ε where implementations switch to a fallback (a lerp below
// 1 − cos θ = 10⁻⁴, "return q1" once q0·q1 rounds to 1: Assimp, OSG, Bullet, tf2) whose error
// is far above rounding there. The tiny rotations start at 2^-20, so without this regime the
// band is drawn in under 1% of the cases.
template <class S>
rc::Gen<RotationCase<S>> gen_rotation_close() {
  return rc::gen::exec([] {
    const Ints4 a = *gen_axis_ints(4);
    const int e = *gen_pick(4, std::numeric_limits<S>::digits);
    const int k = *gen_pick(1, 255);
    using std::sqrt;
    const Vec3<S> n = unit_of(Vec3<S>{S(a.a), S(a.b), S(a.c)});
    const S t = ldexp_s(S(k) / S(256), -e);
    const S w = S(sqrt(S(S(1) - t * t)));
    return RotationCase<S>{Quaternion<S>{w, t * n.x, t * n.y, t * n.z}, "close",
                           "axis(" + std::to_string(a.a) + "," + std::to_string(a.b) + "," + std::to_string(a.c) + ") |V|=" + std::to_string(k) +
                               "/256*2^-" + std::to_string(e)};
  });
}

template <class S>
rc::Gen<SlerpCase<S>> gen_slerp_case() {
  return rc::gen::exec([] {
    const auto a = *gen_rotation<S>();
    const int kind = *rc::gen::weightedElement<int>({{4, 0}, {1, 1}, {1, 2}, {2, 3}, {2, 4}, {1, 5}, {2, 6}, {1, 7}});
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
    } else if (kind >= 6) {
      const auto d = *gen_rotation_close<S>();
      b = unit_of(Quaternion<S>(a.q * d.q));
      if (kind == 7) b = -b;
      regime = kind == 6 ? "close endpoints" : "close antipodal endpoints";
      recipe += " / " + d.recipe;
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

// The error of s against the oracle's geodesic point at T: on the shorter arc, or, where the
// arc is ambiguous, on whichever of the two arcs s is nearer (computed without the oracle's
// own shortest-path choice).
template <class S>
ref::O geodesic_error(const Quaternion<S>& s, const ref::Q& A, const ref::Q& B, const ref::O& T) {
  if (!arc_is_ambiguous<S>(A, B)) return ref::diff(s, ref::slerp(A, B, T));
  return std::min(ref::diff(s, ref::slerp(A, B, T, false)), ref::diff(s, ref::slerp(A, ref::scale(ref::O(-1), B), T, false)));
}

// (d0 + d1)/2 with d = | |q|² − 1 | in ε: how far the generated endpoints are from unit norm
// (the oracle normalizes them; the lecture's forms do not).
template <class S>
double endpoint_defect(const Quaternion<S>& q0, const Quaternion<S>& q1) {
  return (ref::in_u<S>(abs(ref::norm2(ref::promote(q0)) - 1)) + ref::in_u<S>(abs(ref::norm2(ref::promote(q1)) - 1))) / 2;
}

// C18, C20, C21: slerp agrees with the oracle's q0 (q0* q1')^t on the shorter arc, for every
// regime, with no NaN (glm#901, qvm#20, hlslpp#68, scikit-robot#807, spatialmath#193).
template <class S, class Impl = RotImpl>
void slerpMatchesTheGeodesic() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const ref::O T = rot_props::promote(c.t);
  const Quaternion<S> s = Impl::slerp(c.q0, c.q1, c.t);
  require(rot::is_finite(s.w) && rot::is_finite(s.x) && rot::is_finite(s.y) && rot::is_finite(s.z), "slerp returned NaN/inf");
  require_within<S>(ref::in_u<S>(geodesic_error(s, A, B, T)), tol::slerp, "slerp against the oracle");
  require_within<S>(ref::in_u<S>(abs(ref::norm(ref::promote(s)) - 1)), tol::slerp_norm, "|slerp| - 1");
}

// C18, C21: s(0) = q0 and s(1) = ±q1 exactly; s(t) = q0 for q1 = q0 (no 0/0).
template <class S, class Impl = RotImpl>
void slerpHasExactEndpoints() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  require(Impl::slerp(c.q0, c.q1, S(0)) == c.q0, "slerp(q0, q1, 0) != q0");
  const Quaternion<S> e = Impl::slerp(c.q0, c.q1, S(1));
  require(e == c.q1 || e == Quaternion<S>(-c.q1), "slerp(q0, q1, 1) != +-q1");
  require(Impl::slerp(c.q0, c.q0, c.t) == c.q0, "slerp(q, q, t) != q");
  const Quaternion<S> anti = Impl::slerp(c.q0, Quaternion<S>(-c.q0), c.t);
  require(anti == c.q0, "slerp(q, -q, t) != q (the same rotation: shortest path is to stay)");
}

// C20: constant speed — d(s(t1), s(t2)) = |t2 − t1|·d(q0, q1) — about a fixed axis — the
// vector part of s(t) q0* is parallel to that of q1' q0* — along the shorter arc:
// s(t)·q0 ≥ 0, so the rotation angle travelled is ≤ π. Where the arc is ambiguous (90°
// apart on S³) all three still hold for either arc: both arcs have the same length, the
// same axis up to sign (q1 q0* and −q1 q0*) and s(t)·q0 = cos(tπ/2) ≥ 0. For q1 = ±q0
// exactly (no axis) the path stays at q0: the vector part of s q0* is zero to rounding.
template <class S, class Impl = RotImpl>
void slerpTurnsAboutAFixedAxisAtConstantSpeed() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const int k2 = *rc::gen::inRange(0, 1025);
  const S t2 = ldexp_s(S(k2), -10);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const ref::Q s1 = ref::promote(Impl::slerp(c.q0, c.q1, c.t)), s2 = ref::promote(Impl::slerp(c.q0, c.q1, t2));
  const ref::O total = ref::distance(A, B);
  const ref::O dt = abs(rot_props::promote(t2) - rot_props::promote(c.t));
  // The distance between two outputs, each within tol::slerp: ≤ 2·2·tol::slerp (the angle
  // is twice the S³ arc).
  require_within<S>(ref::in_u<S>(abs(ref::distance(s1, s2) - dt * total)), 4 * tol::slerp, "constant speed");
  require(ref::qdot(s1, A) >= -ref::O(tol::slerp) * rot_props::promote(std::numeric_limits<S>::epsilon()), "slerp left the shorter arc");
  // Fixed axis: |V(s q0*) × N| ≤ error of s (the vector part has length ≤ 1).
  const ref::Q Bp = ref::qdot(A, B) < 0 ? ref::scale(ref::O(-1), B) : B;
  const ref::Q rel = ref::mul(Bp, ref::conj(A));
  const ref::V N{rel.x, rel.y, rel.z};
  const ref::O nN = ref::vnorm(N);
  const ref::Q srel = ref::mul(s1, ref::conj(A));
  if (nN == 0) {
    RC_TAG("no axis: q1 = +-q0");
    require_within<S>(ref::in_u<S>(ref::vnorm(ref::V{srel.x, srel.y, srel.z})), 2 * tol::slerp, "fixed axis (q1 = +-q0: the path stays at q0)");
    return;
  }
  const ref::V cr = ref::vcross(ref::V{srel.x, srel.y, srel.z}, ref::vscale(1 / nN, N));
  require_within<S>(ref::in_u<S>(ref::vnorm(cr)), 2 * tol::slerp, "fixed axis");
}

// slerp(a, b, t) = slerp(b, a, 1 − t) (the same rotation: up to sign). Where the arc is
// ambiguous each call may take either arc, so what is checked there is that both results
// lie on one of the two arcs at the right parameter (slerp(b, a, 1 − t) on the arc from b to
// ±a is the point slerp(a, ±b, t), up to sign).
template <class S, class Impl = RotImpl>
void slerpIsSymmetric() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const Quaternion<S> s = Impl::slerp(c.q0, c.q1, c.t);
  const Quaternion<S> r = Impl::slerp(c.q1, c.q0, S(S(1) - c.t));  // 1 − k/1024 is exact
  if (arc_is_ambiguous<S>(A, B)) {
    RC_TAG("ambiguous arc: each result on one of the two arcs");
    const ref::O T = rot_props::promote(c.t);
    const ref::Q on_plus = ref::slerp(A, B, T, false), on_minus = ref::slerp(A, ref::scale(ref::O(-1), B), T, false);
    const ref::O es = std::min(ref::diff_up_to_sign(s, on_plus), ref::diff_up_to_sign(s, on_minus));
    const ref::O er = std::min(ref::diff_up_to_sign(r, on_plus), ref::diff_up_to_sign(r, on_minus));
    require_within<S>(ref::in_u<S>(std::max(es, er)), tol::slerp, "slerp(a,b,t) vs slerp(b,a,1-t) (ambiguous arc: either arc)");
    return;
  }
  require_within<S>(ref::in_u<S>(ref::diff_up_to_sign(s, ref::promote(r))), 2 * tol::slerp, "slerp(a,b,t) vs slerp(b,a,1-t)");
}

// C18 = C19: the power form (r q⁻¹)^t q and the sine form (sin((1−t)θ) q + sin(tθ) r)/sin θ
// agree with the geodesic, each within its own bound (tolerances.hpp: slerp_power, slerp_sine;
// neither grows like 1/sin θ). The sine form's θ = acos(q·r) collapses to 0 when q·r rounds
// to 1 (θ below √(2(D + 2.5)ε), D the endpoints' norm defect: the documented floor of C19);
// there it returns q0 exactly, which is what is required in that regime (q0 or the ε
// bound): its error is then the distance from q0 to s(t), ≤ tθ ≤ θ_floor (3.9e-8 in double,
// with D = 1): a bound in √ε, stated by the regime, not added to the others.
template <class S, class Impl = RotImpl>
void powerAndSineFormsAgree() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::promote(c.q0), B = ref::promote(c.q1);
  const ref::O T = rot_props::promote(c.t);
  const Quaternion<S> p = Impl::slerp_power(c.q0, c.q1, c.t), s = Impl::slerp_sine(c.q0, c.q1, c.t);
  require(rot::is_finite(p.w) && rot::is_finite(p.x) && rot::is_finite(p.y) && rot::is_finite(p.z) && rot::is_finite(s.w) && rot::is_finite(s.x) &&
              rot::is_finite(s.y) && rot::is_finite(s.z),
          "a lecture form returned NaN");
  const double defect = endpoint_defect(c.q0, c.q1);
  require_within<S>(ref::in_u<S>(geodesic_error(p, A, B, T)), tol::slerp_power_for<S>() + tol::slerp_form_defect * defect, "slerp_power (C18) against the oracle");
  const double sine_bound = tol::slerp_sine_for<S>() + tol::slerp_form_defect * defect;
  const ref::O theta = acos(std::min(abs(ref::qdot(ref::unit(A), ref::unit(B))), ref::O(1)));
  const ref::O floor = sqrt(2 * (ref::O(defect) + ref::O(2.5)) * rot_props::promote(std::numeric_limits<S>::epsilon()));
  const double err = ref::in_u<S>(geodesic_error(s, A, B, T));
  if (theta <= floor) {
    RC_TAG("sine form: acos floor (theta <= sqrt(2(D + 2.5) eps))");
    if (!(s == c.q0)) require_within<S>(err, sine_bound, "slerp_sine (C19) against the oracle, acos floor: neither q0 nor within the bound");
    return;
  }
  require_within<S>(err, sine_bound, "slerp_sine (C19) against the oracle");
}

// NLERP: nlerp(q0, q1, t) is the normalized chord point unit((1 − t) q0 + t q1') on the
// shorter arc (q1' = ±q1, q0·q1' ≥ 0): the same path as slerp, at another speed; exact
// endpoints q0 and ±q1; unit norm. The oracle normalizes the endpoints first.
template <class S, class Impl = RotImpl>
void nlerpIsTheNormalizedChordOnTheShorterArc() {
  const auto c = *gen_slerp_case<S>();
  RC_TAG(c.regime);
  const ref::Q A = ref::unit(ref::promote(c.q0)), B = ref::unit(ref::promote(c.q1));
  const ref::O T = rot_props::promote(c.t);
  const Quaternion<S> n = Impl::nlerp(c.q0, c.q1, c.t);
  require(rot::is_finite(n.w) && rot::is_finite(n.x) && rot::is_finite(n.y) && rot::is_finite(n.z), "nlerp returned NaN/inf");
  auto chord = [&](const ref::Q& b) { return ref::unit(ref::add(ref::scale(1 - T, A), ref::scale(T, b))); };
  const ref::Q Bm = ref::scale(ref::O(-1), B);
  ref::O err;
  if (arc_is_ambiguous<S>(A, B)) {
    RC_TAG("ambiguous arc: either chord");
    err = std::min(ref::diff(n, chord(B)), ref::diff(n, chord(Bm)));
  } else {
    err = ref::diff(n, chord(ref::qdot(A, B) < 0 ? Bm : B));
  }
  const double defect = endpoint_defect(c.q0, c.q1);
  require_within<S>(ref::in_u<S>(err), tol::nlerp + tol::nlerp_defect * defect, "nlerp against the oracle's normalized chord");
  require_within<S>(ref::in_u<S>(abs(ref::norm(ref::promote(n)) - 1)), tol::nlerp_norm, "|nlerp| - 1");
  require(Impl::nlerp(c.q0, c.q1, S(0)) == c.q0, "nlerp(q0, q1, 0) != q0");
  const Quaternion<S> e = Impl::nlerp(c.q0, c.q1, S(1));
  require(e == c.q1 || e == Quaternion<S>(-c.q1), "nlerp(q0, q1, 1) != +-q1");
}

}  // namespace rot_props::slerp

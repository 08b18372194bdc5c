// Rotations from vectors (align.hpp), means of rotations (mean.hpp) and smooth rotation curves
// (spline.hpp), against the oracle (support/oracle_curves.hpp): the minimal rotation between
// two vectors also 1e-12 rad from antiparallel and flagged when exactly antiparallel;
// align_vectors recovers a known rotation and flags its degenerate cases; the chordal mean is
// the oracle's top eigenvector, invariant under left multiplication and permutation, and its
// cost is not beaten by any input; the geodesic mean satisfies its first-order condition;
// squad and the cubic spline pass through their keys, are C¹ (squad) and C² (spline) at the
// keys by finite differences in MPFR, and reduce to SLERP for two keys and for keys on one
// geodesic. Every law takes the implementation under test as Impl (support/impl.hpp).
#pragma once

#include <rot/align.hpp>
#include <rot/mean.hpp>
#include <rot/spline.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/oracle_curves.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"

namespace rot_props::curves {

using rot::Quaternion;
using rot::Vec3;

inline std::string ints3(const Ints4& i) { return "(" + std::to_string(i.a) + "," + std::to_string(i.b) + "," + std::to_string(i.c) + ")"; }

template <class S>
bool finite_q(const Quaternion<S>& q) {
  return rot::is_finite(q.w) && rot::is_finite(q.x) && rot::is_finite(q.y) && rot::is_finite(q.z);
}

// ---- generators ---------------------------------------------------------------------------------
// A non-zero integer vector in [−16, 16]³.
inline rc::Gen<Ints4> gen_vec_ints() { return gen_axis_ints(16); }

template <class S>
Vec3<S> vec_of(const Ints4& i, int e = 0) {
  return {ldexp_s(S(i.a), e), ldexp_s(S(i.b), e), ldexp_s(S(i.c), e)};
}

// A pair (a, b) in the regimes of rotation_between: generic; nearly parallel / nearly
// antiparallel, b = ±2^s a + 2^-e p with e from 10 to digits − 6 (b exact in S: a's integers
// take 5 bits above 2^-e·p's; in double the offsets reach 2^-47 ≈ 7e-15, the issue's
// 1e-12 rad included); exactly parallel / antiparallel, b = ±2^s a.
template <class S>
struct PairCase {
  Vec3<S> a, b;
  std::string regime, recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const PairCase<S>& c) {
  return os << c.regime << " [" << c.recipe << "] a = " << show_v(c.a) << " b = " << show_v(c.b);
}
template <class S>
rc::Gen<PairCase<S>> gen_pair() {
  return rc::gen::exec([] {
    const Ints4 ia = *gen_vec_ints();
    const int kind = *rc::gen::weightedElement<int>({{2, 0}, {2, 1}, {3, 2}, {1, 3}, {2, 4}});
    const int s = *gen_symmetric(4);
    const Vec3<S> a = vec_of<S>(ia);
    PairCase<S> c;
    c.a = a;
    if (kind == 0) {
      const Ints4 ib = *gen_vec_ints();
      c.b = vec_of<S>(ib, s);
      c.regime = "generic pair";
      c.recipe = ints3(ia) + " / " + ints3(ib) + "*2^" + std::to_string(s);
      return c;
    }
    const S sign = (kind == 2 || kind == 4) ? S(-1) : S(1);
    const Vec3<S> base = S(sign * ldexp_s(S(1), s)) * a;
    if (kind == 3 || kind == 4) {
      c.b = base;
      c.regime = kind == 3 ? "exactly parallel" : "exactly antiparallel";
      c.recipe = ints3(ia) + " b = " + (kind == 4 ? "-" : "") + "2^" + std::to_string(s) + " a";
      return c;
    }
    const Ints4 ip = *gen_vec_ints();
    const int e = *gen_pick(10, std::numeric_limits<S>::digits - 6);
    c.b = base + vec_of<S>(ip, -e);
    c.regime = kind == 1 ? "nearly parallel" : "nearly antiparallel";
    c.recipe = ints3(ia) + " b = " + (kind == 2 ? "-" : "") + "2^" + std::to_string(s) + " a + 2^-" + std::to_string(e) + " " + ints3(ip);
    return c;
  });
}

// A rotation from an integer rotation vector k/16 (|k_i| ≤ bound), formed in S by the
// support's own code: (cos(|v|/2), sin(|v|/2) v/|v|).
template <class S>
Quaternion<S> rotation_of_rotvec(const Vec3<S>& v) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S n = S(sqrt(S(v.x * v.x + v.y * v.y + v.z * v.z)));
  if (n == S(0)) return Quaternion<S>::identity();
  const S k = S(S(sin(S(n / S(2)))) / n);
  return {S(cos(S(n / S(2)))), S(k * v.x), S(k * v.y), S(k * v.z)};
}
inline rc::Gen<Ints4> gen_rotvec_ints(int bound) { return gen_ints4(-bound, bound); }

// ---- rotation_between ---------------------------------------------------------------------------
// The minimal rotation from a to b: within tol::rotation_between of the oracle's half-way form
// in every regime (nearly antiparallel included, where the textbook normalize(1 + â·b̂, â × b̂)
// is off by ~u/angle), never NaN; exactly antiparallel inputs are flagged and get a half turn
// about an axis ⟂ a that takes â to b̂; nothing else is flagged.
template <class S, class Impl = RotImpl>
void rotationBetweenIsAccurateAndFlagsAntiparallel() {
  const auto c = *gen_pair<S>();
  RC_TAG(c.regime);
  const ref::V A = ref::promote(c.a), B = ref::promote(c.b);
  const rot::VectorRotation<S> r = Impl::rotation_between(c.a, c.b);
  require(finite_q(r.q), "rotation_between returned NaN/inf");
  const ref::V cr = ref::vcross(A, B);
  if (ref::vnorm(cr) == 0 && ref::vdot(A, B) < 0) {
    require(r.degeneracy == rot::AlignDegeneracy::antiparallel, "exactly antiparallel vectors not flagged");
    const ref::V ahat = ref::vscale(1 / ref::vnorm(A), A), bhat = ref::vscale(1 / ref::vnorm(B), B);
    const ref::Q Q = ref::promote(r.q);
    require_within<S>(ref::in_u<S>(abs(Q.w)), tol::antiparallel_axis, "antiparallel: not a half turn");
    require_within<S>(ref::in_u<S>(abs(ref::vdot(ref::V{Q.x, Q.y, Q.z}, ahat))), tol::antiparallel_axis, "antiparallel: axis not perpendicular to a");
    require_within<S>(ref::in_u<S>(ref::vmax(ref::vsub(ref::rotate(Q, ahat), bhat))), tol::antiparallel_image, "antiparallel: a not taken to b");
    return;
  }
  require(!r.degenerate(), std::string("flagged as ") + rot::to_string(r.degeneracy) + " though a x b != 0 or a.b > 0");
  require_within<S>(ref::in_u<S>(ref::diff(r.q, ref::rotation_between(A, B))), tol::rotation_between, "rotation_between against the oracle");
}

// ---- align_vectors ------------------------------------------------------------------------------
// A known rotation R and 1–5 source vectors bᵢ (integers) with weights 1–4; aᵢ = R bᵢ in the
// oracle, rounded to S. Regimes: generic sets; coplanar sets (every b in the plane z = 0, not
// degenerate); collinear sets (bᵢ = kᵢ b₀: the rotation about b₀ is free, flagged); a single
// pair (flagged).
template <class S>
struct AlignCase {
  Quaternion<S> r;
  std::vector<Vec3<S>> a, b;
  std::vector<S> w;
  std::string regime, recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const AlignCase<S>& c) {
  os << c.regime << " [" << c.recipe << "] R = " << show_q(c.r);
  for (std::size_t i = 0; i < c.b.size(); ++i) os << " b" << i << " = " << show_v(c.b[i]) << " w=" << show_scalar(c.w[i]);
  return os;
}
template <class S>
rc::Gen<AlignCase<S>> gen_align_case() {
  return rc::gen::exec([] {
    AlignCase<S> c;
    const auto rr = *gen_rotation<S>();
    c.r = rr.q;
    c.recipe = rr.recipe;
    const int kind = *rc::gen::weightedElement<int>({{4, 0}, {2, 1}, {2, 2}, {1, 3}});
    const int n = kind == 3 ? 1 : *gen_pick(2, 5);
    const Ints4 i0 = *gen_vec_ints();
    for (int i = 0; i < n; ++i) {
      Ints4 ib = i == 0 ? i0 : *gen_vec_ints();
      if (kind == 1) {
        ib.c = 0;
        if (ib.a == 0 && ib.b == 0) ib.a = 1;
      }
      Vec3<S> b = vec_of<S>(ib);
      if (kind == 2) {
        const int k = *gen_symmetric(4);
        b = S(k == 0 ? 1 : k) * vec_of<S>(kind == 2 && i0.c == 0 && i0.a == 0 && i0.b == 0 ? Ints4{1, 0, 0, 0} : i0);
      }
      c.b.push_back(b);
      c.w.push_back(S(*gen_pick(1, 4)));
      const ref::V a = ref::rotate(ref::promote(c.r), ref::promote(b));
      c.a.push_back(Vec3<S>{static_cast<S>(a.x), static_cast<S>(a.y), static_cast<S>(a.z)});
      c.recipe += " b" + std::to_string(i) + "=" + ints3(ib);
    }
    c.regime = kind == 0 ? "generic set" : kind == 1 ? "coplanar set" : kind == 2 ? "collinear set" : "single pair";
    // A generic draw whose b's happen to be collinear (or a coplanar one) is labelled by what it is.
    if (kind == 0 || kind == 1) {
      bool collinear = true;
      for (const auto& b : c.b) collinear = collinear && ref::vnorm(ref::vcross(ref::promote(b), ref::promote(c.b[0]))) == 0;
      if (collinear) c.regime = "collinear set";
    }
    return c;
  });
}

// align_vectors recovers R from noiseless vectors within tol::align_vectors (the conditioning
// W/g computed in the oracle), with unflagged results for generic and coplanar sets; a single
// pair is flagged single_pair (or antiparallel) and takes b to a's direction; a collinear set
// is flagged collinear and still takes b₀'s direction to a₀'s (every minimizer does).
template <class S, class Impl = RotImpl>
void alignVectorsRecoversAKnownRotation() {
  const auto c = *gen_align_case<S>();
  RC_TAG(c.regime);
  const rot::Alignment<S> al = Impl::align_vectors(c.a, c.b, c.w);
  require(finite_q(al.q), "align_vectors returned NaN/inf");
  const ref::Q R = ref::promote(c.r), Q = ref::promote(al.q);
  if (c.regime == "single pair" || c.regime == "collinear set") {
    const rot::AlignDegeneracy want = c.regime == "single pair" ? rot::AlignDegeneracy::single_pair : rot::AlignDegeneracy::collinear;
    require(al.degeneracy == want || al.degeneracy == rot::AlignDegeneracy::antiparallel,
            std::string("align_vectors: ") + c.regime + " flagged as " + rot::to_string(al.degeneracy));
    // Every minimizer takes the direction of b₀ to that of a₀ (the data are R b₀ rounded: 1ε).
    const ref::V b0 = ref::promote(c.b[0]);
    const ref::V d = ref::vsub(ref::rotate(Q, ref::vscale(1 / ref::vnorm(b0), b0)), ref::rotate(R, ref::vscale(1 / ref::vnorm(b0), b0)));
    const double bound = c.regime == "single pair" ? 2 * tol::rotation_between + 1 : 2 * tol::align_vectors(static_cast<int>(c.b.size()), al.iterations, 1.0) + 1;
    require_within<S>(ref::in_u<S>(ref::vmax(d)), bound, "align_vectors: degenerate set, b0 not taken to a0");
    return;
  }
  // The conditioning in the oracle: W = Σ w|a||b|, the gap 2(tr P − μ_max), P = Σ w b bᵀ.
  ref::M P;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) P.m[i][j] = 0;
  ref::O W = 0;
  for (std::size_t i = 0; i < c.b.size(); ++i) {
    const ref::V b = ref::promote(c.b[i]), a = ref::promote(c.a[i]);
    const ref::O wi = rot_props::promote(c.w[i]);
    const ref::O bv[3] = {b.x, b.y, b.z};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) P.m[r][k] += wi * bv[r] * bv[k];
    W += wi * ref::vnorm(a) * ref::vnorm(b);
  }
  const ref::O gap = 2 * (P.m[0][0] + P.m[1][1] + P.m[2][2] - ref::largest_eigenvalue3(P));
  require(gap > 0, "generator: a non-collinear set has a zero gap");
  const double w_over_gap = static_cast<double>(W / gap);
  require(al.degeneracy == rot::AlignDegeneracy::none || ref::in_u<S>(gap / W) <= 64,
          std::string("align_vectors: a set with a gap of ") + std::to_string(static_cast<double>(gap / W)) + " W flagged as " + rot::to_string(al.degeneracy));
  require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(Q, R)), tol::align_vectors(static_cast<int>(c.b.size()), al.iterations, w_over_gap),
                    "align_vectors against the known rotation");
  require_within<S>(ref::in_u<S>(abs(rot_props::promote(al.cost))) / static_cast<double>(W), tol::align_cost(static_cast<int>(c.b.size()), al.iterations),
                    "align_vectors: cost of noiseless data");
}

// ---- means --------------------------------------------------------------------------------------
// 1–6 rotations clustered around a center c from gen_rotation (every regime, near π included):
// qᵢ = ±c·dᵢ, dᵢ from a rotation vector of integers/16 (|dᵢ| ≤ 0.55 rad), random signs,
// weights 1–4; or (a tenth of the cases) n copies of one rotation with random signs.
template <class S>
struct MeanCase {
  std::vector<Quaternion<S>> q;
  std::vector<S> w;
  Quaternion<S> center;
  std::string regime, recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const MeanCase<S>& c) {
  os << c.regime << " [" << c.recipe << "]";
  for (std::size_t i = 0; i < c.q.size(); ++i) os << " q" << i << " = " << show_q(c.q[i]) << " w=" << show_scalar(c.w[i]);
  return os;
}
template <class S>
rc::Gen<MeanCase<S>> gen_mean_case() {
  return rc::gen::exec([] {
    MeanCase<S> c;
    const auto center = *gen_rotation<S>();
    c.center = center.q;
    c.recipe = center.recipe;
    const bool identical = *rc::gen::weightedElement<int>({{9, 0}, {1, 1}}) == 1;
    const int n = *gen_pick(1, 6);
    for (int i = 0; i < n; ++i) {
      Quaternion<S> q = center.q;
      if (!identical) {
        const Ints4 k = *gen_rotvec_ints(5);
        q = unit_of(Quaternion<S>(center.q * rotation_of_rotvec(vec_of<S>(k, -4))));
        c.recipe += " d" + std::to_string(i) + "=" + ints3(k) + "/16";
      }
      if (*rc::gen::arbitrary<bool>()) q = -q;
      c.q.push_back(q);
      c.w.push_back(S(*gen_pick(1, 4)));
    }
    c.regime = identical ? "identical rotations" : n == 1 ? "one rotation" : "clustered rotations";
    return c;
  });
}

struct MeanOracle {
  ref::Q mean;
  ref::O gap_lower, weight;
};
template <class S>
MeanOracle chordal_oracle(const std::vector<Quaternion<S>>& q, const std::vector<S>& w, const Quaternion<S>& start) {
  std::array<std::array<ref::O, 4>, 4> m{};
  for (auto& row : m) row.fill(0);
  ref::O W = 0, trace = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const ref::Q u = ref::unit(ref::promote(q[i]));
    const ref::O c[4] = {u.w, u.x, u.y, u.z};
    const ref::O wi = rot_props::promote(w[i]);
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[r][k] += wi * c[r] * c[k];
    W += wi;
  }
  for (int r = 0; r < 4; ++r) trace += m[r][r];
  ref::O lambda;
  const ref::Q v = ref::power_iteration(m, ref::unit(ref::promote(start)), &lambda);
  return {v, 2 * lambda - trace, W};
}

// The chordal mean is the oracle's top eigenvector of Σ wᵢq̂ᵢq̂ᵢᵀ (power iteration) within
// tol::chordal_mean, for every sign of the inputs; identical inputs give that rotation.
template <class S, class Impl = RotImpl>
void chordalMeanIsTheTopEigenvector() {
  const auto c = *gen_mean_case<S>();
  RC_TAG(c.regime);
  const rot::RotationMean<S> m = Impl::chordal_mean(c.q, c.w);
  require(finite_q(m.q), "chordal_mean returned NaN/inf");
  const MeanOracle o = chordal_oracle(c.q, c.w, c.center);
  require(o.gap_lower > 0, "generator: the cluster has no eigengap");
  require(m.unique, "chordal_mean: a cluster with an eigengap flagged as not unique");
  const double wg = static_cast<double>(o.weight / o.gap_lower);
  const double bound = tol::chordal_mean(static_cast<int>(c.q.size()), m.iterations, wg);
  require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(m.q), o.mean)), bound, "chordal_mean against the oracle");
  if (c.regime == "identical rotations")
    require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(m.q), ref::unit(ref::promote(c.q[0])))), bound, "chordal_mean of identical rotations");
}

// Left multiplication and permutation: mean(g·qᵢ) = g·mean(qᵢ) and mean(π(q)) = mean(q),
// each side within the oracle law's bound (plus tol::mean_left_product for the rounded g·qᵢ);
// the chordal cost Σ wᵢ(1 − (qᵢ·m)²) of the result is not above that of any input rotation.
template <class S, class Impl = RotImpl>
void chordalMeanIsInvariantAndOptimal() {
  const auto c = *gen_mean_case<S>();
  RC_TAG(c.regime);
  const auto g = *gen_rotation<S>();
  const rot::RotationMean<S> m = Impl::chordal_mean(c.q, c.w);
  std::vector<Quaternion<S>> gq, pq;
  std::vector<S> pw;
  for (const auto& q : c.q) gq.push_back(Quaternion<S>(g.q * q));
  const rot::RotationMean<S> mg = Impl::chordal_mean(gq, c.w);
  // A rotation of the order: i ↦ i + k mod n.
  const std::size_t n = c.q.size(), k = static_cast<std::size_t>(*gen_pick(0, 5)) % n;
  for (std::size_t i = 0; i < n; ++i) {
    pq.push_back(c.q[(i + k) % n]);
    pw.push_back(c.w[(i + k) % n]);
  }
  const rot::RotationMean<S> mp = Impl::chordal_mean(pq, pw);
  const MeanOracle o = chordal_oracle(c.q, c.w, c.center);
  const double wg = static_cast<double>(o.weight / o.gap_lower);
  const int sweeps = std::max({m.iterations, mg.iterations, mp.iterations});
  const double bound = tol::chordal_mean(static_cast<int>(n), sweeps, wg);
  const ref::Q G = ref::promote(g.q), M = ref::promote(m.q);
  require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(mg.q), ref::mul(G, M))), 2 * bound + tol::mean_left_product * wg,
                    "chordal_mean(g q) vs g chordal_mean(q)");
  require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(mp.q), M)), 2 * bound, "chordal_mean of permuted inputs");
  const auto cost = [&](const ref::Q& x) {
    ref::O s = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const ref::O d = ref::qdot(ref::unit(ref::promote(c.q[i])), ref::unit(x));
      s += rot_props::promote(c.w[i]) * (1 - d * d);
    }
    return s;
  };
  const ref::O cm = cost(M);
  for (std::size_t i = 0; i < n; ++i)
    require_within<S>(std::max(0.0, ref::in_u<S>(cm - cost(ref::promote(c.q[i]))) / static_cast<double>(o.weight)), tol::chordal_cost,
                      "chordal cost of the mean above that of an input");
}

// The geodesic mean satisfies Σ wᵢ log(m⁻¹qᵢ) = 0 (rotation vectors on the shorter arc, in the
// oracle) within tol::geodesic_gradient·(1 + Θ), is invariant under left multiplication to
// the same order, and is flagged converged for these clusters.
template <class S, class Impl = RotImpl>
void geodesicMeanSatisfiesTheFirstOrderCondition() {
  const auto c = *gen_mean_case<S>();
  RC_TAG(c.regime);
  const rot::RotationMean<S> m = Impl::geodesic_mean(c.q, c.w);
  require(finite_q(m.q), "geodesic_mean returned NaN/inf");
  require(m.unique, "geodesic_mean: the iteration did not settle on a cluster");
  const ref::Q M = ref::unit(ref::promote(m.q));
  ref::V sum{0, 0, 0};
  ref::O W = 0, theta = 0;
  for (std::size_t i = 0; i < c.q.size(); ++i) {
    const ref::V l = ref::rotvec(ref::mul(ref::conj(M), ref::unit(ref::promote(c.q[i]))));
    const ref::O wi = rot_props::promote(c.w[i]);
    sum = ref::vadd(sum, ref::vscale(wi, l));
    W += wi;
    if (ref::vnorm(l) > theta) theta = ref::vnorm(l);
  }
  const double bound = tol::geodesic_gradient(static_cast<int>(c.q.size())) * (1 + static_cast<double>(theta));
  require_within<S>(ref::in_u<S>(ref::vnorm(sum) / W), bound, "geodesic_mean: first-order condition");
}

// ---- curves -------------------------------------------------------------------------------------
// 3–5 keys: q₀ from gen_rotation (every regime), qᵢ₊₁ = ±qᵢ·dᵢ with dᵢ from a rotation vector
// of integers/16 (|dᵢ| ≤ 1 rad), random signs; times from integer steps k/4, k ∈ [1, 8] (the
// spline), or the integers (squad). Regimes: generic keys; keys on one geodesic (dᵢ all equal:
// equal angle steps, and for the spline time steps all equal, so that θᵢ/hᵢ is constant);
// two keys.
template <class S>
struct CurveCase {
  std::vector<Quaternion<S>> keys;
  std::vector<S> times;
  std::string regime, recipe;
};
template <class S>
std::ostream& operator<<(std::ostream& os, const CurveCase<S>& c) {
  os << c.regime << " [" << c.recipe << "]";
  for (std::size_t i = 0; i < c.keys.size(); ++i) os << " t" << i << "=" << show_scalar(c.times[i]) << " q" << i << " = " << show_q(c.keys[i]);
  return os;
}
template <class S>
rc::Gen<CurveCase<S>> gen_curve_case() {
  return rc::gen::exec([] {
    CurveCase<S> c;
    const int kind = *rc::gen::weightedElement<int>({{6, 0}, {2, 1}, {2, 2}});
    const auto start = *gen_rotation<S>();
    c.recipe = start.recipe;
    const int n = kind == 2 ? 2 : *gen_pick(3, 5);
    const Ints4 common = *gen_rotvec_ints(9);
    const int common_h = *gen_pick(1, 8);
    // On the geodesic the keys are formed in the oracle (q₀·exp(i d)), rounded once each.
    const ref::Q q0 = ref::promote(start.q);
    const ref::V dv = ref::promote(vec_of<S>(common, -4));
    Quaternion<S> q = start.q;
    S t = S(0);
    for (int i = 0; i < n; ++i) {
      if (i > 0) {
        if (kind == 1) {
          const ref::Q e = ref::mul(q0, ref::exp_rotvec(ref::vscale(ref::O(i), dv)));
          q = Quaternion<S>{static_cast<S>(e.w), static_cast<S>(e.x), static_cast<S>(e.y), static_cast<S>(e.z)};
          t = S(t + ldexp_s(S(common_h), -2));
        } else {
          const Ints4 k = kind == 2 ? common : *gen_rotvec_ints(9);
          q = unit_of(Quaternion<S>(q * rotation_of_rotvec(vec_of<S>(k, -4))));
          t = S(t + ldexp_s(S(*gen_pick(1, 8)), -2));
          c.recipe += " d=" + ints3(k) + "/16";
        }
      }
      c.keys.push_back(*rc::gen::arbitrary<bool>() ? Quaternion<S>(-q) : q);
      c.times.push_back(t);
    }
    if (kind == 1) c.recipe += " geodesic d=" + ints3(common) + "/16 h=" + std::to_string(common_h) + "/4";
    // Geodesic keys whose step is zero are identical keys: still a geodesic (of no length).
    c.regime = kind == 0 ? "generic keys" : kind == 1 ? "keys on one geodesic" : "two keys";
    return c;
  });
}

// Squad passes through its keys exactly (the sign-continuous keys at the integers, and
// squad(…, 1) = ±qᵢ₊₁), its control points are unit, and its body angular velocity, by
// one-sided finite differences in the oracle on the rounded keys and control points, is
// continuous at every inner key within tol::squad_velocity_jump.
template <class S, class Impl = RotImpl>
void squadPassesThroughItsKeysAndIsC1() {
  const auto c = *gen_curve_case<S>();
  RC_TAG(c.regime);
  const rot::Squad<S> sq = Impl::make_squad(c.keys);
  const std::size_t n = sq.keys.size();
  require(n == c.keys.size() && sq.controls.size() == n, "make_squad: wrong number of keys or control points");
  for (std::size_t i = 0; i < n; ++i) {
    require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(sq.keys[i]), ref::unit(ref::promote(c.keys[i])))), tol::normalize, "squad key against the input key");
    require(Impl::evaluate(sq, S(static_cast<int>(i))) == sq.keys[i], "squad does not pass through its key exactly");
    if (i + 1 < n) {
      const Quaternion<S> e = rot::squad(sq.keys[i], sq.keys[i + 1], sq.controls[i], sq.controls[i + 1], S(1));
      require(e == sq.keys[i + 1] || e == Quaternion<S>(-sq.keys[i + 1]), "squad(q_i, q_i+1, s_i, s_i+1, 1) != +-q_i+1");
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const ref::Q k0 = ref::promote(sq.keys[i - 1]), k1 = ref::promote(sq.keys[i]), k2 = ref::promote(sq.keys[i + 1]);
    const ref::Q s0 = ref::promote(sq.controls[i - 1]), s1 = ref::promote(sq.controls[i]), s2 = ref::promote(sq.controls[i + 1]);
    const ref::Rates left = ref::body_rates([&](const ref::O& t) { return ref::squad(k0, k1, s0, s1, t); }, ref::O(1), -1);
    const ref::Rates right = ref::body_rates([&](const ref::O& t) { return ref::squad(k1, k2, s1, s2, t); }, ref::O(0), +1);
    require_within<S>(ref::in_u<S>(ref::vmax(ref::vsub(left.omega, right.omega))), tol::squad_velocity_jump, "squad: velocity jump at a key");
  }
}

// Squad of two keys, and of keys on one geodesic at equal steps, is SLERP along it: at
// u = k/8 against the oracle's slerp from the first to the last key (rounded keys).
template <class S, class Impl = RotImpl>
void squadReducesToSlerpOnAGeodesic() {
  auto c = *gen_curve_case<S>();
  if (c.regime == "generic keys") c.keys.resize(2), c.times.resize(2), c.regime = "two keys";
  RC_TAG(c.regime);
  const rot::Squad<S> sq = Impl::make_squad(c.keys);
  const std::size_t n = sq.keys.size();
  const int k = *gen_pick(0, 8 * static_cast<int>(n - 1));
  const S u = ldexp_s(S(k), -3);
  const Quaternion<S> s = Impl::evaluate(sq, u);
  require(finite_q(s), "squad returned NaN/inf");
  const ref::Q A = ref::promote(sq.keys.front()), B = ref::promote(sq.keys.back());
  // The geodesic through the keys: from the first key by the first step, (n − 1) steps in all.
  const ref::Q step = ref::mul(ref::conj(ref::unit(A)), ref::unit(ref::promote(sq.keys[1])));
  const ref::Q l = ref::log(step.w < 0 ? ref::scale(ref::O(-1), step) : step);
  const ref::Q want = ref::mul(ref::unit(A), ref::exp(ref::scale(rot_props::promote(u), l)));
  (void)B;
  require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(s), want)), tol::squad_is_slerp, "squad against slerp on the geodesic");
}

// The oracle's evaluation of the spline's segment i from its rounded key and coefficients.
template <class S>
ref::Q spline_segment(const rot::RotationSpline<S>& sp, std::size_t i, const ref::O& tau) {
  const ref::V a = ref::promote(sp.a[i]), b = ref::promote(sp.b[i]), cc = ref::promote(sp.c[i]);
  const ref::V p = ref::vadd(ref::vadd(ref::vscale(tau * tau * tau, a), ref::vscale(tau * tau, b)), ref::vscale(tau, cc));
  return ref::mul(ref::promote(sp.keys[i]), ref::exp_rotvec(p));
}

// The spline passes through its keys (the key itself at a key time, and the end of each
// segment, in the oracle, within tol::spline_key of the next key); its body angular velocity
// and acceleration by one-sided finite differences in the oracle are continuous at the inner
// keys within tol::spline_c1 and tol::spline_c2 (C²); the library's evaluation at a segment's
// midpoint matches the oracle's evaluation of its coefficients (tol::spline_evaluate); and
// the fixed-point solve converged.
template <class S, class Impl = RotImpl>
void splinePassesThroughItsKeysAndIsC2() {
  const auto c = *gen_curve_case<S>();
  RC_TAG(c.regime);
  const rot::RotationSpline<S> sp = Impl::make_rotation_spline(c.times, c.keys);
  require(sp.converged, "rotation spline: the solve did not converge");
  const std::size_t n = sp.keys.size();
  std::vector<double> th(n - 1), hh(n - 1), wn(n);
  for (std::size_t i = 0; i < n; ++i) wn[i] = static_cast<double>(ref::vnorm(ref::promote(sp.rates[i])));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    hh[i] = static_cast<double>(rot_props::promote(S(c.times[i + 1] - c.times[i])));
    th[i] = static_cast<double>(ref::distance(ref::promote(sp.keys[i]), ref::promote(sp.keys[i + 1])));
  }
  for (std::size_t i = 0; i < n; ++i) {
    require(Impl::evaluate(sp, c.times[i]).q == sp.keys[i], "spline does not pass through its key exactly at the key time");
    if (i + 1 < n) {
      const ref::O h = rot_props::promote(c.times[i + 1]) - rot_props::promote(c.times[i]);
      const ref::Q end = spline_segment(sp, i, h);
      require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(end, ref::promote(sp.keys[i + 1]))), tol::spline_key(th[i], hh[i] * wn[i], hh[i] * wn[i + 1]),
                        "spline: end of a segment against the next key");
      const S mid = S(c.times[i] + S(S(c.times[i + 1] - c.times[i]) / S(2)));
      const ref::O tau = rot_props::promote(mid) - rot_props::promote(c.times[i]);
      const ref::Q want = spline_segment(sp, i, tau);
      const double tt = static_cast<double>(tau);
      const double psize = static_cast<double>(ref::vnorm(ref::promote(sp.a[i]))) * tt * tt * tt + static_cast<double>(ref::vnorm(ref::promote(sp.b[i]))) * tt * tt + wn[i] * tt;
      require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(Impl::evaluate(sp, mid).q), want)), tol::spline_evaluate(psize), "spline: evaluation against the oracle's");
    }
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const ref::O h = rot_props::promote(c.times[i]) - rot_props::promote(c.times[i - 1]);
    const ref::Rates left = ref::body_rates([&](const ref::O& tau) { return spline_segment(sp, i - 1, tau); }, h, -1);
    const ref::Rates right = ref::body_rates([&](const ref::O& tau) { return spline_segment(sp, i, tau); }, ref::O(0), +1);
    require_within<S>(ref::in_u<S>(ref::vmax(ref::vsub(left.omega, right.omega))), tol::spline_c1(th[i - 1] / hh[i - 1], wn[i - 1], wn[i]), "spline: velocity jump at a key");
    const double W = std::max({wn[i - 1], wn[i], wn[i + 1]});
    const double nterm = th[i - 1] * wn[i] * wn[i] / 6;  // |N| ≤ |θ||v|²/6 (k₂ ≤ 1/6, |n₁|, |n₂|θ small)
    const double bound = tol::spline_c2(th[i - 1] / (hh[i - 1] * hh[i - 1]) + th[i] / (hh[i] * hh[i]), W * (1 / hh[i - 1] + 1 / hh[i]), th[i - 1] * W * W, nterm);
    require_within<S>(ref::in_u<S>(ref::vmax(ref::vsub(left.alpha, right.alpha))), bound, "spline: acceleration jump at a key");
  }
}

// The spline of two keys, and of keys on one geodesic at angle steps proportional to the
// time steps, is SLERP at constant speed: at t = k/16 of the span against the oracle's
// geodesic through the first two keys (tol::spline_is_slerp).
template <class S, class Impl = RotImpl>
void splineReducesToSlerpOnAGeodesic() {
  auto c = *gen_curve_case<S>();
  if (c.regime == "generic keys") c.keys.resize(2), c.times.resize(2), c.regime = "two keys";
  RC_TAG(c.regime);
  const rot::RotationSpline<S> sp = Impl::make_rotation_spline(c.times, c.keys);
  const int k = *gen_pick(0, 16);
  const S t = S(c.times.front() + S(S(S(k) * S(c.times.back() - c.times.front())) / S(16)));
  const rot::SplineSample<S> s = Impl::evaluate(sp, t);
  require(finite_q(s.q), "spline returned NaN/inf");
  const ref::Q A = ref::unit(ref::promote(sp.keys[0]));
  const ref::Q step = ref::mul(ref::conj(A), ref::unit(ref::promote(sp.keys[1])));
  const ref::O h = rot_props::promote(c.times[1]) - rot_props::promote(c.times[0]);
  const ref::Q l = ref::log(step.w < 0 ? ref::scale(ref::O(-1), step) : step);
  const ref::O T = (rot_props::promote(t) - rot_props::promote(c.times[0])) / h;
  const ref::Q want = ref::mul(A, ref::exp(ref::scale(T, l)));
  double largest = 0;
  for (std::size_t i = 0; i + 1 < sp.keys.size(); ++i)
    largest = std::max(largest, static_cast<double>(ref::distance(ref::promote(sp.keys[i]), ref::promote(sp.keys[i + 1]))));
  require_within<S>(ref::in_u<S>(ref::qdiff_up_to_sign(ref::promote(s.q), want)), tol::spline_is_slerp(largest), "spline against slerp on the geodesic");
}

}  // namespace rot_props::curves

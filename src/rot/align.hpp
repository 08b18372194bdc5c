// Rotations from vectors: the minimal rotation taking one vector to another, accurate when
// they are nearly antiparallel, and the rotation that best aligns two weighted vector sets
// (Wahba's problem, by Davenport's q-method). See conventions.hpp for the conventions.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "distance.hpp"
#include "error.hpp"
#include "quaternion.hpp"
#include "scalar.hpp"
#include "symmetric_eigen.hpp"
#include "vec3.hpp"

namespace rot {

// What made a vector rotation not unique. The rotation returned is still a minimizer.
enum class AlignDegeneracy {
  none,          // the rotation is unique
  antiparallel,  // from a to −a: every half turn about an axis ⟂ a; one of them is returned
  single_pair,   // one pair (align_vectors): any rotation about the target vector may follow
  collinear,     // every pair on one line: the rotation about that line is free
};

inline const char* to_string(AlignDegeneracy d) {
  switch (d) {
    case AlignDegeneracy::none: return "none";
    case AlignDegeneracy::antiparallel: return "antiparallel";
    case AlignDegeneracy::single_pair: return "single pair";
    case AlignDegeneracy::collinear: return "collinear";
  }
  return "?";
}

template <Scalar S>
struct VectorRotation {
  Quaternion<S> q;                                  // unit
  AlignDegeneracy degeneracy = AlignDegeneracy::none;
  bool degenerate() const { return degeneracy != AlignDegeneracy::none; }
};

namespace detail {
template <Scalar S>
void require_finite_nonzero_vector(const Vec3<S>& v, const char* where, const char* what) {
  if (!is_finite(v.x) || !is_finite(v.y) || !is_finite(v.z))
    throw invalid_rotation(std::string(where) + ": " + what + " has a non-finite component");
  if (v.x == S(0) && v.y == S(0) && v.z == S(0)) throw invalid_rotation(std::string(where) + ": " + what + " is zero");
}

// v · 2^-e with 2^e the binade of v's largest component: exact, and the result's largest
// component is in [1/2, 1), so that squares and products below neither overflow nor
// underflow to lose digits (for the IEEE types; multiprecision has no such limits).
template <Scalar S>
Vec3<S> scaled_to_unit_binade(const Vec3<S>& v) {
  using std::abs;
  using std::frexp;
  using std::ldexp;
  S m = abs(v.x);
  if (abs(v.y) > m) m = abs(v.y);
  if (abs(v.z) > m) m = abs(v.z);
  int e = 0;
  (void)frexp(m, &e);
  return {S(ldexp(v.x, -e)), S(ldexp(v.y, -e)), S(ldexp(v.z, -e))};
}

// a·b − c·d with a relative error ≤ 2u where it cancels (and ≤ 3u elsewhere), for every
// scalar: Kahan's algorithm (scalar.hpp, diff_of_products) for the built-in types, whose fma
// is correctly rounded; for the others (cpp_bin_float's fma rounds twice, which turns Kahan's
// algorithm into the plain difference — measured: an error of 6e46 ε for vectors 2^-160 rad
// from antiparallel) the same algorithm with its two FMAs emulated by exact products
// (two_prod, distance.hpp): c·d = w + e₂ and a·b = p + e₁ exactly, fl(a·b − w) = fl((p − w) + e₁)
// with p − w exact by Sterbenz's lemma when the products cancel, and the result f − e₂.
template <Scalar S>
S cross_component(const S& a, const S& b, const S& c, const S& d) {
  if constexpr (std::is_floating_point_v<S>) {
    return diff_of_products(a, b, c, d);
  } else {
    S w, e2, p, e1;
    two_prod(c, d, w, e2);
    two_prod(a, b, p, e1);
    const S f = S(S(p - w) + e1);
    return S(f - e2);
  }
}
template <Scalar S>
Vec3<S> cross_accurate(const Vec3<S>& a, const Vec3<S>& b) {
  return {cross_component(a.y, b.z, a.z, b.y), cross_component(a.z, b.x, a.x, b.z), cross_component(a.x, b.y, a.y, b.x)};
}

// A unit vector ⟂ a (a ≠ 0): a × e_k for the coordinate axis e_k of a's smallest component
// (|a × e_k| ≥ √(2/3)|a|: no cancellation), normalized.
template <Scalar S>
Vec3<S> any_perpendicular(const Vec3<S>& a) {
  using std::abs;
  const S ax = abs(a.x), ay = abs(a.y), az = abs(a.z);
  Vec3<S> e{S(0), S(0), S(0)};
  if (ax <= ay && ax <= az) e.x = S(1);
  else if (ay <= az) e.y = S(1);
  else e.z = S(1);
  const Vec3<S> p = cross(a, e);
  return p / norm(p);
}
}  // namespace detail

// The minimal rotation q with q â q* = b̂ (â = a/|a|, b̂ = b/|b|): the rotation about a × b
// by the angle between them, q = normalize(|a||b| + a·b, a × b) (the half-way form;
// Hanson, "Visualizing quaternions", 2006, §8). The scalar part |a||b| + a·b cancels as b
// nears −a, and a × b as computed by the textbook formula cancels too, so:
//  * a × b is computed with each component accurate to 2u where it cancels, 3u elsewhere
//    (Kahan's FMA determinants, detail::cross_component), whatever the angle;
//  * for a·b < 0 the scalar part is taken as |a × b|²/(|a||b| − a·b) (the identity
//    (|a||b|)² − (a·b)² = |a × b|²; the denominator is ≥ |a||b| there, no cancellation).
// Every factor then has a relative error of a few u, so the result is within a few ε of the
// exact answer for the given (exactly represented) vectors — also 1e-12 rad from
// antiparallel, where the textbook form has an error of ~u/1e-12 (its axis direction is set
// by the tiny component of b ⟂ a). The inputs are first scaled by powers of two (exact), so
// no square over- or underflows.
// Exactly antiparallel (a × b = 0 exactly, a·b < 0): every half turn about an axis ⟂ a is a
// minimal rotation; one of them (about detail::any_perpendicular(a)) is returned and the
// result is flagged AlignDegeneracy::antiparallel. Throws invalid_rotation for a zero or
// non-finite vector.
template <Scalar S>
VectorRotation<S> rotation_between(const Vec3<S>& a_in, const Vec3<S>& b_in) {
  detail::require_finite_nonzero_vector(a_in, "rotation_between", "the first vector");
  detail::require_finite_nonzero_vector(b_in, "rotation_between", "the second vector");
  const Vec3<S> a = detail::scaled_to_unit_binade(a_in), b = detail::scaled_to_unit_binade(b_in);
  const Vec3<S> v = detail::cross_accurate(a, b);
  const S d = dot(a, b);
  const S nn = S(norm(a) * norm(b));
  VectorRotation<S> r;
  if (d >= S(0)) {  // |a||b| + a·b ≥ |a||b|: no cancellation
    r.q = normalize(Quaternion<S>{S(nn + d), v.x, v.y, v.z});
    return r;
  }
  const S v2 = squared_norm(v);
  if (v2 == S(0)) {  // exactly antiparallel: the axis is any direction ⟂ a
    const Vec3<S> n = detail::any_perpendicular(a);
    r.q = Quaternion<S>{S(0), n.x, n.y, n.z};
    r.degeneracy = AlignDegeneracy::antiparallel;
    return r;
  }
  r.q = normalize(Quaternion<S>{S(v2 / S(nn - d)), v.x, v.y, v.z});
  return r;
}

template <Scalar S>
struct Alignment {
  Quaternion<S> q;       // unit, scalar part ≥ 0: the rotation R with R bᵢ ≈ aᵢ
  AlignDegeneracy degeneracy = AlignDegeneracy::none;
  S cost = S(0);         // Σ wᵢ |aᵢ − R bᵢ|², from the eigenvalue: Σ wᵢ(|aᵢ|² + |bᵢ|²) − 2λ_max
  int iterations = 0;    // Jacobi sweeps (0 for a single pair)
  bool degenerate() const { return degeneracy != AlignDegeneracy::none; }
};

// The rotation R minimizing Σ wᵢ |aᵢ − R bᵢ|² (Wahba, "A least squares estimate of satellite
// attitude", SIAM Review 1965), by Davenport's q-method (Keat, "Analysis of least-squares
// attitude determination routine DOAOP", 1977; Markley & Crassidis, "Fundamentals of
// Spacecraft Attitude Determination and Control", 2014, §5.5): the cost is
// Σ wᵢ(|aᵢ|² + |bᵢ|²) − 2 Σ wᵢ aᵢ·(q bᵢ q*), and aᵢ·(q bᵢ q*) = ⟨aᵢq, qbᵢ⟩ = qᵀKᵢq, so the
// optimal unit q (scalar first, Hamilton, active: R bᵢ = q bᵢ q*) is the eigenvector of the
// largest eigenvalue of
//   K = [[σ, zᵀ], [z, B + Bᵀ − σI]],  B = Σ wᵢ aᵢbᵢᵀ, σ = tr B, z = Σ wᵢ bᵢ × aᵢ,
// found by Jacobi (symmetric_eigen.hpp). It is always a proper rotation (no reflection fix-up
// as in the SVD form of Kabsch, "A solution for the best rotation to relate two sets of
// vectors", Acta Cryst. 1976) and is unique exactly when that eigenvalue is simple. For
// noiseless data the gap is 2(μ₂ + μ₃), μ the eigenvalues of Σ wᵢbᵢbᵢᵀ in decreasing order:
// zero exactly when every bᵢ lies on one line. Coplanar sets (μ₃ = 0, μ₂ > 0) are not
// degenerate.
// Degenerate cases, flagged:
//  * one pair with a non-zero weight: the minimal rotation from b to a (rotation_between),
//    flagged single_pair — or antiparallel when b = −a·k exactly;
//  * several pairs whose b (or a) all lie on one line to rounding (the gap of K is below
//    16ε‖K‖_F, the Jacobi backward error with room): one maximizer, flagged collinear.
// a and b must have the same size ≥ 1; w is empty (equal weights) or of that size, ≥ 0,
// finite, not all zero. Throws invalid_rotation for no pairs, or a zero or non-finite vector;
// std::invalid_argument for sizes that differ or bad weights.
template <Scalar S>
Alignment<S> align_vectors(std::span<const Vec3<S>> a, std::span<const Vec3<S>> b, std::span<const S> w = {}) {
  using std::sqrt;
  if (a.empty() || b.empty()) throw invalid_rotation("align_vectors: no vector pairs (at least one is needed)");
  if (a.size() != b.size())
    throw std::invalid_argument("align_vectors: " + std::to_string(a.size()) + " target vectors but " + std::to_string(b.size()) +
                                " source vectors");
  if (!w.empty() && w.size() != a.size())
    throw std::invalid_argument("align_vectors: " + std::to_string(w.size()) + " weights for " + std::to_string(a.size()) + " pairs");
  std::size_t active = 0, last = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    detail::require_finite_nonzero_vector(a[i], "align_vectors", "a target vector");
    detail::require_finite_nonzero_vector(b[i], "align_vectors", "a source vector");
    const S wi = w.empty() ? S(1) : w[i];
    if (!is_finite(wi) || wi < S(0)) throw std::invalid_argument("align_vectors: a weight is negative or not finite");
    if (wi > S(0)) {
      ++active;
      last = i;
    }
  }
  if (active == 0) throw std::invalid_argument("align_vectors: every weight is zero");
  Alignment<S> out;
  S squares = S(0);  // Σ wᵢ(|aᵢ|² + |bᵢ|²)
  S bm[3][3] = {{S(0), S(0), S(0)}, {S(0), S(0), S(0)}, {S(0), S(0), S(0)}};
  for (std::size_t i = 0; i < a.size(); ++i) {
    const S wi = w.empty() ? S(1) : w[i];
    const S av[3] = {a[i].x, a[i].y, a[i].z}, bv[3] = {b[i].x, b[i].y, b[i].z};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) bm[r][c] = S(bm[r][c] + S(wi * av[r]) * bv[c]);
    squares = S(squares + wi * S(squared_norm(a[i]) + squared_norm(b[i])));
  }
  if (active == 1) {
    const VectorRotation<S> r = rotation_between(b[last], a[last]);
    out.q = r.q.w < S(0) ? Quaternion<S>(-r.q) : r.q;
    out.degeneracy = r.degenerate() ? r.degeneracy : AlignDegeneracy::single_pair;
    const S wl = w.empty() ? S(1) : w[last];
    out.cost = S(wl * S(S(norm(a[last]) - norm(b[last])) * S(norm(a[last]) - norm(b[last]))));
    return out;
  }
  const S sigma = S(S(bm[0][0] + bm[1][1]) + bm[2][2]);
  // z = Σ wᵢ bᵢ × aᵢ: (b × a)_x = b_y a_z − b_z a_y = B_zy − B_yz, and cyclically.
  const S z[3] = {S(bm[2][1] - bm[1][2]), S(bm[0][2] - bm[2][0]), S(bm[1][0] - bm[0][1])};
  std::array<std::array<S, 4>, 4> k{};
  k[0][0] = sigma;
  for (int i = 0; i < 3; ++i) {
    k[0][i + 1] = z[i];
    k[i + 1][0] = z[i];
    for (int j = 0; j < 3; ++j) k[i + 1][j + 1] = S(S(bm[i][j] + bm[j][i]) - (i == j ? sigma : S(0)));
  }
  const SymmetricEigen<S, 4> e = symmetric_eigen(k);
  S gap;
  const int top = largest_eigenvalue_index(e, &gap);
  Quaternion<S> q{e.vectors[0][top], e.vectors[1][top], e.vectors[2][top], e.vectors[3][top]};
  if (q.w < S(0)) q = -q;
  out.q = normalize(q);
  out.iterations = e.sweeps;
  S frob = S(0);
  for (const auto& row : k)
    for (const S& x : row) frob = S(frob + x * x);
  if (!(e.converged && gap > S(S(16) * std::numeric_limits<S>::epsilon() * S(sqrt(frob)))))
    out.degeneracy = AlignDegeneracy::collinear;
  const S c = S(squares - S(S(2) * e.values[top]));
  out.cost = c < S(0) ? S(0) : c;  // rounding can take a zero cost below 0
  return out;
}

}  // namespace rot

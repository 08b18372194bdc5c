// The weighted mean of N rotations: the chordal L2 mean (Markley, Cheng, Crassidis & Oshman,
// "Averaging quaternions", J. Guidance, Control, and Dynamics 30(4), 2007) and the geodesic
// (Karcher / Riemannian) mean (Karcher, "Riemannian center of mass and mollifier smoothing",
// 1977; Moakher, "Means and averaging in the group of rotations", SIAM J. Matrix Anal. Appl.
// 2002). See conventions.hpp for the library's conventions.
//
// Chordal mean: the rotation R minimizing Σ wᵢ ‖R − Rᵢ‖²_F. With ‖R(q) − R(p)‖²_F =
// 8(1 − (q·p)²) for unit quaternions this is the unit q maximizing qᵀ M q, M = Σ wᵢ qᵢqᵢᵀ:
// the eigenvector of M's largest eigenvalue (symmetric_eigen.hpp). Each qᵢ enters only
// through qᵢqᵢᵀ, so the sign of an input (q ≡ −q) does not matter, and the result is unique
// exactly when that eigenvalue is simple (it is double, e.g., for two half turns about
// perpendicular axes with equal weights).
//
// Geodesic mean: the rotation m minimizing Σ wᵢ d(m, Rᵢ)², d the rotation angle; the first-
// order condition is Σ wᵢ log(m⁻¹qᵢ) = 0 (log taken on the shorter arc, w ≥ 0). Found by the
// fixed-point (Gauss–Newton) iteration m ← m·exp(δ), δ = Σ wᵢ log(m⁻¹qᵢ)/Σ wᵢ, started at
// the chordal mean. Unique and convergent when the rotations lie in a geodesic ball of
// radius < π/2 (Karcher 1977; Manton, "A globally convergent numerical algorithm for
// computing the centre of mass on compact Lie groups", ICARCV 2004); beyond that the result
// is a local minimizer only.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "error.hpp"
#include "quaternion.hpp"
#include "quaternion_exp.hpp"
#include "scalar.hpp"
#include "symmetric_eigen.hpp"

namespace rot {

template <Scalar S>
struct RotationMean {
  Quaternion<S> q;       // the mean, unit, scalar part ≥ 0
  bool unique = true;    // false: the largest eigenvalue of M is double to rounding (chordal)
                         // or the iteration did not settle (geodesic): any minimizer is as good
  int iterations = 0;    // Jacobi sweeps (chordal) or fixed-point steps (geodesic)
};

namespace detail {
template <Scalar S>
void require_mean_input(std::span<const Quaternion<S>> q, std::span<const S> w, const char* where) {
  if (q.empty()) throw invalid_rotation(std::string(where) + ": no rotations to average");
  if (!w.empty() && w.size() != q.size())
    throw std::invalid_argument(std::string(where) + ": " + std::to_string(w.size()) + " weights for " +
                                std::to_string(q.size()) + " rotations");
  for (const Quaternion<S>& r : q) require_finite_nonzero(r, where);
  bool positive = w.empty();
  for (const S& x : w) {
    if (!is_finite(x) || x < S(0)) throw std::invalid_argument(std::string(where) + ": a weight is negative or not finite");
    if (x > S(0)) positive = true;
  }
  if (!positive) throw std::invalid_argument(std::string(where) + ": every weight is zero");
}

template <Scalar S>
S weight_at(std::span<const S> w, std::size_t i) {
  return w.empty() ? S(1) : w[i];
}

// The rotation vector of the shorter arc of q (unit): 2·vec(log(±q)), w ≥ 0, |v| ≤ π.
template <Scalar S>
Vec3<S> shortest_log2(const Quaternion<S>& q) {
  const Quaternion<S> l = log(q.w < S(0) ? Quaternion<S>(-q) : q);
  return {S(S(2) * l.x), S(S(2) * l.y), S(S(2) * l.z)};
}
// exp of the rotation vector v: (cos(|v|/2), sin(|v|/2) v/|v|).
template <Scalar S>
Quaternion<S> exp_rotvec(const Vec3<S>& v) {
  return exp(Quaternion<S>{S(0), S(v.x / S(2)), S(v.y / S(2)), S(v.z / S(2))});
}
}  // namespace detail

// The chordal L2 mean of the rotations q (any sign, normalized here) with weights w (empty:
// equal weights): the largest eigenvector of M = Σ wᵢ q̂ᵢq̂ᵢᵀ (Markley et al. 2007). Its
// accuracy is ~ε‖M‖/g, g the gap between M's two largest eigenvalues; `unique` is false when
// that gap is below 16ε‖M‖_F (a double eigenvalue to within the solver's backward error:
// the returned q is then one maximizer of qᵀMq among several). Throws invalid_rotation for no
// rotations or a zero or non-finite one; std::invalid_argument for a weight count that is
// not q.size(), a negative or non-finite weight, or weights that are all zero.
template <Scalar S>
RotationMean<S> chordal_mean(std::span<const Quaternion<S>> q, std::span<const S> w = {}) {
  using std::sqrt;
  detail::require_mean_input(q, w, "chordal_mean");
  std::array<std::array<S, 4>, 4> m{};
  for (auto& row : m) row.fill(S(0));
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Quaternion<S> u = normalize(q[i]);
    const S c[4] = {u.w, u.x, u.y, u.z};
    const S wi = detail::weight_at(w, i);
    for (int r = 0; r < 4; ++r)
      for (int k = r; k < 4; ++k) m[r][k] = S(m[r][k] + S(wi * c[r]) * c[k]);
  }
  const SymmetricEigen<S, 4> e = symmetric_eigen(m);
  S gap;
  const int k = largest_eigenvalue_index(e, &gap);
  S frob = S(0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) frob = S(frob + (r <= c ? m[r][c] : m[c][r]) * (r <= c ? m[r][c] : m[c][r]));
  Quaternion<S> mean{e.vectors[0][k], e.vectors[1][k], e.vectors[2][k], e.vectors[3][k]};
  if (mean.w < S(0)) mean = -mean;
  RotationMean<S> out;
  out.q = normalize(mean);  // the Jacobi vectors are unit to a few ε: restore it exactly
  // 16ε‖M‖_F: the Jacobi backward error (a few ε‖M‖_F per sweep, ≤ ~8 sweeps here) with room;
  // a smaller gap cannot be told from a double eigenvalue.
  out.unique = e.converged && gap > S(S(16) * std::numeric_limits<S>::epsilon() * S(sqrt(frob)));
  out.iterations = e.sweeps;
  return out;
}

// The geodesic (Karcher) mean: the fixed-point iteration m ← m·exp(δ), δ = Σ wᵢ log(m⁻¹qᵢ)
// / Σ wᵢ (rotation vectors on the shorter arc), from the chordal mean. Stops when |δ| ≤ ε
// (a step below the spacing of the result's components), or once |δ| is below 256ε and no
// longer halves (the rounding of the sum of logs, a few ε·max|log|, is reached: further
// steps only move m within it), or after max_iterations (then unique is false).
// Same errors as chordal_mean.
template <Scalar S>
RotationMean<S> geodesic_mean(std::span<const Quaternion<S>> q, std::span<const S> w = {}, int max_iterations = 100) {
  using std::sqrt;
  RotationMean<S> out = chordal_mean(q, w);
  std::vector<Quaternion<S>> unit(q.size());
  S total = S(0);
  for (std::size_t i = 0; i < q.size(); ++i) {
    unit[i] = normalize(q[i]);
    total = S(total + detail::weight_at(w, i));
  }
  const S eps = std::numeric_limits<S>::epsilon();
  Quaternion<S> m = out.q;
  S previous = S(-1);
  bool settled = false;
  int it = 0;
  for (; it < max_iterations; ++it) {
    const Quaternion<S> m_inv = conjugate(m);
    Vec3<S> sum{S(0), S(0), S(0)};
    for (std::size_t i = 0; i < unit.size(); ++i) {
      const Vec3<S> l = detail::shortest_log2(Quaternion<S>(m_inv * unit[i]));
      sum = sum + S(detail::weight_at(w, i)) * l;
    }
    const Vec3<S> delta = sum / total;
    const S step = norm(delta);
    if (step <= eps || (step <= S(S(256) * eps) && previous >= S(0) && S(S(2) * step) > previous)) {
      settled = true;
      if (step > eps) m = normalize(Quaternion<S>(m * detail::exp_rotvec(delta)));  // the last useful step
      ++it;
      break;
    }
    m = normalize(Quaternion<S>(m * detail::exp_rotvec(delta)));
    previous = step;
  }
  if (m.w < S(0)) m = -m;
  out.q = m;
  out.iterations = it;
  out.unique = out.unique && settled;
  return out;
}

}  // namespace rot

// Renormalization policies applied to the chain under test after the n-th composition.
//  none            nothing: the chain drifts off the rotation group as rounding accumulates.
//  exact:K         every K-th step the exact projection onto the group: q/|q| for a
//                  quaternion (rot::normalize), the nearest rotation (orthogonal polar factor,
//                  rot::nearest_rotation, Higham 1986) for a matrix.
//  gram-schmidt:K  matrices only: Gram–Schmidt on the columns every K-th step
//                  (rot::gram_schmidt; not the nearest rotation, it favours column 0).
//  rescale         every step the first-order correction without a square root: for a
//                  quaternion Sophus' Padé form q·2/(1+|q|²) (rot::rescale_first_order); for a
//                  matrix one step of the Björck–Bowie iteration X ← X (I + ½(I − XᵀX))
//                  (Å. Björck & C. Bowie, "An iterative algorithm for computing the best
//                  estimate of an orthogonal matrix", SIAM J. Numer. Anal. 8(2), 1971), the
//                  same first-order Newton step toward the polar factor.
//  div-sqrt:K      quaternions only: q_i/√|q|² every K-th step, rot::normalize's formula of
//                  5c857c4 (Eigen's normalized()), biased near unit norm (README,
//                  "Renormalized quaternions").
//  max-scaled:K    quaternions only: s = q/max|q_i|, then s_i/√|s|², rot::normalize's formula
//                  before 5c857c4.
#pragma once

#include <cstdint>

#include "drift/drift.hpp"
#include "rot/matrix.hpp"
#include "rot/orthonormalize.hpp"
#include "rot/quaternion.hpp"

namespace rot::studies::drift {

template <class S>
Mat3<S> bjorck_bowie_step(const Mat3<S>& x) {
  const Mat3<S> defect = Mat3<S>::identity() - transpose(x) * x;  // I − XᵀX
  return x + x * Mat3<S>(S(1) / S(2) * defect);
}

template <class S>
Quaternion<S> normalize_div_sqrt(const Quaternion<S>& q) {
  using std::sqrt;
  const S n = S(sqrt(squared_norm(q)));
  return {S(q.w / n), S(q.x / n), S(q.y / n), S(q.z / n)};
}

template <class S>
Quaternion<S> normalize_max_scaled(const Quaternion<S>& q) {
  using std::sqrt;
  const S m = detail::max_abs(q);
  const Quaternion<S> s{S(q.w / m), S(q.x / m), S(q.y / m), S(q.z / m)};
  const S n = S(sqrt(squared_norm(s)));
  return {S(s.w / n), S(s.x / n), S(s.y / n), S(s.z / n)};
}

template <class S>
void apply_policy(const Policy& p, std::int64_t n, Quaternion<S>& q) {
  switch (p.kind) {
    case Policy::Kind::none: return;
    case Policy::Kind::exact:
      if (n % p.every == 0) q = normalize(q);
      return;
    case Policy::Kind::rescale: q = rescale_first_order(q); return;
    case Policy::Kind::div_sqrt:
      if (n % p.every == 0) q = normalize_div_sqrt(q);
      return;
    case Policy::Kind::max_scaled:
      if (n % p.every == 0) q = normalize_max_scaled(q);
      return;
    case Policy::Kind::gram_schmidt: return;  // refused by validate() for quaternions
  }
}

template <class S>
void apply_policy(const Policy& p, std::int64_t n, Mat3<S>& m) {
  switch (p.kind) {
    case Policy::Kind::none: return;
    case Policy::Kind::exact:
      if (n % p.every == 0) m = nearest_rotation(m);
      return;
    case Policy::Kind::gram_schmidt:
      if (n % p.every == 0) m = gram_schmidt(m);
      return;
    case Policy::Kind::rescale: m = bjorck_bowie_step(m); return;
    case Policy::Kind::div_sqrt:
    case Policy::Kind::max_scaled: return;  // refused by validate() for matrices
  }
}

}  // namespace rot::studies::drift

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
void apply_policy(const Policy& p, std::int64_t n, Quaternion<S>& q) {
  switch (p.kind) {
    case Policy::Kind::none: return;
    case Policy::Kind::exact:
      if (n % p.every == 0) q = normalize(q);
      return;
    case Policy::Kind::rescale: q = rescale_first_order(q); return;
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
  }
}

}  // namespace rot::studies::drift

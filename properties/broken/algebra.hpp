// Broken quaternion algebra and 2D rotations, each a realistic bug that a law of
// laws/algebra.hpp or laws/complex.hpp must catch (law_power_test.cpp).
#pragma once

#include <rot/complex2d.hpp>
#include <rot/quaternion.hpp>

#include <cmath>
#include <complex>

#include "../support/impl.hpp"

namespace rot_props::broken {

using rot::Quaternion;
using rot::Vec3;

// The Hamilton product with the cross term's sign lost: aa' − V·V' + aV' + a'V − V×V' (the
// product in the other order, qp; the JPL/Shuster convention mixed into a Hamilton library).
struct ProductCrossTermSignLost : RotImpl {
  template <class S>
  static Quaternion<S> mul(const Quaternion<S>& p, const Quaternion<S>& q) {
    return q * p;
  }
};

// The product without the cross term V×V' (commutative, and not associative).
struct ProductWithoutCrossTerm : RotImpl {
  template <class S>
  static Quaternion<S> mul(const Quaternion<S>& p, const Quaternion<S>& q) {
    return {S(p.w * q.w - (p.x * q.x + p.y * q.y + p.z * q.z)), S(p.w * q.x + q.w * p.x), S(p.w * q.y + q.w * p.y), S(p.w * q.z + q.w * p.z)};
  }
};

// A product that renormalizes its result (what SciPy's fix for #12314 does to rotations,
// applied to quaternions in general): not bilinear, so it does not distribute.
struct ProductNormalized : RotImpl {
  template <class S>
  static Quaternion<S> mul(const Quaternion<S>& p, const Quaternion<S>& q) {
    const Quaternion<S> r = p * q;
    if (r == Quaternion<S>{S(0), S(0), S(0), S(0)}) return r;
    return rot::normalize(r);
  }
};

// compose(a, b) in the wrong order: b·a.
struct ComposeWrongOrder : RotImpl {
  template <class S>
  static Quaternion<S> compose(const Quaternion<S>& a, const Quaternion<S>& b) {
    return b * a;
  }
  using RotImpl::compose;
};

// norm without the square root (|q|² returned as |q|).
struct NormIsSquaredNorm : RotImpl {
  template <class S>
  static S norm(const Quaternion<S>& q) {
    return rot::squared_norm(q);
  }
  using RotImpl::norm;
};

// The textbook norm √(w² + x² + y² + z²): overflows to ∞ above √max and underflows to 0
// below √min.
struct NormNaive : RotImpl {
  template <class S>
  static S norm(const Quaternion<S>& q) {
    using std::sqrt;
    return S(sqrt(S(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z)));
  }
  using RotImpl::norm;
};

// The conjugate that negates the real part (SciPy PR #17334's discussion of inv()): −a + V.
struct ConjugateNegatesTheRealPart : RotImpl {
  template <class S>
  static Quaternion<S> conjugate(const Quaternion<S>& q) {
    return {S(-q.w), q.x, q.y, q.z};
  }
};

// The conjugate used as the inverse: right for unit quaternions only.
struct InverseIsConjugate : RotImpl {
  template <class S>
  static Quaternion<S> inverse(const Quaternion<S>& q) {
    return rot::conjugate(q);
  }
  using RotImpl::inverse;
};

// The textbook normalization q/√(|q|²): overflows for large q, and does not reject zero.
struct NormalizeNaive : RotImpl {
  template <class S>
  static Quaternion<S> normalize(const Quaternion<S>& q) {
    using std::sqrt;
    const S n = S(sqrt(rot::squared_norm(q)));
    return {S(q.w / n), S(q.x / n), S(q.y / n), S(q.z / n)};
  }
};

// The plain cross product a × b in place of the compensated one: cancels for nearly
// parallel vectors.
struct AccurateCrossIsPlain : RotImpl {
  template <class S>
  static Vec3<S> accurate_cross(const Vec3<S>& a, const Vec3<S>& b) {
    return rot::cross(a, b);
  }
};

// The Taylor form (3 − |q|²)/2 in place of the Padé form 2/(1 + |q|²): first order too, but
// three times the second-order norm defect.
struct RescaleTaylorForm : RotImpl {
  template <class S>
  static Quaternion<S> rescale_first_order(const Quaternion<S>& q) {
    return q * S(S(S(3) - rot::squared_norm(q)) / S(2));
  }
};

// Dividing by |q|² instead of |q| (q/|q|² is the inverse's scaling): only first-order wrong.
struct RescaleBySquaredNorm : RotImpl {
  template <class S>
  static Quaternion<S> rescale_first_order(const Quaternion<S>& q) {
    return q * S(S(1) / rot::squared_norm(q));
  }
};

// ---- 2D rotations -------------------------------------------------------------------------------
// A lost sign in the complex product: (xu + yv) + i(xv + yu).
struct Rotate2dLostSign : RotImpl {
  template <class S>
  static std::complex<S> rotate2d(const std::complex<S>& a, const std::complex<S>& z) {
    return {S(a.real() * z.real() + a.imag() * z.imag()), S(a.real() * z.imag() + a.imag() * z.real())};
  }
};

// e^{−iθ}: the rotation the wrong way round (clockwise).
struct Rotation2dClockwise : RotImpl {
  template <class S>
  static std::complex<S> rotation2d(const S& theta) {
    return std::conj(rot::rotation2d(theta));
  }
};

// atan2 with its arguments swapped: atan2(x, y), the angle from the y axis.
struct Angle2dSwappedArguments : RotImpl {
  template <class S>
  static S angle2d(const std::complex<S>& z) {
    using std::atan2;
    return S(atan2(z.real(), z.imag()));
  }
};

// atan(y/x): loses the quadrant (x < 0).
struct Angle2dWithoutQuadrant : RotImpl {
  template <class S>
  static S angle2d(const std::complex<S>& z) {
    using std::atan;
    return S(atan(S(z.imag() / z.real())));
  }
};

}  // namespace rot_props::broken

// 2D rotations by unit complex numbers (C6–C9), the lecture's warm-up.
#pragma once

#include <rot/complex2d.hpp>

#include <complex>

#include "../support/generators.hpp"
#include "../support/impl.hpp"
#include "../support/require.hpp"
#include "../support/tolerances.hpp"

namespace rot_props::complex2d {

template <class S>
std::complex<S> gen_small_complex() {
  const Ints4 i = *gen_ints4(-64, 64);
  return {S(i.a), S(i.b)};
}

// C6, C7: zw = (xu − yv) + i(xv + yu), exactly on integers; i² = −1; the conjugate x − iy;
// complex products commute (C9: the order of 2D rotations does not matter).
template <class S, class Impl = RotImpl>
void productMatchesTheFormula() {
  const std::complex<S> z = gen_small_complex<S>(), w = gen_small_complex<S>();
  RC_TAG("small integers");
  const std::complex<S> zw = Impl::rotate2d(z, w);
  require(zw == std::complex<S>(S(z.real() * w.real() - z.imag() * w.imag()), S(z.real() * w.imag() + z.imag() * w.real())), "zw differs from C7");
  require(Impl::rotate2d(z, w) == Impl::rotate2d(w, z), "complex product does not commute");
  require(Impl::compose2d(z, w) == zw, "compose2d(a, b) != a b");
  const std::complex<S> i{S(0), S(1)};
  require(Impl::rotate2d(i, i) == std::complex<S>(S(-1), S(0)), "i^2 != -1");
}

// C9: multiplying z by e^{iθ} rotates P(z) by θ about the origin and keeps |z|.
template <class S, class Impl = RotImpl>
void multiplicationByUnitComplexRotates() {
  const auto theta = *gen_angle<S>();
  RC_TAG(theta.regime);
  const std::complex<S> z = gen_small_complex<S>();
  const std::complex<S> r = Impl::rotation2d(theta.angle);
  const ref::O t = rot_props::promote(theta.angle), c = cos(t), s = sin(t);
  require_within<S>(ref::in_u<S>(abs(rot_props::promote(r.real()) - c)), tol::trig<S>(static_cast<double>(theta.angle)), "cos of rotation2d");
  require_within<S>(ref::in_u<S>(abs(rot_props::promote(r.imag()) - s)), tol::trig<S>(static_cast<double>(theta.angle)), "sin of rotation2d");
  const ref::O x = rot_props::promote(z.real()), y = rot_props::promote(z.imag());
  const ref::O nz = sqrt(x * x + y * y);
  const std::complex<S> rz = Impl::rotate2d(r, z);
  if (nz == 0) {  // zero stays zero, exactly
    require(rz == std::complex<S>(S(0), S(0)), "e^{i theta} 0 != 0");
    return;
  }
  const ref::O ex = c * x - s * y, ey = s * x + c * y;
  const ref::O err = std::max(abs(rot_props::promote(rz.real()) - ex), abs(rot_props::promote(rz.imag()) - ey));
  // rotate2d's own error plus the entries' trig budget beyond 1ε through |x| + |y| ≤ √2|z|.
  require_within<S>(ref::in_u<S>(err / nz), tol::rotate2d + 1.42 * (tol::trig<S>(static_cast<double>(theta.angle)) - 1), "e^{i theta} z");
}

// C9: e^{ia} e^{ib} = e^{i(a+b)}, and the angle of e^{iθ} is θ (mod 2π).
template <class S, class Impl = RotImpl>
void rotationAnglesAdd() {
  const auto a = *gen_angle<S>(), b = *gen_angle<S>();
  RC_TAG(a.regime);
  const std::complex<S> ab = Impl::compose2d(Impl::rotation2d(a.angle), Impl::rotation2d(b.angle));
  const ref::O t = rot_props::promote(a.angle) + rot_props::promote(b.angle);
  const ref::O err = std::max(abs(rot_props::promote(ab.real()) - cos(t)), abs(rot_props::promote(ab.imag()) - sin(t)));
  require_within<S>(ref::in_u<S>(err), tol::compose2d + 1.42 * (tol::trig<S>(static_cast<double>(a.angle)) + tol::trig<S>(static_cast<double>(b.angle)) - 2), "e^{ia} e^{ib}");
  // The angle back, compared modulo 2π, relative to |θ| (tiny angles keep their digits).
  const ref::O th = rot_props::promote(a.angle);
  const ref::O back = rot_props::promote(S(Impl::angle2d(Impl::rotation2d(a.angle))));
  const ref::O two_pi = 2 * ref::pi();
  ref::O d = back - th;
  d = d - two_pi * round(d / two_pi);
  const ref::O scale = abs(th) < 1 ? abs(th) : ref::O(1) * abs(th);
  if (th == 0) {
    require(back == 0, "angle2d(rotation2d(0)) != 0");
  } else {
    require_within<S>(ref::in_u<S>(abs(d) / scale), tol::angle2d_for<S>(), "angle2d(rotation2d(theta))");
  }
}

// C8: z = |z| e^{i arg z}.
template <class S, class Impl = RotImpl>
void polarFormReconstructsZ() {
  const std::complex<S> z = gen_small_complex<S>();
  RC_TAG("small integers");
  const ref::O x = rot_props::promote(z.real()), y = rot_props::promote(z.imag());
  const ref::O nz = sqrt(x * x + y * y);
  if (nz == 0) return;
  using std::abs;
  const S r = S(abs(z));
  const std::complex<S> e = Impl::rotation2d(Impl::angle2d(z));
  const std::complex<S> back{S(r * e.real()), S(r * e.imag())};
  const ref::O err = std::max(abs(rot_props::promote(back.real()) - x), abs(rot_props::promote(back.imag()) - y));
  require_within<S>(ref::in_u<S>(err / nz), tol::polar_form, "|z| e^{i arg z}");
}

}  // namespace rot_props::complex2d

// Smooth rotation curves through many keys: Shoemake's squad (C¹ for uniformly spaced keys)
// and a C² cubic rotation spline through keys at arbitrary times with its angular velocity
// and acceleration. See conventions.hpp for the library's conventions; slerp.hpp for SLERP.
//
// Both curves first make consecutive keys sign-continuous (qᵢ·qᵢ₊₁ ≥ 0, replacing qᵢ₊₁ by
// −qᵢ₊₁ where needed: the same rotations), so that each segment takes the shorter arc.
//
// Angular velocity and acceleration are in the body frame: for q(t), q̇ = ½ q (0, ω), i.e.
// ω = 2 vec(q* q̇), and α = ω̇.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "error.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "quaternion_exp.hpp"
#include "scalar.hpp"
#include "slerp.hpp"
#include "vec3.hpp"

namespace rot {

namespace detail {
template <Scalar S>
std::vector<Quaternion<S>> sign_continuous_keys(std::span<const Quaternion<S>> keys, const char* where) {
  std::vector<Quaternion<S>> k;
  k.reserve(keys.size());
  for (const Quaternion<S>& q : keys) {
    require_finite_nonzero(q, where);
    Quaternion<S> u = normalize(q);
    if (!k.empty() && dot(k.back(), u) < S(0)) u = -u;
    k.push_back(u);
  }
  return k;
}

// log(q) of a unit q as the pure quaternion (0, φ N), φ ∈ [0, π]: half the rotation vector.
template <Scalar S>
Quaternion<S> log_unit(const Quaternion<S>& q) {
  const Quaternion<S> l = log(q);
  return {S(0), l.x, l.y, l.z};
}
}  // namespace detail

// ---- squad ------------------------------------------------------------------------------------
// Shoemake's spherical cubic (Shoemake, "Animating rotation with quaternion curves",
// SIGGRAPH 1985; the control points of Shoemake, "Quaternion calculus and fast animation",
// SIGGRAPH course notes 1987):
//   squad(q₀, q₁, s₀, s₁, t) = slerp(slerp(q₀, q₁, t), slerp(s₀, s₁, t), 2t(1 − t)),
//   sᵢ = qᵢ exp(−(log(qᵢ⁻¹qᵢ₊₁) + log(qᵢ⁻¹qᵢ₋₁))/4),
// with s₀ = q₀ and s_{n−1} = q_{n−1} at the ends. With these control points the curve
// through uniformly spaced keys is C¹ (Dam, Koch & Lillholm, "Quaternions, interpolation and
// animation", DIKU-TR-98/5, 1998, §6.2): the velocity at key i is qᵢ(Lᵢ₊ − Lᵢ₋)/2, Lᵢ± =
// log(qᵢ⁻¹qᵢ±₁), from either side. For two keys, or keys on one geodesic at equal steps
// (Lᵢ₋ = −Lᵢ₊, so sᵢ = qᵢ), squad is SLERP. Exact at the keys: squad(…, 0) = q₀ and
// squad(…, 1) = ±q₁ (slerp's exact endpoints, and 2t(1 − t) = 0 there).
template <Scalar S>
Quaternion<S> squad(const Quaternion<S>& q0, const Quaternion<S>& q1, const Quaternion<S>& s0, const Quaternion<S>& s1, const S& t) {
  const S h = S(S(S(2) * t) * S(S(1) - t));
  return slerp(slerp(q0, q1, t), slerp(s0, s1, t), h);
}

template <Scalar S>
struct Squad {
  std::vector<Quaternion<S>> keys;      // unit, sign-continuous
  std::vector<Quaternion<S>> controls;  // sᵢ, one per key
};

// The control points of squad for the keys (≥ 1; normalized and made sign-continuous).
// Throws invalid_rotation for no keys or a zero or non-finite key.
template <Scalar S>
Squad<S> make_squad(std::span<const Quaternion<S>> keys) {
  if (keys.empty()) throw invalid_rotation("make_squad: no keys");
  Squad<S> sq;
  sq.keys = detail::sign_continuous_keys(keys, "make_squad");
  const std::size_t n = sq.keys.size();
  sq.controls.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || i + 1 == n) {  // the ends: no neighbour on one side, sᵢ = qᵢ (zero end tangent term)
      sq.controls[i] = sq.keys[i];
      continue;
    }
    const Quaternion<S> inv = conjugate(sq.keys[i]);
    const Quaternion<S> lp = detail::log_unit(Quaternion<S>(inv * sq.keys[i + 1]));
    const Quaternion<S> lm = detail::log_unit(Quaternion<S>(inv * sq.keys[i - 1]));
    const Quaternion<S> e = exp(Quaternion<S>(S(S(-1) / S(4)) * Quaternion<S>(lp + lm)));
    sq.controls[i] = normalize(Quaternion<S>(sq.keys[i] * e));
  }
  return sq;
}

// The squad curve at u ∈ [0, n − 1]: segment i = ⌊u⌋ at t = u − i (the keys at the integers).
// Exact at the keys (returns the sign-continuous key). Throws std::invalid_argument for u
// outside [0, n − 1] or not finite.
template <Scalar S>
Quaternion<S> evaluate(const Squad<S>& sq, const S& u) {
  using std::floor;
  const std::size_t n = sq.keys.size();
  if (!is_finite(u) || u < S(0) || u > S(static_cast<long>(n - 1)))
    throw std::invalid_argument("squad: parameter outside [0, n - 1]");
  const S f = S(floor(u));
  std::size_t i = static_cast<std::size_t>(static_cast<long>(f));
  if (i + 1 >= n) return sq.keys[n - 1];
  const S t = S(u - f);
  if (t == S(0)) return sq.keys[i];
  return squad(sq.keys[i], sq.keys[i + 1], sq.controls[i], sq.controls[i + 1], t);
}

// ---- the C² cubic rotation spline -------------------------------------------------------------
// Keys qᵢ at increasing times tᵢ (i = 0 … n−1). On segment i, with τ = t − tᵢ ∈ [0, hᵢ],
//   q(t) = qᵢ exp(p(τ)/2),  p(τ) = ((aᵢτ + bᵢ)τ + cᵢ)τ,  p(hᵢ) = θᵢ = rotation vector of qᵢ*qᵢ₊₁,
// the cumulative form in the body frame (Kim, Kim & Shin, "A general construction scheme for
// unit quaternion curves with simple high order derivatives", SIGGRAPH 1995; the angular-rate
// formulation of SciPy's RotationSpline, scipy/spatial/transform/_rotation_spline.py).
// The body angular velocity is ω = J(p) ṗ and the acceleration α = J(p) p̈ + N(p, ṗ), with J
// the right Jacobian of exp and N its derivative along the curve:
//   J(p) = I − k₁[p]× + k₂[p]×²,       k₁ = (1 − cos θ)/θ², k₂ = (θ − sin θ)/θ³,
//   J(p)⁻¹ = I + ½[p]× + k[p]×²,       k = (k₂/2 − k₃)/k₁, k₃ = (½ − k₁)/θ²,
//   N(p, ṗ) = (p·ṗ)(n₁ p×ṗ + n₂ p×(p×ṗ)) + k₂ ṗ×(p×ṗ),  n₁ = −k₁′/θ, n₂ = k₂′/θ,
// θ = |p| (derived by differentiating J(p)ṗ; the same coefficients as SciPy's). At a key
// ω = cᵢ (J(0) = I). Each segment is the cubic Hermite with p(0) = 0, ṗ(0) = ωᵢ, p(hᵢ) = θᵢ,
// ṗ(hᵢ) = vᵢ = J(θᵢ)⁻¹ωᵢ₊₁ (so that ω is continuous):
//   aᵢ = (−2θᵢ + hᵢ(ωᵢ + vᵢ))/hᵢ³,  bᵢ = (3θᵢ − hᵢ(2ωᵢ + vᵢ))/hᵢ²,  cᵢ = ωᵢ.
// C² at the interior keys: α from segment i−1 at its end, J(θᵢ₋₁)p̈ᵢ₋₁(hᵢ₋₁) + N(θᵢ₋₁, vᵢ₋₁),
// equals 2bᵢ from segment i at its start (N(0, ·) = 0); with J(θ)θ = θ this is, for
// i = 1 … n−2, the block-tridiagonal system
//   (2/hᵢ₋₁) J(θᵢ₋₁) ωᵢ₋₁ + 4(1/hᵢ₋₁ + 1/hᵢ) ωᵢ + (2/hᵢ) J(θᵢ)⁻¹ ωᵢ₊₁
//       = 6θᵢ₋₁/hᵢ₋₁² + 6θᵢ/hᵢ² − N(θᵢ₋₁, J(θᵢ₋₁)⁻¹ωᵢ),
// with the end rates fixed as SciPy's: ω₀ = θ₀/h₀, ω_{n−1} = θ_{n−2}/h_{n−2}. N makes it
// nonlinear: it is solved by the fixed-point iteration that evaluates N at the previous
// rates (SciPy's), each step a block Thomas solve (the system is block diagonally dominant
// for segment angles below ~2 rad: ‖J‖ ≤ 1, ‖J⁻¹‖ ≤ (θ/2)/sin(θ/2)). It stops when no rate
// changes by more than 4ε of the largest rate, or by less than 256ε without halving (the
// rounding floor), or after max_iterations (then converged = false).
// Two keys: ω₀ = ω₁ = θ₀/h₀, a = b = 0 to rounding: SLERP at constant speed. Keys on one
// geodesic at angular steps proportional to their time steps: N = 0 and every ωᵢ = θ/h, so
// the spline is that SLERP too.
template <Scalar S>
struct RotationSpline {
  std::vector<S> times;
  std::vector<Quaternion<S>> keys;     // unit, sign-continuous
  std::vector<Vec3<S>> a, b, c;        // per segment (n − 1 of each)
  std::vector<Vec3<S>> rates;          // ωᵢ at the keys (body frame)
  int iterations = 0;
  bool converged = true;
};

template <Scalar S>
struct SplineSample {
  Quaternion<S> q;
  Vec3<S> angular_velocity;      // body frame, rad per unit of time
  Vec3<S> angular_acceleration;  // body frame
};

namespace detail {
// Σₙ (−1)ⁿ x^{2n} · f(n)/(2n + m)! for x² = x2 ≤ 4, with f(n) = 1 (deriv = false) or
// f(n) = 2n·(−1) shifted (deriv = true: Σ_{n≥1} (−1)ⁿ 2n x^{2n−2}/(2n + m)!, the derivative
// divided by x). Terms until one is below ε/4 of the sum; for x² ≤ 4 the terms fall by
// x²/((2n+m+1)(2n+m+2)) ≤ 1/3 from the first, so there is no cancellation worth a digit.
template <Scalar S>
S factorial_series(const S& x2, int m, bool deriv) {
  using std::abs;
  S fact = S(1);
  for (int j = 2; j <= m; ++j) fact = S(fact * S(j));
  S term_power = S(1);  // x^{2n} (or x^{2n−2})
  S sum = S(0);
  const S eps = std::numeric_limits<S>::epsilon();
  for (int n = deriv ? 1 : 0; n < 400; ++n) {
    if (n > 0) {
      fact = S(fact * S(2 * n + m - 1) * S(2 * n + m));
      if (!deriv || n > 1) term_power = S(term_power * x2);
    }
    S term = S(term_power / fact);
    if (deriv) term = S(term * S(2 * n));
    if (n % 2 == 1) term = -term;
    sum = S(sum + term);
    if (abs(term) <= S(eps / S(4)) * abs(sum)) break;
  }
  return sum;
}

// The coefficients of J, J⁻¹ and N at θ = |p| (see above). Series for θ ≤ 2 (where the
// closed forms cancel: θ − sin θ, ½ − k₁, 2(1 − cos θ) − θ sin θ), the closed forms above
// (their cancellation there costs at most a factor 2.8, at θ = 2 in n₁).
template <Scalar S>
struct JacobianCoefficients {
  S k1, k2, kinv, n1, n2;
};
template <Scalar S>
JacobianCoefficients<S> jacobian_coefficients(const S& theta) {
  using std::cos;
  using std::sin;
  JacobianCoefficients<S> c;
  const S half_sinc = sinc(S(theta / S(2)));
  c.k1 = S(half_sinc * half_sinc / S(2));  // (1 − cos θ)/θ² = ½ (sin(θ/2)/(θ/2))², no cancellation
  S k3;
  if (theta <= S(2)) {
    const S t2 = S(theta * theta);
    c.k2 = factorial_series(t2, 3, false);
    k3 = factorial_series(t2, 4, false);
    c.n1 = S(-factorial_series(t2, 2, true));
    c.n2 = factorial_series(t2, 3, true);
  } else {
    const S s = sin(theta), co = cos(theta);
    const S t2 = S(theta * theta), t3 = S(t2 * theta);
    c.k2 = S(S(theta - s) / t3);
    k3 = S(S(S(1) / S(2) - c.k1) / t2);
    const S one_minus_cos = S(S(2) * S(sin(S(theta / S(2)))) * S(sin(S(theta / S(2)))));
    c.n1 = S(S(S(S(2) * one_minus_cos) - S(theta * s)) / S(t2 * t2));
    c.n2 = S(S(S(S(-2) * theta) + S(S(3) * s)) - S(theta * co)) / S(t3 * t2);
  }
  c.kinv = S(S(S(c.k2 / S(2)) - k3) / c.k1);
  return c;
}

// J(p) v and J(p)⁻¹ v.
template <Scalar S>
Vec3<S> jacobian_times(const Vec3<S>& p, const Vec3<S>& v, bool inverse_jacobian) {
  const JacobianCoefficients<S> k = jacobian_coefficients(norm(p));
  const Vec3<S> pv = cross(p, v), ppv = cross(p, pv);
  if (inverse_jacobian) return v + S(S(1) / S(2)) * pv + k.kinv * ppv;
  return v - k.k1 * pv + k.k2 * ppv;
}

// N(p, ṗ) = (p·ṗ)(n₁ p×ṗ + n₂ p×(p×ṗ)) + k₂ ṗ×(p×ṗ).
template <Scalar S>
Vec3<S> jacobian_derivative_term(const Vec3<S>& p, const Vec3<S>& pd) {
  const JacobianCoefficients<S> k = jacobian_coefficients(norm(p));
  const Vec3<S> cp = cross(p, pd), ccp = cross(p, cp), dccp = cross(pd, cp);
  const S d = dot(p, pd);
  return d * (k.n1 * cp + k.n2 * ccp) + k.k2 * dccp;
}

// The 3×3 matrix of v ↦ J(θ)v or J(θ)⁻¹v (columns: images of the unit vectors).
template <Scalar S>
Mat3<S> jacobian_matrix(const Vec3<S>& theta, bool inverse_jacobian) {
  Mat3<S> m;
  for (int j = 0; j < 3; ++j) {
    Vec3<S> e{S(0), S(0), S(0)};
    (j == 0 ? e.x : j == 1 ? e.y : e.z) = S(1);
    const Vec3<S> col = jacobian_times(theta, e, inverse_jacobian);
    m.m[0][j] = col.x;
    m.m[1][j] = col.y;
    m.m[2][j] = col.z;
  }
  return m;
}

template <Scalar S>
Vec3<S> mat_vec(const Mat3<S>& m, const Vec3<S>& v) {
  return {S(m.m[0][0] * v.x + m.m[0][1] * v.y + m.m[0][2] * v.z), S(m.m[1][0] * v.x + m.m[1][1] * v.y + m.m[1][2] * v.z),
          S(m.m[2][0] * v.x + m.m[2][1] * v.y + m.m[2][2] * v.z)};
}
template <Scalar S>
Mat3<S> mat_mul(const Mat3<S>& a, const Mat3<S>& b) {
  Mat3<S> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = S(S(a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j]) + a.m[i][2] * b.m[2][j]);
  return r;
}

// X = A⁻¹B for a 3×3 A and 3×k right-hand sides, by Gaussian elimination with partial
// pivoting (A here is block diagonally dominant: no pivot is small).
template <Scalar S>
void solve3(Mat3<S> a, S rhs[3][4], int k) {
  using std::abs;
  for (int col = 0; col < 3; ++col) {
    int piv = col;
    for (int r = col + 1; r < 3; ++r)
      if (abs(a.m[r][col]) > abs(a.m[piv][col])) piv = r;
    if (piv != col) {
      for (int j = 0; j < 3; ++j) std::swap(a.m[piv][j], a.m[col][j]);
      for (int j = 0; j < k; ++j) std::swap(rhs[piv][j], rhs[col][j]);
    }
    for (int r = col + 1; r < 3; ++r) {
      const S f = S(a.m[r][col] / a.m[col][col]);
      for (int j = col; j < 3; ++j) a.m[r][j] = S(a.m[r][j] - f * a.m[col][j]);
      for (int j = 0; j < k; ++j) rhs[r][j] = S(rhs[r][j] - f * rhs[col][j]);
    }
  }
  for (int col = 2; col >= 0; --col) {
    for (int j = 0; j < k; ++j) {
      S s = rhs[col][j];
      for (int c = col + 1; c < 3; ++c) s = S(s - a.m[col][c] * rhs[c][j]);
      rhs[col][j] = S(s / a.m[col][col]);
    }
  }
}

}  // namespace detail

// The C² spline through the keys at the times (both of size n ≥ 2, times finite and
// strictly increasing; keys normalized and made sign-continuous). Throws invalid_rotation
// for a zero or non-finite key, std::invalid_argument for fewer than two keys, sizes that
// differ, or times that are not finite and strictly increasing.
template <Scalar S>
RotationSpline<S> make_rotation_spline(std::span<const S> times, std::span<const Quaternion<S>> keys, int max_iterations = 100) {
  using std::sqrt;
  if (keys.size() < 2) throw std::invalid_argument("make_rotation_spline: at least two keys are needed");
  if (times.size() != keys.size())
    throw std::invalid_argument("make_rotation_spline: " + std::to_string(times.size()) + " times for " + std::to_string(keys.size()) + " keys");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!is_finite(times[i])) throw std::invalid_argument("make_rotation_spline: a time is not finite");
    if (i > 0 && !(times[i] > times[i - 1])) throw std::invalid_argument("make_rotation_spline: times must increase strictly");
  }
  RotationSpline<S> sp;
  sp.times.assign(times.begin(), times.end());
  sp.keys = detail::sign_continuous_keys(keys, "make_rotation_spline");
  const std::size_t n = sp.keys.size(), m = n - 1;
  std::vector<S> h(m);
  std::vector<Vec3<S>> theta(m);
  for (std::size_t i = 0; i < m; ++i) {
    h[i] = S(sp.times[i + 1] - sp.times[i]);
    const Quaternion<S> l = detail::log_unit(Quaternion<S>(conjugate(sp.keys[i]) * sp.keys[i + 1]));
    theta[i] = Vec3<S>{S(S(2) * l.x), S(S(2) * l.y), S(S(2) * l.z)};
  }
  std::vector<Vec3<S>>& w = sp.rates;
  w.resize(n);
  for (std::size_t i = 0; i < m; ++i) w[i] = theta[i] / h[i];
  w[n - 1] = theta[m - 1] / h[m - 1];
  if (n > 2) {
    const std::size_t k = n - 2;  // unknowns ω₁ … ω_{n−2}
    std::vector<Mat3<S>> jac(m), jinv(m);
    for (std::size_t i = 0; i < m; ++i) {
      jac[i] = detail::jacobian_matrix(theta[i], false);
      jinv[i] = detail::jacobian_matrix(theta[i], true);
    }
    const S eps = std::numeric_limits<S>::epsilon();
    S previous = S(-1);
    sp.converged = false;
    std::vector<Mat3<S>> dprime(k);
    std::vector<Vec3<S>> rprime(k);
    for (int it = 0; it < max_iterations; ++it) {
      sp.iterations = it + 1;
      // Block Thomas: row r (key i = r + 1): sub = (2/h_{i−1}) J(θ_{i−1}), diag = 4(1/h_{i−1} + 1/h_i) I,
      // super = (2/h_i) J⁻¹(θ_i).
      for (std::size_t r = 0; r < k; ++r) {
        const std::size_t i = r + 1;
        const S d = S(S(4) * S(S(S(1) / h[i - 1]) + S(S(1) / h[i])));
        const Vec3<S> v_prev = detail::jacobian_times(theta[i - 1], w[i], true);
        Vec3<S> rhs = S(S(6) / S(h[i - 1] * h[i - 1])) * theta[i - 1] + S(S(6) / S(h[i] * h[i])) * theta[i] -
                      detail::jacobian_derivative_term(theta[i - 1], v_prev);
        if (r == 0) rhs = rhs - S(S(2) / h[0]) * detail::mat_vec(jac[0], w[0]);
        if (r + 1 == k) rhs = rhs - S(S(2) / h[i]) * detail::mat_vec(jinv[i], w[n - 1]);
        Mat3<S> diag;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) diag.m[a][b] = a == b ? d : S(0);
        if (r > 0) {
          // L = sub · D'⁻¹; D' = diag − L·super_{r−1}; r' = rhs − L r'_{r−1}, via X = D'⁻¹[super_{r−1} | r'_{r−1}].
          const Mat3<S> sub = S(S(2) / h[i - 1]) * jac[i - 1];
          const Mat3<S> sup_prev = S(S(2) / h[i - 1]) * jinv[i - 1];
          S x[3][4];
          for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b) x[a][b] = sup_prev.m[a][b];
          }
          x[0][3] = rprime[r - 1].x;
          x[1][3] = rprime[r - 1].y;
          x[2][3] = rprime[r - 1].z;
          detail::solve3(dprime[r - 1], x, 4);
          Mat3<S> xs;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) xs.m[a][b] = x[a][b];
          diag = diag - detail::mat_mul(sub, xs);
          rhs = rhs - detail::mat_vec(sub, Vec3<S>{x[0][3], x[1][3], x[2][3]});
        }
        dprime[r] = diag;
        rprime[r] = rhs;
      }
      std::vector<Vec3<S>> next(k);
      for (std::size_t rr = k; rr-- > 0;) {
        Vec3<S> rhs = rprime[rr];
        if (rr + 1 < k) rhs = rhs - S(S(2) / h[rr + 1]) * detail::mat_vec(jinv[rr + 1], next[rr + 1]);
        S x[3][4] = {{rhs.x}, {rhs.y}, {rhs.z}};
        detail::solve3(dprime[rr], x, 1);
        next[rr] = Vec3<S>{x[0][0], x[1][0], x[2][0]};
      }
      S change = S(0), size = S(0);
      for (std::size_t r = 0; r < k; ++r) {
        const S dc = detail::max_abs(Vec3<S>(next[r] - w[r + 1]));
        if (dc > change) change = dc;
        const S sz = detail::max_abs(next[r]);
        if (sz > size) size = sz;
        w[r + 1] = next[r];
      }
      // Converged: the change is at the rounding level of the rates (4ε of the largest), or
      // below 256ε of it and no longer halving: the rounding floor of the block solve (its
      // backward error, a few ε times the system's condition, ≤ ~3 for these diagonally
      // dominant blocks) is reached, and further steps only move the rates within it.
      const S scale = size > S(0) ? size : S(1);
      const S rel = S(change / scale);
      if (rel <= S(S(4) * eps) || (rel <= S(S(256) * eps) && previous >= S(0) && S(S(2) * rel) > previous)) {
        sp.converged = true;
        break;
      }
      previous = rel;
    }
  }
  sp.a.resize(m);
  sp.b.resize(m);
  sp.c.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3<S> v = detail::jacobian_times(theta[i], w[i + 1], true);
    const S hi = h[i];
    sp.a[i] = (S(-2) * theta[i] + hi * Vec3<S>(w[i] + v)) / S(S(hi * hi) * hi);
    sp.b[i] = (S(3) * theta[i] - hi * Vec3<S>(S(2) * w[i] + v)) / S(hi * hi);
    sp.c[i] = w[i];
  }
  return sp;
}

// The spline at time t ∈ [t₀, t_{n−1}]: the rotation, its body angular velocity and
// acceleration. At a key time the key itself (exactly) with the rate and the acceleration of
// the segment that starts there (the last key: the end of the last segment). Throws
// std::invalid_argument for t outside the times or not finite.
template <Scalar S>
SplineSample<S> evaluate(const RotationSpline<S>& sp, const S& t) {
  if (!is_finite(t) || t < sp.times.front() || t > sp.times.back())
    throw std::invalid_argument("rotation spline: time outside [t0, t_last]");
  const std::size_t m = sp.a.size();
  std::size_t i = static_cast<std::size_t>(std::upper_bound(sp.times.begin(), sp.times.end(), t) - sp.times.begin());
  i = i == 0 ? 0 : i - 1;
  if (i >= m) i = m - 1;  // t = t_last: the end of the last segment
  const S tau = S(t - sp.times[i]);
  const Vec3<S> p = tau * Vec3<S>(tau * Vec3<S>(tau * sp.a[i] + sp.b[i]) + sp.c[i]);
  const Vec3<S> pd = tau * Vec3<S>(S(S(3) * tau) * sp.a[i] + S(2) * sp.b[i]) + sp.c[i];
  const Vec3<S> pdd = S(S(6) * tau) * sp.a[i] + S(2) * sp.b[i];
  SplineSample<S> s;
  if (tau == S(0)) {
    s.q = sp.keys[i];
  } else if (t == sp.times.back()) {
    s.q = sp.keys.back();
  } else {
    s.q = normalize(Quaternion<S>(sp.keys[i] * exp(Quaternion<S>{S(0), S(p.x / S(2)), S(p.y / S(2)), S(p.z / S(2))})));
  }
  s.angular_velocity = detail::jacobian_times(p, pd, false);
  s.angular_acceleration = detail::jacobian_times(p, pdd, false) + detail::jacobian_derivative_term(p, pd);
  return s;
}

}  // namespace rot

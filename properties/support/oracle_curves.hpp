// The oracle for rotations from vectors, rotation means and rotation curves (laws/curves.hpp):
// reference formulas in MPFR (oracle.hpp) written independently of src/rot — the minimal
// rotation by the half-way vector, the chordal mean by power iteration (not Jacobi), the
// eigenvalues of a 3×3 symmetric matrix in closed form, squad from the oracle's slerp, and
// derivatives of any curve by one-sided finite differences.
#pragma once

#include <functional>

#include "oracle.hpp"

namespace rot_props::ref {

inline V vsub(const V& a, const V& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline O vmax(const V& a) {
  O m = abs(a.x);
  if (abs(a.y) > m) m = abs(a.y);
  if (abs(a.z) > m) m = abs(a.z);
  return m;
}
inline O qmax(const Q& a) {
  O m = abs(a.w);
  for (const O& c : {abs(a.x), abs(a.y), abs(a.z)}) if (c > m) m = c;
  return m;
}
inline Q qsub(const Q& a, const Q& b) { return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z}; }
// min over the sign of |a ∓ b|∞ (the rotation's equality).
inline O qdiff_up_to_sign(const Q& a, const Q& b) {
  const O d1 = qmax(qsub(a, b)), d2 = qmax(add(a, b));
  return d1 < d2 ? d1 : d2;
}

// The minimal rotation taking a/|a| to b/|b|: unit(|a||b| + a·b, a × b) (the half-way form,
// evaluated at 160 digits: its cancellation near antiparallel costs twice the digits of the
// angle to −a, ≤ 2·50 of them for the tested offsets, leaving ≥ 60).
inline Q rotation_between(const V& a, const V& b) {
  const V c = vcross(a, b);
  return unit(Q{vnorm(a) * vnorm(b) + vdot(a, b), c.x, c.y, c.z});
}

// The rotation vector (shorter arc) of a unit q, and exp of a rotation vector.
inline V rotvec(const Q& q0) {
  const Q q = q0.w < 0 ? scale(O(-1), q0) : q0;
  const Q l = log(unit(q));
  return {2 * l.x, 2 * l.y, 2 * l.z};
}
inline Q exp_rotvec(const V& v) { return exp(Q{O(0), v.x / 2, v.y / 2, v.z / 2}); }

// The largest eigenvalue of a symmetric 3×3 matrix (closed form: Smith, "Eigenvalues of a
// symmetric 3 × 3 matrix", CACM 1961).
inline O largest_eigenvalue3(const M& a) {
  const O p1 = a.m[0][1] * a.m[0][1] + a.m[0][2] * a.m[0][2] + a.m[1][2] * a.m[1][2];
  const O q = (a.m[0][0] + a.m[1][1] + a.m[2][2]) / 3;
  const O p2 = (a.m[0][0] - q) * (a.m[0][0] - q) + (a.m[1][1] - q) * (a.m[1][1] - q) + (a.m[2][2] - q) * (a.m[2][2] - q) + 2 * p1;
  if (p2 == 0) return q;
  const O p = sqrt(p2 / 6);
  M b;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b.m[i][j] = (a.m[i][j] - (i == j ? q : O(0))) / p;
  const O det = b.m[0][0] * (b.m[1][1] * b.m[2][2] - b.m[1][2] * b.m[2][1]) - b.m[0][1] * (b.m[1][0] * b.m[2][2] - b.m[1][2] * b.m[2][0]) +
                b.m[0][2] * (b.m[1][0] * b.m[2][1] - b.m[1][1] * b.m[2][0]);
  O r = det / 2;
  if (r > 1) r = 1;
  if (r < -1) r = -1;
  return q + 2 * p * cos(acos(r) / 3);
}

// The largest eigenvector of a positive semi-definite 4×4 matrix by power iteration from x0
// (400 steps: with λ₂/λ₁ ≤ 0.4, as for the clustered rotations of the mean laws, the error
// is ≤ 0.4^400 ≈ 1e-159), and its Rayleigh quotient.
inline Q power_iteration(const std::array<std::array<O, 4>, 4>& m, Q x, O* lambda = nullptr) {
  for (int it = 0; it < 400; ++it) {
    const O c[4] = {x.w, x.x, x.y, x.z};
    O y[4];
    for (int r = 0; r < 4; ++r) y[r] = m[r][0] * c[0] + m[r][1] * c[1] + m[r][2] * c[2] + m[r][3] * c[3];
    x = unit(Q{y[0], y[1], y[2], y[3]});
  }
  if (lambda) {
    const O c[4] = {x.w, x.x, x.y, x.z};
    O l = 0;
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) l += c[r] * m[r][k] * c[k];
    *lambda = l;
  }
  return x.w < 0 ? scale(O(-1), x) : x;
}

// Shoemake's squad with the oracle's slerp (the shorter arc at each level, as rot's slerp).
inline Q squad(const Q& q0, const Q& q1, const Q& s0, const Q& s1, const O& t) {
  return slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2 * t * (1 - t));
}

// Body angular velocity ω = 2 vec(q* q̇) and acceleration α = 2 vec(q* q̈) (q̇*q̇ is real) of
// a curve at t, from one side (side = +1: the values at t, t + δ, t + 2δ, t + 3δ; −1: t − kδ),
// by the second-order one-sided differences q̇ ≈ (−3q₀ + 4q₁ − q₂)/(2δ) and
// q̈ ≈ (2q₀ − 5q₁ + 4q₂ − q₃)/δ². With δ = 10⁻⁴⁰ the truncation (δ²·|q⁽³⁾|, δ²·|q⁽⁴⁾|) is
// ~10⁻⁸⁰ and the rounding (10⁻¹⁶⁰/δ²) ~10⁻⁸⁰: far below the ε of every tested type (≥ 10⁻⁵⁰).
struct Rates {
  V omega, alpha;
};
inline Rates body_rates(const std::function<Q(const O&)>& curve, const O& t, int side) {
  const O d = O(side) * O("1e-40");
  const Q q0 = curve(t), q1 = curve(t + d), q2 = curve(t + 2 * d), q3 = curve(t + 3 * d);
  const auto lin = [](const O& a, const Q& x, const O& b, const Q& y, const O& c, const Q& z, const O& e, const Q& u) {
    return add(add(scale(a, x), scale(b, y)), add(scale(c, z), scale(e, u)));
  };
  const Q qd = scale(1 / (2 * d), lin(O(-3), q0, O(4), q1, O(-1), q2, O(0), q3));
  const Q qdd = scale(1 / (d * d), lin(O(2), q0, O(-5), q1, O(4), q2, O(-1), q3));
  const Q w = mul(conj(q0), qd), a = mul(conj(q0), qdd);
  return {V{2 * w.x, 2 * w.y, 2 * w.z}, V{2 * a.x, 2 * a.y, 2 * a.z}};
}

}  // namespace rot_props::ref

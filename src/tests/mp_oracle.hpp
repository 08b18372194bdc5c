// The oracle of the known-answer tests: exact conversion of a test scalar into MPFR with 160
// decimal digits (~532 bits, twice MPFR-256, the widest type under test, so that the oracle's
// own rounding, ≤ 2^-530 per operation, is invisible in errors in u of every tested type),
// reference formulas written out independently of src/rot in namespace rot_test::oracle
// (textbook forms, not the library's algorithms: a bug in rot cannot hide in its oracle), and
// errors in units of u. u = ε/2 is the unit roundoff of the type under test (2^-53 for double).
// The library's functions are never evaluated in mp as a reference; they are only run on the
// type under test.
#pragma once

#include <rot/rot.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "scalar_types.hpp"

namespace rot_test {

using mp = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<160>,
                                         boost::multiprecision::et_off>;

template <class S>
S unit_roundoff() {
  return S(rot::epsilon<S>() / S(2));
}

// The accuracy of the scalar type's own elementary functions, in u: glibc (float, double,
// long double) and MPFR are faithful (≤ 1u). Boost's cpp_bin_float functions are not:
// measured here on 2000 arguments in [−2, 2] against MPFR-256, sin 7.1u, atan2 6.3u,
// exp 4.7u, log 7.1u at log 5 (14u relative near log 1 = 0), sqrt 1u. (atan2 relative to its
// result reaches 10.2u over 2·10⁵ first-quadrant arguments: properties/support/tolerances.hpp,
// atan2_excess; the bounds here that take this figure have it as one term among others.) Tolerances dominated
// by one elementary function take max(their bound, this).
template <class S>
double function_error_u() {
  return std::is_same_v<S, bin_float_50> ? 8.0 : 1.0;
}

// S → mp, exactly (every type under test has ≤ 256 significand bits).
template <class S>
mp to_mp(const S& s) {
  if constexpr (std::is_same_v<S, mp>) return s;
  else return mp(s);
}
// mp → S, rounded to nearest.
template <class S>
S from_mp(const mp& s) {
  if constexpr (std::is_same_v<S, mp>) return s;
  else return static_cast<S>(s);
}

template <class S> rot::Vec3<mp> to_mp(const rot::Vec3<S>& v) { return {to_mp(v.x), to_mp(v.y), to_mp(v.z)}; }
template <class S> rot::Quaternion<mp> to_mp(const rot::Quaternion<S>& q) { return {to_mp(q.w), to_mp(q.x), to_mp(q.y), to_mp(q.z)}; }
template <class S> rot::Mat3<mp> to_mp(const rot::Mat3<S>& m) {
  rot::Mat3<mp> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = to_mp(m.m[i][j]);
  return r;
}
template <class S> rot::Vec3<S> from_mp(const rot::Vec3<mp>& v) { return {from_mp<S>(v.x), from_mp<S>(v.y), from_mp<S>(v.z)}; }
template <class S> rot::Quaternion<S> from_mp(const rot::Quaternion<mp>& q) { return {from_mp<S>(q.w), from_mp<S>(q.x), from_mp<S>(q.y), from_mp<S>(q.z)}; }

// |computed − exact| / |exact| in units of u of S (0 when both are 0; huge when only the
// exact value is 0).
template <class S>
double rel_err_u(const S& computed, const mp& exact) {
  using std::abs;
  const mp diff = abs(mp(to_mp(computed) - exact));
  if (diff == mp(0)) return 0.0;
  if (exact == mp(0)) return 1e300;
  return static_cast<double>(mp(diff / abs(exact) / to_mp(unit_roundoff<S>())));
}

// max_i |computed_i − exact_i| / scale in units of u of S.
template <class S>
double abs_err_u(const S& computed, const mp& exact, const mp& scale = mp(1)) {
  using std::abs;
  return static_cast<double>(mp(abs(mp(to_mp(computed) - exact)) / scale / to_mp(unit_roundoff<S>())));
}
template <class S>
double abs_err_u(const rot::Vec3<S>& c, const rot::Vec3<mp>& e, const mp& scale = mp(1)) {
  return std::max({abs_err_u(c.x, e.x, scale), abs_err_u(c.y, e.y, scale), abs_err_u(c.z, e.z, scale)});
}
template <class S>
double abs_err_u(const rot::Quaternion<S>& c, const rot::Quaternion<mp>& e, const mp& scale = mp(1)) {
  return std::max({abs_err_u(c.w, e.w, scale), abs_err_u(c.x, e.x, scale), abs_err_u(c.y, e.y, scale),
                   abs_err_u(c.z, e.z, scale)});
}
template <class S>
double abs_err_u(const rot::Mat3<S>& c, const rot::Mat3<mp>& e) {
  double m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m = std::max(m, abs_err_u(c.m[i][j], e.m[i][j]));
  return m;
}
namespace oracle {
using Q = rot::Quaternion<mp>;
using V = rot::Vec3<mp>;
using M = rot::Mat3<mp>;

// π from MPFR's own constant through atan (not the library's pi<S>()).
inline mp pi() { return mp(mp(4) * atan(mp(1))); }

inline mp dot(const V& a, const V& b) { return mp(a.x * b.x + a.y * b.y + a.z * b.z); }
inline mp norm(const V& a) { return mp(sqrt(dot(a, a))); }
inline V scale(const mp& s, const V& a) { return {mp(s * a.x), mp(s * a.y), mp(s * a.z)}; }
inline V add(const V& a, const V& b) { return {mp(a.x + b.x), mp(a.y + b.y), mp(a.z + b.z)}; }
inline V sub(const V& a, const V& b) { return {mp(a.x - b.x), mp(a.y - b.y), mp(a.z - b.z)}; }
inline V cross(const V& a, const V& b) {
  return {mp(a.y * b.z - a.z * b.y), mp(a.z * b.x - a.x * b.z), mp(a.x * b.y - a.y * b.x)};
}
inline V unit(const V& a) { return scale(mp(mp(1) / norm(a)), a); }

inline mp qdot(const Q& a, const Q& b) { return mp(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z); }
inline mp qnorm(const Q& q) { return mp(sqrt(qdot(q, q))); }
inline Q qscale(const mp& s, const Q& q) { return {mp(s * q.w), mp(s * q.x), mp(s * q.y), mp(s * q.z)}; }
inline Q qunit(const Q& q) { return qscale(mp(mp(1) / qnorm(q)), q); }
inline Q conj(const Q& q) { return {q.w, mp(-q.x), mp(-q.y), mp(-q.z)}; }
inline V vec(const Q& q) { return {q.x, q.y, q.z}; }
// Hamilton's product written out component by component (the lecture's table, C10).
inline Q mul(const Q& a, const Q& b) {
  return {mp(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z), mp(a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y),
          mp(a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x), mp(a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w)};
}
inline Q inv(const Q& q) { return qscale(mp(mp(1) / qdot(q, q)), conj(q)); }

// The unit quaternion of the rotation by θ about the direction of n (any length):
// (cos θ/2, sin θ/2 · n/|n|).
inline Q quaternion(const V& n, const mp& theta) {
  const V u = unit(n);
  const mp h = mp(theta / 2), s = mp(sin(h));
  return {mp(cos(h)), mp(s * u.x), mp(s * u.y), mp(s * u.z)};
}
// The rotation vector v: θ = |v| about v/|v|; the identity for v = 0.
inline Q quaternion(const V& v) {
  const mp t = norm(v);
  if (t == 0) return {mp(1), mp(0), mp(0), mp(0)};
  return quaternion(v, t);
}
// The matrix of q/|q| by the textbook formula (Shoemake 1985), from the normalized q.
inline M matrix(const Q& q0) {
  const Q q = qunit(q0);
  const mp w = q.w, x = q.x, y = q.y, z = q.z;
  M r;
  r.m[0][0] = mp(1 - 2 * (y * y + z * z)); r.m[0][1] = mp(2 * (x * y - w * z)); r.m[0][2] = mp(2 * (x * z + w * y));
  r.m[1][0] = mp(2 * (x * y + w * z)); r.m[1][1] = mp(1 - 2 * (x * x + z * z)); r.m[1][2] = mp(2 * (y * z - w * x));
  r.m[2][0] = mp(2 * (x * z - w * y)); r.m[2][1] = mp(2 * (y * z + w * x)); r.m[2][2] = mp(1 - 2 * (x * x + y * y));
  return r;
}
// Rodrigues' rotation matrix about the direction of n: R = cos θ I + sin θ [u]× + (1 − cos θ) u uᵀ.
inline M matrix(const V& n, const mp& theta) {
  const V u = unit(n);
  const mp c = mp(cos(theta)), s = mp(sin(theta)), k = mp(1 - c);
  const mp a[3] = {u.x, u.y, u.z};
  M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = mp(k * a[i] * a[j] + (i == j ? c : mp(0)));
  r.m[0][1] -= s * u.z; r.m[0][2] += s * u.y;
  r.m[1][0] += s * u.z; r.m[1][2] -= s * u.x;
  r.m[2][0] -= s * u.y; r.m[2][1] += s * u.x;
  return r;
}
inline M matrix(const V& v) {
  const mp t = norm(v);
  if (t == 0) return matrix(V{mp(1), mp(0), mp(0)}, mp(0));
  return matrix(v, t);
}
// Rodrigues' rotation of a vector: v cos θ + (u × v) sin θ + u (u·v)(1 − cos θ).
inline V rotate(const V& n, const mp& theta, const V& v) {
  const V u = unit(n);
  const mp c = mp(cos(theta)), s = mp(sin(theta));
  return add(add(scale(c, v), scale(s, cross(u, v))), scale(mp(dot(u, v) * (1 - c)), u));
}

// exp(a + V) = e^a (cos|V|, sin|V| V/|V|); log q = (ln|q|, atan2(|V|, w) V/|V|) (the lecture's
// C18 definitions; log(−1) = (0, π, 0, 0) by the library's documented convention).
inline Q exp(const Q& q) {
  const mp n = norm(vec(q)), ea = mp(boost::multiprecision::exp(q.w));
  if (n == 0) return {ea, mp(0), mp(0), mp(0)};
  const mp s = mp(ea * sin(n) / n);
  return {mp(ea * cos(n)), mp(s * q.x), mp(s * q.y), mp(s * q.z)};
}
inline Q log(const Q& q) {
  const mp n = norm(vec(q)), r = qnorm(q);
  if (n == 0) return q.w < 0 ? Q{mp(boost::multiprecision::log(r)), pi(), mp(0), mp(0)} : Q{mp(boost::multiprecision::log(r)), mp(0), mp(0), mp(0)};
  const mp s = mp(atan2(n, q.w) / n);
  return {mp(boost::multiprecision::log(r)), mp(s * q.x), mp(s * q.y), mp(s * q.z)};
}
inline Q pow(const Q& q, const mp& t) { return exp(qscale(t, log(q))); }
// SLERP in the power form q0 (q0⁻¹ r)^t, r = ±q1 with q0·r ≥ 0 (the shorter arc; Shoemake
// 1985), on the given (rounded, unit to a few u) inputs: s(0) = q0 and s(1) = r exactly.
inline Q slerp(const Q& q0, const Q& q1, const mp& t) {
  const Q r = qdot(q0, q1) < 0 ? qscale(mp(-1), q1) : q1;
  return mul(q0, pow(mul(inv(q0), r), t));
}

inline M transpose(const M& a) {
  M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[j][i];
  return r;
}
inline M mmul(const M& a, const M& b) {
  M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = mp(a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j]);
  return r;
}
inline mp det(const M& a) {
  return mp(a.m[0][0] * (a.m[1][1] * a.m[2][2] - a.m[1][2] * a.m[2][1]) - a.m[0][1] * (a.m[1][0] * a.m[2][2] - a.m[1][2] * a.m[2][0]) +
            a.m[0][2] * (a.m[1][0] * a.m[2][1] - a.m[1][1] * a.m[2][0]));
}
// The nearest rotation to M (det M > 0) in the Frobenius norm: its orthogonal polar factor
// Q = M (MᵀM)^{−1/2}, with (MᵀM)^{−1/2} = V Λ^{−1/2} Vᵀ from the eigen-decomposition of the
// symmetric MᵀM by cyclic Jacobi rotations (Golub & Van Loan, Matrix Computations, §8.5) —
// not the scaled Newton iteration the library uses. Jacobi converges quadratically; sweeps
// stop when the off-diagonal part is below 2^-520 of the diagonal.
inline M nearest_rotation(const M& m) {
  if (!(det(m) > 0)) throw std::domain_error("oracle::nearest_rotation: det M <= 0");
  M a = mmul(transpose(m), m), v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v.m[i][j] = mp(i == j ? 1 : 0);
  const mp tiny = mp(ldexp(mp(1), -520));
  for (int sweep = 0; sweep < 60; ++sweep) {
    const mp off = mp(abs(a.m[0][1]) + abs(a.m[0][2]) + abs(a.m[1][2]));
    const mp diag = mp(abs(a.m[0][0]) + abs(a.m[1][1]) + abs(a.m[2][2]));
    if (off <= tiny * diag) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a.m[p][q] == 0) continue;
        // The rotation (c, s) that zeroes a_pq: t = sign(τ)/(|τ| + √(1 + τ²)), τ = (a_qq − a_pp)/(2 a_pq).
        const mp tau = mp((a.m[q][q] - a.m[p][p]) / (2 * a.m[p][q]));
        const mp t = mp((tau >= 0 ? mp(1) : mp(-1)) / (abs(tau) + sqrt(mp(1 + tau * tau))));
        const mp c = mp(1 / sqrt(mp(1 + t * t))), s = mp(t * c);
        M j;
        for (int x = 0; x < 3; ++x)
          for (int y = 0; y < 3; ++y) j.m[x][y] = mp(x == y ? 1 : 0);
        j.m[p][p] = c; j.m[q][q] = c; j.m[p][q] = s; j.m[q][p] = mp(-s);
        a = mmul(transpose(j), mmul(a, j));
        v = mmul(v, j);
      }
  }
  M d;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d.m[i][j] = mp(i == j ? mp(1 / sqrt(a.m[i][i])) : mp(0));
  return mmul(m, mmul(v, mmul(d, transpose(v))));
}
// The rotation angle of a rotation matrix R in [0, π]: atan2(|axial(R)|, (tr R − 1)/2), the
// axial vector (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂)/2 having length sin θ (accurate for small θ,
// unlike acos of the trace).
inline mp rotation_angle(const M& r) {
  const V ax{mp((r.m[2][1] - r.m[1][2]) / 2), mp((r.m[0][2] - r.m[2][0]) / 2), mp((r.m[1][0] - r.m[0][1]) / 2)};
  return mp(atan2(norm(ax), mp((r.m[0][0] + r.m[1][1] + r.m[2][2] - 1) / 2)));
}
// The geodesic distance between two rotation matrices: the angle of AᵀB.
inline mp angular_distance(const M& a, const M& b) { return rotation_angle(mmul(transpose(a), b)); }
}  // namespace oracle

// Relative error of a vector in the 2-norm: |c − e| / |e| in u.
template <class S>
double vec_rel_err_u(const rot::Vec3<S>& c, const rot::Vec3<mp>& e) {
  const mp n = oracle::norm(e);
  const mp d = oracle::norm(oracle::sub(to_mp(c), e));
  if (d == mp(0)) return 0.0;
  if (n == mp(0)) return 1e300;
  return static_cast<double>(mp(d / n / to_mp(unit_roundoff<S>())));
}

// The "[measured]" lines the report quotes: printed by the tests, grep-able.
inline void report_measured(const std::string& what, const std::string& scalar, double value) {
  std::printf("[measured] %s %s: %.3g u\n", what.c_str(), scalar.c_str(), value);
}

template <class S>
std::string scalar_name() {
  return ScalarNames::GetName<S>(0);
}

// The message of the rot::invalid_rotation that f throws, or "(no exception)".
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const rot::invalid_rotation& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace rot_test

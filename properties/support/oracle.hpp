// The oracle: reference formulas evaluated in MPFR with 160 decimal digits (scalars.hpp) on
// the exactly promoted inputs. Written independently of src/rot (different formulas where
// there is a choice: the product by the lecture's vector form C12, rotation through the
// matrix of q/|q|, angles by atan2), so that a bug in the library cannot hide in its oracle.
#pragma once

#include <rot/matrix.hpp>
#include <rot/quaternion.hpp>
#include <rot/vec3.hpp>

#include <array>

#include "scalars.hpp"

namespace rot_props::ref {

using O = Oracle;
using Q = rot::Quaternion<O>;
using V = rot::Vec3<O>;
using M = rot::Mat3<O>;

inline O pi() { return boost::multiprecision::atan(O(1)) * 4; }

template <class S> Q promote(const rot::Quaternion<S>& q) { return {rot_props::promote(q.w), rot_props::promote(q.x), rot_props::promote(q.y), rot_props::promote(q.z)}; }
template <class S> V promote(const rot::Vec3<S>& v) { return {rot_props::promote(v.x), rot_props::promote(v.y), rot_props::promote(v.z)}; }
template <class S> M promote(const rot::Mat3<S>& m) {
  M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = rot_props::promote(m.m[i][j]);
  return r;
}

inline O vdot(const V& a, const V& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V vcross(const V& a, const V& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline V vscale(const O& s, const V& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V vadd(const V& a, const V& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline O vnorm(const V& a) { return sqrt(vdot(a, a)); }

// C12: QQ' = aa' − V·V' + aV' + a'V + V×V'.
inline Q mul(const Q& p, const Q& q) {
  const V u{p.x, p.y, p.z}, v{q.x, q.y, q.z};
  const V r = vadd(vadd(vscale(p.w, v), vscale(q.w, u)), vcross(u, v));
  return {p.w * q.w - vdot(u, v), r.x, r.y, r.z};
}
inline Q conj(const Q& q) { return {q.w, -q.x, -q.y, -q.z}; }
inline O norm2(const Q& q) { return q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z; }
inline O norm(const Q& q) { return sqrt(norm2(q)); }
inline Q scale(const O& s, const Q& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
inline Q add(const Q& a, const Q& b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Q unit(const Q& q) { return scale(O(1) / norm(q), q); }
inline Q inv(const Q& q) { return scale(O(1) / norm2(q), conj(q)); }
inline O qdot(const Q& a, const Q& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

// The rotation matrix of q/|q| (Rodrigues' form in terms of the unit quaternion).
inline M matrix(const Q& q0) {
  const Q q = unit(q0);
  const O w = q.w, x = q.x, y = q.y, z = q.z;
  M r;
  r.m[0][0] = 1 - 2 * (y * y + z * z); r.m[0][1] = 2 * (x * y - w * z); r.m[0][2] = 2 * (x * z + w * y);
  r.m[1][0] = 2 * (x * y + w * z); r.m[1][1] = 1 - 2 * (x * x + z * z); r.m[1][2] = 2 * (y * z - w * x);
  r.m[2][0] = 2 * (x * z - w * y); r.m[2][1] = 2 * (y * z + w * x); r.m[2][2] = 1 - 2 * (x * x + y * y);
  return r;
}
inline M mmul(const M& a, const M& b) {
  M r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
  return r;
}
inline V mvec(const M& a, const V& v) {
  return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z, a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
          a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}
inline V rotate(const Q& q, const V& v) { return mvec(matrix(q), v); }

// The rotation angle of q in [0, π]: 2 atan2(|V|, |w|) (q ≡ −q).
inline O angle(const Q& q) { return 2 * atan2(vnorm(V{q.x, q.y, q.z}), abs(q.w)); }
// Geodesic distance between the rotations a and b: the angle of a* b.
inline O distance(const Q& a, const Q& b) { return angle(mul(conj(unit(a)), unit(b))); }

// The elementary rotation about axis 0 = x, 1 = y, 2 = z.
inline M axis_rotation(int axis, const O& t) {
  const O c = cos(t), s = sin(t);
  M r = M::identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  r.m[i][i] = c; r.m[i][j] = -s; r.m[j][i] = s; r.m[j][j] = c;
  return r;
}
inline Q axis_quaternion(int axis, const O& t) {
  Q q{cos(t / 2), O(0), O(0), O(0)};
  const O s = sin(t / 2);
  (axis == 0 ? q.x : axis == 1 ? q.y : q.z) = s;
  return q;
}

// exp and log of quaternions (C18): exp(a + V) = e^a (cos|V| + sin|V| V/|V|).
inline Q exp(const Q& q) {
  const V v{q.x, q.y, q.z};
  const O n = vnorm(v), ea = boost::multiprecision::exp(q.w);
  if (n == 0) return {ea, O(0), O(0), O(0)};
  const O s = ea * sin(n) / n;
  return {ea * cos(n), s * v.x, s * v.y, s * v.z};
}
inline Q log(const Q& q) {
  const V v{q.x, q.y, q.z};
  const O n = vnorm(v), r = norm(q);
  const O phi = atan2(n, q.w);
  if (n == 0) return {boost::multiprecision::log(r), O(0), O(0), O(0)};
  const O s = phi / n;
  return {boost::multiprecision::log(r), s * v.x, s * v.y, s * v.z};
}

// SLERP along the shorter arc: q0 (q0* q1')^t with q1' = ±q1, q0·q1' ≥ 0 (C18, C20).
inline Q slerp(const Q& q0, const Q& q1, const O& t, bool shortest = true) {
  const Q a = unit(q0);
  Q b = unit(q1);
  if (shortest && qdot(a, b) < 0) b = scale(O(-1), b);
  const Q d = mul(conj(a), b);
  const Q l = log(d);
  return mul(a, exp(scale(t, l)));
}

// Errors.
template <class S> O diff(const rot::Quaternion<S>& a, const Q& b) {
  const Q p = promote(a);
  O m = abs(p.w - b.w);
  for (const O& d : {abs(p.x - b.x), abs(p.y - b.y), abs(p.z - b.z)}) if (d > m) m = d;
  return m;
}
// Up to sign: the rotation's equality, not the algebra's (q ≡ −q).
template <class S> O diff_up_to_sign(const rot::Quaternion<S>& a, const Q& b) {
  const O d1 = diff(a, b), d2 = diff(a, scale(O(-1), b));
  return d1 < d2 ? d1 : d2;
}
template <class S> O diff(const rot::Vec3<S>& a, const V& b) {
  const V p = promote(a);
  O m = abs(p.x - b.x);
  if (abs(p.y - b.y) > m) m = abs(p.y - b.y);
  if (abs(p.z - b.z) > m) m = abs(p.z - b.z);
  return m;
}
template <class S> O diff(const rot::Mat3<S>& a, const M& b) {
  O m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const O d = abs(rot_props::promote(a.m[i][j]) - b.m[i][j]);
      if (d > m) m = d;
    }
  return m;
}
inline O mdiff(const M& a, const M& b) {
  O m = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) if (abs(a.m[i][j] - b.m[i][j]) > m) m = abs(a.m[i][j] - b.m[i][j]);
  return m;
}

// An error in units of the epsilon of S.
template <class S> double in_u(const O& err) {
  return static_cast<double>(err / rot_props::promote(std::numeric_limits<S>::epsilon()));
}

}  // namespace rot_props::ref

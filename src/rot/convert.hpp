// Conversions between representations, all in one place (as in Ceres' rotation.h) so that
// no header includes its peers in a cycle. See conventions.hpp for the conventions.
#pragma once

#include <algorithm>
#include <cmath>

#include <string>

#include "axis_angle.hpp"
#include "double_double.hpp"
#include "error.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "quaternion_exp.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

// Quaternion → rotation matrix, for any non-zero q (q need not be unit: dividing by |q|²
// makes the result the rotation of q/|q|, Reynolds, "On quaternion/rotation matrix
// conversions and errors", 2017). The diagonal keeps the full form (w² + x² − y² − z²)/|q|²
// rather than 1 − 2(y² + z²): Reynolds measured it 3–4× more accurate and more conformal.
template <Scalar S>
inline Mat3<S> to_matrix(const Quaternion<S>& q) {
  const S ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const S n = ww + xx + yy + zz;
  // Kept with four divisions: one reciprocal and products (3 divisions fewer) measured no
  // faster in throughput and 1.1× in latency, and 1 − d for the reciprocal of a near-unit
  // |q|² (no division at all) rounds ties the wrong way for |q|² just below 1 — a bias that
  // doubled the determinant defect of the drift study's matrix chains (studies/bench README).
  const S s = S(2) / n;
  const S xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const S wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return {{{S((ww + xx - yy - zz) / n), S(s * (xy - wz)), S(s * (xz + wy))},
           {S(s * (xy + wz)), S((ww - xx + yy - zz) / n), S(s * (yz - wx))},
           {S(s * (xz - wy)), S(s * (yz + wx)), S((ww - xx - yy + zz) / n)}}};
}

// Unit quaternion → rotation matrix: to_matrix(q) above without the division by |q|², for
// a q that is unit to within rounding (a normalized quaternion, a product of a few unit ones,
// a renormalized chain) — what Eigen's toRotationMatrix and glm's mat3_cast accept, at
// their cost (the four divisions made to_matrix 1.7× their time, studies/bench,
// quat_to_mat). The norm is not checked: for |q|² = 1 + δ the result is (1 + δ) times the
// rotation matrix of q/|q| (a uniform scale, not a rotation error), so use to_matrix for a q
// that may be far from unit. The diagonal keeps Reynolds' full form, summed in pairs
// ((w² − z²) ± (x² − y²), (w² + z²) − (x² + y²)): each entry is within 2ε + |δ| of the
// matrix of q/|q| (squares u each, two sums u each, relative to |q|² ≤ 1 + δ; the law
// unitMatrixFormIsAccurate, tolerances.hpp to_matrix_unit).
template <Scalar S>
inline Mat3<S> to_matrix_unit(const Quaternion<S>& q) {
  const S ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const S x2 = q.x + q.x, y2 = q.y + q.y, z2 = q.z + q.z;  // exact
  const S xy = x2 * q.y, xz = x2 * q.z, yz = y2 * q.z;     // 2xy, 2xz, 2yz: one rounding each
  const S wx = x2 * q.w, wy = y2 * q.w, wz = z2 * q.w;
  const S a = S(ww - zz), b = S(xx - yy), c = S(ww + zz), d = S(xx + yy);
  return {{{S(a + b), S(xy - wz), S(xz + wy)},
           {S(xy + wz), S(a - b), S(yz - wx)},
           {S(xz - wy), S(yz + wx), S(c - d)}}};
}

// Rotation matrix → unit quaternion with w ≥ 0, by Shepperd's largest-pivot method
// (S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and Control 1(3), 1978):
// of 4w², 4x², 4y², 4z² (each 1 ± the diagonal entries) take the largest, whose square root
// is ≥ 1, and divide only by it. The plain trace formula w = √(1 + tr R)/2 loses every digit
// near the half turn (tr R → −1), where w → 0.

namespace detail {
// The index of the largest of t0…t3 (the first of equal ones), and that value in tk: by
// selects and arithmetic, not jumps (the pivot is data-dependent, and a mispredicted jump per
// call made to_quaternion 4× slower than glm's, studies/bench, mat_to_quat).
template <Scalar S>
inline int largest_pivot(const S& t0, const S& t1, const S& t2, const S& t3, S& tk) {
  using std::max;  // max(a, b) is b only if a < b: the first of equal ones is kept
  int k = t0 < t1;
  tk = max(t0, t1);
  k += int(tk < t2) * (2 - k);  // arithmetic, not ?: — GCC turned that into a jump
  tk = max(tk, t2);
  k += int(tk < t3) * (3 - k);
  tk = max(tk, t3);
  return k;
}
}  // namespace detail

template <Scalar S>
inline Quaternion<S> to_quaternion(const Mat3<S>& r) {
  using std::sqrt;
  const S m00 = r.m[0][0], m11 = r.m[1][1], m22 = r.m[2][2];
  // Row k of the symmetric matrix 4 q qᵀ (in the order w, x, y, z) is 4 q_k q: the diagonal
  // entries are 4q_k² = t_k, the others sums and differences of off-diagonal entries of R.
  const S t0 = S(S(1) + m00 + m11 + m22), t1 = S(S(1) + m00 - m11 - m22),
          t2 = S(S(1) - m00 + m11 - m22), t3 = S(S(1) - m00 - m11 + m22);
  const S dx = S(r.m[2][1] - r.m[1][2]), dy = S(r.m[0][2] - r.m[2][0]), dz = S(r.m[1][0] - r.m[0][1]);
  const S sxy = S(r.m[0][1] + r.m[1][0]), sxz = S(r.m[0][2] + r.m[2][0]), syz = S(r.m[1][2] + r.m[2][1]);
  // The pivot: the largest t_k (the first of equal ones), whose square root 2|q_k| is ≥ 1
  // for a rotation. Chosen by selects, not jumps: the pivot and the sign below are
  // data-dependent, and a mispredicted jump per call made this 4× slower than glm's
  // (studies/bench, mat_to_quat, over 2^14 random rotations).
  S tk;
  const int k = detail::largest_pivot(t0, t1, t2, t3, tk);
  const S rows[4][4] = {{t0, dx, dy, dz}, {dx, t1, sxy, sxz}, {dy, sxy, t2, syz}, {dz, sxz, syz, t3}};
  const S(&row)[4] = rows[k];
  const S root = sqrt_no_errno(tk);  // 2|q_k|
  const S half = S(1) / S(2);
  // 1 / (4|q_k|), with the sign that makes w ≥ 0 (q and −q are the same rotation; row[0] is
  // 4 q_k w, and for k = 0 it is t0 > 0). A w of −0 keeps the sign of the pivot.
  // The pivot as t_k · inv (= 4q_k²/(4|q_k|)) rather than √t_k / 2: then all four components
  // are row k of 4qqᵀ times the same inv, whose rounding and the square root's scale q by a
  // few u without turning it: 4.55u → 3.68u worst over 2·10^5 uniform rotations in double
  // (against 256-bit MPFR), at no cost. What is left is mostly t_k's own rounding (three
  // sums, up to 5u absolute for t_k ≥ 1, on the pivot component alone): recomputed by
  // Knuth's TwoSum (about twenty more operations) it gave 2.71u but 1.2–1.3× the time of
  // the peers (studies/bench, mat_to_quat, 2026-12-22), so it was not taken then. In double
  // (binary64) a cheaper form is: t_k is rounded to nearest in three sums whose rounding
  // errors are recovered exactly — tk = ((1 + a) + b) + c, a, b, c = ±m00, ±m11, ±m22 with
  // row k's signs, by FastTwoSum (|a| ≤ 1) and two TwoSums, whose sums are the very sums
  // that gave tk — and their total lo corrects the scale of the square root to first order
  // in ρ = lo/tk (|ρ| ≤ 2^-51; lo is a correction, off the path from tk to √tk and ÷):
  //   inv = inv₀ (1 − ρ/2),  pivot = tk·inv₀ (1 + ρ/2),  ρ/2 = 2·lo·inv₀² (no division).
  S inv = S(half / root), pivot = S(tk * inv);
  if constexpr (detail::dd::is_binary64_v<S>) {
    // Row k's signs (+ + +, + − −, − + −, − − +), as exact products by ±1 from a table.
    static constexpr double plus_minus[2] = {1.0, -1.0};
    const unsigned hi_bit = unsigned(k) >> 1, lo_bit = unsigned(k) & 1;
    const S a = S(S(plus_minus[hi_bit]) * m00), b = S(S(plus_minus[lo_bit]) * m11),
            c = S(S(plus_minus[hi_bit ^ lo_bit]) * m22);
    const S s1 = S(S(1) + a), e1 = S(a - S(s1 - S(1)));
    const S s2 = S(s1 + b), b2 = S(s2 - s1), e2 = S(S(s1 - S(s2 - b2)) + S(b - b2));
    const S c3 = S(tk - s2), e3 = S(S(s2 - S(tk - c3)) + S(c - c3));
    const S lo = S(S(e1 + e2) + e3);
    const S rho_half = S(S(S(2) * lo) * S(inv * inv));
    inv = S(inv - S(inv * rho_half));
    pivot = S(pivot + S(pivot * rho_half));
  }
  if constexpr (std::is_floating_point_v<S>) {
    const S sign = row[0] + S(0);  // −0 + 0 = +0: no flip for w = −0
    inv = std::copysign(inv, sign);
    pivot = std::copysign(pivot, sign);
  } else if (row[0] < S(0)) {
    inv = -inv;
    pivot = -pivot;
  }
  // Not q[k] = pivot on an array: that store inside the returned 32 bytes stalled the
  // store-to-load forwarding of the copy that followed (2.5× the time of glm's branches).
  // Nor ?: — GCC compiles it to jumps; detail::select masks the bits for float and double.
  return {detail::select(k == 0, pivot, S(row[0] * inv)), detail::select(k == 1, pivot, S(row[1] * inv)),
          detail::select(k == 2, pivot, S(row[2] * inv)), detail::select(k == 3, pivot, S(row[3] * inv))};
}

// ---- axis-angle and rotation vector ------------------------------------------------
//
// Accuracy notes shared by the functions below (why they have the branches they have):
//  * The angle of a quaternion is 2·atan2(|V|, |w|), never 2·acos(w): atan2 of the vector
//    norm and the scalar part is well-conditioned over the whole range [0, π] (Kahan, "How
//    futile are mindless assessments of roundoff", 2006), while acos loses half the digits
//    near 0 and near π. It is invariant under scaling, so q need not be unit.
//  * No 1 − cos θ anywhere: it is computed as 2 sin²(θ/2), which has no cancellation near 0.
//  * Quotients such as sin(θ/2)/θ and atan2(|V|, w)/|V| are formed from accurately computed
//    numerator and denominator; they keep full relative accuracy for every θ > 0 down to
//    subnormals (sin x and atan2(x, w) round to x and x/w once x is tiny), so the only
//    branch needed is θ = 0 exactly, where the limit is used.

namespace detail {

template <Scalar S>
inline void require_finite(const Vec3<S>& v, const char* where, const char* what) {
  if (!is_finite(v.x) || !is_finite(v.y) || !is_finite(v.z))
    throw invalid_rotation(std::string(where) + ": " + what + " has a non-finite component");
}

template <Scalar S>
inline void require_finite(const Mat3<S>& r, const char* where) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!is_finite(r.m[i][j]))
        throw invalid_rotation(std::string(where) + ": matrix entry (" + std::to_string(i) +
                               ", " + std::to_string(j) + ") is not finite");
}

// The unit axis of an AxisAngle (normalized here, so a slightly non-unit axis is accepted).
// A zero axis has no direction: allowed only with the angle 0 (the identity), for which the
// axis (1, 0, 0) is returned.
template <Scalar S>
Vec3<S> unit_axis_checked(const AxisAngle<S>& a, const char* where) {
  require_finite(a.axis, where, "axis");
  if (!is_finite(a.angle)) throw invalid_rotation(std::string(where) + ": angle is not finite");
  const S n = norm(a.axis);
  if (n == S(0)) {  // no direction: only the identity is meaningful
    if (a.angle == S(0)) return {S(1), S(0), S(0)};
    throw invalid_rotation(std::string(where) + ": axis is zero but the angle is not");
  }
  return a.axis / n;
}

template <Scalar S>
inline Vec3<S> unit_axis(const AxisAngle<S>& a, const char* where) {
  if constexpr (std::is_same_v<S, float>) {
    // float: in double, as normalize (quaternion.hpp): ≈ 0.5u per component, no scaling.
    const double x = a.axis.x, y = a.axis.y, z = a.axis.z;
    const double n2 = x * x + y * y + z * z;
    if (n2 > 0.0 && n2 <= std::numeric_limits<double>::max() && is_finite(a.angle)) {
      const double inv = 1.0 / sqrt_no_errno(n2);
      return {float(x * inv), float(y * inv), float(z * inv)};
    }
  } else if constexpr (is_ieee_binary_v<S>) {
    // The common case first: |axis|² neither over- nor underflows (then the axis is finite
    // too), and axis/√|axis|² needs no scaling (the scaled path below cost three more
    // divisions: 1.5× the peers' time, studies/bench, axis_angle_rotate).
    const S n2 = squared_norm(a.axis);
    const S lo = std::numeric_limits<S>::min() / (std::numeric_limits<S>::epsilon() *
                                                   std::numeric_limits<S>::epsilon());
    if (n2 >= lo && n2 <= std::numeric_limits<S>::max() && is_finite(a.angle)) {
      const S n = sqrt_no_errno(n2);
      return {S(a.axis.x / n), S(a.axis.y / n), S(a.axis.z / n)};
    }
  }
  return unit_axis_checked(a, where);
}

// ½ (sin(x/2)/(x/2))² = (1 − cos x)/x² = 2 sin²(x/2)/x², for x ≥ 0; ½ at x = 0.
template <Scalar S>
inline S one_minus_cos_over_sq(const S& x) {
  using std::sin;
  const S h = x / S(2);
  if (h == S(0)) return S(1) / S(2);  // the 0/0 limit (also x = denorm_min, whose half is 0)
  const S s = S(S(sin(h)) / h);
  return S(s * s / S(2));
}

// The Rodrigues matrix I + a K + b K² for K the cross-product matrix of u (K v = u × v),
// written out: K² = u uᵀ − |u|² I.
template <Scalar S>
inline Mat3<S> rodrigues(const Vec3<S>& u, const S& a, const S& b) {
  const S xx = u.x * u.x, yy = u.y * u.y, zz = u.z * u.z;
  const S xy = u.x * u.y, xz = u.x * u.z, yz = u.y * u.z;
  const S ax = a * u.x, ay = a * u.y, az = a * u.z;
  return {{{S(S(1) - b * S(yy + zz)), S(b * xy - az), S(b * xz + ay)},
           {S(b * xy + az), S(S(1) - b * S(xx + zz)), S(b * yz - ax)},
           {S(b * xz - ay), S(b * yz + ax), S(S(1) - b * S(xx + yy))}}};
}

// The rotation matrix of the quaternion q = (w, k u), w and k double-doubles, u a double
// vector, |q| = 1 to within a few u (cos and sin from libm), each entry rounded once.
// Why: the matrix of the rounded quaternion costs the quaternion's rounding (1.54u of
// rotation) plus to_matrix's own 1.46u (studies/accuracy), over the 0.70u of rounding the
// nine entries. Here the homogeneous entries (w² + x² − y² − z², 2(xy − wz), …) = |q|² R
// are formed in double-double (relative error ~2^-100 of the terms, which are ≤ 2 for a
// near-unit q), and divided by |q|² = 1 + e as E − E e (e ~ u, so e² ~ u² is dropped);
// what is left is libm's rounding of cos and sin (≤ 1u of angle) and the final rounding.
// S is double or a wrapper that gives its bits (dd::is_binary64_v).
template <class S>
inline Mat3<S> matrix_dd(const dd::DDT<S>& w, const dd::DDT<S>& k, const Vec3<S>& u) {
  using namespace dd;
  using DD = DDT<S>;
  const DD x = mul(k, u.x), y = mul(k, u.y), z = mul(k, u.z);
  const DD ww = mul(w, w), xx = mul(x, x), yy = mul(y, y), zz = mul(z, z);
  const DD xy = mul(x, y), xz = mul(x, z), yz = mul(y, z);
  const DD wx = mul(w, x), wy = mul(w, y), wz = mul(w, z);
  const DD n = add(add(ww, xx), add(yy, zz));
  const S e = S(n.hi - S(1)) + n.lo;  // n.hi ∈ [½, 2]: n.hi − 1 exact (Sterbenz)
  const auto out = [e](const DD& v) { return S(v.hi + S(v.lo - S(v.hi * e))); };
  // 2(a ± b): the sign is a negation (exact, the bits of ±1 times b), the doubling exact.
  const auto twice = [&](const DD& a, const DD& b, bool minus) {
    const DD d = add(a, minus ? DD{S(-b.hi), S(-b.lo)} : b);
    return out(DD{S(S(2) * d.hi), S(S(2) * d.lo)});
  };
  const DD wwxx = add(ww, xx), yyzz = add(yy, zz), wwyy = add(ww, yy), xxzz = add(xx, zz);
  const DD wwzz = add(ww, zz), xxyy = add(xx, yy);
  return {{{out(sub(wwxx, yyzz)), twice(xy, wz, true), twice(xz, wy, false)},
           {twice(xy, wz, false), out(sub(wwyy, xxzz)), twice(yz, wx, true)},
           {twice(xz, wy, true), twice(yz, wx, false), out(sub(wwzz, xxyy))}}};
}

}  // namespace detail

// Axis-angle → unit quaternion (C16): (cos(θ/2), sin(θ/2) n), n the normalized axis.
// Throws invalid_rotation for a non-finite input or a zero axis with a non-zero angle.
template <Scalar S>
inline Quaternion<S> to_quaternion(const AxisAngle<S>& a) {
  const Vec3<S> n = detail::unit_axis(a, "to_quaternion(AxisAngle)");
  return from_axis_angle_unit(n, a.angle);
}

// Quaternion (any non-zero q, not only unit) → axis-angle with the angle in [0, π]:
// q and −q are the same rotation, so take the sign with w ≥ 0; then
// angle = 2·atan2(|V|, w) ∈ [0, π], axis = V/|V|. Exact for quarter and half turns.
// Throws invalid_rotation for a zero or non-finite q.
template <Scalar S>
inline AxisAngle<S> to_axis_angle(const Quaternion<S>& q) {
  using std::atan2;
  detail::require_finite_nonzero(q, "to_axis_angle(Quaternion)");
  const Quaternion<S> p = q.w < S(0) ? -q : q;  // the representative with w ≥ 0: angle ≤ π
  const Vec3<S> v = p.vec();
  const S n = norm(v);
  if (n == S(0)) return {{S(1), S(0), S(0)}, S(0)};  // the identity: no axis, (1,0,0) by convention
  return {v / n, S(S(2) * S(atan2(n, p.w)))};
}

// Quaternion → rotation vector: v = (2·atan2(|V|, w)/|V|) V with w ≥ 0, |v| ∈ [0, π].
// The factor 2·atan2(|V|, w)/|V| → 2/w as |V| → 0 with full relative accuracy, so a rotation
// vector of 1e-300 comes out with all its digits. Throws for a zero or non-finite q.
template <Scalar S>
inline RotationVector<S> to_rotation_vector(const Quaternion<S>& q) {
  using std::atan2;
  detail::require_finite_nonzero(q, "to_rotation_vector(Quaternion)");
  const Quaternion<S> p = q.w < S(0) ? -q : q;  // w ≥ 0: the shorter of the two angles
  const Vec3<S> v = p.vec();
  const S n = norm(v);
  if (n == S(0)) return {{S(0), S(0), S(0)}};  // the identity (the factor's limit 2/w times 0)
  if constexpr (detail::dd::is_binary64_v<S>) {
    // The plain factor's ≈ 3.5u relative error (quaternion_exp.hpp, atan2_over_norm_dd) is
    // an absolute rotation error of θ · 3.5u: up to 11u at θ ≈ π, against a floor of 2.78u
    // (the rounding of three components of size ~π). Below θ = 2·atan(1/4) ≈ 0.49 (|V| <
    // w/4) it stays under 1.8u, so the double-double factor is paid for only above.
    detail::dd::DDT<S> kk;
    S ks;  // 1 here: |V| > w/4 ≥ 0 is never the tiny |V| with w < 0 that needs a scale
    if (n > S(p.w * S(0.25)) && detail::atan2_over_norm_dd(p.w, v.x, v.y, v.z, kk, ks)) {
      kk = {S(S(S(2) * ks) * kk.hi), S(S(S(2) * ks) * kk.lo)};
      return {{detail::mul_round(kk, v.x), detail::mul_round(kk, v.y), detail::mul_round(kk, v.z)}};
    }
  } else if constexpr (std::is_same_v<S, float>) {
    // float: the plain formula in double (≈ 3.5 · 2^-53 relative), rounded once to float.
    const double nd = norm(Vec3<double>{v.x, v.y, v.z});
    const double kd = 2.0 * std::atan2(nd, double(p.w)) / nd;
    return {{float(kd * double(v.x)), float(kd * double(v.y)), float(kd * double(v.z))}};
  }
  const S k = S(S(2) * S(atan2(n, p.w)) / n);
  return {k * v};
}

// Rotation vector → unit quaternion: (cos(θ/2), (sin(θ/2)/θ) v), θ = |v|.
// Throws invalid_rotation for a non-finite v.
template <Scalar S>
inline Quaternion<S> to_quaternion(const RotationVector<S>& r) {
  using std::cos;
  using std::sin;
  detail::require_finite(r.v, "to_quaternion(RotationVector)", "rotation vector");
  const S theta = norm(r.v);
  if constexpr (detail::dd::is_binary64_v<S>) {
    // The plain formula's error (7.45u near π against a floor of 1.54u: the ~1.5u of |v| is
    // up to 5u of angle, see cos_sinc_dd) scales with θ; below θ = ½ it is under ~1.1u, so
    // the double-double is paid for only above.
    detail::dd::DDT<S> c, k;
    if (theta > S(0.5) && detail::cos_sinc_dd(r.v.x, r.v.y, r.v.z, S(0.5), c, k))
      return {c.hi, detail::mul_round(k, r.v.x), detail::mul_round(k, r.v.y), detail::mul_round(k, r.v.z)};
  } else if constexpr (std::is_same_v<S, float>) {
    // float: the plain formula in double (a few 2^-53), rounded once to float.
    const Quaternion<double> qd = to_quaternion(RotationVector<double>{{r.v.x, r.v.y, r.v.z}});
    return {float(qd.w), float(qd.x), float(qd.y), float(qd.z)};
  }
  const S h = theta / S(2);
  const S k = S(detail::sinc(h) / S(2));  // sin(θ/2)/θ, ½ when θ/2 underflows to 0
  return {S(cos(h)), S(k * r.v.x), S(k * r.v.y), S(k * r.v.z)};
}

// Axis-angle → rotation matrix by Rodrigues' formula as the lecture writes it (O. Rodrigues,
// "Des lois géométriques qui régissent les déplacements d'un système solide", 1840):
//   R = I + sin θ K + (1 − cos θ) K²,  K v = n × v,
// with 1 − cos θ = 2 sin²(θ/2) (no cancellation at small θ). Kept for the lecture and the
// operation counts; to_matrix(AxisAngle) below is more accurate: the diagonal 1 − b(n_j² +
// n_k²) with b up to 2 cancels near the half turn, and measured in double against MPFR-256
// over 20000 axes and angles (a quarter of them within 1e-8 of π, a quarter below 1e-8)
// this form's worst entry is 11.8u against 4.0u through the quaternion.
template <Scalar S>
inline Mat3<S> to_matrix_rodrigues(const AxisAngle<S>& a) {
  using std::sin;
  const Vec3<S> n = detail::unit_axis(a, "to_matrix_rodrigues(AxisAngle)");
  const S sh = sin(S(a.angle / S(2)));
  return detail::rodrigues(n, S(sin(a.angle)), S(S(2) * sh * sh));
}

// Axis-angle → rotation matrix: through the unit quaternion (cos(θ/2), sin(θ/2) n) and
// Reynolds' full-diagonal quaternion → matrix form (to_matrix(Quaternion) above), the same
// rotation as Rodrigues' formula with a smaller error (4.0u against 11.8u, see above).
template <Scalar S>
inline Mat3<S> to_matrix(const AxisAngle<S>& a) {
  if constexpr (detail::dd::is_binary64_v<S>) {
    // Measured 3.19u (uniform) against a floor of 0.70u: the rounded axis n = a/|a| (~1u),
    // the rounded quaternion and to_matrix's own error add. Here n is never rounded:
    // q = (cos θ/2, (sin(θ/2)/|a|) a) with |a| the double-double root of exact squares, and
    // the matrix is formed from it in double-double (matrix_dd). Below θ = ½ the plain path
    // stays under ~0.4u (its errors scale with sin θ and 1 − cos θ), so the double-double is
    // paid for only above.
    using std::abs;
    using std::cos;
    using std::sin;
    using DD = detail::dd::DDT<S>;
    const Vec3<S>& u = a.axis;
    S m = abs(u.x);
    if (abs(u.y) > m) m = abs(u.y);
    if (abs(u.z) > m) m = abs(u.z);
    if (abs(a.angle) > S(0.5) && abs(a.angle) <= S(8) && detail::dd::in_range(m)) {
      const DD na = detail::dd::sqrt(detail::dd::sum_of_squares(u.x, u.y, u.z));
      const S h = a.angle / S(2);
      const S sh = sin(h), ch = cos(h);
      return detail::matrix_dd(DD{ch, S(0)}, detail::dd::div(DD{sh, S(0)}, na), u);
    }
  }
  const Vec3<S> n = detail::unit_axis(a, "to_matrix(AxisAngle)");
  return to_matrix(from_axis_angle_unit(n, a.angle));
}

// Rotation vector → rotation matrix, Rodrigues in terms of v = θ n (K_v v' = v × v'):
//   R = I + (sin θ/θ) K_v + ((1 − cos θ)/θ²) K_v²,  (1 − cos θ)/θ² = ½ (sin(θ/2)/(θ/2))².
// Both factors have finite limits (1 and ½) taken at θ = 0. As for the axis-angle, the
// library's to_matrix(RotationVector) goes through the quaternion instead (more accurate).
template <Scalar S>
inline Mat3<S> to_matrix_rodrigues(const RotationVector<S>& r) {
  detail::require_finite(r.v, "to_matrix_rodrigues(RotationVector)", "rotation vector");
  const S theta = norm(r.v);
  return detail::rodrigues(r.v, detail::sinc(theta), detail::one_minus_cos_over_sq(theta));
}

// Rotation vector → rotation matrix through the quaternion (cos(θ/2), (sin(θ/2)/θ) v).
template <Scalar S>
inline Mat3<S> to_matrix(const RotationVector<S>& r) {
  detail::require_finite(r.v, "to_matrix(RotationVector)", "rotation vector");
  if constexpr (detail::dd::is_binary64_v<S>) {
    // As to_matrix(AxisAngle): 7.45u near π through the rounded quaternion (the rounded |v|,
    // the rounded quaternion, to_matrix's own error), floor 0.74u; the double-double
    // quaternion of cos_sinc_dd goes into matrix_dd unrounded, for θ > ½ (below, the plain
    // path's error scales with θ and stays under ~0.4u).
    detail::dd::DDT<S> c, k;
    if (norm(r.v) > S(0.5) && detail::cos_sinc_dd(r.v.x, r.v.y, r.v.z, S(0.5), c, k))
      return detail::matrix_dd(c, k, r.v);
  }
  return to_matrix(to_quaternion(r));
}

namespace detail {
// Matrix → axis-angle in double without rounding the quaternion. The axis and the angle do
// not depend on the quaternion's scale, so Shepperd's pivot row p = 4 q_k q (row k of 4 q qᵀ,
// see to_quaternion) serves as the quaternion itself; its entries are sums of two or four
// matrix entries, exact as double-doubles (TwoSum). Then |V| is a double-double root of exact
// squares, the angle 2·atan2(|V|, w) a double-double atan (double_double.hpp) and the axis
// V/|V| a double-double quotient, each rounded once. Why: through the rounded quaternion
// (to_quaternion's 3.1u of rotation) and to_axis_angle(Quaternion) the result reached 5.15u
// over 10^6 uniform rotations (studies/accuracy, matrix_to_axis_angle), against a floor of
// 2.44u; this is at the floor (2.44u over 3·10^5 in a harness, every regime). false where
// |V| < 2^-450 (a rotation by less than ~2^-449: the caller takes the quaternion route,
// accurate there) or an entry is out of the double-double range.
template <class S>
inline bool to_axis_angle_dd(const Mat3<S>& r, AxisAngle<S>& out) {
  namespace dd = detail::dd;
  using std::abs;
  const S m00 = r.m[0][0], m11 = r.m[1][1], m22 = r.m[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(abs(r.m[i][j]) <= S(0x1p450))) return false;
  const S t0 = S(S(1) + m00 + m11 + m22), t1 = S(S(1) + m00 - m11 - m22),
          t2 = S(S(1) - m00 + m11 - m22), t3 = S(S(1) - m00 - m11 + m22);
  S tk;
  const int k = largest_pivot(t0, t1, t2, t3, tk);
  // t_k = ((1 + a) + b) + c with row k's signs, exactly (as in to_quaternion).
  static constexpr double plus_minus[2] = {1.0, -1.0};
  const unsigned hi_bit = unsigned(k) >> 1, lo_bit = unsigned(k) & 1;
  const dd::DDT<S> s1 = dd::two_sum(S(1), S(S(plus_minus[hi_bit]) * m00));
  const dd::DDT<S> s2 = dd::two_sum(s1.hi, S(S(plus_minus[lo_bit]) * m11));
  const dd::DDT<S> s3 = dd::two_sum(s2.hi, S(S(plus_minus[hi_bit ^ lo_bit]) * m22));
  const dd::DDT<S> t = dd::fast_two_sum(s3.hi, S(S(s1.lo + s2.lo) + s3.lo));
  const dd::DDT<S> dx = dd::two_sum(r.m[2][1], S(-r.m[1][2])), dy = dd::two_sum(r.m[0][2], S(-r.m[2][0])),
                   dz = dd::two_sum(r.m[1][0], S(-r.m[0][1]));
  const dd::DDT<S> sxy = dd::two_sum(r.m[0][1], r.m[1][0]), sxz = dd::two_sum(r.m[0][2], r.m[2][0]),
                   syz = dd::two_sum(r.m[1][2], r.m[2][1]);
  const dd::DDT<S> rows[4][4] = {{t, dx, dy, dz}, {dx, t, sxy, sxz}, {dy, sxy, t, syz}, {dz, sxz, syz, t}};
  dd::DDT<S> w = rows[k][0], x = rows[k][1], y = rows[k][2], z = rows[k][3];
  if (w.hi < S(0)) {  // the representative with w ≥ 0: angle ≤ π
    w = {S(-w.hi), S(-w.lo)};
    x = {S(-x.hi), S(-x.lo)};
    y = {S(-y.hi), S(-y.lo)};
    z = {S(-z.hi), S(-z.lo)};
  }
  S m = abs(x.hi);
  if (abs(y.hi) > m) m = abs(y.hi);
  if (abs(z.hi) > m) m = abs(z.hi);
  if (!dd::in_range(m)) return false;
  const dd::DDT<S> n = dd::norm(x, y, z);
  const dd::DDT<S> phi = n.hi <= w.hi ? dd::atan(dd::div(n, w)) : dd::sub(dd::pi_over_2<S>(), dd::atan(dd::div(w, n)));
  out = {{dd::div(x, n).hi, dd::div(y, n).hi, dd::div(z, n).hi}, S(S(2) * phi.hi)};
  return true;
}
}  // namespace detail

// Matrix → axis-angle. double: from Shepperd's pivot row in double-double
// (detail::to_axis_angle_dd); other scalars, and double where that path declines: Shepperd's
// quaternion (to_quaternion above, w ≥ 0), then the quaternion's axis-angle. The matrix is
// assumed to be a rotation (check it with require_rotation, orthonormalize.hpp); entries must
// be finite.
template <Scalar S>
inline AxisAngle<S> to_axis_angle(const Mat3<S>& r) {
  detail::require_finite(r, "to_axis_angle(Mat3)");
  if constexpr (detail::dd::is_binary64_v<S>) {
    AxisAngle<S> a;
    if (detail::to_axis_angle_dd(r, a)) return a;
  }
  return to_axis_angle(to_quaternion(r));
}

// Matrix → rotation vector, through Shepperd's quaternion as above.
template <Scalar S>
inline RotationVector<S> to_rotation_vector(const Mat3<S>& r) {
  detail::require_finite(r, "to_rotation_vector(Mat3)");
  return to_rotation_vector(to_quaternion(r));
}

// Rotation vector → axis-angle: axis v/|v|, angle |v|. A vector longer than π is the same
// rotation as a shorter one about the opposite axis; it is reduced through the quaternion
// so that the angle is in [0, π] as for every conversion. v = 0 gives axis (1, 0, 0).
template <Scalar S>
inline AxisAngle<S> to_axis_angle(const RotationVector<S>& r) {
  detail::require_finite(r.v, "to_axis_angle(RotationVector)", "rotation vector");
  const S theta = norm(r.v);
  if (theta == S(0)) return {{S(1), S(0), S(0)}, S(0)};  // the identity, arbitrary axis
  if (theta > pi<S>()) return to_axis_angle(to_quaternion(r));  // reduce to [0, π]
  return {r.v / theta, theta};
}

// Axis-angle → rotation vector: angle · n (n the normalized axis). Angles outside [−π, π]
// are reduced through the quaternion so that |v| ≤ π.
template <Scalar S>
inline RotationVector<S> to_rotation_vector(const AxisAngle<S>& a) {
  using std::abs;
  const Vec3<S> n = detail::unit_axis(a, "to_rotation_vector(AxisAngle)");
  if (abs(a.angle) > pi<S>()) return to_rotation_vector(from_axis_angle_unit(n, a.angle));
  return {a.angle * n};
}

namespace detail {
// Rodrigues' formula as it is usually written, using n × (n × v) = n (n·v) − v:
//   v' = v cos θ + (n × v) sin θ + n (n·v)(1 − cos θ) = v + sin θ (n × v) + 2 sin²(θ/2) n × (n × v),
// in plain arithmetic, the axis renormalized first: rotate(AxisAngle, v) for the scalars
// other than double and float, and for inputs out of the compensated range. It reaches ~10u
// near the half turn in double; the lecture's operation counts (C25) are this form's.
template <Scalar S>
inline Vec3<S> rotate_rodrigues_plain(const AxisAngle<S>& a, const Vec3<S>& v) {
  using std::cos;
  using std::sin;
  const Vec3<S> n = detail::unit_axis(a, "rotate(AxisAngle)");
  // sin θ = 2 sin(θ/2) cos(θ/2): one sincos of θ/2 instead of two sines (1.5u relative on
  // sin θ instead of 0.5u; the error of this function is the nested cross product's, ~12u
  // near π, studies/accuracy).
  const S h = S(a.angle / S(2));
  const S sh = sin(h), ch = cos(h);
  const Vec3<S> nv = cross(n, v);
  return v + S(S(2) * sh * ch) * nv + S(S(2) * sh * sh) * cross(n, nv);
}
}  // namespace detail

// Rotate v by an axis-angle (Rodrigues' rotation). In double, Rodrigues' formula is evaluated
// with compensated arithmetic (compensated.hpp, rodrigues): within 1.5u of the exact rotation
// about the normalized axis, where the plain form above reaches ~10u near the half turn
// (studies/accuracy, rotate_rodrigues), at about 2.5 times its cost (studies/bench,
// axis_angle_rotate). An axis with |axis|² within 2^-30 of 1 is used as it is, its
// normalization carried to first order; another is normalized first (its rounding, ≤ 1u of
// direction, then adds to the error). float takes the plain form in double. Other scalars, and inputs
// out of range, take the plain form. Throws invalid_rotation for a non-finite axis or angle,
// or a zero axis with a non-zero angle.
template <Scalar S>
inline Vec3<S> rotate(const AxisAngle<S>& a, const Vec3<S>& v) {
  if constexpr (std::is_same_v<S, float>) {
    // The plain form in double: its ~10u of double is 2^-25 of float's u.
    const Vec3<double> r = detail::rotate_rodrigues_plain(AxisAngle<double>{{a.axis.x, a.axis.y, a.axis.z}, a.angle},
                                                          Vec3<double>{v.x, v.y, v.z});
    return {float(r.x), float(r.y), float(r.z)};
  } else if constexpr (detail::dd::is_binary64_v<S>) {
    namespace c = detail::compensated;
    using std::abs;
    const S mn = detail::max_abs(a.axis), mv = detail::max_abs(v);
    if (is_finite(a.angle) && detail::dd::in_range(mn) && c::in_range(S(1), mv)) {
      const detail::dd::DDT<S> nn = detail::dd::sum_of_squares(a.axis.x, a.axis.y, a.axis.z);
      const S delta = S(S(nn.hi - S(1)) + nn.lo);  // nn.hi − 1 exact near 1 (Sterbenz)
      if (abs(delta) <= S(0x1p-30)) return c::rodrigues(a.axis, a.angle, delta, v);
      const Vec3<S> n = detail::unit_axis(a, "rotate(AxisAngle)");  // |n|² − 1 now ~u
      const detail::dd::DDT<S> n2 = detail::dd::sum_of_squares(n.x, n.y, n.z);
      return c::rodrigues(n, a.angle, S(S(n2.hi - S(1)) + n2.lo), v);
    }
  }
  return detail::rotate_rodrigues_plain(a, v);
}

// Rotate v by a rotation vector (through its axis-angle).
template <Scalar S>
inline Vec3<S> rotate(const RotationVector<S>& r, const Vec3<S>& v) {
  return rotate(to_axis_angle(r), v);
}

// compose(a, b): b first, then a (C17). Axis-angles and rotation vectors do not compose in
// closed form; the product is taken in quaternions (exact algebra, 16 mul + 12 add) and
// converted back (angle in [0, π]).
template <Scalar S>
inline AxisAngle<S> compose(const AxisAngle<S>& a, const AxisAngle<S>& b) {
  return to_axis_angle(Quaternion<S>(to_quaternion(a) * to_quaternion(b)));
}

template <Scalar S>
inline RotationVector<S> compose(const RotationVector<S>& a, const RotationVector<S>& b) {
  return to_rotation_vector(Quaternion<S>(to_quaternion(a) * to_quaternion(b)));
}

// The inverse rotation: the same angle about the opposite axis (keeps the angle in [0, π]).
template <Scalar S>
inline AxisAngle<S> inverse(const AxisAngle<S>& a) {
  return {-a.axis, a.angle};
}

template <Scalar S>
inline RotationVector<S> inverse(const RotationVector<S>& r) {
  return {-r.v};
}

}  // namespace rot

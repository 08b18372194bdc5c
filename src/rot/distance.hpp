// Distances between rotations: the geodesic angle, accurate relative to the angle itself.
// See conventions.hpp for the library's conventions.
//
// Why not the usual formulas: 2·acos(|q0·q1|) cannot resolve angles below √(2u) (1.5e-8 in
// double), and even 2·atan2(|q0 − q1|, |q0 + q1|) loses relative accuracy like u/θ once the
// inputs are not exactly unit (they never are after rounding): q and (1 + ε) q are the same
// rotation at a distance of about ε. Eigen's angularDistance, glm and scipy lose ~2u/θ
// (issue 3). Here the angle is that of the relative rotation p = q0* q1,
//   θ = 2·atan2(|vec p|, |w p|),
// which is invariant under scaling of q0 and q1 (so non-unit inputs are the rotations of
// q0/|q0| and q1/|q1|, exactly), and whose vector part
//   vec p = w0 V1 − w1 V0 − V0 × V1,
// a sum of products that cancels down to ~θ, is computed by a compensated dot product
// (Ogita, Rump & Oishi, "Accurate sum and dot product", SIAM J. Sci. Comput. 2005, Dot2):
// as accurate as if computed in twice the working precision, then rounded once, so its
// relative error is u + O(cond · u²), cond ≈ 1/θ. The result is accurate to a few u
// relative to θ down to θ ≈ u (measured in src/tests/distance_test.cpp against MPFR-256).
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "convert.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "scalar.hpp"
#include "vec3.hpp"

namespace rot {

namespace detail {

// Error-free transformations: s + e = a + b exactly (Knuth's TwoSum) and p + e = a·b
// exactly (TwoProduct; Ogita, Rump & Oishi 2005). TwoProduct uses the FMA for the built-in
// types, whose std::fma is correctly rounded. For every other type it uses Dekker's
// splitting (T. J. Dekker, "A floating-point technique for extending the available
// precision", Numer. Math. 1971), which needs only round-to-nearest in base 2: Boost's
// cpp_bin_float has an fma that rounds twice (measured: 1000 of 1000 products inexact),
// which would silently turn Dot2 into a plain dot product. (a and b by value: callers pass
// s as a.)
template <Scalar S>
void two_sum(const S a, const S b, S& s, S& e) {
  s = S(a + b);
  const S bb = S(s - a);
  e = S(S(a - S(s - bb)) + S(b - bb));
}

// Veltkamp's splitting constant 2^⌈p/2⌉ + 1 for p significand bits.
template <Scalar S>
const S& dekker_split_factor() {
  static const S factor = [] {
    S f(1);
    for (int i = 0; i < (std::numeric_limits<S>::digits + 1) / 2; ++i) f = S(f * S(2));
    return S(f + S(1));
  }();
  return factor;
}

template <Scalar S>
void two_prod(const S a, const S b, S& p, S& e) {
  p = S(a * b);
  if constexpr (std::is_floating_point_v<S>) {
    e = fused_mul_add(a, b, S(-p));
  } else {
    const S& f = dekker_split_factor<S>();
    const S ca = S(f * a), cb = S(f * b);
    const S ah = S(ca - S(ca - a)), al = S(a - ah);
    const S bh = S(cb - S(cb - b)), bl = S(b - bh);
    e = S(S(S(S(ah * bh) - p) + S(ah * bl)) + S(S(al * bh)) + S(al * bl));
  }
}

// Σ a[i]·b[i] by Dot2 (Ogita, Rump & Oishi 2005, Algorithm 5.3): the result is as accurate
// as the plain dot product evaluated in twice the precision and rounded.
// Dot2's loop: p the rounded sum of the products, s the sum of every error term; the dot
// product in twice the precision is p + s.
template <Scalar S, int N>
void dot2_sums(const S (&a)[N], const S (&b)[N], S& p, S& s) {
  S h, r, q;
  two_prod(a[0], b[0], p, s);
  for (int i = 1; i < N; ++i) {
    two_prod(a[i], b[i], h, r);
    two_sum(p, h, p, q);
    s = S(s + S(q + r));
  }
}

template <Scalar S, int N>
S dot2(const S (&a)[N], const S (&b)[N]) {
  S p, s;
  detail::dot2_sums(a, b, p, s);
  return S(p + s);
}

}  // namespace detail

// The vector part and the scalar part of q0* q1, each by a compensated dot product.
template <Scalar S>
Quaternion<S> accurate_relative_rotation(const Quaternion<S>& q0, const Quaternion<S>& q1) {
  // q0* q1 = (w0 w1 + V0·V1,  w0 V1 − w1 V0 − V0 × V1)
  const S aw[4] = {q0.w, q0.x, q0.y, q0.z}, bw[4] = {q1.w, q1.x, q1.y, q1.z};
  const S ax[4] = {q0.w, S(-q1.w), S(-q0.y), q0.z}, bx[4] = {q1.x, q0.x, q1.z, q1.y};
  const S ay[4] = {q0.w, S(-q1.w), S(-q0.z), q0.x}, by[4] = {q1.y, q0.y, q1.x, q1.z};
  const S az[4] = {q0.w, S(-q1.w), S(-q0.x), q0.y}, bz[4] = {q1.z, q0.z, q1.y, q1.x};
  return {detail::dot2(aw, bw), detail::dot2(ax, bx), detail::dot2(ay, by), detail::dot2(az, bz)};
}

namespace detail {
// Dot2 as above, its result split into the rounded value (dot2's, bit for bit) and the
// rounding error of that last sum: hi + lo is the twice-the-precision dot product.
template <Scalar S, int N>
dd::DDT<S> dot2_pair(const S (&a)[N], const S (&b)[N]) {
  S p, s;
  detail::dot2_sums(a, b, p, s);
  S hi, lo;
  two_sum(p, s, hi, lo);
  return {hi, lo};
}
}  // namespace detail

// The rotation angle of q in [0, π]: 2·atan2(|V|, |w|) (q ≡ −q; scale-invariant, q need not
// be unit). Throws invalid_rotation for a zero or non-finite q.
template <Scalar S>
S rotation_angle(const Quaternion<S>& q) {
  using std::abs;
  using std::atan2;
  detail::require_finite_nonzero(q, "rotation_angle(Quaternion)");
  return S(S(2) * S(atan2(norm(q.vec()), S(abs(q.w)))));
}

// The geodesic distance between the rotations of q0 and q1 in [0, π] (q ≡ −q): the angle of
// q0* q1, computed accurately (see the header comment). Taking |w| of the relative rotation
// is the choice of the closer of ±q1. Throws invalid_rotation for a zero or non-finite input.
template <Scalar S>
S angular_distance(const Quaternion<S>& q0, const Quaternion<S>& q1) {
  detail::require_finite_nonzero(q0, "angular_distance");
  detail::require_finite_nonzero(q1, "angular_distance");
  if constexpr (detail::dd::is_binary64_v<S>) {
    // |vec p| from the double-double components of p (Dot2 before its last rounding), its
    // squares exact and its root a double-double (double_double.hpp): |vec p| rounded once.
    // The plain norm (vec3.hpp, ~1.5u relative) and the rounding of each component cost up
    // to 2.4u of angle beyond atan2's own (measured at 10^6 inputs: 4.40u against a floor of
    // 2u, studies/accuracy, angular_distance_quaternion). Outside the double-double range
    // (a distance below 2^-450, where the error is relative and the plain path is already
    // accurate) the plain path below.
    using std::abs;
    using std::atan2;
    const S aw[4] = {q0.w, q0.x, q0.y, q0.z}, bw[4] = {q1.w, q1.x, q1.y, q1.z};
    const S ax[4] = {q0.w, S(-q1.w), S(-q0.y), q0.z}, bx[4] = {q1.x, q0.x, q1.z, q1.y};
    const S ay[4] = {q0.w, S(-q1.w), S(-q0.z), q0.x}, by[4] = {q1.y, q0.y, q1.x, q1.z};
    const S az[4] = {q0.w, S(-q1.w), S(-q0.x), q0.y}, bz[4] = {q1.z, q0.z, q1.y, q1.x};
    const detail::dd::DDT<S> x = detail::dot2_pair(ax, bx), y = detail::dot2_pair(ay, by), z = detail::dot2_pair(az, bz);
    S m = abs(x.hi);
    if (abs(y.hi) > m) m = abs(y.hi);
    if (abs(z.hi) > m) m = abs(z.hi);
    if (detail::dd::in_range(m)) {
      const detail::dd::DDT<S> n = detail::dd::norm(x, y, z);
      return S(S(2) * S(atan2(n.hi, S(abs(detail::dot2(aw, bw))))));
    }
  }
  return rotation_angle(accurate_relative_rotation(q0, q1));
}

// The rotation angle of a rotation matrix in [0, π]: with a = (R₂₁ − R₁₂, R₀₂ − R₂₀,
// R₁₀ − R₀₁) = 2 sin θ n and c = tr R − 1 = 2 cos θ, θ = atan2(|a|, c). Both are read off
// entries directly (no acos of the trace, which loses half the digits near 0 and π).
template <Scalar S>
S rotation_angle(const Mat3<S>& r) {
  using std::atan2;
  detail::require_finite(r, "rotation_angle(Mat3)");
  const Vec3<S> a{S(r.m[2][1] - r.m[1][2]), S(r.m[0][2] - r.m[2][0]), S(r.m[1][0] - r.m[0][1])};
  const S c = S(S(r.m[0][0] + r.m[1][1]) + S(r.m[2][2] - S(1)));
  return atan2(norm(a), c);  // both sides carry the factor 2: atan2(2 sin θ, 2 cos θ)
}

// The geodesic distance between two rotation matrices: the angle of M = R0ᵀ R1, with the
// skew part 2 sin θ n (each component a 6-term sum of products) and 2 cos θ = tr M − 1 (a
// 9-term sum minus 1) computed by compensated dot products, so that close rotations keep
// their relative accuracy (the rounded product R0ᵀ R1 alone would leave an absolute error
// of ~u in sin θ, a relative error of u/θ).
template <Scalar S>
S angular_distance(const Mat3<S>& r0, const Mat3<S>& r1) {
  using std::atan2;
  detail::require_finite(r0, "angular_distance");
  detail::require_finite(r1, "angular_distance");
  // M_ij = Σ_k r0[k][i] r1[k][j]; a_x = M21 − M12, a_y = M02 − M20, a_z = M10 − M01.
  auto skew = [&](int i, int j) {
    // Terms in cancelling pairs (r0_ki r1_kj, −r0_kj r1_ki): for r0 = r1 each pair cancels
    // exactly in Dot2, so the distance of a matrix to itself is exactly 0 (Dot2 is accurate
    // to u² of Σ|terms|, not exact, for other orders).
    const S a[6] = {r0.m[0][i], S(-r0.m[0][j]), r0.m[1][i], S(-r0.m[1][j]), r0.m[2][i], S(-r0.m[2][j])};
    const S b[6] = {r1.m[0][j], r1.m[0][i], r1.m[1][j], r1.m[1][i], r1.m[2][j], r1.m[2][i]};
    return detail::dot2(a, b);
  };
  const Vec3<S> axial{skew(2, 1), skew(0, 2), skew(1, 0)};
  S a[10], b[10];
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) {
      a[3 * k + i] = r0.m[k][i];
      b[3 * k + i] = r1.m[k][i];
    }
  a[9] = S(-1);
  b[9] = S(1);
  const S c = detail::dot2(a, b);  // tr(R0ᵀ R1) − 1 = 2 cos θ
  return atan2(norm(axial), c);
}

// Whether a and b are the same rotation exactly, up to the sign of the quaternion
// (component-wise equality of a with b or −b). For a tolerance, compare angular_distance.
template <Scalar S>
bool same_rotation(const Quaternion<S>& a, const Quaternion<S>& b) {
  return a == b || a == -b;
}

}  // namespace rot

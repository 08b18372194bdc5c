// Compensated evaluation of the vector rotations for double: the formula's value as if
// computed in twice the working precision, then rounded once per component (the
// "compensated" schemes of Ogita, Rump & Oishi, "Accurate sum and dot product", SIAM J. Sci.
// Comput. 26, 2005, and Graillat, Langlois & Louvet, "Algorithms for accurate, validated and
// fast polynomial evaluation", 2009, applied to a fixed expression). Every product is split
// into its rounded value and its exact error (one FMA), every sum into its rounded value and
// its exact error (TwoSum); the errors are summed in plain arithmetic, which is accurate to
// first order, and added once at the end. The result's error is half an ulp per component
// plus O(u²) terms: within the correctly rounded floor for every input in range.
//
// Why: the plain formulas round 6–9 times per component, and near the half turn their terms
// are twice |v| and cancel, so their error reaches 6u (Giesen's form, as Eigen's q * v) or
// 10u (Rodrigues, as the library had it), against a floor of 0.84u (studies/accuracy). The
// cost is measured in studies/bench (quat_rotate, axis_angle_rotate).
//
// Bits: the FMA is the instruction where the CPU has it and libm's correctly rounded fma
// otherwise (fused_mul_add, scalar.hpp), so the result is the same on every machine.
// Templates over T so that Counted<double> (counted.hpp) runs and counts the same operations.
#pragma once

#include <cmath>

#include "scalar.hpp"
#include "vec3.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace rot::detail::compensated {

template <class T>
struct Pair {
  T hi, lo;
};

// hi + lo = a·b exactly (no underflow of the error term), one FMA.
template <class T>
inline Pair<T> exact_product(const T& a, const T& b) {
  const T p = T(a * b);
  return {p, fused_mul_add(a, b, T(-p))};
}

// hi + lo = a + b exactly (Knuth's TwoSum).
template <class T>
inline Pair<T> exact_sum(const T& a, const T& b) {
  const T s = T(a + b);
  const T bb = T(s - a);
  return {s, T(T(a - T(s - bb)) + T(b - bb))};
}

// a·b − c·d as hi + lo, to first order (two exact products, one TwoSum).
template <class T>
inline Pair<T> product_difference(const T& a, const T& b, const T& c, const T& d) {
  const Pair<T> p = compensated::exact_product(a, b), q = compensated::exact_product(c, d);
  const Pair<T> s = compensated::exact_sum(p.hi, T(-q.hi));
  return {s.hi, T(s.lo + T(p.lo - q.lo))};
}

// (a + al)(b + bl) − (c + cl)(d + dl), rounded once: the products of the rounded parts exact,
// their difference by TwoSum, the lo parts (|lo| ≤ ½ ulp of their hi) at first order.
template <class T>
inline T product_difference_rounded(const T& a, const T& al, const T& b, const T& bl, const T& c, const T& cl,
                                    const T& d, const T& dl) {
  const Pair<T> p = compensated::product_difference(a, b, c, d);
  const T first_order = T(T(T(al * b) + T(a * bl)) - T(T(cl * d) + T(c * dl)));
  return T(p.hi + T(p.lo + first_order));
}

// a × b as three pairs.
template <class T>
inline void cross_pairs(const Vec3<T>& a, const Vec3<T>& b, Pair<T> (&c)[3]) {
  c[0] = compensated::product_difference(a.y, b.z, a.z, b.y);
  c[1] = compensated::product_difference(a.z, b.x, a.x, b.z);
  c[2] = compensated::product_difference(a.x, b.y, a.y, b.x);
}

// a · b as a pair, to first order.
template <class T>
inline Pair<T> dot_pair(const Vec3<T>& a, const Vec3<T>& b) {
  const Pair<T> p0 = compensated::exact_product(a.x, b.x);
  const Pair<T> p1 = compensated::exact_product(a.y, b.y);
  const Pair<T> p2 = compensated::exact_product(a.z, b.z);
  const Pair<T> s1 = compensated::exact_sum(p0.hi, p1.hi);
  const Pair<T> s2 = compensated::exact_sum(s1.hi, p2.hi);
  return {s2.hi, T(T(s2.lo + s1.lo) + T(T(p0.lo + p1.lo) + p2.lo))};
}

// Whether the products and sums below stay finite for these magnitudes (the error terms may
// underflow for tiny inputs: then the result degrades towards the plain formula's accuracy,
// never to a NaN). Also false for a NaN or an infinity, which take the plain formula.
template <class T>
inline bool in_range(const T& max_q, const T& max_v) {
  return max_q <= T(0x1p200) && max_v <= T(0x1p600);
}

// Giesen's form v + w t + u × t, t = 2 u × v (u the vector part of q, w its scalar part),
// with every first-order rounding error carried: the value of rotate_fast's formula, rounded
// once per component.
template <class T>
inline Vec3<T> rotate_fast(const T& w, const Vec3<T>& u, const Vec3<T>& v) {
  Pair<T> t[3];
  compensated::cross_pairs(u, v, t);
  for (Pair<T>& e : t) e = {T(T(2) * e.hi), T(T(2) * e.lo)};  // exact
  const Vec3<T> th{t[0].hi, t[1].hi, t[2].hi};
  Pair<T> c[3];
  compensated::cross_pairs(u, th, c);
  // u × (th + tl) = u × th + u × tl: the second term to first order.
  c[0].lo = T(c[0].lo + T(T(u.y * t[2].lo) - T(u.z * t[1].lo)));
  c[1].lo = T(c[1].lo + T(T(u.z * t[0].lo) - T(u.x * t[2].lo)));
  c[2].lo = T(c[2].lo + T(T(u.x * t[1].lo) - T(u.y * t[0].lo)));
  const T vs[3] = {v.x, v.y, v.z};
  T r[3];
  for (int i = 0; i < 3; ++i) {
    const Pair<T> p = compensated::exact_product(w, t[i].hi);
    const T err = T(p.lo + T(w * t[i].lo));
    const Pair<T> a = compensated::exact_sum(vs[i], p.hi);
    const Pair<T> b = compensated::exact_sum(a.hi, c[i].hi);
    r[i] = T(b.hi + T(T(a.lo + b.lo) + T(err + c[i].lo)));
  }
  return {r[0], r[1], r[2]};
}

// Rodrigues' formula for an axis n with |n|² = 1 + delta (|delta| tiny: the caller checks)
// and the angle theta, in the form
//   v' = cos θ v + k n + a (n × v),  k = (1 − cos θ)(n·v)/|n|²,  a = sin θ/|n|,
// with 1/|n|² = 1 − delta and 1/|n| = 1 − delta/2 to first order, 1 − cos θ exact (TwoSum),
// and every product's and sum's error carried. What is left is libm's rounding of sin θ and
// cos θ (each ≤ ½u absolute, on orthogonal terms) and the final rounding.
template <class T>
inline Vec3<T> rodrigues(const Vec3<T>& n, const T& theta, const T& delta, const Vec3<T>& v) {
  using std::cos;
  using std::sin;
  const T s = sin(theta), c = cos(theta);
  const Pair<T> d = compensated::dot_pair(n, v);
  const Pair<T> om = compensated::exact_sum(T(1), T(-c));  // 1 − cos θ, exactly
  const Pair<T> k0 = compensated::exact_product(om.hi, d.hi);
  const T kh = k0.hi;
  const T kl = T(T(k0.lo + T(T(om.hi * d.lo) + T(om.lo * d.hi))) - T(kh * delta));
  const T al = T(T(-s * delta) / T(2));
  Pair<T> x[3];
  compensated::cross_pairs(n, v, x);
  const T vs[3] = {v.x, v.y, v.z}, ns[3] = {n.x, n.y, n.z};
  T r[3];
  for (int i = 0; i < 3; ++i) {
    const Pair<T> p1 = compensated::exact_product(c, vs[i]);
    const Pair<T> p2 = compensated::exact_product(kh, ns[i]);
    const Pair<T> p3 = compensated::exact_product(s, x[i].hi);
    const T first_order = T(T(T(kl * ns[i]) + T(s * x[i].lo)) + T(al * x[i].hi));
    const T err = T(T(p1.lo + p2.lo) + T(p3.lo + first_order));
    const Pair<T> a = compensated::exact_sum(p1.hi, p2.hi);
    const Pair<T> b = compensated::exact_sum(a.hi, p3.hi);
    r[i] = T(b.hi + T(T(a.lo + b.lo) + err));
  }
  return {r[0], r[1], r[2]};
}

// (a0·k) p + (b0·k) q for 4-vectors, as if in twice the working precision, rounded once per
// component (slerp's blend, slerp.hpp): the weights' products by k split exactly, then every
// product of a weight's rounded part by a component split exactly and every sum by TwoSum; the
// weights' error parts times the components at first order. The error is half an ulp per
// component plus O(u²) terms. Magnitudes: the products are those of the plain a·p + b·q, so
// nothing overflows that did not there; an error term that underflows only loses accuracy.
template <class T>
inline void weighted_sum(const T& a0, const T& b0, const T& k, const T (&p)[4], const T (&q)[4], T (&r)[4]) {
  const Pair<T> a = compensated::exact_product(a0, k), b = compensated::exact_product(b0, k);
  for (int i = 0; i < 4; ++i) {
    const Pair<T> x = compensated::exact_product(a.hi, p[i]), y = compensated::exact_product(b.hi, q[i]);
    const Pair<T> s = compensated::exact_sum(x.hi, y.hi);
    const T first_order = T(T(a.lo * p[i]) + T(b.lo * q[i]));
    r[i] = T(s.hi + T(T(s.lo + T(x.lo + y.lo)) + first_order));
  }
}

// The Hamilton product p·q (quaternion.hpp, C12) with each component's four products split
// exactly (one FMA each) and summed by TwoSum in pairs, the errors added once at the end:
// Ogita, Rump & Oishi's Dot2 for the four-term sums. The result is the exact product's value
// within ½ ulp per component plus γ₄²·Σ|p_i q_j| (Ogita et al., Theorem 4.3 with n = 4:
// about 16u² relative to |p||q|), so within the correctly rounded floor (studies/accuracy,
// compose_quaternion; the plain 16 multiplications and 12 additions reach 4.3u near the half
// turn). Signs are carried on q's components (negation is exact). The arrays are (w, x, y, z).
// Term i of component k is p_i · qs_i[k], qs_i the row of q below.
template <class T>
inline void hamilton(const T (&p)[4], const T (&q)[4], T (&r)[4]) {
  const T qs[4][4] = {{q[0], q[1], q[2], q[3]},
                      {T(-q[1]), q[0], T(-q[3]), q[2]},
                      {T(-q[2]), q[3], q[0], T(-q[1])},
                      {T(-q[3]), T(-q[2]), q[1], q[0]}};
  for (int k = 0; k < 4; ++k) {
    const Pair<T> t0 = compensated::exact_product(p[0], qs[0][k]), t1 = compensated::exact_product(p[1], qs[1][k]);
    const Pair<T> t2 = compensated::exact_product(p[2], qs[2][k]), t3 = compensated::exact_product(p[3], qs[3][k]);
    const Pair<T> s01 = compensated::exact_sum(t0.hi, t1.hi), s23 = compensated::exact_sum(t2.hi, t3.hi);
    const Pair<T> s = compensated::exact_sum(s01.hi, s23.hi);
    const T err = T(T(T(t0.lo + t1.lo) + T(t2.lo + t3.lo)) + T(T(s01.lo + s23.lo) + s.lo));
    r[k] = T(s.hi + err);
  }
}

// Whether hamilton's products and sums stay finite: every |p_i q_j| ≤ 2^1000 and their sums
// of four below the overflow threshold. False for a NaN or an infinity (TwoSum of an infinity
// is a NaN), which take the plain product.
template <class T>
inline bool in_product_range(const T& max_p, const T& max_q) {
  return max_p <= T(0x1p500) && max_q <= T(0x1p500);
}

#if defined(__x86_64__) && defined(__GNUC__)
// rotate_fast above for double with the three components in the lanes of one AVX register,
// where the CPU has AVX2 and FMA (asked once at start-up; rotate(q, v) takes the scalar form
// otherwise). Every lane does exactly the scalar form's operations in the same order, and the
// FMA is exact in both, and no product and sum is contracted into an FMA in either (the
// default -O2 target has no FMA instruction to contract to; the lanes forbid it), so the bits
// are the same (tested: src/tests/fast_paths_test.cpp). A build for an FMA target (-mfma,
// -march=haswell) may contract the scalar form's error terms, which moves its last bits
// there, not its accuracy.
// Why: the scalar form's ~150 flops cost 6× rotate_fast's time (studies/bench, quat_rotate);
// in lanes, a third of that.
namespace avx2 {
// The target, and no contraction of a product and a sum into an FMA (GCC contracts by default
// in C++): only the explicit FMAs below, as in the scalar form, or the bits would differ.
#define ROT_AVX2_FMA __attribute__((target("avx2,fma"), optimize("fp-contract=off")))

inline const bool available = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0 && __builtin_cpu_supports("fma") != 0;
}();

struct Lanes {
  __m256d hi, lo;
};

// (a.y, a.z, a.x, 0) and (a.z, a.x, a.y, 0).
ROT_AVX2_FMA inline __m256d yzx(__m256d a) {
  return _mm256_permute4x64_pd(a, _MM_SHUFFLE(3, 0, 2, 1));
}
ROT_AVX2_FMA inline __m256d zxy(__m256d a) {
  return _mm256_permute4x64_pd(a, _MM_SHUFFLE(3, 1, 0, 2));
}

ROT_AVX2_FMA inline Lanes exact_sum(__m256d a, __m256d b) {
  const __m256d s = _mm256_add_pd(a, b);
  const __m256d bb = _mm256_sub_pd(s, a);
  return {s, _mm256_add_pd(_mm256_sub_pd(a, _mm256_sub_pd(s, bb)), _mm256_sub_pd(b, bb))};
}

// cross_pairs: lane i is product_difference of the scalar form's component i.
ROT_AVX2_FMA inline Lanes cross_pairs(__m256d a, __m256d b) {
  const __m256d a1 = yzx(a), b1 = zxy(b), a2 = zxy(a), b2 = yzx(b);
  const __m256d p = _mm256_mul_pd(a1, b1), q = _mm256_mul_pd(a2, b2);
  const __m256d ep = _mm256_fmsub_pd(a1, b1, p), eq = _mm256_fmsub_pd(a2, b2, q);
  const Lanes s = exact_sum(p, _mm256_sub_pd(_mm256_setzero_pd(), q));
  return {s.hi, _mm256_add_pd(s.lo, _mm256_sub_pd(ep, eq))};
}

ROT_AVX2_FMA inline Vec3<double> rotate_fast(double w, const Vec3<double>& u3,
                                                                   const Vec3<double>& v3) {
  const __m256d u = _mm256_set_pd(0.0, u3.z, u3.y, u3.x), v = _mm256_set_pd(0.0, v3.z, v3.y, v3.x);
  const __m256d two = _mm256_set1_pd(2.0);
  Lanes t = avx2::cross_pairs(u, v);
  t = {_mm256_mul_pd(two, t.hi), _mm256_mul_pd(two, t.lo)};
  Lanes c = avx2::cross_pairs(u, t.hi);
  c.lo = _mm256_add_pd(c.lo, _mm256_sub_pd(_mm256_mul_pd(yzx(u), zxy(t.lo)), _mm256_mul_pd(zxy(u), yzx(t.lo))));
  const __m256d wv = _mm256_set1_pd(w);
  const __m256d p = _mm256_mul_pd(wv, t.hi);
  const __m256d err = _mm256_add_pd(_mm256_fmsub_pd(wv, t.hi, p), _mm256_mul_pd(wv, t.lo));
  const Lanes a = avx2::exact_sum(v, p);
  const Lanes b = avx2::exact_sum(a.hi, c.hi);
  const __m256d r = _mm256_add_pd(b.hi, _mm256_add_pd(_mm256_add_pd(a.lo, b.lo), _mm256_add_pd(err, c.lo)));
  alignas(32) double out[4];
  _mm256_store_pd(out, r);
  return {out[0], out[1], out[2]};
}
// weighted_sum above with the four components in the lanes, operation for operation.
ROT_AVX2_FMA inline void weighted_sum(double a0, double b0, double k, const double (&p4)[4],
                                      const double (&q4)[4], double (&r4)[4]) {
  const __m128d a0v = _mm_set_sd(a0), b0v = _mm_set_sd(b0), kv = _mm_set_sd(k);
  const __m128d ah = _mm_mul_sd(a0v, kv), bh = _mm_mul_sd(b0v, kv);
  const __m256d a_hi = _mm256_broadcastsd_pd(ah), b_hi = _mm256_broadcastsd_pd(bh);
  const __m256d a_lo = _mm256_broadcastsd_pd(_mm_fmsub_sd(a0v, kv, ah));
  const __m256d b_lo = _mm256_broadcastsd_pd(_mm_fmsub_sd(b0v, kv, bh));
  const __m256d p = _mm256_loadu_pd(p4), q = _mm256_loadu_pd(q4);
  const __m256d x = _mm256_mul_pd(a_hi, p), y = _mm256_mul_pd(b_hi, q);
  const __m256d ex = _mm256_fmsub_pd(a_hi, p, x), ey = _mm256_fmsub_pd(b_hi, q, y);
  const Lanes s = avx2::exact_sum(x, y);
  const __m256d first_order = _mm256_add_pd(_mm256_mul_pd(a_lo, p), _mm256_mul_pd(b_lo, q));
  const __m256d r = _mm256_add_pd(s.hi, _mm256_add_pd(_mm256_add_pd(s.lo, _mm256_add_pd(ex, ey)), first_order));
  _mm256_storeu_pd(r4, r);
}
// hamilton above with the four components in the lanes, operation for operation: lane k of
// the products of p_i by row i of q (permuted and signed by exact shuffles and sign flips).
// q is (w, x, y, z) in one register, p4 the four components in memory (broadcast from there).
ROT_AVX2_FMA inline __m256d hamilton_lanes(const double* p4, __m256d q) {
  const __m256d swap_pairs = _mm256_permute_pd(q, 0b0101);     // (x, w, z, y)
  const __m256d swap_halves = _mm256_permute2f128_pd(q, q, 1);  // (y, z, w, x)
  const __m256d reversed = _mm256_permute_pd(swap_halves, 0b0101);  // (z, y, x, w)
  const __m256d neg0 = _mm256_setr_pd(-0.0, 0.0, -0.0, 0.0), neg1 = _mm256_setr_pd(-0.0, 0.0, 0.0, -0.0),
                neg2 = _mm256_setr_pd(-0.0, -0.0, 0.0, 0.0);
  const __m256d b0 = q, b1 = _mm256_xor_pd(swap_pairs, neg0), b2 = _mm256_xor_pd(swap_halves, neg1),
                b3 = _mm256_xor_pd(reversed, neg2);
  const __m256d a0 = _mm256_broadcast_sd(&p4[0]), a1 = _mm256_broadcast_sd(&p4[1]), a2 = _mm256_broadcast_sd(&p4[2]),
                a3 = _mm256_broadcast_sd(&p4[3]);
  const __m256d t0 = _mm256_mul_pd(a0, b0), t1 = _mm256_mul_pd(a1, b1), t2 = _mm256_mul_pd(a2, b2),
                t3 = _mm256_mul_pd(a3, b3);
  const __m256d e0 = _mm256_fmsub_pd(a0, b0, t0), e1 = _mm256_fmsub_pd(a1, b1, t1), e2 = _mm256_fmsub_pd(a2, b2, t2),
                e3 = _mm256_fmsub_pd(a3, b3, t3);
  const Lanes s01 = avx2::exact_sum(t0, t1), s23 = avx2::exact_sum(t2, t3);
  const Lanes s = avx2::exact_sum(s01.hi, s23.hi);
  const __m256d err = _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(e0, e1), _mm256_add_pd(e2, e3)),
                                    _mm256_add_pd(_mm256_add_pd(s01.lo, s23.lo), s.lo));
  return _mm256_add_pd(s.hi, err);
}
ROT_AVX2_FMA inline void hamilton(const double (&p4)[4], const double (&q4)[4], double (&r4)[4]) {
  _mm256_storeu_pd(r4, hamilton_lanes(p4, _mm256_loadu_pd(q4)));
}
// operator*'s double path in one call, on the quaternions' own storage (p4, q4: four
// contiguous doubles w, x, y, z): in_product_range's test (every |p_i|, |q_i| ≤ 2^500, false
// for a NaN) in the lanes, then hamilton_lanes into r4. False, r4 untouched, out of range.
// Why not the arrays above: copying p and q into local arrays for the call (two 16-byte stores
// each, then a 32-byte load, which store forwarding cannot serve) and a scalar range test of
// 8 andpd, 6 maxsd and 2 comisd cost more than the kernel (studies/bench, quat_mul).
ROT_AVX2_FMA inline bool product_in_range(const double* p4, const double* q4, double* r4) {
  const __m256d q = _mm256_loadu_pd(q4), p = _mm256_loadu_pd(p4);
  const __m256d magnitude = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffff));
  const __m256d limit = _mm256_set1_pd(0x1p500);
  const __m256d ok = _mm256_and_pd(_mm256_cmp_pd(_mm256_and_pd(p, magnitude), limit, _CMP_LE_OQ),
                                   _mm256_cmp_pd(_mm256_and_pd(q, magnitude), limit, _CMP_LE_OQ));
  if (__builtin_expect(_mm256_movemask_pd(ok) != 0xF, 0)) return false;
  _mm256_storeu_pd(r4, hamilton_lanes(p4, q));
  return true;
}
#undef ROT_AVX2_FMA
}  // namespace avx2
#endif

}  // namespace rot::detail::compensated

// The fast paths of the everyday operations (issue 7, studies/bench): each one is checked
// against the plain formula it replaces or against a more precise reference, so that speed
// never changes a result beyond what its comment states.
//  * to_quaternion(Mat3) without jumps picks the same pivot and sign as Shepperd's method
//    written with branches;
//  * normalize of a float, computed in double, is correctly rounded but for double rounding;
//    of a double away from unit norm, it is q_i / √|q|² (Eigen's formula) with |q|² rounded
//    once (the additions' errors recovered), within 3u, also for |q| near the exponent limits; of a double or long double near unit norm (||q|² − 1| < √ε), it is
//    correctly rounded but within 2^-20 ulp of a tie, and so without the bias of Eigen's
//    formula there (studies/drift/README.md, "Renormalized quaternions").
#include <rot/compensated.hpp>
#include <rot/convert.hpp>
#include <rot/quaternion.hpp>
#include <rot/random.hpp>

#include <gtest/gtest.h>

#include "lecture/forms.hpp"
#include "scalar_types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>
#include <utility>

namespace {

template <class S>
rot::Quaternion<S> random_quaternion(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> c(lo, hi);
  return {S(c(rng)), S(c(rng)), S(c(rng)), S(c(rng))};
}

// Shepperd's method with branches, as the library had it before the branch-free form, with
// the library's later choice of pivot component t_k · inv (convert.hpp) in place of √t_k / 2,
// and in double its correction of the scale by the rounding error of t_k.
template <class S>
rot::Quaternion<S> shepperd_branchy(const rot::Mat3<S>& r) {
  const S m00 = r.m[0][0], m11 = r.m[1][1], m22 = r.m[2][2];
  const S t[4] = {S(1) + m00 + m11 + m22, S(1) + m00 - m11 - m22, S(1) - m00 + m11 - m22,
                  S(1) - m00 - m11 + m22};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (t[i] > t[k]) k = i;
  const S root = std::sqrt(t[k]), half = S(0.5);
  S inv = half / root, pivot = t[k] * inv;
  if constexpr (std::is_same_v<S, double>) {
    // In double, the library corrects the scale by the rounding errors of t_k's three sums
    // (convert.hpp): the exact errors by Knuth's TwoSum, written out here with the signs of
    // t[k]'s definition above.
    const S d[3] = {m00, m11, m22};
    const int sign[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    S sum = S(1), lo = S(0);
    for (int n = 0; n < 3; ++n) {
      const S a = sum, b = S(sign[k][n]) * d[n], s = a + b, bb = s - a;
      lo = n == 0 ? (a - (s - bb)) + (b - bb) : lo + ((a - (s - bb)) + (b - bb));
      sum = s;
    }
    const S rho_half = (S(2) * lo) * (inv * inv);
    inv = inv - inv * rho_half;
    pivot = pivot + pivot * rho_half;
  }
  if (k == 0)
    return {pivot, (r.m[2][1] - r.m[1][2]) * inv, (r.m[0][2] - r.m[2][0]) * inv,
            (r.m[1][0] - r.m[0][1]) * inv};
  const int i = k - 1, j = (i + 1) % 3, l = (j + 1) % 3;
  S v[3];
  v[i] = pivot;
  v[j] = (r.m[i][j] + r.m[j][i]) * inv;
  v[l] = (r.m[i][l] + r.m[l][i]) * inv;
  const S w = (r.m[l][j] - r.m[j][l]) * inv;
  if (w < S(0)) return {-w, -v[0], -v[1], -v[2]};
  return {w, v[0], v[1], v[2]};
}

template <class S>
void expect_same_bits(const rot::Quaternion<S>& a, const rot::Quaternion<S>& b, int i) {
  EXPECT_TRUE(a == b && std::signbit(a.w) == std::signbit(b.w) && std::signbit(a.x) == std::signbit(b.x) &&
              std::signbit(a.y) == std::signbit(b.y) && std::signbit(a.z) == std::signbit(b.z))
      << "input " << i << ": (" << a.w << ", " << a.x << ", " << a.y << ", " << a.z << ") against ("
      << b.w << ", " << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(FastPaths, branchFreeShepperdMatchesTheBranchyOneBitForBit) {
  std::mt19937_64 rng(11);
  for (int i = 0; i < 20000; ++i) {
    const auto q = rot::random_rotation<double>(rng);
    const auto rd = rot::to_matrix(q);
    expect_same_bits(rot::to_quaternion(rd), shepperd_branchy(rd), i);
    rot::Mat3<float> rf;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) rf.m[a][b] = float(rd.m[a][b]);
    expect_same_bits(rot::to_quaternion(rf), shepperd_branchy(rf), i);
  }
  // Half turns, with the signed zeros a hand-written matrix has: pivots x, y, z and the
  // tie-break (first of equal pivots), w = ±0 keeping the pivot's sign.
  const double n0 = -0.0;
  const rot::Mat3<double> cases[] = {
      {{{1, 0, 0}, {0, -1, 0}, {0, n0, -1}}},   // R21 − R12 = −0 − 0 = −0: w = −0
      {{{-1, 0, n0}, {0, 1, 0}, {0, 0, -1}}},   // R02 − R20 = −0
      {{{-1, 0, 0}, {n0, -1, 0}, {0, 0, 1}}},   // R10 − R01 = −0
      {{{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}},  // about (1, 1, 0)/√2: t1 = t2
  };
  for (int i = 0; i < 4; ++i) {
    expect_same_bits(rot::to_quaternion(cases[i]), shepperd_branchy(cases[i]), 1000000 + i);
    EXPECT_GE(rot::to_quaternion(cases[i]).w, 0.0);
  }
}

TEST(FastPaths, floatNormalizeIsCorrectlyRoundedButForDoubleRounding) {
  // The double computation of q_i/|q| has relative error ≤ 3·2^-53 (the sum of four exact
  // squares, the square root, the reciprocal and the product, each rounded once), 2^-28 of a
  // float ulp; rounding it to float adds ≤ ½ ulp. So every component is within ½ + 2^-27
  // ulp of the exact value (long double reference: 2^-64 relative).
  std::mt19937_64 rng(13);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const auto q = random_quaternion<float>(rng, -3, 3);
    const auto n = rot::normalize(q);
    const long double len = std::sqrt((long double)q.w * q.w + (long double)q.x * q.x +
                                      (long double)q.y * q.y + (long double)q.z * q.z);
    const float got[4] = {n.w, n.x, n.y, n.z}, in[4] = {q.w, q.x, q.y, q.z};
    for (int c = 0; c < 4; ++c) {
      const long double exact = in[c] / len;
      const float ulp = std::nextafter(std::fabs(got[c]), std::numeric_limits<float>::infinity()) - std::fabs(got[c]);
      const double err = double(std::fabs(got[c] - exact) / ulp);
      worst = std::max(worst, err);
      ASSERT_LE(err, 0.5 + std::ldexp(1.0, -27)) << "component " << c << " of input " << i;
    }
  }
  ::testing::Test::RecordProperty("worst_ulp", std::to_string(worst));
}

// |q|² of normalize's far-from-unit path (squared_norm_compensated): the three additions'
// rounding errors recovered by TwoSum, so the result is Σ fl(q_i²) rounded once, to within
// O(u²) (the e terms' own roundings): |n2 − Σ fl(q_i²)| ≤ u·Σ fl(q_i²)·(1 + 2^-40), Σ taken
// exactly in 256 bits. The plain pairwise sum, two roundings on every path, is seen to break
// that bound on the same inputs (so the check has teeth).
template <class S>
void expect_squared_norm_rounded_once() {
  using mp = rot_test::mpfr_256;
  std::mt19937_64 rng(23);
  const mp u = mp(std::ldexp(1.0, -std::numeric_limits<S>::digits));
  int plain_beyond = 0;
  for (int i = 0; i < 100000; ++i) {
    const auto q = random_quaternion<S>(rng, -3, 3);
    const S p[4] = {S(q.w * q.w), S(q.x * q.x), S(q.y * q.y), S(q.z * q.z)};
    const mp exact = mp(p[0]) + mp(p[1]) + mp(p[2]) + mp(p[3]);
    const mp bound = u * exact * mp(1 + std::ldexp(1.0, -40));
    ASSERT_LE(mp(abs(mp(rot::detail::squared_norm_compensated(q)) - exact)), bound) << i;
    const S plain = S(S(p[0] + p[1]) + S(p[2] + p[3]));
    plain_beyond += mp(abs(mp(plain) - exact)) > bound ? 1 : 0;
  }
  ::testing::Test::RecordProperty("plain_pairwise_beyond_one_rounding", std::to_string(plain_beyond));
  EXPECT_GT(plain_beyond, 0);
}

TEST(FastPaths, normalizesSquaredNormIsTheSumOfTheSquaresRoundedOnce) {
  expect_squared_norm_rounded_once<double>();
  expect_squared_norm_rounded_once<long double>();
}

TEST(FastPaths, doubleNormalizeIsScaleInvariantAndWithinItsBound) {
  // q_i / √|q|² with |q|² from squared_norm_compensated in the common case: relative error of
  // a component ≤ u (half of |q|²'s 2u) + u (the root) + u (the quotient) + O(u²) against
  // q_i/|q| in 256 bits. Scaled by a power of two (exactly) when |q|² would over- or underflow,
  // which gives the same bits as the unscaled input.
  using mp = rot_test::mpfr_256;
  std::mt19937_64 rng(17);
  const double u = std::ldexp(1.0, -53);
  for (int i = 0; i < 20000; ++i) {
    const auto q = random_quaternion<double>(rng, -3, 3);
    const rot::Quaternion<double> plain = rot::normalize(q);
    {
      const mp len = sqrt(mp(q.w) * mp(q.w) + mp(q.x) * mp(q.x) + mp(q.y) * mp(q.y) + mp(q.z) * mp(q.z));
      const double got[4] = {plain.w, plain.x, plain.y, plain.z}, in[4] = {q.w, q.x, q.y, q.z};
      for (int c = 0; c < 4; ++c) {
        if (in[c] == 0) continue;
        const mp exact = mp(in[c]) / len;
        ASSERT_LE(double(mp(abs(mp(got[c]) - exact) / abs(exact))), 3 * u * (1 + 1e-6)) << i << " component " << c;
      }
    }
    for (const int e : {-1060, -900, 600, 1000}) {  // |q|² underflows or overflows
      const rot::Quaternion<double> s{std::ldexp(q.w, e), std::ldexp(q.x, e), std::ldexp(q.y, e),
                                      std::ldexp(q.z, e)};
      if (e > -1000) {  // the scaling is exact: the same bits
        ASSERT_EQ(rot::normalize(s), plain) << i << " at 2^" << e;
        continue;
      }
      // At 2^-1060 the components are subnormal (rounded by ldexp): against the long double
      // normalization of that input, within the formula's 3u (components ≤ 1, so 3u absolute).
      const long double len = std::sqrt((long double)s.w * s.w + (long double)s.x * s.x +
                                        (long double)s.y * s.y + (long double)s.z * s.z);
      const auto n = rot::normalize(s);
      const double got[4] = {n.w, n.x, n.y, n.z}, in[4] = {s.w, s.x, s.y, s.z};
      for (int c = 0; c < 4; ++c)
        ASSERT_LE(double(std::fabs(got[c] - in[c] / len)), 3 * u + std::ldexp(1.0, -62)) << i;
    }
  }
  EXPECT_THROW((void)rot::normalize(rot::Quaternion<double>{0, 0, 0, 0}), rot::invalid_rotation);
  EXPECT_THROW((void)rot::normalize(rot::Quaternion<float>{0, 0, 0, 0}), rot::invalid_rotation);
  EXPECT_THROW((void)rot::normalize(rot::Quaternion<float>{1, std::numeric_limits<float>::infinity(), 0, 0}),
               rot::invalid_rotation);
  EXPECT_THROW((void)rot::normalize(rot::Quaternion<double>{1, 0, std::nan(""), 0}), rot::invalid_rotation);
  // Denormal but non-zero: normalized, not rejected.
  const auto d = rot::normalize(rot::Quaternion<double>{0, 0, std::numeric_limits<double>::denorm_min(), 0});
  EXPECT_EQ(d, (rot::Quaternion<double>{0, 0, 1, 0}));
  const auto f = rot::normalize(rot::Quaternion<float>{0, std::numeric_limits<float>::denorm_min(), 0, 0});
  EXPECT_EQ(f, (rot::Quaternion<float>{0, 1, 0, 0}));
}

// Near unit norm. The inputs are what a renormalized chain hands to normalize: the product of
// two unit quaternions (norm 1 ± a few u), and the same scaled by 1 + k·2^-(p/2 + 14) (k in
// ±4095, p the significand bits) to reach |q|² − 1 up to 2^-(p/2 + 1), inside the near-unit
// path's √ε. Each component is checked against q_i/|q| in 256 bits:
// within ½ ulp + 2^-20 ulp (near_unit_normalize's bound). The mean of (|n| − 1)/u over the
// products measures the bias that made renormalized chains drift: for correctly rounded
// components it is a mean of roundings whose positions within the ulp are spread, ≈ 0
// (standard error ≈ 0.3u/√M = 0.001u for M = 10^5; bound 0.02u); Eigen's formula q_i/√|q|²
// has +0.44u here (+0.48u along the drift chains: it leaves |q|² = 1 + 2u unchanged, as
// √(1 + 2u) rounds to 1) and fails it.
template <class S>
void expect_near_unit_normalize_correctly_rounded() {
  using mp = rot_test::mpfr_256;
  std::mt19937_64 rng(19);
  const int digits = std::numeric_limits<S>::digits;
  const mp u = mp(std::ldexp(1.0, -digits));
  double worst_ulp = 0;
  mp bias_new(0), bias_div(0);
  const int samples = 100000;
  for (int i = 0; i < samples; ++i) {
    const auto a = rot::random_rotation<S>(rng), b = rot::random_rotation<S>(rng);
    rot::Quaternion<S> q = rot::compose(a, b);
    const bool scaled = i % 4 == 3;
    if (scaled) {
      const S f = S(1) + S(std::ldexp(double(std::int64_t(rng() % 8191) - 4095), -(digits / 2 + 14)));
      q = {S(q.w * f), S(q.x * f), S(q.y * f), S(q.z * f)};
    }
    const auto n = rot::normalize(q);
    const mp len = sqrt(mp(q.w) * mp(q.w) + mp(q.x) * mp(q.x) + mp(q.y) * mp(q.y) + mp(q.z) * mp(q.z));
    const S got[4] = {n.w, n.x, n.y, n.z}, in[4] = {q.w, q.x, q.y, q.z};
    for (int c = 0; c < 4; ++c) {
      const mp exact = mp(in[c]) / len;
      const S mag = std::fabs(got[c]);
      const S ulp = std::nextafter(mag, std::numeric_limits<S>::infinity()) - mag;
      const double err = double(mp(abs(mp(got[c]) - exact) / mp(ulp)));
      worst_ulp = std::max(worst_ulp, err);
      ASSERT_LE(err, 0.5 + std::ldexp(1.0, -20)) << "component " << c << " of input " << i;
    }
    if (scaled) continue;
    const auto norm_of = [](const rot::Quaternion<S>& r) -> mp {
      return sqrt(mp(r.w) * mp(r.w) + mp(r.x) * mp(r.x) + mp(r.y) * mp(r.y) + mp(r.z) * mp(r.z));
    };
    using std::sqrt;
    const S d = sqrt(S(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z));
    bias_new += (norm_of(n) - 1) / u;
    bias_div += (norm_of(rot::Quaternion<S>{S(q.w / d), S(q.x / d), S(q.y / d), S(q.z / d)}) - 1) / u;
  }
  const double m = samples - samples / 4;
  const double mean_new = double(bias_new) / m, mean_div = double(bias_div) / m;
  ::testing::Test::RecordProperty("worst_ulp", std::to_string(worst_ulp));
  ::testing::Test::RecordProperty("mean_norm_change_u", std::to_string(mean_new));
  ::testing::Test::RecordProperty("mean_norm_change_u_div_sqrt", std::to_string(mean_div));
  std::printf("near-unit normalize (%d-bit): worst %.6f ulp; mean (|n| - 1)/u %.5f, q/sqrt|q|^2 %.5f\n", digits,
              worst_ulp, mean_new, mean_div);
  EXPECT_LT(std::fabs(mean_new), 0.02);
  EXPECT_GT(mean_div, 0.3);  // the measure sees the bias it is there to exclude
}

TEST(FastPaths, nearUnitNormalizeIsCorrectlyRoundedAndUnbiased) {
  expect_near_unit_normalize_correctly_rounded<double>();
  expect_near_unit_normalize_correctly_rounded<long double>();
}

}  // namespace

// rotate(q, v) in double takes the compensated fast form in AVX lanes where the CPU has AVX2
// and FMA (compensated.hpp): bit for bit the scalar compensated form, so that the result does
// not depend on the machine. Inputs at many scales and non-unit quaternions, and the value
// checked against the exact fast formula in 256-bit MPFR to within the ½ε of one rounding.
TEST(FastPaths, laneRotateMatchesTheScalarCompensatedFormBitForBit) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (!rot::detail::compensated::avx2::available) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  std::mt19937_64 rng(20261222);
  std::uniform_int_distribution<int> scale(-40, 40);
  long mismatches = 0;
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    rot::Quaternion<double> q = rot::random_rotation<double>(rng);
    if (n % 4 == 1) q = random_quaternion<double>(rng, -2.0, 2.0);  // any non-zero q
    const rot::Vec3<double> v = rot::random_unit_vector<double>(rng) * std::ldexp(1.0, scale(rng));
    const rot::Vec3<double> lanes = rot::detail::compensated::avx2::rotate_fast(q.w, q.vec(), v);
    const rot::Vec3<double> scalar = rot::detail::compensated::rotate_fast(q.w, q.vec(), v);
    if (!(lanes.x == scalar.x && lanes.y == scalar.y && lanes.z == scalar.z)) ++mismatches;
    if (n % 50 == 0) {  // the value: the exact fast formula, in 2-norm relative to its size
      using M = rot_test::mpfr_256;
      const rot::Vec3<M> e = lecture::rotate_fast(rot::Quaternion<M>{M(q.w), M(q.x), M(q.y), M(q.z)},
                                              rot::Vec3<M>{M(v.x), M(v.y), M(v.z)});
      const M dx = M(lanes.x) - e.x, dy = M(lanes.y) - e.y, dz = M(lanes.z) - e.z;
      const M rel = sqrt(dx * dx + dy * dy + dz * dz) / sqrt(e.x * e.x + e.y * e.y + e.z * e.z);
      worst = std::max(worst, double(rel) / std::numeric_limits<double>::epsilon());
    }
  }
  EXPECT_EQ(mismatches, 0);
  // One rounding per component: ≤ ½ε in 2-norm, plus second-order terms (tolerances.hpp,
  // rotate_compensated).
  EXPECT_LE(worst, 0.51);
#else
  GTEST_SKIP() << "x86-64 with GCC only";
#endif
}

// The Hamilton product in double (operator*, compose) takes the compensated product in AVX
// lanes where the CPU has AVX2 and FMA (compensated.hpp, hamilton): bit for bit the scalar
// compensated form, and within ½ε of the exact product in 2-norm relative to |p||q| = |pq|:
// Dot2 with four terms errs by ≤ u|r_k| + γ₄²Σ_i|p_i q_j| per component (Ogita, Rump & Oishi
// 2005, Theorem 4.3), Σ_i|p_i q_j| ≤ |p||q| (Cauchy–Schwarz), so the 2-norm error is
// ≤ u|pq| + 2γ₄²|p||q|, u = ε/2 and γ₄² ≈ 16u². Non-unit quaternions at many scales; out of
// range (components above 2^500, infinities) operator* is the plain product, never a NaN.
TEST(FastPaths, laneHamiltonProductMatchesTheScalarCompensatedFormBitForBit) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (!rot::detail::compensated::avx2::available) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  std::mt19937_64 rng(20261224);
  std::uniform_int_distribution<int> scale(-60, 60);
  long mismatches = 0, not_operator = 0;
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    rot::Quaternion<double> a = rot::random_rotation<double>(rng), b = rot::random_rotation<double>(rng);
    if (n % 4 == 1) a = random_quaternion<double>(rng, -2.0, 2.0) * std::ldexp(1.0, scale(rng));
    if (n % 4 == 2) b = random_quaternion<double>(rng, -2.0, 2.0) * std::ldexp(1.0, scale(rng));
    const double p[4] = {a.w, a.x, a.y, a.z}, q[4] = {b.w, b.x, b.y, b.z};
    double lanes[4], scalar[4];
    rot::detail::compensated::avx2::hamilton(p, q, lanes);
    rot::detail::compensated::hamilton(p, q, scalar);
    const rot::Quaternion<double> op = a * b;
    const double ops[4] = {op.w, op.x, op.y, op.z};
    for (int i = 0; i < 4; ++i) {
      if (!(lanes[i] == scalar[i])) ++mismatches;
      if (!(ops[i] == lanes[i])) ++not_operator;
    }
    if (n % 50 == 0) {
      using M = rot_test::mpfr_256;
      const rot::Quaternion<M> e = lecture::hamilton(rot::Quaternion<M>{M(a.w), M(a.x), M(a.y), M(a.z)},
                                                     rot::Quaternion<M>{M(b.w), M(b.x), M(b.y), M(b.z)});
      const M ea[4] = {e.w, e.x, e.y, e.z};
      M err2 = 0, ref2 = 0;
      for (int i = 0; i < 4; ++i) {
        err2 += (M(lanes[i]) - ea[i]) * (M(lanes[i]) - ea[i]);
        ref2 += ea[i] * ea[i];
      }
      worst = std::max(worst, double(sqrt(err2 / ref2)) / std::numeric_limits<double>::epsilon());
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(not_operator, 0);
  EXPECT_LE(worst, 0.51);
  // Out of the compensated range: the plain product's value, finite or infinite, not a NaN.
  const double inf = std::numeric_limits<double>::infinity();
  const rot::Quaternion<double> big{0x1p600, 1, 0, 0}, unit{0.5, 0.5, 0.5, 0.5}, with_inf{inf, 0, 0, 0};
  EXPECT_EQ(big * unit, rot::detail::hamilton_plain(big, unit));
  const rot::Quaternion<double> r = with_inf * unit;
  EXPECT_EQ(r, rot::detail::hamilton_plain(with_inf, unit));
  EXPECT_TRUE(std::isinf(r.w) && std::isinf(r.x) && std::isinf(r.y) && std::isinf(r.z));
  // The range test is in the lanes (avx2::product_in_range): each component of either factor,
  // in turn, just above 2^500 takes the plain product, at 2^500 the compensated one, and a NaN
  // in any of them gives the plain product's NaNs, where they are.
  const double above = std::nextafter(0x1p500, inf), nan = std::numeric_limits<double>::quiet_NaN();
  // Terms of one magnitude with cancellation, so that the plain and compensated products
  // differ in every case (checked: the test tells the two paths apart).
  const double y[4] = {0.37, 0.61, -0.23, 0.53};
  for (int lane = 0; lane < 4; ++lane)
    for (const bool first : {true, false}) {
      double x[4] = {0.3 * 0x1p500, -0.7 * 0x1p500, 0.11 * 0x1p500, 0.9 * 0x1p500};
      x[lane] = above;
      rot::Quaternion<double> big_q{x[0], x[1], x[2], x[3]}, other{y[0], y[1], y[2], y[3]};
      if (!first) std::swap(big_q, other);
      const rot::Quaternion<double> plain_big = rot::detail::hamilton_plain(big_q, other);
      EXPECT_EQ(big_q * other, plain_big) << lane << first;
      double c_big[4];
      first ? rot::detail::compensated::hamilton(x, y, c_big) : rot::detail::compensated::hamilton(y, x, c_big);
      EXPECT_NE(plain_big, (rot::Quaternion<double>{c_big[0], c_big[1], c_big[2], c_big[3]})) << lane << first;
      x[lane] = 0x1p500;
      double compensated[4];
      first ? rot::detail::compensated::hamilton(x, y, compensated) : rot::detail::compensated::hamilton(y, x, compensated);
      const rot::Quaternion<double> xq{x[0], x[1], x[2], x[3]}, yq{y[0], y[1], y[2], y[3]};
      EXPECT_EQ(first ? xq * yq : yq * xq, (rot::Quaternion<double>{compensated[0], compensated[1], compensated[2], compensated[3]}))
          << lane << first;
      x[lane] = nan;
      const rot::Quaternion<double> nq{x[0], x[1], x[2], x[3]};
      const rot::Quaternion<double> got = first ? nq * unit : unit * nq;
      const rot::Quaternion<double> plain = first ? rot::detail::hamilton_plain(nq, unit) : rot::detail::hamilton_plain(unit, nq);
      EXPECT_EQ(std::isnan(got.w), std::isnan(plain.w)) << lane << first;
      EXPECT_EQ(std::isnan(got.x), std::isnan(plain.x)) << lane << first;
      EXPECT_EQ(std::isnan(got.y), std::isnan(plain.y)) << lane << first;
      EXPECT_EQ(std::isnan(got.z), std::isnan(plain.z)) << lane << first;
    }
#else
  GTEST_SKIP() << "x86-64 with GCC only";
#endif
}

// slerp's compensated blend (a0·k) q0 + (b0·k) q1 in AVX lanes (compensated.hpp): bit for bit
// the scalar form, and within the ½ε of one rounding per component (relative to the blend's
// 2-norm, plus second-order terms) of the exact value in 256-bit MPFR. Weights as slerp forms
// them (two sines of parts of an angle, k up to 2^40) and non-unit 4-vectors at many scales.
TEST(FastPaths, laneSlerpBlendMatchesTheScalarCompensatedFormBitForBit) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (!rot::detail::compensated::avx2::available) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  std::mt19937_64 rng(20261223);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> scale(-40, 40);
  long mismatches = 0;
  double worst = 0;
  for (int n = 0; n < 200000; ++n) {
    const rot::Quaternion<double> q0 = random_quaternion<double>(rng, -2.0, 2.0) * std::ldexp(1.0, scale(rng));
    const rot::Quaternion<double> q1 = random_quaternion<double>(rng, -2.0, 2.0) * std::ldexp(1.0, scale(rng));
    const double omega = 1.5707963267948966 * unit(rng), t = unit(rng);
    const double a0 = std::sin((1.0 - t) * omega), b0 = (n % 2 ? -1.0 : 1.0) * std::sin(t * omega);
    const double k = std::ldexp(1.0 + unit(rng), scale(rng) / 2 + 20);
    const double p[4] = {q0.w, q0.x, q0.y, q0.z}, q[4] = {q1.w, q1.x, q1.y, q1.z};
    double lanes[4], scalar[4];
    rot::detail::compensated::avx2::weighted_sum(a0, b0, k, p, q, lanes);
    rot::detail::compensated::weighted_sum(a0, b0, k, p, q, scalar);
    for (int i = 0; i < 4; ++i)
      if (!(lanes[i] == scalar[i])) {
        ++mismatches;
        break;
      }
    if (n % 50 == 0) {
      using M = rot_test::mpfr_256;
      M err2 = 0, ref2 = 0;
      for (int i = 0; i < 4; ++i) {
        const M e = M(a0) * M(k) * M(p[i]) + M(b0) * M(k) * M(q[i]);
        err2 += (M(lanes[i]) - e) * (M(lanes[i]) - e);
        ref2 += e * e;
      }
      if (ref2 > 0) worst = std::max(worst, double(sqrt(err2 / ref2)) / std::numeric_limits<double>::epsilon());
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_LE(worst, 0.51);
#else
  GTEST_SKIP() << "x86-64 with GCC only";
#endif
}

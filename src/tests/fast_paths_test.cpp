// The fast paths of the everyday operations (issue 7, studies/bench): each one is checked
// against the plain formula it replaces or against a more precise reference, so that speed
// never changes a result beyond what its comment states.
//  * to_quaternion(Mat3) without jumps picks the same pivot and sign as Shepperd's method
//    written with branches;
//  * normalize of a float, computed in double, is correctly rounded but for double rounding;
//    of a double, it is q_i / √|q|² (Eigen's formula), also for |q| near the exponent limits.
#include <rot/convert.hpp>
#include <rot/quaternion.hpp>
#include <rot/random.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

template <class S>
rot::Quaternion<S> random_quaternion(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> c(lo, hi);
  return {S(c(rng)), S(c(rng)), S(c(rng)), S(c(rng))};
}

// Shepperd's method with branches, as the library had it before the branch-free form.
template <class S>
rot::Quaternion<S> shepperd_branchy(const rot::Mat3<S>& r) {
  const S m00 = r.m[0][0], m11 = r.m[1][1], m22 = r.m[2][2];
  const S t[4] = {S(1) + m00 + m11 + m22, S(1) + m00 - m11 - m22, S(1) - m00 + m11 - m22,
                  S(1) - m00 - m11 + m22};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (t[i] > t[k]) k = i;
  const S root = std::sqrt(t[k]), half = S(0.5), inv = half / root;
  if (k == 0)
    return {half * root, (r.m[2][1] - r.m[1][2]) * inv, (r.m[0][2] - r.m[2][0]) * inv,
            (r.m[1][0] - r.m[0][1]) * inv};
  const int i = k - 1, j = (i + 1) % 3, l = (j + 1) % 3;
  S v[3];
  v[i] = half * root;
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
  RecordProperty("worst_ulp", std::to_string(worst));
}

TEST(FastPaths, doubleNormalizeIsEigensFormulaAtEveryScale) {
  // q_i / √|q|² in the common case; scaled by a power of two (exactly) when |q|² would over-
  // or underflow, which gives the same bits as the unscaled formula on the scaled input.
  std::mt19937_64 rng(17);
  for (int i = 0; i < 20000; ++i) {
    const auto q = random_quaternion<double>(rng, -3, 3);
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    const rot::Quaternion<double> plain{q.w / n, q.x / n, q.y / n, q.z / n};
    ASSERT_EQ(rot::normalize(q), plain) << i;
    for (const int e : {-1060, -900, 600, 1000}) {  // |q|² underflows or overflows
      const rot::Quaternion<double> s{std::ldexp(q.w, e), std::ldexp(q.x, e), std::ldexp(q.y, e),
                                      std::ldexp(q.z, e)};
      if (e > -1000) {  // the scaling is exact: the same bits
        ASSERT_EQ(rot::normalize(s), plain) << i << " at 2^" << e;
        continue;
      }
      // At 2^-1060 the components are subnormal (rounded by ldexp): against the long double
      // normalization of that input, within the formula's 4u (|q|²: γ_4 = 4u relative, its
      // root 2u + u, the quotient u; components ≤ 1, so 4u absolute).
      const long double len = std::sqrt((long double)s.w * s.w + (long double)s.x * s.x +
                                        (long double)s.y * s.y + (long double)s.z * s.z);
      const auto u = rot::normalize(s);
      const double got[4] = {u.w, u.x, u.y, u.z}, in[4] = {s.w, s.x, s.y, s.z};
      for (int c = 0; c < 4; ++c)
        ASSERT_LE(double(std::fabs(got[c] - in[c] / len)), 4 * std::ldexp(1.0, -53)) << i;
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

}  // namespace

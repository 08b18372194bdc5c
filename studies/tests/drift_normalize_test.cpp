// Why renormalized quaternion chains drifted more after 5c857c4 (studies/drift/README.md,
// "Renormalized quaternions"): the error of each operation of a double chain
// q_n = normalize(q_(n−1) · s_n) (steps small:0.1, rot::random_small_rotation, the study's
// default generator), split into the products' and the normalizations' parts.
//
// Each operation's error is a rotation: for a result a of the exact b (both taken as
// rotations, a/|a| and b/|b|), e = 2·vec(â·b̂*), the small rotation vector with â = exp(e/2)·b̂
// in the world frame. Later steps multiply on the right, so they leave a left factor alone:
// to first order the chain's final error is the plain sum Σ e_n of every operation's e. If
// the e_n were independent with mean zero, |Σ e_n| ≈ √(Σ |e_n|²) (a random walk); the
// coherence |Σ e_n| / √(Σ |e_n|²) measures how far they add up instead. The reference is
// long double (64 bits: each operation's exact value to 2^-11 u; the sums are of many such).
//
// Normalize formulas: rot::normalize (this tree), q_i/√|q|² (5c857c4's, div-sqrt) and the
// largest-component scaling before it (max-scaled), the same as the study's policies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "drift/policy.hpp"
#include "rot/quaternion.hpp"
#include "rot/random.hpp"

namespace {

using Q = rot::Quaternion<double>;
using L = rot::Quaternion<long double>;

L up(const Q& q) { return {q.w, q.x, q.y, q.z}; }
L unit(const L& q) { return q / std::sqrt(rot::squared_norm(q)); }

// e = 2·vec(â·b̂*), sign chosen for the short way.
void add_error(const L& a, const L& b, long double sum[3], long double& sum_sq) {
  const L d = unit(a) * rot::conjugate(unit(b));
  const long double s = d.w < 0 ? -2 : 2;
  const long double e[3] = {s * d.x, s * d.y, s * d.z};
  for (int i = 0; i < 3; ++i) sum[i] += e[i];
  sum_sq += e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
}

struct Split {
  double coherence_normalize = 0, coherence_product = 0;  // |Σe| / √Σ|e|²
  double rms_normalize_u = 0;                              // RMS |e| per normalize, in u
  double mean_norm_change_u = 0;                           // mean (|normalize(p)| − 1)/u
  double angle_u = 0;                                      // the chain's final angle error
};

template <class Normalize>
Split run_chain(std::uint64_t seed, long steps, Normalize normalize) {
  const long double u = std::ldexp(1.0L, -53);
  std::mt19937_64 rng(seed);
  Q q = rot::random_small_rotation<double>(rng, 0.1);
  L ref = up(q);
  long double en[3] = {0, 0, 0}, ep[3] = {0, 0, 0}, en2 = 0, ep2 = 0, dn = 0;
  for (long n = 2; n <= steps; ++n) {
    const Q s = rot::random_small_rotation<double>(rng, 0.1);
    const Q p = rot::compose(q, s);
    add_error(up(p), up(q) * up(s), ep, ep2);
    ref = ref * up(s);
    const Q r = normalize(p);
    add_error(up(r), up(p), en, en2);
    dn += std::sqrt(rot::squared_norm(up(r))) - 1;
    q = r;
  }
  long double tot[3] = {0, 0, 0}, tot2 = 0;
  add_error(up(q), ref, tot, tot2);
  auto len = [](const long double v[3]) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  Split out;
  out.coherence_normalize = double(len(en) / std::sqrt(en2));
  out.coherence_product = double(len(ep) / std::sqrt(ep2));
  out.rms_normalize_u = double(std::sqrt(en2 / (steps - 1)) / u);
  out.mean_norm_change_u = double(dn / (steps - 1) / u);
  out.angle_u = double(std::sqrt(tot2) / u);
  return out;
}

struct Summary {
  double coherence_rms = 0, product_coherence_rms = 0, rms_u = 0, mean_norm_u = 0, angle_rms_u = 0;
};

// 4 seeds × 2·10^5 steps: RMS over the seeds of the coherences and of the final angle.
template <class Normalize>
Summary summarize(const char* name, Normalize normalize) {
  constexpr int kSeeds = 4;
  // 2·10^5 by default (the assertions' setting); ROT_DRIFT_NORMALIZE_STEPS overrides it to
  // reproduce the README's longer runs.
  const char* env = std::getenv("ROT_DRIFT_NORMALIZE_STEPS");
  const long kSteps = env ? std::atol(env) : 200000;
  Summary s;
  for (int k = 1; k <= kSeeds; ++k) {
    const Split r = run_chain(static_cast<std::uint64_t>(k), kSteps, normalize);
    std::printf("%-10s seed %d: normalize coherence %.2f, product coherence %.2f, normalize rms %.3f u, "
                "mean |n| - 1 %+.4f u, final angle %.0f u\n",
                name, k, r.coherence_normalize, r.coherence_product, r.rms_normalize_u, r.mean_norm_change_u, r.angle_u);
    s.coherence_rms += r.coherence_normalize * r.coherence_normalize / kSeeds;
    s.product_coherence_rms += r.coherence_product * r.coherence_product / kSeeds;
    s.rms_u += r.rms_normalize_u / kSeeds;
    s.mean_norm_u += r.mean_norm_change_u / kSeeds;
    s.angle_rms_u += r.angle_u * r.angle_u / kSeeds;
  }
  s.coherence_rms = std::sqrt(s.coherence_rms);
  s.product_coherence_rms = std::sqrt(s.product_coherence_rms);
  s.angle_rms_u = std::sqrt(s.angle_rms_u);
  std::printf("%-10s: normalize coherence RMS %.2f (products %.2f), normalize rms %.3f u per step, mean |n| - 1 "
              "%+.4f u, final angle RMS %.0f u\n",
              name, s.coherence_rms, s.product_coherence_rms, s.rms_u, s.mean_norm_u, s.angle_rms_u);
  return s;
}

}  // namespace

// A random walk has coherence ≈ 1 (|Σe|/√Σ|e|² of independent zero-mean vectors in 3-D has
// mean square 1; the RMS over 4 seeds lies below 2 with probability ≈ 0.999 — chi-square
// with 12 degrees of freedom, P(χ² > 48) < 10^-5 — so 2 is the bound). The library's
// near-unit path must walk; q_i/√|q|² must not (it is what the test is there to see:
// 2.5–5.4 per seed), and it must leave |n| ≈ 1 + 0.48u on average where the library leaves
// ≈ 0 (bound 0.02u: the mean of 2·10^5 roundings of spread ≈ 0.3u has standard error 0.001u).
TEST(DriftNormalize, libraryNormalizeAddsErrorsLikeARandomWalk) {
  using rot::studies::drift::normalize_div_sqrt;
  using rot::studies::drift::normalize_max_scaled;
  const Summary lib = summarize("rot", [](const Q& p) { return rot::normalize(p); });
  const Summary div = summarize("div-sqrt", [](const Q& p) { return normalize_div_sqrt(p); });
  const Summary max = summarize("max-scaled", [](const Q& p) { return normalize_max_scaled(p); });
  RecordProperty("coherence_rot", std::to_string(lib.coherence_rms));
  RecordProperty("coherence_div_sqrt", std::to_string(div.coherence_rms));
  RecordProperty("coherence_max_scaled", std::to_string(max.coherence_rms));
  EXPECT_LT(lib.coherence_rms, 2.0);
  EXPECT_LT(std::fabs(lib.mean_norm_u), 0.02);
  EXPECT_GT(div.coherence_rms, 2.0);
  EXPECT_GT(div.mean_norm_u, 0.3);
  EXPECT_LT(lib.product_coherence_rms, 2.0);  // the products' roundings walk in every chain
}

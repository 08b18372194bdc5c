// The visiting orders of the benchmark's input patterns (studies/bench/README.md, "What is
// measured"), kept apart from Google Benchmark so that a unit test checks them
// (studies/tests/bench_pattern_test.cpp): a pass is a permutation of the pool, successive
// passes differ, and every pass of the window pattern visits at least kMinWindow inputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace rot::bench {

// Issue 19: a window sliding through at least 8192 inputs, so that a branch predictor cannot
// learn the outcomes of a branchy kernel.
inline constexpr std::size_t kMinWindow = 8192;

// The default pool: 2^15 inputs (ROT_BENCH_POOL_LOG2 overrides it, 13..20, so that a pass
// visits at least kMinWindow inputs). The README ("Pool size") gives the measurement behind it.
inline constexpr unsigned kPoolLog2 = 15;

// SplitMix64's finalizer (Steele, Lea, Flood, "Fast splittable pseudorandom number
// generators", 2014): a bijection of 64-bit words that scatters consecutive integers.
inline std::uint64_t splitmix64(std::uint64_t z) {
  z = (z + 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A uniformly random permutation of 0..n-1: Fisher–Yates (Durstenfeld, CACM 7(7), 1964), the
// index drawn as bits mod (i + 1) from std::mt19937_64 (our own mapping from bits, the standard
// distributions differ between standard libraries; the modulo bias is below 2^-40 for
// n ≤ 2^24). Same seed, same permutation.
inline std::vector<std::uint32_t> random_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::uint32_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint32_t>(i);
  std::mt19937_64 rng(seed);
  for (std::size_t i = n; i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng() % i);
    std::swap(p[i - 1], p[j]);
  }
  return p;
}

// The visiting order of one pass over a pool of n = 2^k inputs: index(j) = π(j) XOR m, with π
// a random permutation of the pool (fixed seed) and m a new mask at every pass (SplitMix64 of
// the pass number). π scatters the accesses over the whole pool (no two neighbours in the
// order are neighbours in memory, as for a user's independent inputs); m makes every pass a
// different permutation, so the sequence of branch outcomes of a pass never repeats one of an
// earlier pass (up to the n masks) and cannot be learnt however small the pool is (this
// machine's predictor learnt a pool of 2^14 walked in the same order pass after pass: glm's
// quat_cast 3.9 instead of 16 ns, 2026-12-14). The same orders for every implementation.
class PassOrder {
 public:
  PassOrder(std::size_t n, std::uint64_t seed) : perm_(random_permutation(n, seed)), mask_(n - 1) {
    if (n < 2 || (n & (n - 1)) != 0) throw std::invalid_argument("PassOrder: the pool size must be a power of two");
  }
  // The diagnostic order (ROT_BENCH_ORDER=sequential, never in make bench): 0, 1, …, n − 1
  // at every pass, the pattern a predictor can learn (README, "Why random orders").
  static PassOrder sequential(std::size_t n) {
    PassOrder o(n, 0);
    for (std::size_t i = 0; i < n; ++i) o.perm_[i] = static_cast<std::uint32_t>(i);
    o.mask_ = 0;
    return o;
  }
  std::size_t operator()(std::size_t j) const { return perm_[j] ^ m_; }
  void next() { m_ = static_cast<std::size_t>(splitmix64(++pass_)) & mask_; }
  std::size_t size() const { return perm_.size(); }

 private:
  std::vector<std::uint32_t> perm_;
  std::size_t mask_;
  std::uint64_t pass_ = 0;
  std::size_t m_ = 0;
};

}  // namespace rot::bench

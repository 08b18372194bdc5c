// Shared pieces of the benchmark program (studies/bench/README.md): the input pool size, the
// opaque zero that carries the latency chains of unary operations, and the counters.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace rot::bench {

// 2^14 independent inputs per pool, within L2/L3. Each pass over a pool visits it in a new
// order (PassOrder): a pool walked in the same order pass after pass is learned by this
// machine's branch predictor — glm's branchy quat_cast took 3.9 ns per call over 2^14
// matrices in a fixed order, 13.5 ns over 2^16 and 14.4 ns over 2^20 (2026-12-14, AMD Zen 5),
// while branch-free code took 13.3 ns at every size. (Issue 7 warned of 20–50% for a small
// repeated pool; here it was 3.5×.)
inline constexpr std::size_t kPool = std::size_t{1} << 14;
inline constexpr std::size_t kMask = kPool - 1;

// The visiting order of one pass: index(j) = j XOR m, a permutation of the pool that keeps
// neighbours near each other (the same cache lines, mostly the same pages); m changes at
// every pass (SplitMix64 of the pass number), so no pass repeats the sequence of branch
// outcomes of an earlier one. The same orders for every implementation. (An affine order
// a·j + b scattered the accesses and doubled the time of the cheap operations.)
class PassOrder {
 public:
  std::size_t operator()(std::size_t j) const { return j ^ m_; }
  void next() {
    std::uint64_t z = (pass_++ + 1) * 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    m_ = static_cast<std::size_t>(z ^ (z >> 31)) & kMask;
  }

 private:
  std::uint64_t pass_ = 0;
  std::size_t m_ = 0;
};
// Throughput results go to a ring of this many outputs, made observable after each block.
inline constexpr std::size_t kBlock = 64;
inline constexpr std::uint64_t kSeed = 20261214;

// A zero the compiler cannot see through: the latency chain of a unary operation feeds its
// output into the next input as next = pool[k] + 0·output (one multiply-add on the critical
// path, the same for every implementation).
double opaque_zero();

// ns_per_op: nanoseconds of CPU time per single operation (ops operations per iteration);
// items_per_second: operations per second.
inline void set_per_op_counters(benchmark::State& state, std::size_t ops) {
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(ops));
  state.counters["ns_per_op"] = benchmark::Counter(
      static_cast<double>(ops) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void register_op_benchmarks();
void register_reference_benchmarks();  // only in the -O2 executable (bench_reference.cpp)

}  // namespace rot::bench

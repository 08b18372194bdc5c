// Shared pieces of the benchmark program (studies/bench/README.md): the input pool size, the
// opaque zero that carries the latency chains of unary operations, and the counters.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace rot::bench {

// 2^14 independent inputs per pool: more than a branch predictor can learn (a small
// repeated pool flatters branchy code by 20–50%, issue 7), and still within L2/L3.
inline constexpr std::size_t kPool = std::size_t{1} << 14;
inline constexpr std::size_t kMask = kPool - 1;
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

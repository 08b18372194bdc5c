// Shared pieces of the benchmark program (studies/bench/README.md): the input pool size, the
// opaque zero that carries the latency chains of unary operations, the counters and the
// validation of every adapter before timing. The visiting orders are in bench_pattern.hpp.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "bench_pattern.hpp"

namespace rot::bench {

// The number of inputs per pool: 2^ROT_BENCH_POOL_LOG2 (environment; default kPoolLog2 of
// bench_pattern.hpp, accepted 13..20). Read once, before any pool is built.
std::size_t pool_size();
// The visiting order of a pattern's passes: PassOrder(pool_size(), seed), or with
// ROT_BENCH_ORDER=sequential (a diagnostic, README "Why random orders") the same sequential
// order at every pass.
PassOrder pass_order(std::uint64_t seed);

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

// Checks every result of every operation of every adapter, on every input of the pool, against
// rot in long double (bench_ops.cpp); prints each mismatch and returns their number. Run by
// main() before any timing: a benchmark of an adapter that computes something else (another
// convention, a transposed matrix) would compare nothing.
int validate_op_adapters();
void register_op_benchmarks();
void register_reference_benchmarks();  // only in the -O2 executable (bench_reference.cpp)

}  // namespace rot::bench

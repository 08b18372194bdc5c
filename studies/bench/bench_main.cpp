// The benchmark program's entry point: defaults for a `make bench` run (8 repetitions,
// aggregates only, random interleaving), the custom context (compiler, flags, git revision,
// CPU model), and the registration of the benchmarks (studies/bench/README.md).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "bench_common.hpp"

#ifndef ROT_BENCH_COMPILER
#define ROT_BENCH_COMPILER "unknown"
#endif
#ifndef ROT_BENCH_FLAGS
#define ROT_BENCH_FLAGS "unknown"
#endif
#ifndef ROT_BENCH_GIT_REVISION
#define ROT_BENCH_GIT_REVISION "unknown"
#endif
#ifndef ROT_BENCH_VARIANT
#define ROT_BENCH_VARIANT "unknown"
#endif

namespace rot::bench {

namespace {
volatile double g_zero = 0.0;

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string s = line.substr(colon + 1);
        s.erase(0, s.find_first_not_of(" \t"));
        return s;
      }
    }
  }
  return "unknown";
}
}  // namespace

double opaque_zero() { return g_zero; }

std::size_t pool_size() {
  static const std::size_t n = [] {
    unsigned log2 = kPoolLog2;
    if (const char* e = std::getenv("ROT_BENCH_POOL_LOG2")) {
      const int v = std::atoi(e);
      if (v < 13 || v > 20) {
        std::fprintf(stderr, "rot_bench: ROT_BENCH_POOL_LOG2=%s is outside 13..20\n", e);
        std::exit(2);
      }
      log2 = static_cast<unsigned>(v);
    }
    return std::size_t{1} << log2;
  }();
  return n;
}

PassOrder pass_order(std::uint64_t seed) {
  static const bool sequential = [] {
    const char* e = std::getenv("ROT_BENCH_ORDER");
    if (!e || std::string(e) == "random") return false;
    if (std::string(e) == "sequential") return true;
    std::fprintf(stderr, "rot_bench: ROT_BENCH_ORDER=%s is neither random nor sequential\n", e);
    std::exit(2);
  }();
  return sequential ? PassOrder::sequential(pool_size()) : PassOrder(pool_size(), seed);
}

}  // namespace rot::bench

int main(int argc, char** argv) {
  // Defaults first, the user's arguments after them (a later flag overrides an earlier one).
  // 8 repetitions (medians of 8, random interleaving) keep `make bench` under 5 minutes on the
  // shared 2-core VM (issue 19): with 10, the two executables ran 217 s at load 4.7
  // (2026-12-22), to which the incremental build adds about a minute.
  std::vector<std::string> defaults = {"--benchmark_repetitions=8",
                                       "--benchmark_report_aggregates_only=true",
                                       "--benchmark_enable_random_interleaving=true",
                                       "--benchmark_min_time=0.02"};
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (auto& d : defaults) args.push_back(d.data());
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;

  benchmark::AddCustomContext("compiler", ROT_BENCH_COMPILER);
  benchmark::AddCustomContext("cxx_flags", ROT_BENCH_FLAGS);
  benchmark::AddCustomContext("git_revision", ROT_BENCH_GIT_REVISION);
  benchmark::AddCustomContext("variant", ROT_BENCH_VARIANT);
  benchmark::AddCustomContext("cpu_model", rot::bench::cpu_model());
  benchmark::AddCustomContext("pool_size", std::to_string(rot::bench::pool_size()));
  if (const char* e = std::getenv("ROT_BENCH_ORDER")) benchmark::AddCustomContext("order", e);
  benchmark::AddCustomContext("patterns",
                              "throughput: independent inputs, random order per pass, results observed per block of 64; "
                              "latency: dependent chain; window: one call at a time, each result observed before the next "
                              "call, the whole pool in a random order per pass (studies/bench/README.md)");
  benchmark::AddCustomContext("ns_per_op", "CPU ns per single operation (median aggregate)");

  // Every adapter's results against rot in long double before anything is timed.
  if (const int bad = rot::bench::validate_op_adapters(); bad != 0) {
    std::fprintf(stderr, "rot_bench: %d adapter result(s) differ from the reference: nothing timed\n", bad);
    return 1;
  }
  benchmark::AddCustomContext("validated", "every result of every operation and adapter on every pool input, against rot in long double");
  rot::bench::register_op_benchmarks();
#ifdef ROT_BENCH_REFERENCE
  rot::bench::register_reference_benchmarks();
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

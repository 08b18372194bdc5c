// A minimal thread pool over a list of independent jobs: parallel_for(n, threads, job) runs
// job(0..n-1) on `threads` workers pulling the next index from a shared counter. The first
// exception thrown by a job stops the others from starting new jobs and is rethrown.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <mpfr.h>

namespace rot::studies {

template <class Job>
void parallel_for(std::size_t n, unsigned threads, Job&& job) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    while (!failed.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) return;
      try {
        job(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed.store(true);
      }
    }
  };
  const unsigned count = static_cast<unsigned>(std::min<std::size_t>(std::max(1u, threads), std::max<std::size_t>(n, 1)));
  std::vector<std::thread> pool;
  // MPFR keeps per-thread caches (constants such as π, the Taylor tables of atan and cos);
  // a worker frees its own before it exits, so that nothing is left allocated by a thread
  // that is gone (LeakSanitizer reports those, and a long sweep would accumulate them).
  for (unsigned t = 1; t < count; ++t)
    pool.emplace_back([&worker] {
      worker();
      mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
    });
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

// Number of hardware threads (at least 1).
inline unsigned hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace rot::studies

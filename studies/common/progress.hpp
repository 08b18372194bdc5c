// A progress bar with an ETA, drawn on stderr only when it is a terminal. Work is counted in
// abstract units (a study weighs each job by its expected cost); add() is thread-safe and
// cheap (one relaxed atomic add), the drawing happens on a background thread 4× a second.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

namespace rot::studies {

class Progress {
 public:
  // enabled = false (or stderr not a terminal) makes every call a no-op apart from counting.
  Progress(std::string label, std::uint64_t total, bool enabled);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void add(std::uint64_t units) { done_.fetch_add(units, std::memory_order_relaxed); }
  // Stops drawing and clears the line.
  void finish();

 private:
  void draw(double elapsed_s) const;
  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  std::atomic<std::uint64_t> done_{0};
  std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread drawer_;
};

// "1.2 s", "3 min 04 s", "1 h 02 min".
std::string format_duration(double seconds);

}  // namespace rot::studies

// Log-spaced checkpoints 1, 2, 5, 10, 20, 50, ... (the 1-2-5 series) up to n, and n itself.
#pragma once

#include <cstdint>
#include <vector>

namespace rot::studies {

inline std::vector<std::int64_t> log_checkpoints(std::int64_t n) {
  std::vector<std::int64_t> out;
  for (std::int64_t decade = 1; decade <= n; decade *= 10) {
    for (std::int64_t m : {1, 2, 5}) {
      if (m * decade <= n) out.push_back(m * decade);
    }
    if (decade > n / 10) break;
  }
  if (out.empty() || out.back() != n) out.push_back(n);
  return out;
}

}  // namespace rot::studies

#pragma once
// Timing and statistics shared by the planner's scenario benchmarks.
#include <time.h>

#include <algorithm>
#include <vector>

namespace btforge::bench {

// CPU seconds of this process (other processes share the machine, so wall time is noisy).
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

}  // namespace btforge::bench

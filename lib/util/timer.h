#pragma once
// Wall-clock and process CPU seconds for reports and benchmarks.

#include <time.h>

#include <chrono>

namespace cf {

class Timer {
 public:
  Timer() : m_start(std::chrono::steady_clock::now()) {}
  /// Seconds since construction or the last reset().
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }
  void reset() { m_start = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point m_start;
};

/// CPU seconds the whole process (all its threads) spent since construction:
/// on a shared machine a rate per CPU-second is steadier than per wall second.
class CpuTimer {
 public:
  CpuTimer() : m_start(now()) {}
  double seconds() const { return now() - m_start; }

 private:
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  double m_start;
};

}  // namespace cf

#pragma once
// Process CPU seconds (all threads) for reports and benchmarks: on a shared
// machine a rate per CPU-second is steadier than per wall second.

#include <time.h>

namespace cf {

class CpuTimer {
 public:
  CpuTimer() : m_start(now()) {}
  /// CPU seconds the whole process spent since construction.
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

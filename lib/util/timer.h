#pragma once
// Wall-clock seconds for reports and benchmarks.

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

}  // namespace cf

// timer.h — wall-clock stopwatch for stage timings (reports only: the part search decides by
// counted work, search_clock.h, and uses this only for its safety cap).
#pragma once

#include <chrono>

namespace interlock {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace interlock

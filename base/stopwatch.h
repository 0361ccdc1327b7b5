// Wall-clock timing for the stage times every command and report prints. One definition, so
// every figure fragcheck reports is measured the same way (steady clock, milliseconds).
#pragma once

#include <chrono>

namespace fragcheck {

/// Starts when constructed; ms() is the time since then (or since the last restart()).
class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  Stopwatch() : start_(Clock::now()) {}
  double ms() const { return std::chrono::duration<double, std::milli>(Clock::now() - start_).count(); }
  void restart() { start_ = Clock::now(); }

 private:
  Clock::time_point start_;
};

}  // namespace fragcheck

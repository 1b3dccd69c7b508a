// Wall-clock stopwatch and deadlines for limits.
#pragma once

#include <chrono>
#include <limits>

namespace di {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;
  Stopwatch() : start_(Clock::now()) {}
  void restart() { start_ = Clock::now(); }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double milliseconds() const { return seconds() * 1e3; }

 private:
  Clock::time_point start_;
};

// A point in time after which work should stop; an infinite deadline never expires.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  static Deadline never() { return Deadline(); }
  static Deadline after_seconds(double s) {
    Deadline d;
    if (s < std::numeric_limits<double>::infinity() && s >= 0) {
      d.finite_ = true;
      d.end_ = Clock::now() +
               std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
    }
    return d;
  }
  bool expired() const { return finite_ && Clock::now() >= end_; }
  bool finite() const { return finite_; }

 private:
  bool finite_ = false;
  Clock::time_point end_{};
};

}  // namespace di

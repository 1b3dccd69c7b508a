// Wall-clock stopwatch and deadlines for limits.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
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

// The process was asked to stop (SIGINT or SIGTERM, by the command's signal handler): from then on
// every Deadline counts as expired, so that grounding, search, motion planning, solves and the
// domain search all stop at their next limit check, and the command reports the interruption.
// request_interruption is async-signal-safe.
inline std::atomic<int> g_interruption_signal{0};
inline void request_interruption(int signal) noexcept {
  g_interruption_signal.store(signal, std::memory_order_relaxed);
}
// The signal that asked to stop, 0 if none.
inline int interruption_signal() noexcept {
  return g_interruption_signal.load(std::memory_order_relaxed);
}

// A point in time after which work should stop; an infinite deadline never expires (but for an
// interruption, above).
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  static Deadline never() { return Deadline(); }
  // Beyond this many seconds (about 30 years) a deadline is never: the clock's integer ticks
  // would overflow.
  static constexpr double kNeverSeconds = 1e9;
  // A deadline `s` seconds from now; s <= 0 has already passed, s NaN or >= kNeverSeconds never
  // does.
  static Deadline after_seconds(double s) {
    Deadline d;
    if (s < kNeverSeconds) {
      d.finite_ = true;
      d.end_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(std::max(s, 0.0)));
    }
    return d;
  }
  // Seconds left (0 once passed; infinity for never).
  double seconds_left() const {
    if (!finite_)
      return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(end_ - Clock::now()).count());
  }
  bool expired() const { return interruption_signal() != 0 || (finite_ && Clock::now() >= end_); }
  bool finite() const { return finite_; }
  // This deadline `s` seconds later (never stays never).
  Deadline later_by(double s) const {
    Deadline d = *this;
    if (finite_)
      d.end_ += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
    return d;
  }
  // The earlier of two deadlines.
  static Deadline earliest(const Deadline& a, const Deadline& b) {
    if (!a.finite_)
      return b;
    if (!b.finite_)
      return a;
    return a.end_ <= b.end_ ? a : b;
  }

 private:
  bool finite_ = false;
  Clock::time_point end_{};
};

// A deadline checked after a given amount of work rather than at every step: reading the clock
// costs about 25 ns, while one step of work ranges from nanoseconds (a small task) to milliseconds
// (a heuristic evaluation on a large one). Work is counted in units the caller picks (operators
// looked at, tuples scanned); the clock is read once `check_every` units have accumulated.
class WorkClock {
 public:
  explicit WorkClock(const Deadline& deadline, std::size_t check_every = std::size_t{1} << 16)
      : deadline_(deadline), check_every_(check_every) {}
  // Adds `work`; true once the deadline has passed.
  bool charge(std::size_t work) {
    pending_ += work;
    if (pending_ < check_every_)
      return false;
    pending_ = 0;
    return deadline_.expired();
  }
  const Deadline& deadline() const { return deadline_; }

 private:
  Deadline deadline_;
  std::size_t check_every_;
  std::size_t pending_ = 0;
};

}  // namespace di

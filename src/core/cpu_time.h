// The calling thread's processor time (apart from core/timer.h, which nearly every file includes).
#pragma once

#include <time.h>

namespace di {

// Processor seconds the calling thread has used: what a piece of work costs on one core, whatever
// else the shared machine runs (for rates measured on it).
inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace di

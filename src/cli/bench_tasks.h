// `domain-infer bench tasks [--json]`: the oracle grid of tasks/benchmark.h, printed for people or
// as one JSON object.
#pragma once

#include <string>

#include "tasks/benchmark.h"

namespace di::cli {

struct TasksBenchFlags {
  bool json = false;
  std::string task;  // empty: all
  int min_objects = 2;
  int max_objects = 9;
  int problems = 10;
  double time_limit = 30;
  int replans = 0;  // 0: the strict solver
  bool physics = false;
};

// Runs the grid; exit 0 when every problem is solved, 4 when a problem stopped on an internal
// error (after the whole grid, that problem counted as failed), else 1.
int run_tasks_bench(const TasksBenchFlags& flags);

}  // namespace di::cli

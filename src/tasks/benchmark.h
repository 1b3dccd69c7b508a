// The task grid behind `domain-infer bench tasks`: every task, every object count it admits, a
// number of generated problems each, solved with the oracle domain under the per-problem time
// limit; per task the success rate, median time and motion-planner queries.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "physics/options.h"

namespace di::tamp {
class TampSolver;
class Vocabulary;
}  // namespace di::tamp

namespace di::tasks {

struct TasksBenchOptions {
  std::vector<std::string> tasks;  // empty: all twelve
  int min_objects = 2;             // clipped to each task's range
  int max_objects = 9;
  int problems = 10;  // per task and object count, seeds 0 .. problems-1
  double time_limit = 30.0;
  int replans = 0;
  // Execute in the physical world (tamp::SolveOptions::physics) instead of kinematically.
  std::optional<physics::PhysicsOptions> physics;
};

struct ProblemOutcome {
  std::string task;
  int objects = 0;
  std::uint64_t seed = 0;
  bool success = false;
  bool valid_plan = false;  // the validator accepts the executed plan for the oracle domain
  bool limit_hit = false;
  double time_s = 0.0;
  long long motion_queries = 0;
  int planner_calls = 0;
  int plan_length = 0;
  std::string reason;
  std::string physical_failure;  // tamp::SolveResult's, with physics
  double simulated_s = 0.0;
  // The solve stopped on an error of domain-infer's own (a bug: the reason says which), not on
  // the problem: run_tasks_benchmark counts it as this problem's failure and goes on.
  bool internal_error = false;
};

struct TaskSummary {
  std::string task;
  int problems = 0;
  int solved = 0;  // success and a valid plan
  double success_rate = 0.0;
  double median_time_s = 0.0;
  double max_time_s = 0.0;
  double median_motion_queries = 0.0;
  double median_plan_length = 0.0;
};

struct TasksBenchResult {
  std::vector<TaskSummary> tasks;
  std::vector<ProblemOutcome> problems;
  double total_s = 0.0;
};

// One oracle solve with `solver` and plan validation.
ProblemOutcome run_oracle_problem(const tamp::TampSolver& solver, const std::string& task,
                                  int objects, std::uint64_t seed, double time_limit,
                                  int replans = 0,
                                  const std::optional<physics::PhysicsOptions>& physics = {});

// The grid, solved with `vocabulary`'s classifiers and skills and the shipped Panda. A problem
// whose solve throws (but for an InputError: the task itself is wrong) is that problem's failure,
// with internal_error and the error as its reason; the grid goes on.
TasksBenchResult run_tasks_benchmark(
    const tamp::Vocabulary& vocabulary, const TasksBenchOptions& options,
    const std::function<void(const ProblemOutcome&)>& progress = {});

}  // namespace di::tasks

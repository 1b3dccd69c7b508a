#include "tasks/benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <exception>

#include "core/error.h"
#include "core/timer.h"
#include "pddl/validator.h"
#include "tamp/solver.h"
#include "tasks/tasks.h"

namespace di::tasks {

namespace {

double median(std::vector<double> v) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

ProblemOutcome outcome_or_internal_error(const tamp::TampSolver& solver, const std::string& task,
                                         int objects, std::uint64_t seed,
                                         const TasksBenchOptions& options) {
  Stopwatch clock;
  try {
    return run_oracle_problem(solver, task, objects, seed, options.time_limit, options.replans,
                              options.physics);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    ProblemOutcome out;
    out.task = task;
    out.objects = objects;
    out.seed = seed;
    out.time_s = clock.seconds();
    out.internal_error = true;
    out.reason = fmt::format("internal error (a bug in domain-infer): {}", e.what());
    return out;
  }
}

}  // namespace

ProblemOutcome run_oracle_problem(const tamp::TampSolver& solver, const std::string& task,
                                  int objects, std::uint64_t seed, double time_limit, int replans,
                                  const std::optional<physics::PhysicsOptions>& physics) {
  const pddl::Domain& domain = oracle_domain(task);
  const tamp::TampProblem problem = generate(task, objects, seed);
  tamp::SolveOptions options;
  options.time_limit = time_limit;
  options.replans = replans;
  options.seed = seed;
  options.physics = physics;
  const tamp::SolveResult r = solver.solve(domain, problem, options);
  ProblemOutcome out;
  out.task = task;
  out.objects = objects;
  out.seed = seed;
  out.success = r.success;
  out.limit_hit = r.limit_hit;
  out.time_s = r.time_s;
  out.motion_queries = r.motion_queries;
  out.planner_calls = r.planner_calls;
  out.plan_length = static_cast<int>(r.plan.size());
  out.reason = r.reason;
  out.physical_failure = r.physical_failure;
  out.simulated_s = r.simulated_s;
  if (r.success) {
    pddl::Problem initial;
    std::string why;
    if (tamp::build_planning_problem(solver.vocabulary(), domain, problem, problem.scene, initial,
                                     why)) {
      const pddl::ValidationResult v = pddl::validate(domain, initial, r.executed);
      out.valid_plan = v.valid;
      if (!v.valid)
        out.reason = "invalid plan: " + v.describe(domain, initial, r.executed);
    } else {
      out.reason = why;
    }
  }
  return out;
}

TasksBenchResult run_tasks_benchmark(const tamp::Vocabulary& vocabulary,
                                     const TasksBenchOptions& options,
                                     const std::function<void(const ProblemOutcome&)>& progress) {
  Stopwatch clock;
  const tamp::TampSolver solver(vocabulary);
  TasksBenchResult result;
  std::vector<std::string> names = options.tasks;
  if (names.empty()) {
    for (const TaskInfo& t : task_list())
      names.push_back(t.name);
  }
  for (const std::string& name : names) {
    const TaskInfo& info = find_task(name);
    TaskSummary summary;
    summary.task = info.name;
    std::vector<double> times, queries, lengths;
    for (int n = std::max(options.min_objects, info.min_objects);
         n <= std::min(options.max_objects, info.max_objects); ++n) {
      for (int s = 0; s < options.problems; ++s) {
        ProblemOutcome o =
            outcome_or_internal_error(solver, info.name, n, static_cast<std::uint64_t>(s), options);
        ++summary.problems;
        if (o.success && o.valid_plan)
          ++summary.solved;
        times.push_back(o.time_s);
        queries.push_back(static_cast<double>(o.motion_queries));
        lengths.push_back(o.plan_length);
        summary.max_time_s = std::max(summary.max_time_s, o.time_s);
        if (progress)
          progress(o);
        result.problems.push_back(std::move(o));
      }
    }
    summary.success_rate =
        summary.problems == 0 ? 0.0 : static_cast<double>(summary.solved) / summary.problems;
    summary.median_time_s = median(times);
    summary.median_motion_queries = median(queries);
    summary.median_plan_length = median(lengths);
    result.tasks.push_back(summary);
  }
  result.total_s = clock.seconds();
  return result;
}

}  // namespace di::tasks

#include "cli/bench_tasks.h"

#include <fmt/core.h>

#include <map>

#include "cli/command.h"
#include "core/json.h"
#include "tamp/vocabulary.h"

namespace di::cli {

int run_tasks_bench(const TasksBenchFlags& flags) {
  tasks::TasksBenchOptions options;
  if (!flags.task.empty())
    options.tasks = {flags.task};
  options.min_objects = flags.min_objects;
  options.max_objects = flags.max_objects;
  options.problems = flags.problems;
  options.time_limit = flags.time_limit;
  options.replans = flags.replans;
  if (flags.physics)
    options.physics = physics::PhysicsOptions{};
  int failures = 0, internal_errors = 0;
  // Failures by what happened: an internal error (a bug, the problem's row says which), a physical
  // failure's reason (tamp::PhysicalFailure), a limit, or "not physical" (a skill or the task
  // planner failed, or the goal was false at the end).
  std::map<std::string, int> failures_by_reason;
  Json failed = Json::array();
  const tasks::TasksBenchResult r = tasks::run_tasks_benchmark(
      tamp::Vocabulary::standard(), options, [&](const tasks::ProblemOutcome& o) {
        if (!(o.success && o.valid_plan)) {
          ++failures;
          const std::string kind = o.internal_error              ? "internal error"
                                   : !o.physical_failure.empty() ? o.physical_failure
                                   : o.limit_hit                 ? "limit"
                                                                 : "not physical";
          internal_errors += o.internal_error ? 1 : 0;
          ++failures_by_reason[kind];
          failed.push_back({{"task", o.task},
                            {"objects", o.objects},
                            {"seed", o.seed},
                            {"failure", kind},
                            {"reason", o.reason}});
          fmt::print(stderr, "FAILED {} n={} seed={}: {}\n", o.task, o.objects, o.seed, o.reason);
        } else if (verbosity() > 0) {
          fmt::print(stderr, "solved {} n={} seed={}\n", o.task, o.objects, o.seed);
        }
      });
  int problems = 0;
  for (const auto& t : r.tasks)
    problems += t.problems;
  if (flags.json) {
    Json tasks = Json::array();
    for (const auto& t : r.tasks) {
      tasks.push_back({{"name", t.task},
                       {"problems", t.problems},
                       {"solved", t.solved},
                       {"success_rate", t.success_rate},
                       {"median_time_s", t.median_time_s},
                       {"max_time_s", t.max_time_s},
                       {"median_motion_queries", t.median_motion_queries},
                       {"median_plan_length", t.median_plan_length}});
    }
    fmt::print("{}\n", Json{{"tasks", tasks},
                            {"problems", problems},
                            {"failures", failures},
                            {"physics", flags.physics},
                            {"failures_by_reason", failures_by_reason},
                            {"failed", failed},
                            {"time_limit_s", flags.time_limit},
                            {"replans", flags.replans},
                            {"total_s", r.total_s}}
                           .dump());
  } else {
    fmt::print("{:<16} {:>8} {:>8} {:>10} {:>10} {:>10} {:>8}\n", "task", "problems", "success",
               "median_s", "max_s", "queries", "length");
    for (const auto& t : r.tasks) {
      fmt::print("{:<16} {:>8} {:>7.1f}% {:>10.3f} {:>10.3f} {:>10.0f} {:>8.0f}\n", t.task,
                 t.problems, 100.0 * t.success_rate, t.median_time_s, t.max_time_s,
                 t.median_motion_queries, t.median_plan_length);
    }
    fmt::print("{} problems, {} failed, {:.1f} s in all\n", problems, failures, r.total_s);
    for (const auto& [kind, count] : failures_by_reason)
      fmt::print("  {} failed: {}\n", count, kind);
  }
  return internal_errors > 0 ? kExitInternalError : failures == 0 ? kExitSuccess : kExitNegative;
}

}  // namespace di::cli

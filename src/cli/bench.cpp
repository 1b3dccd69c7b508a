// domain-infer bench SCENARIO: measured figures (not tests) for the README and for regressions.
#include <fmt/core.h>

#include <filesystem>

#include "cli/bench_motion.h"
#include "cli/bench_tasks.h"
#include "cli/bench_tracks.h"
#include "cli/command.h"
#include "core/json.h"
#include "experiments/inference_benchmark.h"
#include "planner/benchmarks.h"

#ifndef DI_SHARED_IPC_DIR
#define DI_SHARED_IPC_DIR ""
#endif

namespace di::cli {

namespace {

struct PlannerBenchFlags {
  bool json = false;
  std::string ipc_dir = DI_SHARED_IPC_DIR;
  std::string filter;
  double time_limit = 30;
  double budget = 0.5;
};

int run_planner_bench(const PlannerBenchFlags& flags) {
  std::optional<std::string> ipc;
  if (!flags.ipc_dir.empty()) {
    std::error_code ec;
    if (std::filesystem::is_directory(flags.ipc_dir, ec))
      ipc = flags.ipc_dir;
    else
      fmt::print(stderr,
                 "bench planner: no IPC instances at {}, running the generated suite only\n",
                 flags.ipc_dir);
  }
  Json cases = Json::array();
  int failures = 0;
  if (!flags.json)
    fmt::print("{:<34} {:>8} {:>6} {:>10} {:>11} {:>5}\n", "case", "solved", "length", "expanded",
               "median_ms", "reps");
  for (const auto& c : planner::planner_benchmark_cases(ipc)) {
    if (!flags.filter.empty() && c.name.find(flags.filter) == std::string::npos)
      continue;
    auto r = planner::run_benchmark_case(c, flags.time_limit, flags.budget, 3, 201);
    if (!r.valid)
      ++failures;
    cases.push_back({{"name", r.name},
                     {"solved", r.solved},
                     {"valid", r.valid},
                     {"status", r.status},
                     {"length", r.length},
                     {"expanded", r.expanded},
                     {"median_ms", r.median_ms},
                     {"min_ms", r.min_ms},
                     {"repetitions", r.repetitions}});
    if (flags.json) {
      fmt::print(stderr, "{} {:.3f} ms\n", r.name, r.median_ms);
    } else {
      fmt::print("{:<34} {:>8} {:>6} {:>10} {:>11.3f} {:>5}\n", r.name, r.valid ? "yes" : r.status,
                 r.length, r.expanded, r.median_ms, r.repetitions);
    }
  }
  if (flags.json)
    fmt::print("{}\n", Json{{"cases", cases}}.dump());
  return failures == 0 ? kExitSuccess : kExitNegative;
}

struct InferenceBenchFlags {
  bool json = false;
  std::vector<std::string> tasks;
  std::vector<std::string> methods{"ours", "contraction"};
  experiments::InferenceBenchOptions options;
};

int run_inference_bench(InferenceBenchFlags& flags) {
  flags.options.tasks = flags.tasks;
  flags.options.methods.clear();
  for (const auto& m : flags.methods)
    flags.options.methods.push_back(inference::parse_method(m));
  auto rows = experiments::run_inference_benchmark(flags.options);
  Json out = experiments::to_json(rows);
  if (flags.json) {
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("{:<16} {:<14} {:>6} {:>4} {:>8} {:>8} {:>7} {:>6} {:>9}  {}\n", "task", "method",
               "solved", "size", "queries", "memoized", "planner", "tests", "fresh", "domain set");
    for (const auto& r : rows) {
      fmt::print("{:<16} {:<14} {:>6} {:>4} {:>8} {:>8} {:>7} {:>6} {:>4}/{:<4}  {}\n", r.task,
                 inference::to_string(r.method), r.solved ? "yes" : "no", r.size, r.motion_queries,
                 r.memoized_motion_queries, r.planner_calls, r.tests, r.fresh_solved, r.fresh_tried,
                 r.solved ? r.domain_set : r.failure);
    }
    for (const auto& [task, ratio] : out["ratios"].items())
      fmt::print("{}: ours / contraction queries = {:.3f}\n", task, ratio.get<double>());
  }
  return kExitSuccess;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks: measured figures, not tests");
  bench->require_subcommand(1);

  auto flags = std::make_shared<PlannerBenchFlags>();
  CLI::App* planner_cmd = bench->add_subcommand(
      "planner", "Median in-process parse + ground + search time on generated and IPC problems");
  planner_cmd->add_flag("--json", flags->json, "Print one JSON object {\"cases\": [...]}");
  planner_cmd->add_option("--ipc", flags->ipc_dir,
                          "Directory of IPC domains (DOMAIN/domain.pddl + problems)");
  planner_cmd->add_option("--filter", flags->filter, "Only cases whose name contains this");
  planner_cmd->add_option("--time-limit", flags->time_limit, "Seconds per planner call");
  planner_cmd->add_option("--budget", flags->budget, "Seconds of repetitions per case");
  planner_cmd->callback(
      [flags, &exit_code] { exit_code = guarded([&] { return run_planner_bench(*flags); }); });

  auto motion_json = std::make_shared<bool>(false);
  CLI::App* motion_cmd = bench->add_subcommand(
      "motion", "Collision checks/s, pick/place request times and success rate (Panda, tabletop)");
  motion_cmd->add_flag("--json", *motion_json,
                       "Print one JSON object {\"collision_checks_per_s\": ..., ...}");
  motion_cmd->callback([motion_json, &exit_code] {
    exit_code = guarded([&] { return run_motion_bench(*motion_json); });
  });

  auto tasks_flags = std::make_shared<TasksBenchFlags>();
  CLI::App* tasks_cmd = bench->add_subcommand(
      "tasks", "Oracle TAMP solves of the task grid: success rate, median time and motion queries");
  tasks_cmd->add_flag("--json", tasks_flags->json, "Print one JSON object {\"tasks\": [...]}");
  tasks_cmd->add_option("--task", tasks_flags->task, "Only this task");
  tasks_cmd->add_option("--min-objects", tasks_flags->min_objects, "Smallest object count");
  tasks_cmd->add_option("--max-objects", tasks_flags->max_objects, "Largest object count");
  tasks_cmd->add_option("--problems", tasks_flags->problems, "Problems per task and object count");
  tasks_cmd->add_option("--time-limit", tasks_flags->time_limit, "Seconds per problem");
  tasks_cmd->add_option("--replans", tasks_flags->replans,
                        "Replans allowed per problem (0: strict)");
  tasks_cmd->callback([tasks_flags, &exit_code] {
    exit_code = guarded([&] { return run_tasks_bench(*tasks_flags); });
  });

  auto inference_flags = std::make_shared<InferenceBenchFlags>();
  CLI::App* inference_cmd = bench->add_subcommand(
      "inference", "Domain search per task and method: motion-planner queries, fresh success");
  inference_cmd->add_flag("--json", inference_flags->json, "Print one JSON object");
  inference_cmd->add_option("--task", inference_flags->tasks, "Tasks (default: the basic ones)");
  inference_cmd->add_option("--method", inference_flags->methods,
                            "Methods (default: ours contraction)");
  inference_cmd->add_option("--demos", inference_flags->options.demos, "Demonstrations per task");
  inference_cmd->add_option("--validation", inference_flags->options.validation, "|Q_v|");
  inference_cmd->add_option("--noise", inference_flags->options.noise, "Score noise sigma");
  inference_cmd->add_option("--seed", inference_flags->options.seed, "Seed");
  inference_cmd->add_flag("--memoize", inference_flags->options.memoize,
                          "Answer steps asked again in an identical situation from a memo");
  inference_cmd->callback([inference_flags, &exit_code] {
    exit_code = guarded([&] { return run_inference_bench(*inference_flags); });
  });

  add_tracks_bench(*bench, exit_code);
}

}  // namespace di::cli

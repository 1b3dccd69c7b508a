// domain-infer bench SCENARIO: measured figures (not tests) for the README and for regressions.
#include <fmt/core.h>

#include <filesystem>

#include "cli/bench_motion.h"
#include "cli/bench_tasks.h"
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
  bool limits = false;
  std::string ipc_dir = DI_SHARED_IPC_DIR;
  std::string filter;
  double time_limit = 30;
  double budget = 0.5;
};

// How closely time limits hold on problems too large for them (README: the limits table).
int run_limits_bench(const PlannerBenchFlags& flags) {
  Json cases = Json::array();
  int missed = 0;
  if (!flags.json) {
    fmt::print("{:<18} {:<8} {:>8} {:>10} {:>10} {:>11} {:>11} {:>6}  {}\n", "case", "search",
               "limit_s", "elapsed_s", "allowed_s", "grounding_s", "search_s", "kept", "status");
  }
  for (const auto& c : planner::limit_benchmark_cases()) {
    if (!flags.filter.empty() && c.name.find(flags.filter) == std::string::npos)
      continue;
    for (const char* search : {"gbfs-ff", "astar"}) {
      for (double limit : {0.1, 1.0, 3.0, 6.0}) {
        const planner::LimitResult r = planner::run_limit_case(c, search, limit);
        missed += r.kept() ? 0 : 1;
        cases.push_back({{"name", r.name},
                         {"search", r.search},
                         {"limit_s", r.limit_s},
                         {"elapsed_s", r.elapsed_s},
                         {"overshoot_s", r.overshoot_s()},
                         {"allowed_s", r.allowed_s()},
                         {"grounding_s", r.grounding_s},
                         {"search_s", r.search_s},
                         {"status", r.status},
                         {"kept", r.kept()}});
        if (flags.json) {
          fmt::print(stderr, "{} {} {} s: {:.3f} s\n", r.name, r.search, r.limit_s, r.elapsed_s);
        } else {
          fmt::print("{:<18} {:<8} {:>8.2f} {:>10.3f} {:>10.3f} {:>11.3f} {:>11.3f} {:>6}  {}\n",
                     r.name, r.search, r.limit_s, r.elapsed_s, r.allowed_s(), r.grounding_s,
                     r.search_s, r.kept() ? "yes" : "NO", r.status);
        }
      }
    }
  }
  if (flags.json)
    fmt::print("{}\n", Json{{"limits", cases}, {"missed", missed}}.dump());
  return missed == 0 ? kExitSuccess : kExitNegative;
}

int run_planner_bench(const PlannerBenchFlags& flags) {
  if (flags.limits)
    return run_limits_bench(flags);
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
  auto planner_flags = std::make_shared<FlagSet>(*planner_cmd);
  planner_cmd->add_flag("--json", flags->json, "Print one JSON object {\"cases\": [...]}");
  planner_cmd->add_flag("--limits", flags->limits,
                        "Instead: how closely time limits of 0.1, 1, 3 and 6 s hold on blocksworld "
                        "with 200 and 400 blocks (target: within 10 % + 50 ms)");
  planner_cmd
      ->add_option("--ipc", flags->ipc_dir,
                   "Directory of IPC domains (DOMAIN/domain.pddl + problems)")
      ->capture_default_str();
  planner_cmd->add_option("--filter", flags->filter, "Only cases whose name contains this");
  planner_flags->seconds("--time-limit", flags->time_limit, "Seconds per planner call");
  planner_flags->seconds("--budget", flags->budget, "Seconds of repetitions per case");
  planner_cmd->callback([flags, planner_flags, &exit_code] {
    exit_code = guarded(*planner_flags, [&] { return run_planner_bench(*flags); });
  });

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
  auto tasks_checked = std::make_shared<FlagSet>(*tasks_cmd);
  tasks_cmd->add_flag("--json", tasks_flags->json, "Print one JSON object {\"tasks\": [...]}");
  tasks_cmd->add_option("--task", tasks_flags->task, "Only this task")->default_str("all");
  tasks_checked->count("--min-objects", tasks_flags->min_objects, 1, 1000, "Smallest object count");
  tasks_checked->count("--max-objects", tasks_flags->max_objects, 1, 1000, "Largest object count");
  tasks_checked->count("--problems", tasks_flags->problems, 1, 100000,
                       "Problems per task and object count");
  tasks_checked->seconds("--time-limit", tasks_flags->time_limit, "Seconds per problem");
  tasks_checked->count("--replans", tasks_flags->replans, 0, 1000,
                       "Replans allowed per problem (0: strict)");
  tasks_cmd->callback([tasks_flags, tasks_checked, &exit_code] {
    exit_code = guarded(*tasks_checked, [&] { return run_tasks_bench(*tasks_flags); });
  });

  auto inference_flags = std::make_shared<InferenceBenchFlags>();
  CLI::App* inference_cmd = bench->add_subcommand(
      "inference", "Domain search per task and method: motion-planner queries, fresh success");
  auto inference_checked = std::make_shared<FlagSet>(*inference_cmd);
  inference_cmd->add_flag("--json", inference_flags->json, "Print one JSON object");
  inference_cmd->add_option("--task", inference_flags->tasks, "Tasks")
      ->default_str("the basic ones");
  inference_cmd->add_option("--method", inference_flags->methods, "Methods")
      ->default_str("ours contraction");
  inference_checked->count("--demos", inference_flags->options.demos, 1, 100,
                           "Demonstrations per task");
  inference_checked->count("--validation", inference_flags->options.validation, 1, 1000, "|Q_v|");
  inference_checked->number("--noise", inference_flags->options.noise, 0.0, 1.0,
                            "Score noise sigma");
  inference_checked->seed("--seed", inference_flags->options.seed, "Seed");
  inference_cmd->add_flag("--memoize", inference_flags->options.memoize,
                          "Answer steps asked again in an identical situation from a memo");
  inference_cmd->callback([inference_flags, inference_checked, &exit_code] {
    exit_code = guarded(*inference_checked, [&] { return run_inference_bench(*inference_flags); });
  });
}

}  // namespace di::cli

// domain-infer bench SCENARIO: measured figures (not tests) for docs/results.md and for
// regressions.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "cli/bench_amlgym.h"
#include "cli/bench_limits.h"
#include "cli/bench_motion.h"
#include "cli/bench_tasks.h"
#include "cli/bench_tracks.h"
#include "cli/command.h"
#include "core/json.h"
#include "core/timer.h"
#include "experiments/bc_benchmark.h"
#include "experiments/estimator_benchmark.h"
#include "experiments/generalisation.h"
#include "experiments/inference_benchmark.h"
#include "experiments/physics_benchmark.h"
#include "planner/benchmarks.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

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

// How closely time limits hold on problems too large for them (docs/usage.md: the limits table).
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
  ScoresFlags scores;
  std::string refine = "prior";
  std::string prior;
  std::vector<std::string> tasks;
  std::vector<std::string> methods{"ours", "contraction"};
  experiments::InferenceBenchOptions options;
};

int run_inference_bench(InferenceBenchFlags& flags) {
  flags.options.tasks = flags.tasks;
  flags.options.scores = scores_provider(flags.scores);
  flags.options.inference.search.refine =
      refine_options(flags.refine, flags.prior, tamp::Vocabulary::standard().signature());
  flags.options.methods.clear();
  for (const auto& m : flags.methods)
    flags.options.methods.push_back(inference::parse_method(m));
  auto rows = experiments::run_inference_benchmark(flags.options);
  Json out = experiments::to_json(flags.options, rows);
  if (flags.json) {
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("scores from {}\n", out["scores_source"].get<std::string>());
    fmt::print("{:<16} {:<14} {:>6} {:>4} {:>8} {:>8} {:>7} {:>6} {:>9} {:>9}  {}\n", "task",
               "method", "solved", "size", "queries", "memoized", "planner", "tests", "fresh",
               "fresh@max", "domain set");
    for (const auto& r : rows) {
      fmt::print("{:<16} {:<14} {:>6} {:>4} {:>8} {:>8} {:>7} {:>6} {:>4}/{:<4} {:>4}/{:<4}  {}\n",
                 r.task, inference::to_string(r.method), r.solved ? "yes" : "no", r.size,
                 r.motion_queries, r.memoized_motion_queries, r.planner_calls, r.tests,
                 r.fresh_solved, r.fresh_tried, r.fresh_max_solved, r.fresh_max_tried,
                 r.solved ? r.domain_set : r.failure);
      if (r.fresh_max_solved < r.fresh_max_tried)
        fmt::print("  at {} objects: {}\n", r.max_objects, r.fresh_max_failure);
    }
    for (const auto& [task, ratio] : out["ratios"].items())
      fmt::print("{}: ours / contraction queries = {:.3f}\n", task, ratio.get<double>());
  }
  return kExitSuccess;
}

struct EstimatorBenchFlags {
  bool json = false;
  experiments::EstimatorBenchOptions options;
  bool no_retrain = false;
};

int run_estimator_bench(EstimatorBenchFlags& flags) {
  flags.options.retrain = !flags.no_retrain;
  const experiments::EstimatorBenchResult r = experiments::run_estimator_benchmark(flags.options);
  if (flags.json) {
    fmt::print("{}\n", experiments::to_json(r).dump());
    return kExitSuccess;
  }
  fmt::print("{:<16} {:<9} {:>8} {:>10} {:>10} {:>9} {:>7}  {}\n", "task", "kind", "problems",
             "top=oracle", "from demo", "precision", "recall", "most often wrong");
  for (const auto& row : r.rows) {
    fmt::print(
        "{:<16} {:<9} {:>8} {:>10.3f} {:>10.3f} {:>9.3f} {:>7.3f}  {}\n", row.task, row.kind,
        row.problems, row.top_equals_oracle, row.top_equals_oracle_demo, row.precision, row.recall,
        row.worst_count > 0 ? fmt::format("{} ({})", row.worst_element, row.worst_count) : "-");
  }
  fmt::print("model {}; prediction {:.3f} ms (median, model loaded)\n", r.model_path, r.predict_ms);
  if (r.train_s >= 0)
    fmt::print("dataset {:.1f} s, training {:.1f} s; retrained model {} the model file\n",
               r.dataset_s, r.train_s, r.retrained_equals_model ? "equals" : "differs from");
  return kExitSuccess;
}

struct GeneralisationBenchFlags {
  bool json = false;
  ScoresFlags scores;
  std::string demo_objects = "3";
  std::optional<int> validation_objects;
  bool no_memoize = false;
  std::string refine = "prior";
  std::string prior;
  experiments::GeneralisationOptions options;
};

int run_generalisation_bench(GeneralisationBenchFlags& flags) {
  const auto [lo, hi] = parse_range(flags.demo_objects, "--demo-objects");
  if (lo < 1 || hi > 1000)
    throw InputError(fmt::format("--demo-objects: expected counts from 1 to 1000, got '{}'",
                                 flags.demo_objects));
  flags.options.demo_objects.clear();
  for (int n = lo; n <= hi; ++n)
    flags.options.demo_objects.push_back(n);
  flags.options.scores = scores_provider(flags.scores);
  flags.options.validation_objects = flags.validation_objects.value_or(0);
  flags.options.inference.tester.memoize = !flags.no_memoize;
  flags.options.inference.search.refine =
      refine_options(flags.refine, flags.prior, tamp::Vocabulary::standard().signature());
  const auto rows = experiments::run_generalisation_benchmark(flags.options);
  const Json out = experiments::to_json(flags.options, rows);
  if (flags.json) {
    fmt::print("{}\n", out.dump());
    return kExitSuccess;
  }
  fmt::print(
      "scores from {}; one demonstration of {} objects per seed ({}); |Q_v| = {}; {} "
      "tie-breaking(s), {} rebound plan(s); {} fresh problems per size; refinement: {}\n",
      flags.options.scores.name, flags.demo_objects, fmt::join(flags.options.demo_seeds, " "),
      flags.options.validation, flags.options.inference.tester.tie_breakings,
      flags.options.inference.tester.rebound_plans, flags.options.fresh, flags.refine);
  fmt::print("{:<16} {:>4} {:>8} {:>14} {:>14} {:>8} {:>8} {:>8} {:>7}\n", "task", "Q_v", "found",
             "fresh (max)", "fresh (2nd)", "domains", "queries", "refined", "ratio");
  for (const auto& row : rows) {
    auto cell = [&](std::size_t s) {
      if (s >= row.sizes.size())
        return std::string("-");
      const experiments::FreshResult f = row.fresh_total(s);
      return fmt::format("{}/{} @{}", f.solved, f.tried, f.objects);
    };
    const double ratio = row.refinement_query_ratio();
    fmt::print("{:<16} {:>4} {:>8} {:>14} {:>14} {:>8} {:>8} {:>8} {:>7}\n", row.task,
               row.validation_objects, fmt::format("{}/{}", row.domains_found(), row.runs.size()),
               cell(0), cell(1), row.distinct_domains().size(), row.motion_queries(),
               row.refined_runs(),
               std::isnan(ratio) ? std::string("-") : fmt::format("{:.2f}", ratio));
    for (const auto& run : row.runs) {
      fmt::print("  {} objects, seed {}: {} ({} queries)\n", run.demo_objects, run.demo_seed,
                 run.solved ? run.domain_set : "no domain: " + run.failure, run.motion_queries);
      if (!run.dropped.empty())
        fmt::print("    refined: dropped {}\n", fmt::join(run.dropped, ", "));
      if (!run.blocking.empty())
        fmt::print("    blocking: {}\n", fmt::join(run.blocking, ", "));
      for (const auto& free : run.free_parameters)
        fmt::print("    free parameter {}\n", inference::to_string(free));
      for (const auto& f : run.fresh) {
        for (std::size_t i = 0; i < f.failures.size() && i < 2; ++i)
          fmt::print("    {} objects, {}: {}\n", f.objects, f.failures[i].problem,
                     f.failures[i].reason);
        if (f.failures.size() > 2)
          fmt::print("    {} objects: {} more failures (--json lists them)\n", f.objects,
                     f.failures.size() - 2);
      }
    }
  }
  return kExitSuccess;
}

struct PhysicsBenchFlags {
  bool json = false;
  experiments::PhysicsBenchOptions options;
};

int run_physics_bench(const PhysicsBenchFlags& flags) {
  for (const std::string& t : flags.options.tasks)
    (void)tasks::find_task(t);
  (void)tasks::find_task(flags.options.solve_task);
  const experiments::PhysicsBenchResult r = experiments::run_physics_benchmark(flags.options);
  const Json j = experiments::physics_benchmark_json(r);
  if (flags.json) {
    fmt::print("{}\n", j.dump());
  } else {
    fmt::print("{:<16} {:>6} {:>11} {:>11} {:>14} {:>15} {:>9}\n", "scene", "bodies", "simulated_s",
               "cpu_s", "x real (cpu)", "x real (wall)", "contacts");
    for (const experiments::SceneRate& s : r.scenes)
      fmt::print("{:<16} {:>6} {:>11.1f} {:>11.3f} {:>14.1f} {:>15.1f} {:>9}\n", s.task, s.bodies,
                 s.simulated_s, s.cpu_s, s.cpu_rate(), s.wall_rate(), s.peak_contacts);
    fmt::print("\n{}:\n", r.problem);
    for (const experiments::SolveTiming& t : r.solves)
      fmt::print(
          "  {:<30} {:<7} wall {:>7.3f} s, cpu {:>7.3f} s, simulated {:>6.1f} s ({:.1f} s "
          "slept through){}\n",
          t.execution, t.solved ? "solved" : "failed", t.wall_s, t.cpu_s, t.simulated_s, t.slept_s,
          t.solved ? "" : ": " + t.reason);
    if (j.contains("physical_over_kinematic_wall"))
      fmt::print("  physical / kinematic: {:.1f}x wall, {:.1f}x cpu\n",
                 j["physical_over_kinematic_wall"].get<double>(),
                 j["physical_over_kinematic_cpu"].get<double>());
  }
  for (const experiments::SolveTiming& t : r.solves)
    if (!t.solved)
      return kExitNegative;
  return kExitSuccess;
}

struct BcBenchFlags {
  bool json = false;
  experiments::BcBenchmarkOptions options;
};

int run_bc_bench(const BcBenchFlags& flags) {
  const Stopwatch clock;
  const auto rows = experiments::run_bc_benchmark(flags.options);
  if (flags.json) {
    Json out = experiments::to_json(rows);
    out["seed"] = flags.options.seed;
    out["time_s"] = clock.seconds();
    fmt::print("{}\n", out.dump());
    return kExitSuccess;
  }
  fmt::print("behaviour cloning: {} problems per object count, generator seeds from {}\n",
             flags.options.problems, flags.options.seed);
  std::string task, features;
  for (const auto& r : rows) {
    if (r.task != task || r.features != features) {
      if (!task.empty())
        fmt::print("\n");
      task = r.task;
      features = r.features;
      fmt::print("{:<16} {:<11}", task, features);
    }
    fmt::print(" {}:{}/{}", r.objects, r.solved, r.problems);
  }
  fmt::print("\n{:.1f} s in all\n", clock.seconds());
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
  planner_flags->json(flags->json)->description("Print one JSON object {\"cases\": [...]}");
  planner_cmd->add_flag("--limits", flags->limits,
                        "Instead: how closely time limits of 0.1, 1, 3 and 6 s hold on blocksworld "
                        "with 200 and 400 blocks (target: within 10 % + 50 ms)");
  planner_flags
      ->input("--ipc", flags->ipc_dir, "Directory of IPC domains (DOMAIN/domain.pddl + problems)")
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
  tasks_checked->input("--task", tasks_flags->task, "Only this task (a name or a task file)")
      ->default_str("all");
  tasks_checked->count("--min-objects", tasks_flags->min_objects, 1, 1000, "Smallest object count");
  tasks_checked->count("--max-objects", tasks_flags->max_objects, 1, 1000, "Largest object count");
  tasks_checked->count("--problems", tasks_flags->problems, 1, 100000,
                       "Problems per task and object count");
  tasks_checked->seconds("--time-limit", tasks_flags->time_limit, "Seconds per problem");
  tasks_checked->count("--replans", tasks_flags->replans, 0, 1000,
                       "Replans allowed per problem (0: strict)");
  tasks_cmd->add_flag("--physics", tasks_flags->physics,
                      "Execute every solve in the physical world (MuJoCo); failures are counted by "
                      "what happened (fell, slipped, toppled, pushed another body)");
  tasks_cmd->callback([tasks_flags, tasks_checked, &exit_code] {
    exit_code = guarded(*tasks_checked, [&] { return run_tasks_bench(*tasks_flags); });
  });

  auto inference_flags = std::make_shared<InferenceBenchFlags>();
  CLI::App* inference_cmd = bench->add_subcommand(
      "inference", "Domain search per task and method: motion-planner queries, fresh success");
  auto inference_checked = std::make_shared<FlagSet>(*inference_cmd);
  inference_cmd->add_flag("--json", inference_flags->json, "Print one JSON object");
  inference_checked->inputs("--task", inference_flags->tasks, "Tasks (names or task files)")
      ->default_str("the basic ones");
  inference_cmd->add_option("--method", inference_flags->methods, "Methods")
      ->default_str("ours contraction");
  inference_checked->count("--demos", inference_flags->options.demos, 1, 100,
                           "Demonstrations per task");
  inference_checked->count("--validation", inference_flags->options.validation, 1, 1000, "|Q_v|");
  add_scores_options(*inference_cmd, *inference_checked, inference_flags->scores);
  inference_checked->seed("--seed", inference_flags->options.seed, "Seed");
  inference_cmd->add_flag("--memoize", inference_flags->options.inference.tester.memoize,
                          "Answer steps asked again in an identical situation from a memo");
  add_tester_options(*inference_checked, inference_flags->options.inference.tester.tie_breakings,
                     inference_flags->options.inference.tester.rebound_plans);
  inference_checked->count("--demo-seed-sets", inference_flags->options.demo_seed_sets, 0, 100,
                           "Demonstration sets Algorithm 1 is also run from (fresh success at "
                           "the largest size)");
  inference_checked->count("--fresh-at-max", inference_flags->options.fresh_at_max, 0, 1000,
                           "Fresh problems of the largest size per demonstration set");
  add_refine_options(*inference_checked, inference_flags->refine, inference_flags->prior);
  inference_cmd->callback([inference_flags, inference_checked, &exit_code] {
    exit_code = guarded(*inference_checked, [&] { return run_inference_bench(*inference_flags); });
  });

  auto estimator_flags = std::make_shared<EstimatorBenchFlags>();
  CLI::App* estimator_cmd = bench->add_subcommand(
      "estimator",
      "Relevance estimators on fresh problems: omega_top = oracle per task, precision and recall, "
      "dataset, training and prediction times");
  auto estimator_checked = std::make_shared<FlagSet>(*estimator_cmd);
  estimator_checked->json(estimator_flags->json);
  estimator_checked->input("--model", estimator_flags->options.model_path,
                           "Model file (default: data/models/relevance.pt)");
  estimator_checked->inputs("--task", estimator_flags->options.tasks,
                            "Tasks: names or task files (default: all twelve)");
  estimator_checked->count("--per-count", estimator_flags->options.per_count, 1, 1000,
                           "Fresh problems per task and object count");
  estimator_checked->seed("--seed", estimator_flags->options.seed,
                          "First seed of the fresh problems");
  estimator_cmd->add_flag("--no-retrain", estimator_flags->no_retrain,
                          "Do not time dataset generation and training");
  estimator_cmd->callback([estimator_flags, estimator_checked, &exit_code] {
    exit_code = guarded(*estimator_checked, [&] { return run_estimator_bench(*estimator_flags); });
  });

  auto gen = std::make_shared<GeneralisationBenchFlags>();
  CLI::App* gen_cmd = bench->add_subcommand(
      "generalisation",
      "Per task and demonstration seed: Algorithm 1 with the default Q_v, then fresh problems at "
      "the largest size and at twice the demonstration's");
  auto gen_checked = std::make_shared<FlagSet>(*gen_cmd);
  gen_checked->json(gen->json);
  gen_checked->inputs("--task", gen->options.tasks,
                      "Tasks: names or task files (default: all twelve)");
  gen_cmd->add_option("--demo-seeds", gen->options.demo_seeds,
                      "Seeds of the demonstrations, one run each (default: 0 1 2 3 4)");
  gen_cmd
      ->add_option("--demo-objects", gen->demo_objects,
                   "Objects per demonstration: N, or MIN-MAX for one run per size and seed")
      ->capture_default_str();
  gen_cmd->add_flag("--fresh-at-largest", gen->options.fresh_at_largest,
                    "Also solve fresh problems at each task's own largest size");
  gen_checked->count("--validation", gen->options.validation, 1, 1000, "|Q_v|");
  gen_checked->count("--validation-objects", gen->validation_objects, 1, 1000,
                     "Objects per validation problem", "infer's");
  gen_checked->seed("--validation-seed", gen->options.validation_seed,
                    "Seed of the first validation problem");
  gen_checked->count("--fresh", gen->options.fresh, 0, 1000, "Fresh problems per size and run");
  gen_checked->seed("--fresh-seed", gen->options.fresh_seed, "Seed of the first fresh problem");
  add_tester_options(*gen_checked, gen->options.inference.tester.tie_breakings,
                     gen->options.inference.tester.rebound_plans);
  add_scores_options(*gen_cmd, *gen_checked, gen->scores);
  gen_cmd->add_flag("--no-memoize", gen->no_memoize,
                    "Pose every query (the counts reported are the paper's either way)");
  add_refine_options(*gen_checked, gen->refine, gen->prior);
  gen_cmd->callback([gen, gen_checked, &exit_code] {
    exit_code = guarded(*gen_checked, [&] { return run_generalisation_bench(*gen); });
  });
  add_tracks_bench(*bench, exit_code);
  add_limits_bench(*bench, exit_code);
  add_amlgym_bench(*bench, exit_code);

  auto bc = std::make_shared<BcBenchFlags>();
  CLI::App* bc_cmd = bench->add_subcommand(
      "bc", "The shipped behaviour-cloning policies closed-loop on fresh problems of 2-9 objects");
  auto bc_checked = std::make_shared<FlagSet>(*bc_cmd);
  bc_checked->json(bc->json);
  bc_checked->inputs("--task", bc->options.tasks,
                     "Tasks: names or task files (default: the nine basic ones)");
  bc_cmd->add_option("--features", bc->options.features,
                     "Feature kinds (default: logical continuous hybrid)");
  bc_checked->count("--problems", bc->options.problems, 1, 1000, "Problems per object count");
  bc_checked->count("--min-objects", bc->options.min_objects, 1, 1000, "Fewest objects");
  bc_checked->count("--max-objects", bc->options.max_objects, 1, 1000, "Most objects");
  bc_checked->seed("--seed", bc->options.seed, "Generator seed of the first problem per count");
  bc_checked->count("--tries", bc->options.tries_per_step, 1, 1000,
                    "Ground actions tried per step");
  bc_checked->seconds("--time-limit", bc->options.time_limit, "Seconds per problem");
  bc_checked->input("--policies", bc->options.policy_dir,
                    "Folder of <task>-<features>.pt policies (default: data/models/bc)");
  bc_checked->count("--threads", bc->options.threads, 0, 1024, "Threads (0: all cores)");
  bc_cmd->callback([bc, bc_checked, &exit_code] {
    exit_code = guarded(*bc_checked, [&] { return run_bc_bench(*bc); });
  });

  auto phys = std::make_shared<PhysicsBenchFlags>();
  CLI::App* phys_cmd = bench->add_subcommand(
      "physics",
      "The physical world's real-time factor per task scene, and one solve timed "
      "kinematically and physically");
  auto phys_checked = std::make_shared<FlagSet>(*phys_cmd);
  phys_checked->json(phys->json);
  phys_cmd->add_option("--task", phys->options.tasks, "Scenes of these tasks (default: all)");
  phys_checked->count("--objects", phys->options.objects, 1, 20,
                      "Objects of each scene (within the task's range)");
  phys_checked->seed("--seed", phys->options.seed, "Generator seed of the scenes");
  phys_checked->seconds("--seconds", phys->options.seconds, "Simulated seconds per scene");
  phys_cmd->add_option("--solve-task", phys->options.solve_task, "The task of the timed solve")
      ->capture_default_str();
  phys_checked->count("--solve-objects", phys->options.solve_objects, 1, 20,
                      "Objects of the timed solve");
  phys_checked->seed("--solve-seed", phys->options.solve_seed, "Seed of the timed solve");
  phys_checked->seconds("--time-limit", phys->options.time_limit, "Seconds per timed solve");
  phys_cmd->callback([phys, phys_checked, &exit_code] {
    exit_code = guarded(*phys_checked, [&] { return run_physics_bench(*phys); });
  });
}

}  // namespace di::cli

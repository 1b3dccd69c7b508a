// domain-infer infer: a PDDL domain from demonstrations, relevance scores and validation problems,
// by Algorithm 1 of the paper or one of its baselines.
#include <fmt/format.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/files.h"
#include "core/json.h"
#include "demo/demonstration.h"
#include "inference/domain_builder.h"
#include "inference/scores.h"
#include "inference/search.h"
#include "inference/tamp_tester.h"
#include "pddl/writer.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct InferFlags {
  std::vector<std::string> demos;
  std::string task;
  int validation = 3;
  int validation_objects = 0;  // 0: the task's smallest count that is at least 3
  std::uint64_t validation_seed = 1000;
  std::string scores;
  std::string method = "ours";
  std::uint64_t seed = 0;
  std::string output;
  std::int64_t max_tests = -1;
  std::int64_t max_queries = -1;
  double time_limit = 0;  // 0: none
  double problem_time_limit = 30;
  bool json = false;
};

int run_infer(const InferFlags& flags) {
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  const tamp::Signature& signature = vocabulary.signature();

  std::vector<demo::LogicalTrajectory> trajectories;
  for (const auto& path : flags.demos)
    trajectories.push_back(demo::logical_trajectory(demo::load_demonstration(path)));
  inference::DomainBuilder builder(signature, std::move(trajectories), {},
                                   fmt::format("{}", fmt::join(flags.demos, ", ")));

  const tasks::TaskInfo& task = tasks::find_task(flags.task);
  int objects = flags.validation_objects > 0
                    ? flags.validation_objects
                    : std::min(task.max_objects, std::max(task.min_objects, 3));
  if (flags.validation < 1)
    throw InputError("--validation must be at least 1");
  std::vector<tamp::TampProblem> problems;
  for (int i = 0; i < flags.validation; ++i)
    problems.push_back(
        tasks::generate(task.name, objects, flags.validation_seed + static_cast<std::uint64_t>(i)));
  tamp::SolveOptions solve_options;
  solve_options.time_limit = flags.problem_time_limit;
  inference::TampTester tester(std::move(problems), solve_options);

  std::optional<inference::Scores> scores;
  if (!flags.scores.empty())
    scores = inference::load_scores(flags.scores, signature);
  inference::SearchOptions options;
  options.method = inference::parse_method(flags.method);
  options.seed = flags.seed;
  options.budget.max_tests = flags.max_tests;
  options.budget.max_motion_queries = flags.max_queries;
  if (flags.time_limit > 0)
    options.budget.time_s = flags.time_limit;
  inference::SearchResult result =
      inference::search(builder, scores ? &*scores : nullptr, tester, options);

  if (!flags.output.empty())
    write_file_atomically(flags.output, pddl::write_domain(result.domain));
  if (flags.json) {
    fmt::print("{}\n", inference::to_json(signature, result).dump());
  } else {
    fmt::print("{}: {} with {} elements {}\n", inference::to_string(result.method),
               result.solved ? "solved" : "not solved", result.size,
               inference::to_string(signature, result.domain_set));
    fmt::print("  {} tests, {} motion-planner queries, {} planner calls, {:.2f} s\n", result.tests,
               result.motion_queries, result.planner_calls, result.time_s);
    if (!result.unbuilt_actions.empty())
      fmt::print("  actions without demonstrations: {}\n", fmt::join(result.unbuilt_actions, ", "));
    if (!result.failure.empty())
      fmt::print("  {}\n", result.failure);
    if (!flags.output.empty())
      fmt::print("  domain written to {}\n", flags.output);
  }
  if (result.budget_exhausted)
    return kExitLimit;
  return result.solved ? kExitSuccess : kExitNegative;
}

}  // namespace

void add_infer_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<InferFlags>();
  CLI::App* cmd = app.add_subcommand(
      "infer", "Infer a planning domain from demonstrations (Algorithm 1 or a baseline)");
  cmd->add_option("--demo", flags->demos, "Demonstration file (demonstration@1); repeatable")
      ->required();
  cmd->add_option("--task", flags->task, "Task whose generator makes the validation problems")
      ->required();
  cmd->add_option("--validation", flags->validation, "Number of validation problems");
  cmd->add_option("--validation-objects", flags->validation_objects,
                  "Objects per validation problem (default: 3 within the task's range)");
  cmd->add_option("--validation-seed", flags->validation_seed, "Seed of the first one");
  cmd->add_option("--scores", flags->scores, "Relevance scores (scores@1); required by ours");
  cmd->add_option("--method", flags->method, "ours, rib, contraction or hill-climbing")
      ->check(CLI::IsMember({"ours", "rib", "contraction", "hill-climbing"}));
  cmd->add_option("--seed", flags->seed, "Seed of the randomized baselines");
  cmd->add_option("-o,--output", flags->output, "Write the inferred PDDL domain here");
  cmd->add_option("--max-tests", flags->max_tests, "Budget: domain tests");
  cmd->add_option("--max-queries", flags->max_queries, "Budget: motion-planner queries");
  cmd->add_option("--time-limit", flags->time_limit, "Budget: seconds of search");
  cmd->add_option("--problem-time-limit", flags->problem_time_limit,
                  "Seconds per validation problem");
  cmd->add_flag("--json", flags->json, "Print one JSON object");
  cmd->callback([flags, &exit_code] { exit_code = guarded([&] { return run_infer(*flags); }); });
}

}  // namespace di::cli

// domain-infer bc train | bc solve: the behaviour-cloning baselines (issue 13). `bc train` trains
// one policy of a task and a feature kind on the oracle solves of a dataset@1 file (by default the
// estimators' training problems of that task, generated again); `bc solve` runs a policy
// closed-loop on a generated problem or a problem file.
#include <fmt/core.h>

#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "core/timer.h"
#include "learning/bc_policy.h"
#include "learning/dataset.h"
#include "learning/relevance_model.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct BcTrainFlags {
  std::string task;
  std::string features = "logical";
  std::string dataset;  // empty: generate the task's training problems
  std::string output;
  std::uint64_t seed = 0;
  int epochs = 0;  // 0: the default
  bool search = false;
  bool quiet = false;
  bool json = false;
};

int run_bc_train(const BcTrainFlags& f) {
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  tasks::find_task(f.task);  // an unknown task is an InputError before any work
  learning::BcTrainOptions options;
  options.task = f.task;
  options.features = learning::parse_policy_features(f.features);
  options.seed = f.seed;
  if (f.epochs > 0)
    options.hyperparameters.epochs = f.epochs;
  if (f.search)
    options.candidates = learning::bc_search_grid(options.hyperparameters);
  Json searched = Json::array();
  options.on_candidate = [&](const learning::Hyperparameters& h, const learning::EpochReport& b) {
    searched.push_back({{"hyperparameters", learning::to_json(h)}, {"best", b.held_out_loss}});
    if (!f.quiet)
      fmt::print(stderr, "candidate: {} layer(s), {} channels x {} heads: held-out loss {:.4f}\n",
                 h.layers, h.hidden, h.heads, b.held_out_loss);
  };
  learning::Dataset dataset;
  if (!f.dataset.empty()) {
    dataset = learning::load_dataset(f.dataset, vocabulary.signature());
  } else {
    learning::DatasetOptions d;
    d.tasks = {f.task};
    dataset = learning::generate_dataset(vocabulary, d);
  }
  if (!f.quiet) {
    options.on_epoch = [](const learning::EpochReport& r) {
      fmt::print(stderr,
                 "epoch {:4}  train loss {:.4f}  held-out loss {:.4f}  action accuracy {:.3f}  "
                 "exact {:.3f}\n",
                 r.epoch, r.train_loss, r.held_out_loss, r.held_out_accuracy, r.held_out_exact);
    };
  }
  const Stopwatch clock;
  const learning::BcPolicy policy =
      learning::BcPolicy::train(dataset, vocabulary.signature(), options);
  const double seconds = clock.seconds();
  policy.save(f.output);
  const learning::TrainingSummary& s = policy.summary();
  if (f.json) {
    Json out = learning::to_json(s);
    out["task"] = f.task;
    out["features"] = f.features;
    out["output"] = f.output;
    out["time_s"] = seconds;
    out["hyperparameters"] = learning::to_json(policy.hyperparameters());
    out["search"] = searched;
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print(
        "{} policy for {}: trained on {} problems ({} held out) in {:.1f} s, {} epochs; kept "
        "epoch {}: held-out loss {:.4f}, action accuracy {:.3f}, exact steps {:.3f} -> {}\n",
        f.features, f.task, s.train_problems, s.held_out_problems, seconds, s.epochs, s.best_epoch,
        s.best.held_out_loss, s.best.held_out_accuracy, s.best.held_out_exact, f.output);
  }
  return kExitSuccess;
}

struct BcSolveFlags {
  ProblemFlags named;
  std::string policy;
  int tries = 3;
  std::optional<int> step_budget;
  double time_limit = 30;
  bool json = false;
};

int run_bc_solve(const BcSolveFlags& f) {
  f.named.check();
  // --time-limit bounds the whole command: loading the policy's networks (in the background
  // while the problem is read), the step budget's plan and the rollout.
  const Deadline deadline = Deadline::after_seconds(f.time_limit);
  learning::start_loading_networks();
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  const tamp::TampProblem problem = f.named.load();
  if (!learning::wait_for_networks(deadline)) {
    throw LimitError(interruption_signal() != 0
                         ? "interrupted while the policy's networks were loading"
                         : fmt::format("time limit: --time-limit {} s passed while the policy's "
                                       "networks were loading",
                                       f.time_limit));
  }
  const learning::BcPolicy policy =
      learning::BcPolicy::load(f.policy, vocabulary.signature(), problem.task);
  learning::RolloutOptions options;
  options.tries_per_step = f.tries;
  if (f.step_budget) {
    options.step_budget = *f.step_budget;
  } else if (const auto budget = learning::oracle_step_budget(vocabulary, problem, deadline)) {
    options.step_budget = *budget;
  } else if (deadline.expired()) {
    throw LimitError(
        fmt::format("time limit: --time-limit {} s passed while planning the oracle's step budget",
                    f.time_limit));
  } else {
    throw InputError(
        fmt::format("{} has no oracle task plan (it names no task, or its oracle "
                    "domain finds none): give --step-budget N",
                    problem.name));
  }
  options.time_limit = f.time_limit;
  options.deadline = deadline;
  options.seed = f.named.generated.seed;
  const learning::RolloutResult r =
      learning::rollout(vocabulary, world::Robot::panda(), problem, policy, options);
  if (f.json) {
    Json out = solve_result_json(problem.name, r.solve);
    out["policy"] = f.policy;
    out["features"] = learning::to_string(policy.features());
    out["stop"] = learning::to_string(r.stop);
    out["decisions"] = r.decisions;
    out["rejected_tries"] = r.rejected_tries;
    out["step_budget"] = options.step_budget;
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("{}: {} ({} policy, stopped at: {})\n", problem.name,
               r.solve.success ? "solved" : "failed", learning::to_string(policy.features()),
               learning::to_string(r.stop));
    for (std::size_t i = 0; i < r.solve.plan.size(); ++i)
      fmt::print("  {:>3}. {}\n", i + 1, r.solve.plan[i]);
    if (!r.solve.success)
      fmt::print("reason: {}\n", r.solve.reason);
    fmt::print("decisions {} of {}, refused tries {}, motion queries {}, time {:.3f} s\n",
               r.decisions, options.step_budget, r.rejected_tries, r.solve.motion_queries,
               r.solve.time_s);
  }
  if (r.solve.success)
    return kExitSuccess;
  return r.solve.limit_hit ? kExitLimit : kExitNegative;
}

}  // namespace

void add_bc_command(CLI::App& app, int& exit_code) {
  CLI::App* bc = app.add_subcommand("bc", "Behaviour-cloning baselines: train and run policies");
  bc->require_subcommand(1);

  auto t = std::make_shared<BcTrainFlags>();
  CLI::App* train = bc->add_subcommand(
      "train", "Train a policy of one task on the oracle solves of a dataset@1 file");
  auto train_flags = std::make_shared<FlagSet>(*train);
  train_flags
      ->input("--task", t->task, "Task: a name (see `domain-infer tasks`) or a task file (task@1)")
      ->required();
  train_flags->choice("--features", t->features, {"logical", "continuous", "hybrid"},
                      "State features: logical, continuous or hybrid");
  train_flags->input("--dataset", t->dataset,
                     "dataset@1 file (default: the task's training problems, generated again: 30 "
                     "with 2-4 objects, seed 0)");
  train_flags->output("-o,--output", t->output, "Policy file to write")->required();
  train_flags->seed("--seed", t->seed, "Seed of the weights, the split and the batch order");
  train_flags->count("--epochs", t->epochs, 1, 100000, "Epochs at most (default 300)");
  train->add_flag("--search", t->search,
                  "Choose layers, width and heads on the held-out split among the four candidates "
                  "of the shipped policies' search");
  train->add_flag("-q,--quiet", t->quiet, "No progress on stderr");
  train_flags->json(t->json);
  train->callback([t, train_flags, &exit_code] {
    exit_code = guarded(*train_flags, [&] { return run_bc_train(*t); });
  });

  auto s = std::make_shared<BcSolveFlags>();
  CLI::App* solve =
      bc->add_subcommand("solve", "Run a policy closed-loop on a generated problem or a file");
  auto solve_flags = std::make_shared<FlagSet>(*solve);
  add_generator_options(*solve, *solve_flags, s->named.generated,
                        "Problem seed (also seeds the skills' sampling; with --problem only that)");
  solve_flags->input("--problem", s->named.problem,
                     "tamp-problem@1 file to solve, instead of --task/--objects");
  solve_flags->input("--policy", s->policy, "Policy file (domain-infer bc train)")->required();
  solve_flags->count("--tries", s->tries, 1, 1000,
                     "Ground actions tried per step, most probable first");
  solve_flags->count("--step-budget", s->step_budget, 1, 100000, "Steps at most",
                     "3 x the oracle plan's length");
  solve_flags->seconds("--time-limit", s->time_limit, "Seconds for the whole run");
  solve_flags->json(s->json);
  solve->callback([s, solve_flags, solve, &exit_code] {
    s->named.objects_given = solve->count("--objects") > 0;
    exit_code = guarded(*solve_flags, [&] { return run_bc_solve(*s); });
  });
}

}  // namespace di::cli

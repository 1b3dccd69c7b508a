#include "learning/policy_rollout.h"

#include "core/enum_names.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "tamp/execution.h"
#include "tasks/tasks.h"

namespace di::learning {

int argument_slots(const tamp::Signature& signature) {
  std::size_t slots = 0;
  for (const auto& a : signature.actions)
    slots = std::max(slots, a.parameter_types.size());
  return static_cast<int>(slots);
}

std::vector<RankedAction> rank_ground_actions(const tamp::Signature& signature,
                                              std::span<const tamp::ObjectDecl> objects,
                                              const StepDistribution& distribution) {
  const auto slots = static_cast<std::size_t>(argument_slots(signature));
  if (distribution.action.size() != signature.actions.size())
    throw std::invalid_argument(fmt::format("a step distribution over {} actions, not {}",
                                            distribution.action.size(), signature.actions.size()));
  if (distribution.argument.size() < slots)
    throw std::invalid_argument(fmt::format("a step distribution with {} argument slots, not {}",
                                            distribution.argument.size(), slots));
  for (const auto& slot : distribution.argument) {
    if (slot.size() != objects.size())
      throw std::invalid_argument(fmt::format("an argument distribution over {} objects, not {}",
                                              slot.size(), objects.size()));
  }

  std::vector<RankedAction> ranked;
  std::vector<std::string> args;
  for (std::size_t a = 0; a < signature.actions.size(); ++a) {
    const auto& types = signature.actions[a].parameter_types;
    auto bind = [&](auto& self, std::size_t slot, double probability) -> void {
      if (slot == types.size()) {
        ranked.push_back({signature.actions[a].name, args, probability});
        return;
      }
      for (std::size_t o = 0; o < objects.size(); ++o) {
        if (!signature.is_a(objects[o].type, types[slot]))
          continue;
        args.push_back(objects[o].name);
        self(self, slot + 1, probability * distribution.argument[slot][o]);
        args.pop_back();
      }
    };
    bind(bind, 0, distribution.action[a]);
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const RankedAction& x, const RankedAction& y) {
    return x.probability > y.probability;
  });
  return ranked;
}

std::optional<int> oracle_step_budget(const tamp::Vocabulary& vocabulary,
                                      const tamp::TampProblem& problem, const Deadline& deadline) {
  if (problem.task.empty())
    return std::nullopt;
  tamp::SolveOptions options;
  options.deadline = deadline;
  const auto plan =
      tamp::initial_task_plan(vocabulary, tasks::oracle_domain(problem.task), problem, options);
  if (!plan)
    return std::nullopt;
  return std::max(1, 3 * static_cast<int>(plan->size()));
}

namespace {

constexpr EnumName<RolloutResult::Stop> kStopNames[] = {
    {RolloutResult::Stop::kGoal, "goal"},
    {RolloutResult::Stop::kStepBudget, "step budget"},
    {RolloutResult::Stop::kTimeLimit, "time limit"},
    {RolloutResult::Stop::kRuleBroken, "rule broken"}};

}  // namespace

std::string to_string(RolloutResult::Stop stop) {
  return std::string(enum_name<RolloutResult::Stop>(kStopNames, stop));
}

RolloutResult rollout(const tamp::Vocabulary& vocabulary, const world::Robot& robot,
                      const tamp::TampProblem& problem, const ActionPolicy& policy,
                      const RolloutOptions& options) {
  if (options.tries_per_step < 1 || options.step_budget < 0)
    throw std::invalid_argument("a rollout needs at least one try per step and a budget >= 0");
  tamp::SolveOptions solve_options;
  solve_options.time_limit = options.time_limit;
  solve_options.seed = options.seed;
  solve_options.deadline = options.deadline;
  tamp::Execution run(vocabulary, robot, problem, solve_options);
  RolloutResult out;
  auto stop = [&](RolloutResult::Stop why, bool success, std::string reason) {
    out.stop = why;
    out.solve = run.finish(success, std::move(reason));
    return out;
  };
  if (auto why = run.initial_rule_broken())
    return stop(RolloutResult::Stop::kRuleBroken, false, *why);
  const auto time_limit = [&] {
    run.result().limit_hit = true;
    return stop(RolloutResult::Stop::kTimeLimit, false,
                fmt::format("time limit of {} s hit after {} decision(s)", options.time_limit,
                            out.decisions));
  };

  std::string last_refusal;
  while (true) {
    if (run.goal_holds())
      return stop(RolloutResult::Stop::kGoal, true, "");
    if (out.decisions >= options.step_budget) {
      return stop(RolloutResult::Stop::kStepBudget, false,
                  fmt::format("step budget of {} decisions used up without reaching the goal{}",
                              options.step_budget,
                              last_refusal.empty() ? "" : " (last refused: " + last_refusal + ")"));
    }
    if (run.deadline().expired())
      return time_limit();
    ++out.decisions;
    const tamp::LogicalState state = vocabulary.abstract(run.scene(), problem.objects);
    const StepDistribution distribution =
        policy.distribution({run.scene(), problem.objects, state, problem.goal});
    const std::vector<RankedAction> ranked =
        rank_ground_actions(vocabulary.signature(), problem.objects, distribution);
    const std::size_t tries =
        std::min(ranked.size(), static_cast<std::size_t>(options.tries_per_step));
    for (std::size_t k = 0; k < tries; ++k) {
      const tamp::Execution::StepResult r = run.step(ranked[k].action, ranked[k].args);
      if (r.outcome == tamp::Execution::Outcome::kDone)
        break;
      if (r.outcome == tamp::Execution::Outcome::kTimeLimit)
        return time_limit();
      if (r.outcome == tamp::Execution::Outcome::kRuleBroken)
        return stop(RolloutResult::Stop::kRuleBroken, false, r.reason);
      ++out.rejected_tries;
      last_refusal = r.reason;
    }
  }
}

}  // namespace di::learning

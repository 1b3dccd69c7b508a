#include "learning/policy_rollout.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tasks/tasks.h"
#include "tests/learning/learning_support.h"

namespace di::learning {
namespace {

using testing::vocabulary;

std::size_t slots() {
  return static_cast<std::size_t>(argument_slots(vocabulary().signature()));
}

// Uniform over every action and every object.
StepDistribution uniform(std::size_t objects) {
  StepDistribution d;
  const auto actions = vocabulary().signature().actions.size();
  d.action.assign(actions, 1.0 / static_cast<double>(actions));
  d.argument.assign(slots(), std::vector<double>(objects, 1.0 / static_cast<double>(objects)));
  return d;
}

// All mass on one ground action.
StepDistribution one_hot(std::span<const tamp::ObjectDecl> objects, const std::string& action,
                         const std::vector<std::string>& args) {
  StepDistribution d;
  d.action.assign(vocabulary().signature().actions.size(), 0.0);
  d.action[static_cast<std::size_t>(*vocabulary().signature().find_action(action))] = 1.0;
  d.argument.assign(slots(), std::vector<double>(objects.size(), 0.0));
  for (std::size_t k = 0; k < args.size(); ++k)
    for (std::size_t o = 0; o < objects.size(); ++o)
      if (objects[o].name == args[k])
        d.argument[k][o] = 1.0;
  return d;
}

// Follows a fixed plan, one step per decision ("(pick b1)" strings).
class ScriptedPolicy : public ActionPolicy {
 public:
  explicit ScriptedPolicy(std::vector<std::string> plan) : plan_(std::move(plan)) {}
  StepDistribution distribution(const PolicyInput& input) const override {
    if (next_ >= plan_.size())
      return uniform(input.objects.size());
    std::string step = plan_[next_++];
    std::vector<std::string> words;
    std::string word;
    for (char c : step.substr(1, step.size() - 2)) {
      if (c == ' ') {
        words.push_back(word);
        word.clear();
      } else {
        word += c;
      }
    }
    words.push_back(word);
    return one_hot(input.objects, words[0], {words.begin() + 1, words.end()});
  }

 private:
  std::vector<std::string> plan_;
  mutable std::size_t next_ = 0;
};

class UniformPolicy : public ActionPolicy {
 public:
  StepDistribution distribution(const PolicyInput& input) const override {
    return uniform(input.objects.size());
  }
};

TEST(RankGroundActions, OrdersByProbabilityAndKeepsOnlyTypeFittingArguments) {
  const tamp::TampProblem p = tasks::generate("stacking", 3, 0);
  StepDistribution d = uniform(p.objects.size());
  const auto& actions = vocabulary().signature().actions;
  const auto pick = static_cast<std::size_t>(*vocabulary().signature().find_action("pick"));
  d.action.assign(actions.size(), 0.0);
  d.action[pick] = 1.0;
  // Slot 0 prefers the last object.
  d.argument[0].assign(p.objects.size(), 0.1);
  d.argument[0].back() = 0.8;
  const auto ranked = rank_ground_actions(vocabulary().signature(), p.objects, d);
  ASSERT_FALSE(ranked.empty());
  EXPECT_EQ(ranked[0].action, "pick");
  EXPECT_EQ(ranked[0].args, (std::vector<std::string>{p.objects.back().name}));
  EXPECT_DOUBLE_EQ(ranked[0].probability, 0.8);
  for (std::size_t i = 1; i < ranked.size(); ++i)
    EXPECT_GE(ranked[i - 1].probability, ranked[i].probability);
  // Every candidate's arguments fit its parameters' types.
  for (const auto& r : ranked) {
    const auto& types =
        actions[static_cast<std::size_t>(*vocabulary().signature().find_action(r.action))]
            .parameter_types;
    ASSERT_EQ(r.args.size(), types.size());
    for (std::size_t k = 0; k < types.size(); ++k) {
      auto o = std::find_if(p.objects.begin(), p.objects.end(),
                            [&](const tamp::ObjectDecl& x) { return x.name == r.args[k]; });
      ASSERT_NE(o, p.objects.end());
      EXPECT_TRUE(vocabulary().signature().is_a(o->type, types[k])) << r.action;
    }
  }
}

TEST(RankGroundActions, DistributionsOfTheWrongSizeAreRefused) {
  const tamp::TampProblem p = tasks::generate("stacking", 3, 0);
  StepDistribution d = uniform(p.objects.size());
  d.action.pop_back();
  EXPECT_THROW(rank_ground_actions(vocabulary().signature(), p.objects, d), std::invalid_argument);
  d = uniform(p.objects.size() + 1);
  EXPECT_THROW(rank_ground_actions(vocabulary().signature(), p.objects, d), std::invalid_argument);
  d = uniform(p.objects.size());
  d.argument.pop_back();
  EXPECT_THROW(rank_ground_actions(vocabulary().signature(), p.objects, d), std::invalid_argument);
}

TEST(Rollout, APolicyThatFollowsTheOraclePlanReachesTheGoal) {
  const tamp::TampProblem p = tasks::generate("stacking", 3, 1);
  tamp::SolveOptions options;
  const tamp::SolveResult oracle = tamp::solve(tasks::oracle_domain("stacking"), p, options);
  ASSERT_TRUE(oracle.success) << oracle.reason;
  ScriptedPolicy policy(oracle.plan);
  RolloutOptions ro;
  ro.step_budget = static_cast<int>(3 * oracle.plan.size());
  const RolloutResult r = rollout(vocabulary(), world::Robot::panda(), p, policy, ro);
  EXPECT_EQ(r.stop, RolloutResult::Stop::kGoal) << r.solve.reason;
  EXPECT_TRUE(r.solve.success);
  EXPECT_EQ(r.solve.plan, oracle.plan);
  EXPECT_EQ(r.decisions, static_cast<int>(oracle.plan.size()));
  EXPECT_GT(r.solve.motion_queries, 0);
}

TEST(Rollout, StopsAtTheStepBudgetWithThatReason) {
  const tamp::TampProblem p = tasks::generate("stacking", 4, 2);
  UniformPolicy policy;
  RolloutOptions ro;
  ro.step_budget = 2;
  const RolloutResult r = rollout(vocabulary(), world::Robot::panda(), p, policy, ro);
  EXPECT_EQ(r.stop, RolloutResult::Stop::kStepBudget);
  EXPECT_FALSE(r.solve.success);
  EXPECT_EQ(r.decisions, 2);
  EXPECT_NE(r.solve.reason.find("step budget of 2 decisions"), std::string::npos) << r.solve.reason;
  EXPECT_LE(static_cast<int>(r.solve.plan.size()), 2);
}

TEST(Rollout, StopsAtTheTimeLimitWithThatReason) {
  const tamp::TampProblem p = tasks::generate("stacking", 4, 2);
  UniformPolicy policy;
  RolloutOptions ro;
  ro.time_limit = 1e-9;
  ro.step_budget = 1000;
  const RolloutResult r = rollout(vocabulary(), world::Robot::panda(), p, policy, ro);
  EXPECT_EQ(r.stop, RolloutResult::Stop::kTimeLimit);
  EXPECT_TRUE(r.solve.limit_hit);
  EXPECT_NE(r.solve.reason.find("time limit"), std::string::npos) << r.solve.reason;
}

TEST(Rollout, AGoalThatHoldsAtTheStartNeedsNoDecision) {
  tamp::TampProblem p = tasks::generate("stacking", 3, 3);
  p.goal.clear();
  UniformPolicy policy;
  const RolloutResult r = rollout(vocabulary(), world::Robot::panda(), p, policy, {});
  EXPECT_EQ(r.stop, RolloutResult::Stop::kGoal);
  EXPECT_EQ(r.decisions, 0);
  EXPECT_EQ(r.solve.motion_queries, 0);
}

TEST(Rollout, RefusedCandidatesAreTriedUpToKPerDecision) {
  const tamp::TampProblem p = tasks::generate("stacking", 3, 1);
  // Always "stack" with the hand empty: the world refuses every candidate.
  class Refused : public ActionPolicy {
   public:
    StepDistribution distribution(const PolicyInput& input) const override {
      StepDistribution d = uniform(input.objects.size());
      d.action.assign(d.action.size(), 0.0);
      d.action[static_cast<std::size_t>(*vocabulary().signature().find_action("stack"))] = 1.0;
      return d;
    }
  } policy;
  RolloutOptions ro;
  ro.step_budget = 2;
  ro.tries_per_step = 3;
  const RolloutResult r = rollout(vocabulary(), world::Robot::panda(), p, policy, ro);
  EXPECT_EQ(r.stop, RolloutResult::Stop::kStepBudget);
  EXPECT_EQ(r.rejected_tries, 6);
  EXPECT_TRUE(r.solve.plan.empty());
  EXPECT_NE(r.solve.reason.find("last refused"), std::string::npos) << r.solve.reason;
}

}  // namespace
}  // namespace di::learning

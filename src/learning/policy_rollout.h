// Closed-loop execution of a behaviour-cloning policy (issue 13): at each step the policy reads
// the current scene and the goal and gives a distribution over the actions of A and, for each
// argument slot, over the problem's objects; the ground actions whose arguments fit their
// parameter types are ranked by probability, and the first the world accepts of the K most
// probable is executed with its skill. The rollout stops at the true goal (success), at its step
// budget, or at its time limit. Steps, motion-planner queries and limits are counted by the same
// tamp::Execution as the TAMP solver's, so the baselines and domain inference are compared alike.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tamp/logical_state.h"
#include "tamp/problem.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "world/robot.h"

namespace di::learning {

// What a policy says about the next step. `action` has one probability per Signature::actions;
// `argument[k]` one per object (TampProblem::objects order) for argument slot k, for every slot
// up to the vocabulary's largest arity. Each distribution sums to 1.
struct StepDistribution {
  std::vector<double> action;
  std::vector<std::vector<double>> argument;
};

// What the policy sees of one state: the scene (for continuous features), the problem's objects,
// the scene's logical state over all of P, and the goal atoms.
struct PolicyInput {
  const world::Scene& scene;
  std::span<const tamp::ObjectDecl> objects;
  const tamp::LogicalState& state;
  std::span<const tamp::NamedAtom> goal;
};

class ActionPolicy {
 public:
  virtual ~ActionPolicy() = default;
  virtual StepDistribution distribution(const PolicyInput& input) const = 0;
};

// Argument slots of a step distribution: the largest arity among the signature's actions.
int argument_slots(const tamp::Signature& signature);

struct RankedAction {
  std::string action;
  std::vector<std::string> args;
  double probability = 0;  // P(action) × Π over its slots of P(argument)
};

// Every ground action of the signature's A over `objects` whose arguments fit its parameter types
// (an object may fill several slots), most probable first; equal probabilities keep the order of
// the signature's actions, then of the objects. Throws std::invalid_argument when `distribution`
// has the wrong sizes.
std::vector<RankedAction> rank_ground_actions(const tamp::Signature& signature,
                                              std::span<const tamp::ObjectDecl> objects,
                                              const StepDistribution& distribution);

struct RolloutOptions {
  int tries_per_step = 3;  // K: ground actions tried per decision, most probable first
  int step_budget = 30;    // decisions (each executes one step, or tries K and fails)
  double time_limit = 30;  // seconds for the whole rollout
  std::uint64_t seed = 0;  // of the skills' sampling
  // The caller's deadline (a command's): the rollout stops there as at its own time limit.
  Deadline deadline = Deadline::never();
};

struct RolloutResult {
  tamp::SolveResult solve;  // success, plan, motion queries, time, reason, final scene
  enum class Stop { kGoal, kStepBudget, kTimeLimit, kRuleBroken };
  Stop stop = Stop::kStepBudget;
  int decisions = 0;
  int rejected_tries = 0;  // ground actions the world refused
};

std::string to_string(RolloutResult::Stop stop);

// The default step budget of a problem: 3 × the length of its task's oracle task plan (planned,
// not executed: no motion queries); nullopt when the problem names no task or the oracle domain
// finds no plan.
// The planner stops at `deadline` (nullopt then too).
std::optional<int> oracle_step_budget(const tamp::Vocabulary& vocabulary,
                                      const tamp::TampProblem& problem,
                                      const Deadline& deadline = Deadline::never());

// Runs `policy` closed-loop on `problem`. A decision whose K candidates are all refused changes
// nothing but the skills' random source and still counts toward the budget.
RolloutResult rollout(const tamp::Vocabulary& vocabulary, const world::Robot& robot,
                      const tamp::TampProblem& problem, const ActionPolicy& policy,
                      const RolloutOptions& options);

}  // namespace di::learning

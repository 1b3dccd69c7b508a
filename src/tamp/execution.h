// The execution of one TAMP problem in the world, a step at a time: the scene so far, the skills
// and their random source, the motion planner and its query count, the deadline, and the result
// being filled. The TAMP solver plans and executes through it; a closed-loop policy (the
// behaviour-cloning baselines) chooses each step itself and executes it the same way, so every
// method's steps, motion-planner queries and limits are counted alike.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/timer.h"
#include "motion/planner.h"
#include "motion/skills.h"
#include "pddl/model.h"
#include "physics/world.h"
#include "tamp/problem.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "world/robot.h"

namespace di::tamp {

// "(pick b1)".
std::string step_text(const std::string& action, const std::vector<std::string>& args);

class Execution {
 public:
  // `vocabulary`, `robot`, `problem` and `options` must outlive the execution. The deadline is
  // options.time_limit from now; the skills' random source is seeded with options.seed.
  // With options.physics, the problem's scene is built in the physical world and settles first.
  Execution(const Vocabulary& vocabulary, const world::Robot& robot, const TampProblem& problem,
            const SolveOptions& options);
  ~Execution();
  Execution(const Execution&) = delete;
  Execution& operator=(const Execution&) = delete;

  // kPhysicsFailed: the skill ran in the physical world but its settled state is not what the step
  // should have made (tamp/physical_check.h); the step is part of the execution then, as the world
  // has moved.
  enum class Outcome { kDone, kSkillFailed, kRuleBroken, kTimeLimit, kPhysicsFailed };
  struct StepResult {
    Outcome outcome = Outcome::kDone;
    std::string reason;  // of a failure
  };

  const Deadline& deadline() const { return deadline_; }
  const world::Scene& scene() const { return scene_; }
  double elapsed() const { return clock_.seconds(); }
  SolveResult& result() { return result_; }
  // Motion-planner queries posed so far.
  long long motion_queries() const { return motion_planner_.stats().queries; }

  // Runs the action named `action` on the objects named `args` with its skill. When the world
  // accepts it, the step becomes part of the execution (the scene moves on, the plan grows);
  // when the skill fails, nothing changes but the queries it posed and the random source.
  StepResult step(const std::string& action, const std::vector<std::string>& args);
  // The same for a ground action of `domain` over `objects` (as build_planning_problem numbers
  // them), also recorded in SolveResult::executed.
  StepResult step(const pddl::Domain& domain, const std::vector<pddl::Object>& objects,
                  const pddl::PlanStep& step);

  SolveResult finish(bool success, std::string reason);
  // The end of a plan: success iff the goal holds.
  SolveResult finish_at_goal();
  // Whether the goal holds in the current scene (the first atom that does not, when not).
  bool goal_holds(std::string* unmet = nullptr) const;
  // Whether the initial scene already breaks a rule (then why).
  std::optional<std::string> initial_rule_broken() const;

 private:
  // The skill's trajectory run in the physical world, the bodies settled, and the step checked.
  StepResult physical_step(const std::string& action, const std::vector<std::string>& args,
                           const motion::SkillResult& skill);
  // kRuleBroken when the scene the step (action, args) left breaks one of the problem's rules
  // (the step, with the scene `before` it, is then the refused one), else kDone.
  StepResult rules_kept(const std::string& action, const std::vector<std::string>& args,
                        world::Scene before);

  const Vocabulary& vocabulary_;
  const TampProblem& problem_;
  const SolveOptions& options_;
  // After a simulation: the time limit moved on by the time simulating took (SolveOptions).
  void discount_simulation();

  Stopwatch clock_;
  Deadline limit_;     // options.time_limit from the start
  Deadline deadline_;  // the earlier of limit_ (moved on by the simulations) and options.deadline
  Rng rng_;
  motion::MotionPlanner motion_planner_;
  motion::SkillContext context_;
  SolveResult result_;
  std::unique_ptr<physics::PhysicsWorld> physics_;
  world::Scene scene_;
};

}  // namespace di::tamp

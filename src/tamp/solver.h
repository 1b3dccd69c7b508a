// The TAMP solver: abstract the scene with a domain's predicates, plan with the in-process task
// planner, refine every step with its action's skill and execute it in the world; success iff the
// true goal holds in the final scene under P's classifiers and no task rule was broken.
//
// Strict by default: a skill that fails on a step of the plan means the task plan asked for
// something physically impossible, and the solve fails there with the skill's reason. With
// `replans` K > 0 the failed ground action is excluded in that state and the solver replans from
// the current scene, up to K times. The solver accepts any domain whose predicates and actions are
// elements of the vocabulary (same name and arity) and refuses other names with an InputError. It
// does no file I/O and no logging: the domain search calls it thousands of times.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "motion/planner.h"
#include "motion/skills.h"
#include "pddl/model.h"
#include "pddl/parser.h"
#include "physics/options.h"
#include "planner/planner.h"
#include "tamp/problem.h"
#include "tamp/skill_memo.h"
#include "tamp/vocabulary.h"
#include "world/robot.h"

namespace di::tamp {

struct SolveOptions {
  int replans = 0;
  // Seconds for the whole solve: planning and execution. With physics, the simulation's own time
  // is not counted (it grows with the plan's length, each step's bounded by its trajectory and the
  // settle and gripper caps): the limit bounds the deciding, as it does kinematically.
  double time_limit = 30.0;
  // The caller's deadline (a domain search's budget, a command's): the solve stops there as at its
  // own time limit, also inside the task planner and the motion planner.
  Deadline deadline = Deadline::never();
  std::uint64_t seed = 0;  // of the skills' sampling
  // Keep every executed step's trajectory and scenes (for demonstrations and pictures).
  bool keep_trajectory = false;
  motion::SkillOptions skills = [] {
    motion::SkillOptions o;
    o.placement_candidates = 128;  // crowded sinks, stoves and bins need more tries
    return o;
  }();
  // Each query ends at its iteration budget (motion::PlannerOptions::max_iterations), so that a
  // solve's outcome does not depend on the machine's load; the time limit is a safety net far
  // above what the budget takes (a failing query spends its 100 iterations in 0.1-0.4 s here).
  motion::PlannerOptions motion{.max_iterations = 100, .time_limit = 5.0};
  planner::SearchKind search = planner::SearchKind::kGbfsFF;
  // The task planner's planner::Options::tie_breaking_seed (off: the grounding's order).
  std::optional<std::uint64_t> planner_tie_breaking_seed;
  // Answers skills from this memo when it has seen the step (not owned; ignored with
  // keep_trajectory or physics, as the memo keeps no trajectories).
  SkillMemo* memo = nullptr;
  // Execute every step in the physical world (physics/world.h) instead of kinematically: the
  // initial scene settles first, each skill's trajectory runs there and the bodies settle, and
  // the next step starts from the settled scene. A step whose settled state lacks its expected
  // effects, or breaks a goal atom already reached, fails the solve with the reason
  // (tamp/physical_check.h); success is the goal on the settled state. Unset: kinematic.
  std::optional<physics::PhysicsOptions> physics;
  // With physics and keep_trajectory, a scene of the physical execution every this many simulated
  // seconds (for demonstrations and pictures).
  double physics_frame_period = 0.25;
};

struct ExecutedStep {
  std::string action;
  std::vector<std::string> args;
  world::Scene before;  // the scene when the step was triggered
  motion::Trajectory trajectory;
  world::Scene after;  // the scene it left: the skill's, or the physical one settled
  // Physical executions only: scenes sampled along it (SolveOptions::physics_frame_period), the
  // settled one last.
  std::vector<world::Scene> frames;
};

// A step the world refused: a skill failed on it, or it broke a task rule.
struct RefusedStep {
  std::string action;
  std::vector<std::string> args;
  world::Scene before;  // the scene the step was tried in
};

struct SolveResult {
  bool success = false;
  bool limit_hit = false;  // a limit ended the solve (its time limit, or the planner's own)
  bool no_plan = false;    // the task planner proved that the domain has no plan
  // The last step tried, when the world refused it: the step that ended a failed solve.
  std::optional<RefusedStep> refused;
  std::vector<std::string> plan;  // the executed steps, "(pick b1)"
  // The same steps over the domain's actions and the problem's objects in TampProblem::objects
  // order (the object ids of build_planning_problem), for the plan validator.
  pddl::Plan executed;
  std::vector<ExecutedStep> steps;        // with keep_trajectory
  long long motion_queries = 0;           // posed to the motion planner
  long long memoized_motion_queries = 0;  // answered from SolveOptions::memo instead
  int planner_calls = 0;
  int replans = 0;
  double time_s = 0.0;
  double planning_s = 0.0;
  double motion_s = 0.0;
  std::string reason;        // why it failed; empty on success
  world::Scene final_scene;  // with physics: where the bodies ended, also after a failed step
  // Physical executions only: what failed (PhysicalFailure's names: "fell", "slipped", "toppled",
  // "pushed another body", "other"; empty when no step failed physically), the simulated time
  // and the part of it slept through, and the wall-clock time spent simulating (also in time_s).
  std::string physical_failure;
  double simulated_s = 0.0;
  double slept_s = 0.0;  // of simulated_s, moves slept through (physics::PhysicsOptions)
  double physics_s = 0.0;
};

// Throws InputError unless every type, predicate and action of `domain` is in the vocabulary of
// `signature` (predicates and actions with its arity). With the parser's `source` the error
// carries the declaration's file:line:column.
void check_domain(const Signature& signature, const pddl::Domain& domain,
                  const pddl::DomainSource* source = nullptr);

// The planning problem of `problem` for `domain`: objects typed by the nearest type the domain
// declares, init = the atoms of the domain's predicates true under the vocabulary's classifiers.
// Returns false (with `why`) when a goal atom's predicate is not in the domain: the domain cannot
// express the goal (out.objects and out.init are complete even then).
bool build_planning_problem(const Vocabulary& vocabulary, const pddl::Domain& domain,
                            const TampProblem& problem, const world::Scene& scene,
                            pddl::Problem& out, std::string& why);

// The planning problem of `problem`'s initial scene for `domain` (build_planning_problem); nullopt
// when the domain cannot express the goal.
std::optional<pddl::Problem> initial_planning_problem(const Vocabulary& vocabulary,
                                                      const pddl::Domain& domain,
                                                      const TampProblem& problem);

// The task planner's answer for the planning problem of `problem`'s initial scene, as a strict
// solve with `options` plans first (its search and tie-breaking, options.time_limit); nullopt when
// the domain cannot express the goal.
std::optional<planner::Result> plan_initial(const Vocabulary& vocabulary,
                                            const pddl::Domain& domain, const TampProblem& problem,
                                            const SolveOptions& options = {});

// The task plan a strict solve of `problem` with `domain` and `options` executes first: the problem
// built from the initial scene, planned with the options' search and tie-breaking (a solve makes
// the same call, so it is the same plan). nullopt when there is none: the domain cannot express the
// goal, or the planner finds no plan within options.time_limit.
std::optional<pddl::Plan> initial_task_plan(const Vocabulary& vocabulary,
                                            const pddl::Domain& domain, const TampProblem& problem,
                                            const SolveOptions& options = {});

// Solves with the classifiers and skills of one vocabulary, which it refers to: the vocabulary
// must outlive the solver (Vocabulary::standard() does). Domains are checked against that
// vocabulary's signature.
class TampSolver {
 public:
  explicit TampSolver(const Vocabulary& vocabulary, world::Robot robot = world::Robot::panda());
  SolveResult solve(const pddl::Domain& domain, const TampProblem& problem,
                    const SolveOptions& options = {}) const;
  // Executes a given plan (any planner's, over `domain`'s actions and the objects in
  // build_planning_problem's order) step by step with the skills, without planning: the first
  // step the world refuses ends it (reason "step k (a x y) failed: ..."), and it succeeds iff the
  // goal holds after the last step. `options.replans` is not used.
  SolveResult execute(const pddl::Domain& domain, const TampProblem& problem,
                      const pddl::Plan& plan, const SolveOptions& options = {}) const;
  const world::Robot& robot() const { return robot_; }
  const Vocabulary& vocabulary() const { return *vocabulary_; }

 private:
  const Vocabulary* vocabulary_;  // not owned
  world::Robot robot_;
};

// Conveniences for composition roots: a TampSolver with Vocabulary::standard() and the shipped
// Panda.
SolveResult solve(const pddl::Domain& domain, const TampProblem& problem,
                  const SolveOptions& options = {});
SolveResult execute(const pddl::Domain& domain, const TampProblem& problem, const pddl::Plan& plan,
                    const SolveOptions& options = {});

// Whether the goal holds in the scene under the vocabulary's classifiers, and the first atom that
// does not.
bool goal_holds(const Vocabulary& vocabulary, const TampProblem& problem, const world::Scene& scene,
                std::string* unmet = nullptr);

}  // namespace di::tamp

// plan(D, Q_v) with the full TAMP stack: each validation problem is solved strictly (no replans)
// with the candidate domain: task plan with D, refine every step with its skill and the motion
// planner, execute, and check the true goal under P's classifiers. A step the world refuses fails
// the problem, which is what exposes an incomplete domain. Motion-planner queries and planner calls
// are the solver's own counts. With `memoize`, a step asked again in exactly the same situation
// (scene, action, arguments, random state) is answered from a memo of the tester's earlier solves:
// the outcome is the same, its queries are counted as memoized instead of posed.
//
// What counts as solving a problem. One solve tests one plan: the one the task planner happened to
// return. A domain whose action leaves a parameter unconstrained (unstack ?x ?y without
// (on ?x ?y): see FreeParameter in domain_builder.h) lets the planner name any object there, and on
// small problems its choice can happen to be the right one: the domain then passes Q_v by luck and
// fails on larger problems. So a problem counts as solved only if, after the planner's plan, these
// further plans run as well (all strictly, each a full execution in the world):
//   - rebound plans (`rebound_plans` R, default 1): plans the domain admits as well as the
//     planner's, which differ from it in one argument that no precondition of its action mentions
//     and are still valid under D from the initial state to the goal (rebound_plans() below; drawn
//     with a seeded shuffle). D claims that any object may fill such an argument; a rebound plan
//     asks the world whether that claim holds where it matters for the goal. In a tower of three,
//     (unstack b1 b2) instead of (unstack b1 b0) is refused ("it is not on it").
//   - tie-breakings (`tie_breakings` K, default 1: off): the planner's plans under K − 1 seeded
//     random orders of the successors (planner::Options::tie_breaking_seed).
//   - a loosening plan (only in a test with TestOptions::loosened_from: a contraction step that
//     took a predicate out, or a domain of the expansion tested against the expansion's last one):
//     the planner's plans under the seeded orders up to `loosening_orders` that K does not run, in
//     turn, until one that the tighter domain rejects; that one is executed, right after the
//     problem's first plan (at most one per problem). The planner's first plan often does not use
//     what a missing precondition allows: in cook-and-plate without `clear`, three items are
//     stacked in the order the grounding lists them, and only another order stacks onto an item
//     still on the stove, which the world refuses. A plan the tighter domain admits is not
//     executed (it costs no query): the missing preconditions did not make it possible. The
//     tighter domain's own test need not have run it either, so this is a targeted check, not a
//     proof that the looser domain is right.
// The tie-breakings and rebound plans run only when the planner's first plans solved all of Q_v, so
// a candidate that fails costs what it cost before (but for the loosening plans of the problems
// before the one it fails); a plan already executed on the problem is not executed again
// (execution is a function of the plan, the scene and the skills' seed, which all plans share); a
// domain that binds every parameter has no rebound plan and pays nothing extra.
//
// Why these defaults (measured with `bench generalisation`, docs/results.md): on the unstacking
// domain without `on` and 3-block validation towers, the planner names the right ?y under every
// tie-breaking (the FF heuristic, not a tie, picks the only block worth clearing), so K = 2 or 3
// does not reject it while it doubles the queries of every task whose plans can be reordered
// (sorting, washing, …); one rebound plan rejects it and costs nothing on the tasks whose found
// domains bind every parameter or admit no other valid binding.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "inference/tester.h"
#include "tamp/problem.h"
#include "tamp/solver.h"

namespace di::inference {

// What `infer` and the benchmarks use (see above).
inline constexpr int kDefaultTieBreakings = 1;
inline constexpr int kDefaultReboundPlans = 1;
// The orders of the grounding (the planner's own first) a test with TestOptions::loosened_from
// draws plans from by default.
inline constexpr int kDefaultLooseningOrders = 3;

// The plans valid under `domain` from `problem`'s initial state to its goal that differ from
// `plan` in exactly one argument of one step, an argument of a parameter that no precondition of
// the step's action mentions (pddl::unconstrained_parameters): in step order, then parameter, then
// object.
std::vector<pddl::Plan> rebound_plans(const pddl::Domain& domain, const pddl::Problem& problem,
                                      const pddl::Plan& plan);

struct TampTesterOptions {
  bool memoize = false;
  int tie_breakings = kDefaultTieBreakings;  // K ≥ 1
  // Rebound plans tried per problem (R ≥ 0): plans D admits as well as the planner's, which differ
  // from it in one argument that no precondition of its action mentions.
  int rebound_plans = kDefaultReboundPlans;
  // Orders of the grounding (≥ 1, the planner's own first) a test against a tighter domain draws
  // its loosening plan from; at most tie_breakings: none (the tester of the paper's Algorithm 1).
  int loosening_orders = kDefaultLooseningOrders;
  // The seeded tie-breakings use seeds tie_breaking_seed, tie_breaking_seed + 1, …; rebound plans
  // of problem i are drawn with seed tie_breaking_seed + i.
  std::uint64_t tie_breaking_seed = 1;
  tamp::SolveOptions solve = {};  // replans is forced to 0: the test is strict
};

class TampTester : public Tester {
 public:
  // Solves with `vocabulary`'s classifiers and skills; the vocabulary must outlive the tester.
  TampTester(const tamp::Vocabulary& vocabulary, std::vector<tamp::TampProblem> problems,
             TampTesterOptions options = {});

  int problem_count() const override { return static_cast<int>(problems_.size()); }
  std::vector<std::string> goal_predicates() const override;
  TestOutcome test(const DomainSet& set, const pddl::Domain& domain,
                   const TestOptions& options = {}) override;
  // The task planner of the strict solve's first call (tamp::plan_initial), with the solve's
  // options.
  Plannable plannable(const pddl::Domain& domain, int index) override;
  std::string problem_name(int index) const override;

  const std::vector<tamp::TampProblem>& problems() const { return problems_; }

 private:
  // The first failure's problem, whether it had no plan, and the step the world refused.
  void note_failure(TestOutcome& outcome, std::size_t problem, const tamp::SolveResult& r) const;

  std::vector<tamp::TampProblem> problems_;
  TampTesterOptions options_;
  tamp::TampSolver solver_;
  std::unique_ptr<tamp::SkillMemo> memo_;
};

}  // namespace di::inference

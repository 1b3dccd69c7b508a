// The tester of the domain search: plan(D, Q_v) of Algorithm 1. A tester owns the validation
// problem set Q_v and answers, for a candidate domain set ω and its built PDDL domain D, whether D
// solves every problem of Q_v. Testers count their own cost: the search reads it from the outcome.
//
// Implementations:
//   - SymbolicTester (symbolic_tester.h): task plan with D, then execute the plan against a
//     ground-truth reference domain; each executed step is one "motion query".
//   - the TAMP tester (inference/tamp_tester.h, on tamp::TampSolver and the tasks of the
//     twelve-task issue; it lives here since inference sits above tamp): the strict TAMP solve of
//     each validation problem (task plan with D -> skills -> motion planner -> execute -> goal
//     check), counting real motion-planner queries and, separately, those answered from a memo of
//     queries already posed in an identical scene. A problem counts as solved only if further
//     plans the domain admits run too (rebound plans; tamp_tester.h says why).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/timer.h"
#include "inference/domain_set.h"
#include "pddl/model.h"
#include "tamp/logical_state.h"

namespace di::inference {

struct TestOptions {
  // plan(D, Q_v) of Algorithm 1 stops at the first failing problem: one failure decides the
  // answer. The hill-climbing baseline needs the success rate over all of Q_v, so it turns this
  // off.
  bool stop_at_first_failure = true;
  // The search's wall-time budget: a tester checks it between problems (and may inside one) and,
  // when it has passed, stops with timed_out set. Its answer is then unknown, not a failure.
  Deadline deadline = Deadline::never();
  // A domain with more preconditions than the candidate's, which the search could have chosen
  // instead: the set a contraction step took a predicate out of, or the last domain of the
  // expansion. The TAMP tester then also executes the plans that further orders of the grounding
  // give and that this domain rejects: a looser precondition the planner's first plan did not use
  // is untested (tamp_tester.h). Null: none.
  const pddl::Domain* loosened_from = nullptr;
};

// A step of a validation problem's execution that the world refused (a skill failed on it, or it
// broke a task rule): the action and its arguments, and the logical state over all of P in which
// it was tried. The precondition refinement (search.h) reads off it which dropped precondition
// atoms were false there.
struct RefusedStep {
  int problem = 0;  // index into Q_v
  std::string action;
  std::vector<std::string> args;
  tamp::LogicalState state;
  bool operator==(const RefusedStep&) const = default;
};

struct TestOutcome {
  bool solved = false;  // every problem of Q_v solved (problems_solved == problem_count)
  int problems_solved = 0;
  int problems_tried = 0;
  std::int64_t motion_queries = 0;           // queries posed to motion planners (the paper's count)
  std::int64_t memoized_motion_queries = 0;  // queries answered from the memo instead
  std::int64_t planner_calls = 0;            // task-planner calls
  // Further plans of the TAMP tester (tie-breakings, rebound plans) not executed because the same
  // plan had run on that problem already: its outcome is known.
  std::int64_t repeated_plans = 0;
  std::string failure;     // why the first failing problem failed; empty if solved
  bool timed_out = false;  // stopped at TestOptions::deadline; then solved is false
  // A problem failed because its own solve stopped on a limit (the per-problem time limit, or the
  // task planner's): its answer is unknown rather than negative.
  bool limit_hit = false;
  // The first failing problem (index into Q_v; -1 if none), whether its task planner proved that
  // the domain has no plan for it, and the step the world refused, if one was.
  int failed_problem = -1;
  bool no_plan = false;
  std::optional<RefusedStep> refused;

  bool operator==(const TestOutcome&) const = default;
};

Json to_json(const TestOutcome& outcome);

// The predicate names of `goal`, sorted, each once (for Tester::goal_predicates).
std::vector<std::string> predicate_names_of(std::span<const tamp::NamedAtom> goal);

class Tester {
 public:
  virtual ~Tester() = default;
  // |Q_v|.
  virtual int problem_count() const = 0;
  // The predicates Q_v's goals are stated in (names, sorted, each once). A domain that lacks one
  // cannot state that goal, so it solves no problem that has it.
  virtual std::vector<std::string> goal_predicates() const = 0;
  // plan(D, Q_v). `set` is ω (the TAMP tester takes the motion planners C_D of ω's actions from
  // it); `domain` is the PDDL domain built from ω. Must be deterministic for the same inputs.
  virtual TestOutcome test(const DomainSet& set, const pddl::Domain& domain,
                           const TestOptions& options = {}) = 0;
  // Whether `domain` admits a task plan for problem `index` of Q_v: the task planner alone, as the
  // test's first planner call makes it (no skill runs, no motion-planner query; one planner call).
  // kUnknown when the planner stopped on a limit.
  enum class Plannable { kYes, kNo, kUnknown };
  virtual Plannable plannable(const pddl::Domain& domain, int index) = 0;
  // The name of problem `index` (for reports).
  virtual std::string problem_name(int index) const = 0;
};

}  // namespace di::inference

// The domain search (paper Section IV-D) and the baselines of Section V-B. Every method tests
// candidate domain sets with a Tester (plan(D, Q_v)), builds each candidate's PDDL domain with a
// DomainBuilder, and reports the final domain, its cost and a trace with one entry per test.
//
// Methods (all single contraction pass, justified by Assumption 1: once removing e from D fails,
// removing e from any subset of D fails too, so a removal that failed need not be retried):
//   kOurs (Algorithm 1): D = ω_top ∪ goal_support (below); while plan(D, Q_v) fails: add top(L)
//     to D, append it to the element list, pop it from L. Then D_optm = D; for each e of the
//     element list (D's first elements by descending score, then the added ones in order) except
//     the goal predicates: if plan(D_optm − e) succeeds, D_optm = D_optm − e. Fails if L runs out
//     before D solves Q_v.
//     Goal support (beyond the paper): the estimator cannot score highly what no training task
//     made relevant, such as the goal predicate of a new task, and Algorithm 1 would then expand
//     through every better-scored element before reaching it. Two facts need no test: a domain
//     without a predicate of Q_v's goals cannot state them (every test fails, so the goal
//     predicates are in every answer and are never tried for removal), and a goal that does not
//     already hold needs an action that adds its predicate. So D starts with the goal predicates
//     and, for each one no action of D adds, the best-scored demonstrated action that adds it
//     (its lifted post-image over P minus its precondition, domain_builder.h).
//     Precondition refinement (beyond the paper; inference/refinement.h): where Algorithm 1 is
//     bound to fail because a validation problem has no task plan that any domain of the
//     expansion could give it, the precondition atoms that block it are found and left out; with
//     options.refine.enabled = false the search is Algorithm 1 exactly.
//     Loosening plans (beyond the paper; tamp_tester.h): each domain of the expansion is tested
//     against the expansion's last domain (D with every element of L added), so that the TAMP
//     tester also runs, per problem, one plan of another order of the grounding that the last
//     domain rejects: with three items, the planner's first plan need not use what D lacks.
//   Every method's contraction tests the removal of a predicate against the domain it is taken
//     out of in the same way.
//   kRib (random initial, blind): ω = each element of P ∪ A independently with probability
//     `rib_inclusion` (seeded); while not solved, add a uniformly random element outside ω; then
//     contract over ω's elements in a random (seeded) order. Scores are not used.
//   kContraction: D = P ∪ A; if it does not solve Q_v the search fails (by Assumption 2 no subset
//     does); otherwise contract over all elements in a random (seeded) order, as RIB does.
//   kHillClimbing (blind): D = ∅; at each step try adding every single element outside D and
//     measure the success rate over all of Q_v (no early stop); move to the best one (ties by
//     name). When the best addition only equals the rate the climb takes a sideways (plateau) move
//     to a random best candidate (seeded), at most `plateau_moves` times in all (-1: no limit;
//     0: strict hill-climbing, which from ∅ usually stops at once, since no single element solves
//     anything); with none left, or when every addition lowers the rate, it stops and fails. It
//     stops as soon as D solves all of Q_v, then contracts over its elements in the order they
//     were added.
// Budgets: before each test the search checks max_tests, max_motion_queries and the wall-time
// limit (which the tester also gets, to stop inside a test); when one is exhausted it stops,
// reports which, and returns the best domain set so far (the last one known to solve Q_v, else the
// current candidate, with solved = false). A test cut short by the deadline counts (its costs are
// in the totals and the trace) but decides nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "inference/domain_builder.h"
#include "inference/domain_set.h"
#include "inference/refinement.h"
#include "inference/scores.h"
#include "inference/search_methods.h"
#include "inference/tester.h"

namespace di::inference {

struct Budget {
  std::int64_t max_tests = -1;           // -1: no limit
  std::int64_t max_motion_queries = -1;  // -1: no limit
  double time_s = std::numeric_limits<double>::infinity();
};

struct TraceEntry;

struct SearchOptions {
  Method method = Method::kOurs;
  std::uint64_t seed = 0;  // RIB, Contraction order, hill-climbing plateau moves
  Budget budget;
  double rib_inclusion = 0.5;
  int plateau_moves = -1;
  // kOurs only; the baselines are the paper's.
  RefineOptions refine;
  // Called after every test with its trace entry (progress for a user; may be empty).
  std::function<void(const TraceEntry&)> on_test;
};

struct TraceEntry {
  std::string stage;                      // "initial", "expand", "contract", "climb"
  std::string change;                     // "+predicate on", "-action pick", "" for an initial test
  DomainSet set;                          // the domain set tested
  std::vector<PreconditionAtom> dropped;  // precondition atoms left out of its domain (refinement)
  TestOutcome outcome;                    // of this test
  std::int64_t motion_queries_total = 0;  // so far, this test included
  std::int64_t planner_calls_total = 0;
  double time_s = 0;  // since the search started
};

// What goal support adds to ω_top (kOurs): the goal predicates outside it, then the achievers it
// chose, in that order.
struct GoalSupport {
  std::vector<Element> predicates;  // Q_v's goal predicates (all of them, in ω_top or not)
  std::vector<Element> added;       // elements outside `top` that goal support adds
};
// Throws InputError naming a goal predicate the builder's signature lacks.
GoalSupport goal_support(const DomainBuilder& builder, const Scores& scores, const DomainSet& top,
                         const std::vector<std::string>& goal_predicates);

struct SearchResult {
  Method method = Method::kOurs;
  DomainSet domain_set;
  std::vector<Element> goal_support;           // GoalSupport::added (kOurs)
  pddl::Domain domain;                         // built from domain_set
  std::vector<std::string> unbuilt_actions;    // actions of domain_set without demonstrations
  std::vector<FreeParameter> free_parameters;  // of `domain` (domain_builder.h)
  bool solved = false;                         // domain_set was tested and solves Q_v
  int size = 0;                                // |domain_set|
  std::int64_t tests = 0;
  std::int64_t motion_queries = 0;
  std::int64_t memoized_motion_queries = 0;
  std::int64_t planner_calls = 0;
  std::int64_t repeated_plans = 0;  // TestOutcome::repeated_plans, summed
  double time_s = 0;
  bool budget_exhausted = false;
  // "max tests", "max motion queries", "time limit", "interrupted" (SIGINT or SIGTERM).
  std::string budget_reason;
  // Tests that failed because a problem's solve stopped on a limit (TestOutcome::limit_hit): when
  // the search fails with some, its answer is unknown, not negative.
  std::int64_t limited_tests = 0;
  std::string failure;  // why the search failed, if it did
  std::vector<TraceEntry> trace;
  // What the precondition refinement did (kOurs); `domain` leaves out refinement.dropped.
  RefinementReport refinement;
  // Every precondition atom of `domain`'s actions, kept or dropped, with the demonstrated steps it
  // came from and why.
  std::vector<PreconditionRecord> preconditions;
};

// Whether search.cpp has a runner for `method` (every method of search_methods.h must: a test).
bool has_runner(Method method);

// `scores` is required by the methods that use them (kOurs) and ignored by the blind baselines
// (nullptr allowed there). Throws InputError if kOurs gets no scores.
SearchResult search(const DomainBuilder& builder, const Scores* scores, Tester& tester,
                    const SearchOptions& options = {});

// {"method", "solved", "predicates", "actions", "goal_support": ["predicate labeled", …], "size",
// "unbuilt_actions", "free_parameters":
//  [{"action", "parameter": "?x2", "bound_in_demonstrations": ["(on ?x1 ?x2)", …]}, …],
//  "motion_queries", "memoized_motion_queries", "planner_calls", "repeated_plans", "tests",
//  "time_s", "budget_exhausted", "budget_reason", "limited_tests", "failure", "trace": [{"stage",
//  "change", "predicates", "actions", "dropped_preconditions", "solved", "problems_solved",
//  "problems_tried", "motion_queries", "planner_calls", "repeated_plans", "failure", "timed_out",
//  "limit_hit", "failed_problem", "no_plan", "refused_step", "motion_queries_total",
//  "planner_calls_total", "time_s"}, …],
//  "refinement": {"ran", "attempts", "planner_calls", "failure", "dropped": [{"action", "atom",
//   "plausibility", "problem"}], "needed": [{"action", "atom", "plausibility", "refusal"}],
//   "blocking": [{"action", "atom", "plausibility", "problem", "needed", "demonstration_needed"}]},
//  "preconditions": [{"action", "atom", "kept", "reason", "steps": [{"demonstration", "step",
//   "action", "atom"}]}]}   (demonstrations and steps counted from 1)
Json to_json(const tamp::Signature& signature, const SearchResult& result);

}  // namespace di::inference

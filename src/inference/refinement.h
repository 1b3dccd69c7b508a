// Precondition refinement (beyond the paper; on by default in `infer`, the benchmarks and
// `evaluate`; search.h runs it inside Algorithm 1).
//
// The problem. A precondition is the intersection of an action's lifted pre-images (domain
// builder), so with one demonstration it keeps whatever held every time the action was shown: in
// a demonstration whose towers are two blocks high, `unstack ?x1 ?x2` requires (on-table ?x2).
// Algorithm 1 adds and removes whole predicates and actions only; it cannot take such an atom out
// of a predicate the domain needs, and ends with "the priority list ran out".
//
// When refinement runs. Only where Algorithm 1 is bound to fail, so that wherever it succeeds the
// search is unchanged (same tests, same domain, same queries): after a test in which a validation
// problem has no task plan (the planner proved it), the search asks whether that problem has a
// plan with every demonstrated action added. A domain Algorithm 1 can still reach holds D's
// predicates and some of those actions; adding a predicate only adds preconditions (a plan of the
// larger domain is a plan of the smaller one), and adding actions only adds plans, so when even
// that domain has no plan, no later domain of the expansion solves Q_v. Refinement then starts
// from D. It also runs once on the last domain when the priority list runs out.
//
// One attempt at D.
//   1. Candidates: every precondition atom of D's actions over D's predicates that the action does
//      not delete (an atom it makes false is an effect, not a coincidence), less the atoms found
//      needed (step 4).
//   2. If some problem of Q_v has no task plan even without all of them, no atom blocks it: the
//      attempt fails (the expansion goes on).
//   3. Otherwise a deletion filter over the candidates, most plausible first (PreconditionPrior,
//      learned from the training tasks): each is put back when every problem of Q_v still has a
//      task plan with it, else it stays dropped. The dropped set is minimal: putting any one back
//      leaves some problem without a plan. These checks are task-planner calls only, with no motion
//      query (Tester::plannable).
//   4. D without the dropped atoms is tested with the same strict tester as every candidate (TAMP:
//      skills, motion planner, execution, rebound plans). The motion level is the safety net: when
//      the world refuses a step, every dropped atom of the step's action that is false in the state
//      it was tried in is needed (unstacking a covered block); it goes back, and the attempt
//      resumes at step 1. A refusal that no dropped atom explains, or any other failure, ends the
//      attempt. What was found needed holds for later attempts until a predicate is added (which
//      may have been what the refused step really lacked).
// When an attempt fails at step 2 (or D has no candidate), what D lacks is an action: the expansion
// adds next the first action of L that gives every problem a task plan once the candidates are
// dropped (action_that_unblocks), not every better-scored element before it.
// After a refined domain solves Q_v, Algorithm 1's contraction runs as usual, with the dropped
// atoms left out of every domain it tests.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/json.h"
#include "inference/domain_builder.h"
#include "inference/domain_set.h"
#include "inference/precondition_prior.h"
#include "inference/tester.h"

namespace di::inference {

struct RefineOptions {
  bool enabled = true;
  // The order of the deletion filter; null: every atom 0.5 (ties in signature order).
  std::shared_ptr<const PreconditionPrior> prior;
};

// An atom left out of the returned domain.
struct DroppedPrecondition {
  PreconditionAtom atom;
  double plausibility = 0;
  std::string problem;  // a validation problem that has no task plan with it
  bool operator==(const DroppedPrecondition&) const = default;
};

// An atom put back because the world refused a step without it.
struct NeededPrecondition {
  PreconditionAtom atom;
  double plausibility = 0;
  std::string refusal;  // the tester's failure: "v-2: step 3 (unstack b1 b2) failed: ..."
  bool operator==(const NeededPrecondition&) const = default;
};

// When the search fails: an atom that blocks Q_v (the last minimal dropped set), and whether the
// world was found to need it.
struct BlockingPrecondition {
  PreconditionAtom atom;
  double plausibility = 0;
  std::string problem;  // a validation problem with no task plan while it is there
  std::string needed;   // empty, or the refusal that showed it is needed
  bool operator==(const BlockingPrecondition&) const = default;
};

struct RefinementReport {
  bool ran = false;  // at least one attempt
  int attempts = 0;
  std::int64_t planner_calls = 0;  // of the plan checks (steps 2-3 and the trigger); no queries
  std::vector<DroppedPrecondition> dropped;    // of the returned domain
  std::vector<NeededPrecondition> needed;      // of the attempt that returned it (or the last one)
  std::vector<BlockingPrecondition> blocking;  // when no attempt succeeded
  std::string failure;                         // why the last attempt failed
};

// What `infer` reports for each precondition atom of a domain, kept or dropped.
struct PreconditionRecord {
  PreconditionAtom atom;
  bool kept = true;
  std::vector<DemonstratedStep> steps;  // the demonstrated instances it held in
  std::string reason;
};

// {"ran", "attempts", "planner_calls", "failure", "dropped": [{"action", "atom", "plausibility",
//  "problem"}], "needed": [{…, "refusal"}], "blocking": [{…, "problem", "needed",
//  "demonstration_needed"}]}
Json to_json(const tamp::Signature& signature, const RefinementReport& report);

// The further demonstration that would take a blocking atom out: "a demonstration of unstack in
// which (on-table ?x2) is false".
std::string demonstration_needed(const tamp::Signature& signature, const PreconditionAtom& atom);

// The records of every precondition atom of `set`'s built actions over its predicates, and of every
// atom the refinement dropped from them (also when the contraction took its predicate out
// afterwards), in action then atom order.
std::vector<PreconditionRecord> precondition_records(const DomainBuilder& builder,
                                                     const DomainSet& set,
                                                     const RefinementReport& report);

class Refiner {
 public:
  // Tests `set` without `dropped` (the search's own test: budgets, trace, costs); `change`
  // describes it for the trace.
  using TestFn =
      std::function<TestOutcome(const DomainSet& set, const std::vector<PreconditionAtom>& dropped,
                                const std::string& change)>;
  // Throws (the search's budget exception) when a budget is used up; called before each check.
  using BudgetCheck = std::function<void()>;

  Refiner(const DomainBuilder& builder, Tester& tester, RefineOptions options, TestFn test,
          BudgetCheck check_budget);

  // Whether refinement should start at `set`, whose test gave `outcome`: a problem without a task
  // plan that no domain of the expansion can give one (see above), and no attempt at `set` yet.
  bool should_refine(const DomainSet& set, const TestOutcome& outcome);
  // Whether an attempt was made at `set` already.
  bool tried(const DomainSet& set) const;
  // One attempt at `set`: the dropped atoms of a domain that solves Q_v, or nullopt.
  std::optional<std::vector<PreconditionAtom>> refine(const DomainSet& set);

  // When the attempt at `set` failed at step 2 (some problem of Q_v has no task plan even without
  // every candidate atom, or there is no candidate at all): the first action of `later` (the rest
  // of the priority list) with which every problem has a task plan once the candidates are
  // dropped, found by task-planner calls only. Adding a predicate cannot do that (it adds
  // preconditions only, and its own kept-true atoms are candidates), so the expansion, bound to
  // fail without the refinement, can add that action next rather than every element before it,
  // which the contraction would then have to test out one by one (search.h). nullopt: no attempt
  // at `set`, or it failed otherwise, or no single action does it.
  std::optional<int> action_that_unblocks(const DomainSet& set, std::span<const Element> later);

  double plausibility(const PreconditionAtom& atom) const;
  const RefinementReport& report() const { return report_; }

 private:
  // The first problem of Q_v (checked from the last one found without a plan) for which `set`
  // without `dropped` has no task plan, or -1 when all have one.
  int first_unplannable(const DomainSet& set, const std::vector<PreconditionAtom>& dropped);
  // Step 1's candidates at `set` (before the needed atoms are taken out).
  std::vector<PreconditionAtom> candidates(const DomainSet& set) const;
  // Whether every problem of Q_v has a task plan with `set` without its open candidates.
  bool plannable_without_candidates(const DomainSet& set);

  const DomainBuilder& builder_;
  Tester& tester_;
  RefineOptions options_;
  TestFn test_;
  BudgetCheck check_budget_;
  RefinementReport report_;
  std::vector<DomainSet> tried_;
  // Atoms the world refused a step without, and the predicates of the domain it was shown under.
  std::vector<NeededPrecondition> needed_;
  std::vector<int> needed_predicates_;
  int hint_ = 0;
  bool lacks_an_action_ = false;  // the last attempt failed at step 2 or had no candidate
};

}  // namespace di::inference

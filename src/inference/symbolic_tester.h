// A symbolic tester: plan(D, Q_v) against a ground-truth "physics" given as a reference PDDL domain
// over the whole vocabulary P ∪ A. For each validation problem it
//   1. builds the candidate's problem (build_problem): the initial state seen through ω's
//      predicates; a goal atom over a predicate outside ω fails the problem at once (the task
//      planner cannot state the goal), with no planner call;
//   2. task-plans with the candidate domain D (planner::solve: one planner call);
//   3. executes the plan in the reference semantics, step by step, as a robot would: a step whose
//      reference precondition is false fails like a skill failing in the world. Each executed step
//      (the failing one included) is one "motion query": it stands for the motion planning and
//      execution of one action's skill;
//   4. checks the true goal in the resulting reference state.
// It is the tester of the symbolic benchmarks and of the search tests, and a check of an inferred
// domain against an oracle domain. Queries are counted without memoization unless asked for;
// with it, a step posed again in an identical reference state is counted as memoized instead.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "demo/logical.h"
#include "inference/tester.h"
#include "pddl/model.h"
#include "pddl/parser.h"
#include "planner/planner.h"
#include "tamp/signature.h"

namespace di::inference {

// A validation (or demonstration) problem at the logical level: typed objects, the full initial
// logical state over P, and a conjunctive goal of true atoms.
struct LogicalProblem {
  std::string name;
  std::vector<tamp::ObjectDecl> objects;
  tamp::LogicalState initial;
  std::vector<tamp::NamedAtom> goal;
  bool operator==(const LogicalProblem&) const = default;
};

// The signature of a domain's predicates and actions, with its type hierarchy and constants. Throws
// InputError on an (either ...) parameter type, which a vocabulary signature cannot express (at the
// element's location when `source` says where the domain declared it).
tamp::Signature signature_of(const pddl::Domain& domain,
                             const pddl::DomainSource* source = nullptr);

// A PDDL problem as a LogicalProblem. Throws InputError on a negative goal literal.
LogicalProblem logical_problem_of(const pddl::Domain& domain, const pddl::Problem& problem);

// The logical trajectory of a trace: the problem's objects, its states by name, each action with
// the state before it as its pre-image and the state after it as its post-image.
demo::LogicalTrajectory logical_trajectory(const pddl::Domain& domain, const pddl::Problem& problem,
                                           const pddl::Trace& trace);

// Executes `plan` in `domain` from the problem's initial state and records the logical trajectory:
// every step with its pre-image (state before) and post-image (state after), as the classifiers of
// P would see a simulated demonstration. Throws InputError if a step is not applicable.
demo::LogicalTrajectory record_trajectory(const pddl::Domain& domain, const pddl::Problem& problem,
                                          const pddl::Plan& plan);

struct SymbolicTesterOptions {
  planner::Options planner = default_planner_options();
  bool memoize_queries = false;

  static planner::Options default_planner_options() {
    planner::Options o;
    o.limits.time_s = 10;
    o.limits.max_expansions = 200000;
    return o;
  }
};

class SymbolicTester : public Tester {
 public:
  // Throws InputError if a problem does not fit the reference domain (unknown predicate, object
  // or type; a goal over a predicate the reference lacks).
  SymbolicTester(pddl::Domain reference, std::vector<LogicalProblem> problems,
                 SymbolicTesterOptions options = {});

  int problem_count() const override { return static_cast<int>(problems_.size()); }
  std::vector<std::string> goal_predicates() const override;
  TestOutcome test(const DomainSet& set, const pddl::Domain& domain,
                   const TestOptions& options = {}) override;
  Plannable plannable(const pddl::Domain& domain, int index) override;
  std::string problem_name(int index) const override;

  const pddl::Domain& reference() const { return reference_; }
  const std::vector<LogicalProblem>& problems() const { return problems_; }

 private:
  struct Failure {
    bool no_plan = false;
    std::optional<RefusedStep> refused;  // its state: the reference state, over its predicates
  };
  // Runs one problem; returns an empty string on success, else why it failed (and `failure`).
  std::string run(std::size_t index, const pddl::Domain& domain, TestOutcome& outcome,
                  Failure& failure);

  pddl::Domain reference_;
  std::vector<LogicalProblem> problems_;
  std::vector<pddl::Problem> reference_problems_;
  SymbolicTesterOptions options_;
  // (reference state, [action, args...]) of every step already posed.
  std::set<std::pair<std::vector<pddl::GroundAtom>, std::vector<int>>> memo_;
};

}  // namespace di::inference

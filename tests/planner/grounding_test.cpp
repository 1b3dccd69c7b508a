#include "planner/task.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

#include "test_support.h"

namespace di::planner {
namespace {

using testing::parse;

const char* kTypedDomain = R"(
(define (domain typed)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types room ball - object red-ball - ball)
  (:constants home - room)
  (:predicates (at ?b - ball ?r - room) (robot ?r - room) (door ?a - room ?b - room) (heavy ?b - ball))
  (:action move
    :parameters (?from - room ?to - room)
    :precondition (and (robot ?from) (door ?from ?to) (not (= ?from ?to)))
    :effect (and (robot ?to) (not (robot ?from))))
  (:action kick
    :parameters (?b - red-ball ?r - room)
    :precondition (and (robot ?r) (at ?b ?r) (not (heavy ?b)))
    :effect (and (at ?b home) (not (at ?b ?r)))))
)";

const char* kTypedProblem = R"(
(define (problem p) (:domain typed)
  (:objects kitchen hall - room r1 r2 - red-ball plain - ball)
  (:init (robot kitchen) (door kitchen hall) (door hall kitchen) (door hall home) (door hall hall)
         (at r1 kitchen) (at r2 hall) (at plain hall) (heavy r2))
  (:goal (and (at r1 home) (robot home))))
)";

TEST(Grounding, RespectsTypesStaticPreconditionsAndEquality) {
  auto i = parse(kTypedDomain, kTypedProblem);
  GroundTask task = ground(i.domain, i.problem);
  std::vector<std::string> ops;
  for (const auto& op : task.operators)
    ops.push_back(pddl::to_string(i.domain, i.problem, op));
  std::sort(ops.begin(), ops.end());
  // move: only along doors, never onto the same room (door hall hall is excluded by equality).
  // kick: only red balls (not plain), never the heavy r2 (a static negative precondition), and only
  // where the ball can be (r1 starts in the kitchen and may reach home, nowhere else).
  std::vector<std::string> expected = {"(kick r1 home)", "(kick r1 kitchen)", "(move hall home)",
                                       "(move hall kitchen)", "(move kitchen hall)"};
  EXPECT_EQ(ops, expected);
  EXPECT_FALSE(task.goal_unreachable);
  // Static atoms (door, heavy) are not facts; fluent ones are.
  for (const auto& f : task.facts) {
    EXPECT_NE(i.domain.predicates[static_cast<std::size_t>(f.predicate)].name, "door");
    EXPECT_NE(i.domain.predicates[static_cast<std::size_t>(f.predicate)].name, "heavy");
  }
}

TEST(Grounding, UnreachableGoalIsDetectedWithoutSearch) {
  auto i = parse(kTypedDomain, R"(
(define (problem p) (:domain typed)
  (:objects kitchen hall - room r1 r2 - red-ball)
  (:init (robot kitchen) (door kitchen hall) (at r2 hall) (heavy r2))
  (:goal (at r2 home))))");
  GroundTask task = ground(i.domain, i.problem);
  EXPECT_TRUE(task.goal_unreachable);
  Result r = solve(i.domain, i.problem);
  EXPECT_EQ(r.status, Status::kUnsolvable);
  EXPECT_EQ(r.stats.expanded, 0);
}

TEST(Grounding, StaticGoalDecidedAgainstInitialState) {
  auto i = parse(kTypedDomain, R"(
(define (problem p) (:domain typed)
  (:objects kitchen - room r1 - red-ball)
  (:init (robot kitchen) (heavy r1))
  (:goal (and (heavy r1) (not (door kitchen home))))))");
  Result r = solve(i.domain, i.problem);
  EXPECT_EQ(r.status, Status::kSolved);
  EXPECT_TRUE(r.plan.empty());
}

TEST(Grounding, DeleteAndAddOfTheSameAtomLeavesItTrue) {
  auto i = parse(R"(
(define (domain d) (:requirements :strips)
  (:predicates (p) (q))
  (:action a :parameters () :precondition (p) :effect (and (not (p)) (p) (q))))
)",
                 "(define (problem x) (:domain d) (:init (p)) (:goal (and (p) (q))))");
  GroundTask task = ground(i.domain, i.problem);
  ASSERT_EQ(task.operator_count(), 1);
  EXPECT_TRUE(task.del[OperatorId(0)].empty());
  Result r = testing::solve_and_validate(i, {});
  EXPECT_TRUE(r.solved());
  EXPECT_EQ(r.plan.size(), 1u);
}

TEST(Grounding, OperatorsAreReachableInTheRelaxationOnly) {
  // Hanoi: grounding yields moves only onto larger discs or pegs.
  auto i = parse(shipped_domain("hanoi"), hanoi_problem(3));
  GroundTask task = ground(i.domain, i.problem);
  for (const auto& op : task.operators) {
    const auto& d = pddl::object_at(i.domain, i.problem, op.args[0]).name;
    const auto& to = pddl::object_at(i.domain, i.problem, op.args[2]).name;
    if (to.rfind("d", 0) == 0) {
      EXPECT_LT(d, to) << pddl::to_string(i.domain, i.problem, op);
    }
  }
  EXPECT_GT(task.operator_count(), 0);
}

// The reference: the naive fixpoint over every type-fitting binding of every action, by brute
// force, with no join plan. Returns the reachable fluent atoms and the non-contradictory ground
// actions as sets.
std::pair<std::set<pddl::GroundAtom>, std::set<pddl::PlanStep>> reference_grounding(
    const pddl::Domain& domain, const pddl::Problem& problem) {
  std::vector<char> fluent(domain.predicates.size(), 0);
  for (const auto& a : domain.actions) {
    for (const auto& e : a.add_effects)
      fluent[static_cast<std::size_t>(e.predicate)] = 1;
    for (const auto& e : a.delete_effects)
      fluent[static_cast<std::size_t>(e.predicate)] = 1;
  }
  std::set<pddl::GroundAtom> reached(problem.init.begin(), problem.init.end());
  const std::set<pddl::GroundAtom> initial = reached;
  std::set<pddl::PlanStep> actions;
  const int objects = pddl::object_count(domain, problem);
  auto ground_atom = [](const pddl::Atom& atom, const std::vector<pddl::ObjectId>& binding) {
    pddl::GroundAtom g{atom.predicate, {}};
    for (const auto& t : atom.args)
      g.args.push_back(t.is_parameter() ? binding[static_cast<std::size_t>(t.index)] : t.index);
    return g;
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t a = 0; a < domain.actions.size(); ++a) {
      const auto& action = domain.actions[a];
      std::vector<pddl::ObjectId> binding(action.parameters.size());
      std::function<void(std::size_t)> bind = [&](std::size_t p) {
        if (p < binding.size()) {
          for (pddl::ObjectId o = 0; o < objects; ++o) {
            if (!domain.fits(pddl::object_at(domain, problem, o).type, action.parameters[p].types))
              continue;
            binding[p] = o;
            bind(p + 1);
          }
          return;
        }
        std::set<pddl::GroundAtom> positive_fluents;
        for (const auto& lit : action.precondition) {
          if (lit.atom.predicate == pddl::kEquality) {
            auto g = ground_atom(lit.atom, binding);
            if ((g.args[0] == g.args[1]) != lit.positive)
              return;
            continue;
          }
          auto g = ground_atom(lit.atom, binding);
          bool is_fluent = fluent[static_cast<std::size_t>(g.predicate)] != 0;
          if (lit.positive && !reached.count(g))
            return;
          if (!lit.positive && !is_fluent && initial.count(g))
            return;
          if (lit.positive && is_fluent)
            positive_fluents.insert(g);
        }
        for (const auto& lit : action.precondition)
          if (!lit.positive && lit.atom.predicate != pddl::kEquality &&
              positive_fluents.count(ground_atom(lit.atom, binding)))
            return;  // contradictory: dropped by the grounding
        if (!actions.insert({static_cast<pddl::ActionId>(a), binding}).second)
          return;
        for (const auto& e : action.add_effects)
          changed |= reached.insert(ground_atom(e, binding)).second;
      };
      bind(0);
    }
  }
  std::set<pddl::GroundAtom> fluents;
  for (const auto& g : reached)
    if (fluent[static_cast<std::size_t>(g.predicate)])
      fluents.insert(g);
  return {fluents, actions};
}

// The semi-naive fixpoint skips what earlier passes joined; it must still find every atom and
// ground action the naive one does, on domains with static, fluent, typed, negative and equality
// preconditions, and actions joined in several rounds.
TEST(Grounding, SemiNaiveFixpointFindsExactlyWhatTheNaiveOneFinds) {
  std::vector<testing::Instance> instances;
  instances.push_back(parse(kTypedDomain, kTypedProblem));
  instances.push_back(parse(shipped_domain("hanoi"), hanoi_problem(4)));
  instances.push_back(parse(shipped_domain("gripper"), gripper_problem(3)));
  for (std::uint64_t seed : {1, 2})
    instances.push_back(parse(shipped_domain("blocksworld"), blocksworld_problem(4, seed)));
  for (std::uint64_t seed : {1, 5})
    instances.push_back(parse(shipped_domain("logistics"), logistics_problem(2, 3, seed)));
  instances.push_back(parse(read_file(data_path("pddl/switches/domain.pddl")),
                            read_file(data_path("pddl/switches/p4.pddl"))));
  for (const auto& i : instances) {
    GroundTask task = ground(i.domain, i.problem);
    auto [facts, actions] = reference_grounding(i.domain, i.problem);
    std::set<pddl::GroundAtom> got_facts(task.facts.begin(), task.facts.end());
    std::set<pddl::PlanStep> got_actions(task.operators.begin(), task.operators.end());
    EXPECT_EQ(got_facts.size(), task.facts.size()) << "no fact twice";
    EXPECT_EQ(got_actions.size(), task.operators.size()) << "no operator twice";
    EXPECT_EQ(got_facts, facts) << i.problem.name;
    EXPECT_EQ(got_actions, actions) << i.problem.name;
  }
}

}  // namespace
}  // namespace di::planner

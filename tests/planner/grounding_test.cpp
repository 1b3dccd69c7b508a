#include "planner/task.h"

#include <gtest/gtest.h>

#include <algorithm>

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
  EXPECT_TRUE(task.del[0].empty());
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

}  // namespace
}  // namespace di::planner

// The search engine's parts on their own: open lists, the search space, the heuristics.
#include <gtest/gtest.h>

#include "planner/heuristics.h"
#include "planner/open_list.h"
#include "planner/search_space.h"
#include "planner/successor_generator.h"
#include "test_support.h"

namespace di::planner {
namespace {

using testing::parse;

SearchNode node_with(int g, int h) {
  SearchNode n;
  n.g = g;
  n.h = h;
  return n;
}

std::vector<StateId> ids(std::initializer_list<int> values) {
  std::vector<StateId> out;
  for (int v : values)
    out.push_back(StateId(v));
  return out;
}

template <class List>
std::vector<StateId> drain(List& list) {
  std::vector<StateId> order;
  while (!list.empty())
    order.push_back(list.pop());
  return order;
}

TEST(OpenLists, BucketQueueIsLowestKeyFirstAndFifoWithinAKey) {
  BucketQueue q;
  q.push(3, StateId(0));
  q.push(1, StateId(1));
  q.push(3, StateId(2));
  q.push(1, StateId(3));
  q.push(0, StateId(4));
  EXPECT_EQ(drain(q), ids({4, 1, 3, 0, 2}));
}

TEST(OpenLists, PreferredListTakesTurnsAndGainsTurnsOnProgress) {
  PreferredAlternationOpenList open;
  // States 0..3 reached by ordinary operators, 10..13 by preferred ones; all h = 5.
  for (int s = 0; s < 4; ++s)
    open.insert(StateId(s), node_with(0, 5), false);
  for (int s = 10; s < 14; ++s)
    open.insert(StateId(s), node_with(0, 5), true);
  // Turns alternate, preferred first: its list holds only 10..13, the other list all eight.
  std::vector<StateId> first_four;
  for (int i = 0; i < 4; ++i)
    first_four.push_back(open.pop());
  EXPECT_EQ(first_four, ids({10, 0, 11, 1}));
  // Progress: the preferred list gets the next kBoost turns, while it has states.
  open.on_progress();
  EXPECT_EQ(open.pop(), StateId(12));
  EXPECT_EQ(open.pop(), StateId(13));
  // Then the other list, the preferred one being empty.
  EXPECT_EQ(open.pop(), StateId(2));
}

TEST(OpenLists, AstarListOrdersByFThenHThenAge) {
  AstarOpenList open;
  open.insert(StateId(0), node_with(2, 3), false);  // f 5, h 3
  open.insert(StateId(1), node_with(4, 1), false);  // f 5, h 1
  open.insert(StateId(2), node_with(0, 4), false);  // f 4
  open.insert(StateId(3), node_with(3, 2), false);  // f 5, h 2
  open.insert(StateId(4), node_with(4, 1), false);  // f 5, h 1, younger than 1
  EXPECT_EQ(drain(open), ids({2, 1, 4, 3, 0}));
}

TEST(SearchSpace, InternsStatesAndRecordsTheirPaths) {
  auto i = parse(shipped_domain("hanoi"), hanoi_problem(3));
  GroundTask task = ground(i.domain, i.problem);
  SearchSpace space(task);
  SuccessorGenerator successors(task);
  StateId init = space.initial();
  EXPECT_EQ(space.initial(), init);
  std::vector<OperatorId> ops;
  successors.applicable(space.state(init), ops);
  ASSERT_FALSE(ops.empty());
  auto [s, fresh] = space.successor(init, ops[0]);
  EXPECT_TRUE(fresh);
  EXPECT_EQ(space.node(s).g, 1);
  EXPECT_EQ(space.plan_to(s), (std::vector<OperatorId>{ops[0]}));
  // The same operator from the same state: the same, known state.
  auto [again, fresh_again] = space.successor(init, ops[0]);
  EXPECT_EQ(again, s);
  EXPECT_FALSE(fresh_again);
  EXPECT_EQ(space.size(), 2u);
  EXPECT_TRUE(space.plan_to(init).empty());
}

// On random blocksworld states reached by random walks: h_max <= LM-cut <= the optimal remaining
// cost (A*'s plan from that state), 0 exactly at a goal; FF's preferred operators are applicable.
TEST(Heuristics, AdmissibleOnesAreOrderedAndBelowTheOptimumAndFFPrefersApplicableOperators) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    auto i = parse(shipped_domain("blocksworld"), blocksworld_problem(5, seed));
    GroundTask task = ground(i.domain, i.problem);
    MaxHeuristic h_max(task);
    LmCutHeuristic lm_cut(task);
    FFHeuristic ff(task);
    SuccessorGenerator successors(task);
    Options astar = testing::search_options(SearchKind::kAstar);
    Result optimal = solve(i.domain, i.problem, astar);
    ASSERT_TRUE(optimal.solved());
    const int optimum = static_cast<int>(optimal.plan.size());

    PackedState s(task);
    std::vector<OperatorId> preferred, applicable;
    int hm = h_max.evaluate(s.view(), &preferred);
    EXPECT_TRUE(preferred.empty());
    int lc = lm_cut.evaluate(s.view(), nullptr);
    int hf = ff.evaluate(s.view(), &preferred);
    EXPECT_LE(hm, lc) << seed;
    EXPECT_LE(lc, optimum) << seed;
    EXPECT_GE(hf, lc > 0 ? 1 : 0) << seed;
    ASSERT_FALSE(preferred.empty()) << "a non-goal state has a first relaxed-plan step";
    successors.applicable(s.view(), applicable);
    for (OperatorId op : preferred)
      EXPECT_NE(std::find(applicable.begin(), applicable.end(), op), applicable.end());

    // Along the optimal plan the optimum falls by one per step; every admissible value stays at or
    // below it, and reaches 0 at the goal.
    PackedState along(task);
    for (int step = 0; step < optimum; ++step) {
      const auto& wanted = optimal.plan[static_cast<std::size_t>(step)];
      OperatorId op;
      for (OperatorId o : task.operator_ids())
        if (task.operators[o] == wanted)
          op = o;
      ASSERT_TRUE(op.valid());
      along.apply(task, op);
      int remaining = optimum - step - 1;
      EXPECT_LE(h_max.evaluate(along.view(), nullptr), remaining);
      EXPECT_LE(lm_cut.evaluate(along.view(), nullptr), remaining);
    }
    EXPECT_TRUE(is_goal(task, along.view()));
    EXPECT_EQ(lm_cut.evaluate(along.view(), nullptr), 0);
    EXPECT_EQ(ff.evaluate(along.view(), &preferred), 0);
    EXPECT_TRUE(preferred.empty());
  }
}

TEST(Heuristics, ADeadEndIsInfiniteForEveryHeuristic) {
  auto i = parse(read_file(data_path("pddl/switches/domain.pddl")), R"(
(define (problem walled) (:domain switches) (:objects c1 c2 - cell)
  (:init (at hall) (adjacent hall c1) (adjacent c1 hall) (blocked c2))
  (:goal (at c1))))");
  GroundTask task = ground(i.domain, i.problem);
  ASSERT_FALSE(task.goal_unreachable);
  // Remove the only way to c1 from the initial state: the goal is unreachable from it.
  PackedState s(task);
  for (FactId f : task.initial)
    s.clear(f);
  MaxHeuristic h_max(task);
  LmCutHeuristic lm_cut(task);
  FFHeuristic ff(task);
  EXPECT_EQ(h_max.evaluate(s.view(), nullptr), kInfinity);
  EXPECT_EQ(lm_cut.evaluate(s.view(), nullptr), kInfinity);
  EXPECT_EQ(ff.evaluate(s.view(), nullptr), kInfinity);
}

}  // namespace
}  // namespace di::planner

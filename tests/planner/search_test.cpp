#include "planner/search.h"

#include <gtest/gtest.h>

#include <deque>
#include <filesystem>
#include <unordered_map>

#include "planner/state_registry.h"
#include "planner/successor_generator.h"
#include "test_support.h"

namespace di::planner {
namespace {

using testing::parse;
using testing::search_options;
using testing::solve_and_validate;

// Length of a shortest plan by blind breadth-first search: an oracle independent of heuristics.
int shortest_plan_length(const testing::Instance& i) {
  GroundTask task = ground(i.domain, i.problem);
  if (task.goal_unreachable)
    return -1;
  StateRegistry registry(task.fact_count());
  SuccessorGenerator successors(task);
  PackedState s(task);
  IdVector<StateId, int> depth(1, 0);
  std::deque<StateId> queue{registry.insert(s.view()).first};
  std::vector<OperatorId> ops;
  while (!queue.empty()) {
    StateId id = queue.front();
    queue.pop_front();
    if (is_goal(task, registry.get(id)))
      return depth[id];
    successors.applicable(registry.get(id), ops);
    for (OperatorId op : ops) {
      s.assign(registry.get(id));
      s.apply(task, op);
      auto [tid, fresh] = registry.insert(s.view());
      if (!fresh)
        continue;
      depth.push_back(depth[id] + 1);
      queue.push_back(tid);
    }
  }
  return -1;
}

TEST(Search, BothSearchesSolveShippedProblemsWithValidPlans) {
  for (const char* name : {"blocksworld/p5", "hanoi/p3", "switches/p4"}) {
    std::string dir = data_path("pddl/" + std::string(name).substr(0, std::string(name).find('/')));
    auto i = parse(read_file(dir + "/domain.pddl"),
                   read_file(data_path("pddl/" + std::string(name) + ".pddl")));
    for (auto kind : {SearchKind::kGbfsFF, SearchKind::kAstar}) {
      Result r = solve_and_validate(i, search_options(kind));
      EXPECT_TRUE(r.solved()) << name << " " << to_string(kind);
      EXPECT_GT(r.stats.facts, 0);
      EXPECT_GT(r.stats.operators, 0);
      EXPECT_GT(r.stats.evaluated, 0);
      EXPECT_GE(r.stats.states, r.stats.expanded);
    }
  }
}

TEST(Search, AstarFindsKnownOptima) {
  for (int discs = 1; discs <= 5; ++discs) {
    auto i = parse(shipped_domain("hanoi"), hanoi_problem(discs));
    for (auto h : {AdmissibleHeuristic::kLmCut, AdmissibleHeuristic::kHmax}) {
      Result r = solve_and_validate(i, search_options(SearchKind::kAstar, h));
      ASSERT_TRUE(r.solved());
      EXPECT_EQ(static_cast<int>(r.plan.size()), (1 << discs) - 1) << discs << " discs";
    }
  }
  for (int balls = 1; balls <= 6; ++balls) {
    auto i = parse(shipped_domain("gripper"), gripper_problem(balls));
    Result r = solve_and_validate(i, search_options(SearchKind::kAstar));
    ASSERT_TRUE(r.solved());
    EXPECT_EQ(static_cast<int>(r.plan.size()), gripper_optimal_length(balls)) << balls << " balls";
  }
}

TEST(Search, AstarMatchesBreadthFirstOptimumOnRandomBlocksworld) {
  for (int blocks = 3; blocks <= 6; ++blocks) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      auto i = parse(shipped_domain("blocksworld"), blocksworld_problem(blocks, seed));
      int optimum = shortest_plan_length(i);
      for (auto h : {AdmissibleHeuristic::kLmCut, AdmissibleHeuristic::kHmax}) {
        Result r = solve_and_validate(i, search_options(SearchKind::kAstar, h));
        ASSERT_TRUE(r.solved());
        EXPECT_EQ(static_cast<int>(r.plan.size()), optimum) << blocks << " blocks, seed " << seed;
      }
      Result g = solve_and_validate(i, search_options(SearchKind::kGbfsFF));
      ASSERT_TRUE(g.solved());
      EXPECT_GE(static_cast<int>(g.plan.size()), optimum);
    }
  }
}

TEST(Search, GeneratedProblemsOfGrowingSizeGiveValidPlans) {
  for (int n : {2, 5, 10, 20, 30}) {
    auto i = parse(shipped_domain("blocksworld"), blocksworld_problem(n, 11));
    EXPECT_TRUE(solve_and_validate(i, search_options(SearchKind::kGbfsFF)).solved()) << n;
  }
  for (int n : {2, 4, 6, 8}) {
    auto i = parse(shipped_domain("hanoi"), hanoi_problem(n));
    EXPECT_TRUE(solve_and_validate(i, search_options(SearchKind::kGbfsFF)).solved()) << n;
  }
  for (int n : {2, 8, 16}) {
    auto i = parse(shipped_domain("gripper"), gripper_problem(n));
    EXPECT_TRUE(solve_and_validate(i, search_options(SearchKind::kGbfsFF)).solved()) << n;
  }
  for (auto [c, p] : {std::pair{1, 2}, std::pair{3, 5}, std::pair{5, 10}}) {
    auto i = parse(shipped_domain("logistics"), logistics_problem(c, p, 3));
    EXPECT_TRUE(solve_and_validate(i, search_options(SearchKind::kGbfsFF)).solved())
        << c << "," << p;
    if (c <= 3) {
      EXPECT_TRUE(solve_and_validate(i, search_options(SearchKind::kAstar)).solved());
    }
  }
}

// Gripper: every ball is interchangeable with every other, so the order of the successors decides
// which of many equally good plans the search returns.
TEST(Search, SeededTieBreakingGivesValidPlansThatDependOnTheSeedAlone) {
  auto i = parse(shipped_domain("gripper"), gripper_problem(6));
  for (auto kind : {SearchKind::kGbfsFF, SearchKind::kAstar}) {
    Options fixed = search_options(kind);
    const Result plain = solve_and_validate(i, fixed);
    ASSERT_TRUE(plain.solved());
    // Off by default: the same plan every time.
    EXPECT_EQ(solve_and_validate(i, fixed).plan, plain.plan);
    int differ = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      Options seeded = fixed;
      seeded.tie_breaking_seed = seed;
      const Result a = solve_and_validate(i, seeded);
      const Result b = solve_and_validate(i, seeded);
      ASSERT_TRUE(a.solved()) << seed;
      EXPECT_EQ(a.plan, b.plan) << "seed " << seed;
      if (kind == SearchKind::kAstar) {
        EXPECT_EQ(a.plan.size(), plain.plan.size()) << "A* stays optimal under any tie-breaking";
      }
      differ += a.plan != plain.plan;
    }
    EXPECT_GE(differ, 3) << to_string(kind);
  }
}

TEST(Search, UnsolvableProblemsAreProvenUnsolvableByBothSearches) {
  // A block on itself: reachable in the delete relaxation, so only exhaustive search can tell.
  auto blocks = parse(shipped_domain("blocksworld"), R"(
(define (problem self) (:domain blocksworld) (:objects a b c - block)
  (:init (handempty) (ontable a) (ontable b) (on c b) (clear a) (clear c))
  (:goal (on a a))))");
  // Switches: the goal cell is blocked, and the way round does not exist.
  auto switches = parse(read_file(data_path("pddl/switches/domain.pddl")), R"(
(define (problem walled) (:domain switches) (:objects c1 c2 - cell)
  (:init (at hall) (adjacent hall c1) (adjacent c1 hall) (adjacent c1 c2) (blocked c2))
  (:goal (at c2))))");
  for (auto* i : {&blocks, &switches}) {
    for (auto kind : {SearchKind::kGbfsFF, SearchKind::kAstar}) {
      Result r = solve(i->domain, i->problem, search_options(kind));
      EXPECT_EQ(r.status, Status::kUnsolvable) << i->problem.name << " " << to_string(kind);
      EXPECT_TRUE(r.plan.empty());
    }
  }
}

TEST(Search, NegativeGoalsAndPreconditionsAreRespected) {
  auto i = parse(read_file(data_path("pddl/switches/domain.pddl")),
                 read_file(data_path("pddl/switches/p4.pddl")));
  for (auto kind : {SearchKind::kGbfsFF, SearchKind::kAstar}) {
    Result r = solve_and_validate(i, search_options(kind));
    ASSERT_TRUE(r.solved());
    if (kind == SearchKind::kAstar) {
      EXPECT_EQ(r.plan.size(), 9u);
    }
  }
}

TEST(Search, LimitsStopTheSearchWithTheirStatus) {
  auto i = parse(shipped_domain("hanoi"), hanoi_problem(9));
  Options expansions = search_options(SearchKind::kAstar);
  expansions.limits.max_expansions = 50;
  Result r = solve(i.domain, i.problem, expansions);
  EXPECT_EQ(r.status, Status::kExpansionLimit);
  EXPECT_LE(r.stats.expanded, 51);

  Options time = search_options(SearchKind::kAstar);
  time.limits.time_s = 0.02;
  EXPECT_EQ(solve(i.domain, i.problem, time).status, Status::kTimeLimit);

  Options memory = search_options(SearchKind::kAstar);
  memory.limits.memory_mb = 1;
  EXPECT_EQ(solve(i.domain, i.problem, memory).status, Status::kMemoryLimit);
}

// GBFS-FF on every IPC problem under `dir` (DOMAIN/domain.pddl + problems): the number solved, each
// with a plan the validator accepts.
int solve_ipc_instances(const std::string& dir) {
  int solved = 0;
  for (const auto& c : planner_benchmark_cases(dir)) {
    if (c.source == "generated")
      continue;
    auto i = parse(c.domain_text, c.problem_text);
    Result r = solve_and_validate(i, search_options(SearchKind::kGbfsFF));
    EXPECT_TRUE(r.solved()) << c.name << ": " << to_string(r.status);
    solved += r.solved();
  }
  return solved;
}

TEST(Search, IpcSampleSolvesWithValidPlans) {
  EXPECT_EQ(solve_ipc_instances(testing::ipc_sample_dir()), 12);
}

TEST(Search, SharedIpcInstancesSolveWithValidPlans) {
  if (!testing::have_shared_ipc())
    GTEST_SKIP() << "../shared/benchmarks/ipc absent: only the repository's IPC sample is tested";
  EXPECT_GT(solve_ipc_instances(testing::shared_ipc_dir()), 20);
}

TEST(Search, AstarSolvesSmallIpcInstancesOptimally) {
  for (const char* name : {"blocks/probBLOCKS-4-0", "blocks/probBLOCKS-5-1", "gripper/prob01",
                           "logistics00/probLOGISTICS-4-0"}) {
    std::string path = testing::ipc_sample_dir() + "/" + name + ".pddl";
    std::string dir = path.substr(0, path.rfind('/'));
    auto i = parse(read_file(dir + "/domain.pddl"), read_file(path));
    Result r = solve_and_validate(i, search_options(SearchKind::kAstar));
    ASSERT_TRUE(r.solved()) << name;
    EXPECT_EQ(static_cast<int>(r.plan.size()), shortest_plan_length(i)) << name;
  }
}

}  // namespace
}  // namespace di::planner

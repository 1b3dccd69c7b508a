// Properties over random problems: every plan found is valid by the validator, and A*'s plans are
// never longer than greedy search's.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "test_support.h"

namespace di::planner {
namespace {

RC_GTEST_PROP(PlannerProperties, RandomBlocksworldPlansAreValidAndAstarIsNoLonger, ()) {
  const int blocks = *rc::gen::inRange(1, 7);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  auto i = testing::parse(shipped_domain("blocksworld"), blocksworld_problem(blocks, seed));
  Result greedy = solve(i.domain, i.problem, testing::search_options(SearchKind::kGbfsFF));
  Result astar = solve(i.domain, i.problem, testing::search_options(SearchKind::kAstar));
  RC_ASSERT(greedy.solved());
  RC_ASSERT(astar.solved());
  RC_ASSERT(pddl::validate(i.domain, i.problem, greedy.plan).valid);
  RC_ASSERT(pddl::validate(i.domain, i.problem, astar.plan).valid);
  RC_ASSERT(astar.plan.size() <= greedy.plan.size());
}

RC_GTEST_PROP(PlannerProperties, RandomLogisticsPlansAreValid, ()) {
  const int cities = *rc::gen::inRange(1, 4);
  const int packages = *rc::gen::inRange(1, 6);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000000);
  auto i = testing::parse(shipped_domain("logistics"), logistics_problem(cities, packages, seed));
  Result r = solve(i.domain, i.problem, testing::search_options(SearchKind::kGbfsFF));
  RC_ASSERT(r.solved());
  RC_ASSERT(pddl::validate(i.domain, i.problem, r.plan).valid);
}

}  // namespace
}  // namespace di::planner

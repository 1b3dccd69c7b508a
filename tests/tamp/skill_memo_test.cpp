// The skill memo: exact (a memoized solve returns what the unmemoized one does) and it saves the
// queries of steps asked again in the same situation.
#include "tamp/skill_memo.h"

#include <gtest/gtest.h>

#include "tamp/solver.h"
#include "tasks/tasks.h"
#include "world/scene_io.h"

namespace di::tamp {
namespace {

void expect_same_solve(const SolveResult& memoized, const SolveResult& plain) {
  EXPECT_EQ(memoized.success, plain.success);
  EXPECT_EQ(memoized.plan, plain.plan);
  EXPECT_EQ(memoized.reason, plain.reason);
  EXPECT_EQ(world::scene_to_json(memoized.final_scene), world::scene_to_json(plain.final_scene));
  // Every query the plain solve posed was either posed again or answered from the memo.
  EXPECT_EQ(memoized.motion_queries + memoized.memoized_motion_queries, plain.motion_queries);
}

TEST(SkillMemo, TheSameSolveAgainPosesNoQueries) {
  const pddl::Domain& oracle = tasks::oracle_domain("cooking");
  const TampProblem p = tasks::generate("cooking", 3, 2);
  SkillMemo memo;
  SolveOptions options;
  options.seed = 5;
  const SolveResult plain = solve(oracle, p, options);
  ASSERT_TRUE(plain.success) << plain.reason;
  options.memo = &memo;
  const SolveResult first = solve(oracle, p, options);
  expect_same_solve(first, plain);
  EXPECT_EQ(first.memoized_motion_queries, 0);
  EXPECT_EQ(memo.size(), plain.plan.size());
  const SolveResult second = solve(oracle, p, options);
  expect_same_solve(second, plain);
  EXPECT_EQ(second.motion_queries, 0);
  EXPECT_EQ(second.memoized_motion_queries, plain.motion_queries);
  EXPECT_EQ(memo.hits(), static_cast<std::int64_t>(plain.plan.size()));
}

TEST(SkillMemo, ADifferentRandomStateIsADifferentSituation) {
  const pddl::Domain& oracle = tasks::oracle_domain("stacking");
  const TampProblem p = tasks::generate("stacking", 3, 1);
  SkillMemo memo;
  SolveOptions options;
  options.memo = &memo;
  options.seed = 1;
  ASSERT_TRUE(solve(oracle, p, options).success);
  options.seed = 2;  // the same scenes and steps, other samples: nothing may be reused
  const SolveResult other = solve(oracle, p, options);
  EXPECT_EQ(other.memoized_motion_queries, 0);
  options.memo = nullptr;
  expect_same_solve(other, solve(oracle, p, options));
}

TEST(SkillMemo, AFullMemoRecordsNoMore) {
  const TampProblem p = tasks::generate("stacking", 3, 0);
  SkillMemo memo(2);
  SolveOptions options;
  options.memo = &memo;
  const SolveResult r = solve(tasks::oracle_domain("stacking"), p, options);
  ASSERT_TRUE(r.success) << r.reason;
  ASSERT_GT(r.plan.size(), 2u);
  EXPECT_EQ(memo.size(), 2u);
  const SolveResult again = solve(tasks::oracle_domain("stacking"), p, options);
  EXPECT_GT(again.memoized_motion_queries, 0);
  EXPECT_GT(again.motion_queries, 0);
  EXPECT_EQ(again.plan, r.plan);
}

TEST(SkillMemo, KeysTellScenesApartByEveryNumber) {
  const TampProblem p = tasks::generate("stacking", 3, 0);
  world::Scene moved = p.scene;
  moved.bodies[0].pose.translation().x() += 1e-12;
  const std::string args[] = {"b0"};
  EXPECT_EQ(SkillMemo::key(p.scene, "pick", args), SkillMemo::key(p.scene, "pick", args));
  EXPECT_NE(SkillMemo::key(p.scene, "pick", args), SkillMemo::key(moved, "pick", args));
  const std::string other[] = {"b1"};
  EXPECT_NE(SkillMemo::key(p.scene, "pick", args), SkillMemo::key(p.scene, "pick", other));
  EXPECT_NE(SkillMemo::key(p.scene, "pick", args), SkillMemo::key(p.scene, "unstack", args));
}

}  // namespace
}  // namespace di::tamp

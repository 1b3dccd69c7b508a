#include "motion/planner.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace di::motion {
namespace {

using world::Body;
using world::make_pose;

struct PlannerTest : ::testing::Test {
  world::Robot robot = world::Robot::panda();
  world::Scene scene = world::make_empty_scene(robot.home());
  JointVector left, right;

  void SetUp() override {
    // Low over the table on either side of a wall in front of the robot.
    Rng rng(3);
    left = *robot.ik(robot.tcp_pose(robot.home()) * make_pose(0.25, 0.4, 0.35), robot.home(), rng);
    right =
        *robot.ik(robot.tcp_pose(robot.home()) * make_pose(0.25, -0.4, 0.35), robot.home(), rng);
  }

  void add_wall() {
    Body wall;
    wall.name = "wall";
    wall.extents = {0.5, 0.04, 0.45};
    wall.pose = make_pose(0.55, 0.0, 0.225);
    scene.bodies.push_back(wall);
  }
};

TEST_F(PlannerTest, StraightLineFirst) {
  world::CollisionChecker checker(robot, scene);
  MotionPlanner planner;
  Rng rng(1);
  ASSERT_TRUE(checker.valid(left) && checker.valid(right));
  const MotionResult r = planner.plan(checker, left, right, rng);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_EQ(r.path.size(), 2u);
  EXPECT_EQ(planner.stats().queries, 1);
  EXPECT_EQ(planner.stats().straight_line, 1);
  EXPECT_EQ(check_path(checker, r.path, 0.01), -1);
}

TEST_F(PlannerTest, RrtConnectAroundAWallAndDenseRecheck) {
  add_wall();
  world::CollisionChecker checker(robot, scene);
  ASSERT_TRUE(checker.valid(left) && checker.valid(right));
  ASSERT_FALSE(check_segment(checker, left, right, 0.01));
  MotionPlanner planner;
  Rng rng(1);
  const MotionResult r = planner.plan(checker, left, right, rng);
  ASSERT_TRUE(r.ok()) << r.detail;
  EXPECT_GT(r.path.size(), 2u);
  EXPECT_TRUE(r.path.front().isApprox(left));
  EXPECT_TRUE(r.path.back().isApprox(right));
  EXPECT_EQ(check_path(checker, r.path, 0.01), -1);
  EXPECT_LE(testing::max_tcp_step(checker, r.path, 0.01), 0.01 + 1e-9);
  ASSERT_EQ(planner.stats().records.size(), 1u);
  EXPECT_FALSE(planner.stats().records[0].straight_line);
  EXPECT_EQ(planner.stats().solved, 1);
  EXPECT_GT(planner.stats().total_ms, 0.0);
}

TEST_F(PlannerTest, SameSeedSamePath) {
  add_wall();
  world::CollisionChecker checker(robot, scene);
  MotionPlanner a, b;
  Rng ra(99), rb(99);
  const MotionResult x = a.plan(checker, left, right, ra);
  const MotionResult y = b.plan(checker, left, right, rb);
  ASSERT_TRUE(x.ok() && y.ok());
  ASSERT_EQ(x.path.size(), y.path.size());
  for (std::size_t i = 0; i < x.path.size(); ++i) {
    EXPECT_EQ(x.path[i], y.path[i]);
  }
}

TEST_F(PlannerTest, InvalidEndsFailCleanly) {
  add_wall();
  world::CollisionChecker checker(robot, scene);
  MotionPlanner planner;
  Rng rng(1);
  JointVector bad = robot.home();
  bad[3] = 0.5;  // outside the limits
  EXPECT_EQ(planner.plan(checker, bad, right, rng).outcome, QueryOutcome::InvalidStart);
  const MotionResult r = planner.plan(checker, left, bad, rng);
  EXPECT_EQ(r.outcome, QueryOutcome::InvalidGoal);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.detail.empty());
  EXPECT_EQ(planner.stats().queries, 2);
  EXPECT_EQ(planner.stats().solved, 0);
}

TEST_F(PlannerTest, TimeLimitEndsTheSearch) {
  add_wall();
  world::CollisionChecker checker(robot, scene);
  MotionPlanner planner({.time_limit = 1e-6});
  Rng rng(1);
  const MotionResult r = planner.plan(checker, left, right, rng);
  EXPECT_EQ(r.outcome, QueryOutcome::NoPath);
  EXPECT_NE(r.detail.find("no collision-free path"), std::string::npos) << r.detail;
  EXPECT_EQ(planner.stats().queries, 1);
}

// The iteration budget, not the clock, ends a search: with the time limit out of the way the same
// query gives the same answer, path and iteration count whatever the limit is.
TEST_F(PlannerTest, IterationBudgetEndsTheSearchTheSameWayEveryTime) {
  add_wall();
  world::CollisionChecker checker(robot, scene);
  MotionPlanner none({.max_iterations = 0, .time_limit = 100});
  Rng r0(1);
  const MotionResult empty = none.plan(checker, left, right, r0);
  EXPECT_EQ(empty.outcome, QueryOutcome::NoPath);
  EXPECT_NE(empty.detail.find("0 RRT-Connect iterations"), std::string::npos) << empty.detail;
  EXPECT_EQ(none.stats().records[0].iterations, 0);

  MotionPlanner a({.max_iterations = 100, .time_limit = 100});
  MotionPlanner b({.max_iterations = 100, .time_limit = 50});
  Rng ra(1), rb(1);
  const MotionResult x = a.plan(checker, left, right, ra);
  const MotionResult y = b.plan(checker, left, right, rb);
  ASSERT_TRUE(x.ok() && y.ok());
  EXPECT_EQ(x.path, y.path);
  EXPECT_EQ(a.stats().records[0].iterations, b.stats().records[0].iterations);
  EXPECT_GT(a.stats().records[0].iterations, 0);
  // The default budget is far above what this detour needs.
  EXPECT_LT(a.stats().records[0].iterations, MotionPlanner().options().max_iterations / 4);
}

}  // namespace
}  // namespace di::motion

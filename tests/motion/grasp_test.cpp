#include "motion/grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace di::motion {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Grasp, YawsAlternateAboutTheCentreNearestFirst) {
  const std::vector<double> yaws = alternating_yaws(1.0, 5);
  ASSERT_EQ(yaws.size(), 5u);
  const double expected[] = {1.0, 1.0 - kPi / 4, 1.0 + kPi / 4, 1.0 - kPi / 2, 1.0 + kPi / 2};
  for (std::size_t k = 0; k < yaws.size(); ++k)
    EXPECT_DOUBLE_EQ(yaws[k], expected[k]) << k;
  EXPECT_TRUE(alternating_yaws(0.0, 0).empty());
  EXPECT_DOUBLE_EQ(alternating_yaws(0.0, 2, 0.1)[1], -0.1);
}

TEST(Grasp, OpeningKeepsTheClearanceUpToTheGrippersWidth) {
  const world::Robot robot = world::Robot::panda();
  MotionPlanner planner;
  Rng rng(1);
  SkillOptions options;
  options.grasp_opening_clearance = 0.01;
  const SkillContext context(robot, planner, rng, options);
  EXPECT_DOUBLE_EQ(grasp_opening(context, 0.04), 0.06);
  EXPECT_DOUBLE_EQ(grasp_opening(context, 0.075), robot.max_gripper_width());
}

// The natural yaw is the tool's yaw at home turned to face the spot: a quarter turn about the base
// from one spot to another a quarter turn away.
TEST(Grasp, NaturalYawTurnsWithTheSpot) {
  const world::Robot robot = world::Robot::panda();
  const world::Scene scene = world::make_empty_scene(robot.home());
  const double ahead = natural_yaw(robot, scene, {0.5, 0.0, 0.1});
  const double left = natural_yaw(robot, scene, {0.0, 0.5, 0.1});
  EXPECT_NEAR(std::remainder(left - ahead, 2 * kPi), kPi / 2, 1e-12);
}

}  // namespace
}  // namespace di::motion

// The physical world's done-when checks (issue 26): a body released above the table lands on it;
// a tower of five placed by the skills still stands after 5 s; a grasped block carried 30 cm
// moves less than 5 mm relative to the fingers. Every check is on simulated state with
// tolerances; simulations end at their own time caps.
#include "physics/world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "motion/grasp.h"
#include "motion/skills.h"
#include "world/state.h"

namespace di::physics {
namespace {

using world::Body;
using world::Scene;

Body block(const std::string& name, double x, double y, double z_above_table, double yaw = 0.0) {
  Body b;
  b.name = name;
  b.extents = {0.045, 0.045, 0.045};
  b.pose = world::make_pose(x, y, 0.0225 + z_above_table, yaw);
  b.properties["mass"] = 0.3;
  return b;
}

double tilt_degrees(const world::Pose& p) {
  return std::acos(std::clamp(p.linear()(2, 2), -1.0, 1.0)) * 180.0 / 3.14159265358979;
}

// Runs a skill's trajectory in the world and lets it settle; returns the settled scene.
Scene run(PhysicsWorld& world, const motion::SkillResult& skill,
          ExecutionReport* report = nullptr) {
  EXPECT_TRUE(skill.ok()) << skill.reason;
  const ExecutionReport r = world.execute(skill.trajectory);
  if (report)
    *report = r;
  EXPECT_TRUE(world.settle().settled);
  return world.scene();
}

class PhysicsWorldTest : public ::testing::Test {
 protected:
  // Moves the hand, holding what it holds in `from`, to the tool pose `tcp` (one joint-space
  // move) in the world, and lets it settle.
  Scene move_hand(PhysicsWorld& world, const Scene& from, const world::Pose& tcp,
                  ExecutionReport* report = nullptr) {
    world::CollisionChecker& checker = context.checker_for(from);
    const auto q = motion::solve_ik(context, checker, from, tcp, from.robot.joints, nullptr, 30);
    EXPECT_TRUE(q);
    if (!q)
      return from;
    motion::SkillBuilder move(from, context);
    EXPECT_TRUE(move.move_to(*q, "carry")) << move.last_problem();
    return run(world, move.succeed(), report);
  }

  const world::Robot robot = world::Robot::panda();
  Rng rng{7};
  motion::MotionPlanner planner;
  motion::SkillContext context{robot, planner, rng};
  Scene empty = world::make_empty_scene(robot.home());
};

TEST_F(PhysicsWorldTest, ABodyReleasedAboveTheTableLandsOnIt) {
  Scene s = empty;
  s.bodies.push_back(block("b0", 0.5, 0.1, 0.10, 0.4));
  PhysicsWorld world(robot, s);
  const SettleReport settled = world.settle();
  EXPECT_TRUE(settled.settled);
  // A fall of 10 cm takes 0.14 s; it comes to rest soon after.
  EXPECT_GT(settled.seconds, 0.14);
  EXPECT_LT(settled.seconds, 1.0);
  const Body b = world.scene().bodies[0];
  EXPECT_NEAR(world::bottom_z(b), s.table.top(), 0.002);
  EXPECT_NEAR(b.pose.translation().x(), 0.5, 0.002);
  EXPECT_NEAR(b.pose.translation().y(), 0.1, 0.002);
  EXPECT_LT(tilt_degrees(b.pose), 1.0);
  EXPECT_GT(world.simulated_seconds(), 0.14);
  EXPECT_GT(world.steps(), 0);
}

TEST_F(PhysicsWorldTest, ABodyThatLeavesTheTableFallsToTheFloor) {
  Scene s = empty;
  // Its centre beyond the table's edge (x = 0.95): it tips over the edge and falls.
  s.bodies.push_back(
      block("b0", s.table.pose.translation().x() + s.table.extents.x() / 2 + 0.01, 0.0, 0.0));
  PhysicsWorld world(robot, s);
  world.hold(1.0);
  EXPECT_LT(world.scene().bodies[0].pose.translation().z(), s.table.top() - 0.5);
}

// Carried out beyond the table's edge and back, a body meets the table again where it is put
// down (labeling n=9 seed 1: the pen, swung behind the robot, fell through the table).
TEST_F(PhysicsWorldTest, ABodyCarriedBeyondTheTablesEdgeAndBackIsPutDownOnIt) {
  Scene s = empty;
  s.bodies.push_back(block("b0", 0.45, -0.15, 0.0, 0.3));
  PhysicsWorld world(robot, s);
  world.settle();
  const Scene grasped = run(world, motion::pick(world.scene(), "b0", context));
  ASSERT_TRUE(grasped.holding(0));
  // Behind the robot's base, past the table's back edge (x = -0.25).
  world::Pose behind = world::tcp_world(grasped, robot, grasped.robot.joints);
  behind.translation() = Eigen::Vector3d(-0.4, 0.0, 0.35);
  const Scene beyond = move_hand(world, grasped, behind);
  ASSERT_TRUE(beyond.holding(0));
  ASSERT_LT(beyond.bodies[0].pose.translation().x(),
            s.table.pose.translation().x() - s.table.extents.x() / 2);
  const motion::SkillResult put = motion::place_on_table(beyond, 0.45, 0.15, 0.0, context);
  const Scene down = run(world, put);
  EXPECT_FALSE(down.holding(0));
  EXPECT_NEAR(world::bottom_z(down.bodies[0]), s.table.top(), 0.003);
  EXPECT_LT((down.bodies[0].pose.translation() - put.scene.bodies[0].pose.translation()).norm(),
            0.005);
}

TEST_F(PhysicsWorldTest, ATowerOfFivePlacedByTheSkillsStillStandsAfterFiveSeconds) {
  Scene s = empty;
  const double spots[5][2] = {{0.45, 0.0}, {0.45, 0.2}, {0.55, -0.2}, {0.35, -0.25}, {0.6, 0.2}};
  for (int i = 0; i < 5; ++i)
    s.bodies.push_back(block("b" + std::to_string(i), spots[i][0], spots[i][1], 0.0, 0.2 * i));
  PhysicsWorld world(robot, s);
  world.settle();
  Scene now = world.scene();
  for (int i = 1; i < 5; ++i) {
    now = run(world, motion::pick(now, "b" + std::to_string(i), context));
    ASSERT_EQ(world.held_body(), i);
    now = run(world, motion::place_on(now, "b" + std::to_string(i - 1), context));
    ASSERT_EQ(world.held_body(), -1);
  }
  const Scene built = world.scene();
  world.hold(5.0);
  const Scene later = world.scene();
  for (int i = 1; i < 5; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_TRUE(world::rests_on(later.bodies[k], later.bodies[k - 1], 0.003)) << i;
    EXPECT_LT(tilt_degrees(later.bodies[k].pose), 2.0) << i;
    EXPECT_LT((later.bodies[k].pose.translation() - built.bodies[k].pose.translation()).norm(),
              0.001)
        << i;
    // Centred on the one below, as the skill placed it.
    EXPECT_LT((later.bodies[k].pose.translation().head<2>() -
               later.bodies[k - 1].pose.translation().head<2>())
                  .norm(),
              0.006)
        << i;
  }
  EXPECT_NEAR(world::top_z(later.bodies[4]), s.table.top() + 5 * 0.045, 0.005);
}

TEST_F(PhysicsWorldTest,
       AGraspedBlockCarriedThirtyCentimetresMovesLessThanFiveMillimetresInTheFingers) {
  Scene s = empty;
  s.bodies.push_back(block("b0", 0.45, -0.15, 0.0, 0.3));
  s.bodies[0].properties["mass"] = 0.5;  // the heaviest the generators make
  PhysicsWorld world(robot, s);
  world.settle();
  ExecutionReport report;
  const Scene grasped = run(world, motion::pick(world.scene(), "b0", context), &report);
  ASSERT_TRUE(report.grasp_held);
  ASSERT_TRUE(grasped.holding(0));
  const world::Pose tcp0 = world::tcp_world(grasped, robot, grasped.robot.joints);
  const world::Pose in_fingers0 = tcp0.inverse() * grasped.bodies[0].pose;
  // 30 cm across the table at the same height, the fingers still pointing down.
  world::Pose target = tcp0;
  target.translation().y() += 0.30;
  const Scene carried = move_hand(world, grasped, target, &report);
  ASSERT_TRUE(carried.holding(0));
  const world::Pose tcp1 = world::tcp_world(carried, robot, carried.robot.joints);
  EXPECT_NEAR((tcp1.translation() - tcp0.translation()).norm(), 0.30, 0.002);
  const world::Pose in_fingers1 = tcp1.inverse() * carried.bodies[0].pose;
  EXPECT_LT((in_fingers1.translation() - in_fingers0.translation()).norm(), 0.005);
  EXPECT_LT(report.slip, 0.005);
  EXPECT_EQ(report.lost, -1);
}

TEST_F(PhysicsWorldTest, FingersWithoutFrictionLetTheBlockSlip) {
  Scene s = empty;
  s.bodies.push_back(block("b0", 0.45, -0.15, 0.0, 0.3));
  PhysicsOptions slippery;
  slippery.finger_friction = 0.01;
  slippery.body_friction = 0.01;
  PhysicsWorld world(robot, s, slippery);
  world.settle();
  const Scene after = run(world, motion::pick(world.scene(), "b0", context));
  // The fingers rose without it.
  EXPECT_FALSE(after.holding(0));
  EXPECT_NEAR(world::bottom_z(after.bodies[0]), s.table.top(), 0.003);
}

TEST_F(PhysicsWorldTest, TheArmTracksTheSkillsTrajectoryAndEffectsSetProperties) {
  Scene s = empty;
  s.bodies.push_back(block("b0", 0.5, 0.0, 0.0));
  PhysicsWorld world(robot, s);
  world.settle();
  const motion::SkillResult pick = motion::pick(world.scene(), "b0", context);
  motion::SkillBuilder paint(pick.scene, context);
  paint.set_property(0, "paint", 1.0, "paint");
  const Scene after = run(world, pick);
  EXPECT_LT((after.robot.joints - pick.scene.robot.joints).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_NEAR(after.robot.gripper, 0.045, 0.002);  // closed on the block
  world.execute(paint.succeed().trajectory);
  EXPECT_EQ(world.scene().bodies[0].properties.at("paint"), 1.0);
}

}  // namespace
}  // namespace di::physics

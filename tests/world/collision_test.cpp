#include "world/collision.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "world/state.h"

namespace di::world {
namespace {

constexpr double kMargin = 0.005;

Body box_at(const std::string& name, const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  Body b;
  b.name = name;
  b.extents = size;
  b.pose = Pose::Identity();
  b.pose.translation() = center;
  return b;
}

struct Fixture_ : ::testing::Test {
  Robot robot = Robot::panda();
  Scene scene = make_empty_scene(robot.home());
  // The finger tips at home point straight down, 1 cm beyond the tcp.
  Eigen::Vector3d tcp = tcp_world(scene, robot, robot.home()).translation();
  double tip_z = tcp.z() - 0.01;
};

using Collision = Fixture_;

TEST_F(Collision, HomeIsFreeInAnEmptyScene) {
  CollisionChecker c(robot, scene);
  EXPECT_TRUE(c.valid(robot.home()));
  EXPECT_FALSE(c.first_contact(robot.home()));
  EXPECT_GT(c.self_pairs(), 10);
  EXPECT_EQ(c.checks(), 2);
}

TEST_F(Collision, SeparatedBodyIsFree) {
  scene.bodies.push_back(box_at("far", {0.6, 0.4, 0.025}, {0.05, 0.05, 0.05}));
  scene.bodies.push_back(
      box_at("below", {tcp.x(), tcp.y(), tip_z - 0.05 - 2.5 * kMargin}, {0.1, 0.1, 0.1}));
  CollisionChecker c(robot, scene, {kMargin});
  EXPECT_TRUE(c.valid(robot.home()));
}

TEST_F(Collision, TouchingBodyCollidesThroughTheMargin) {
  // Top face exactly at the finger tips: distance 0 < margin.
  scene.bodies.push_back(box_at("below", {tcp.x(), tcp.y(), tip_z - 0.05}, {0.1, 0.1, 0.1}));
  CollisionChecker c(robot, scene, {kMargin});
  EXPECT_FALSE(c.valid(robot.home()));
  // Half a margin away still collides; two margins away is free.
  scene.bodies[0].pose.translation().z() = tip_z - 0.05 - 0.5 * kMargin;
  c.set_scene(scene);
  EXPECT_FALSE(c.valid(robot.home()));
  scene.bodies[0].pose.translation().z() = tip_z - 0.05 - 2 * kMargin;
  c.set_scene(scene);
  EXPECT_TRUE(c.valid(robot.home()));
}

TEST_F(Collision, PenetratingBodyCollidesAndIsNamed) {
  scene.bodies.push_back(box_at("block", tcp, {0.1, 0.1, 0.03}));
  CollisionChecker c(robot, scene);
  auto contact = c.first_contact(robot.home());
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->second, "block");
  EXPECT_NE(contact->first.find("finger"), std::string::npos) << contact->first;
  // Ignored (the body the gripper closes around), it no longer counts.
  c.set_ignored(0, true);
  EXPECT_TRUE(c.valid(robot.home()));
  c.clear_ignored();
  EXPECT_FALSE(c.valid(robot.home()));
}

TEST_F(Collision, FixturesCollide) {
  scene.fixtures.push_back(
      {"stove", Fixture::Kind::Stove, {0.3, 0.3, 0.6}, make_pose(tcp.x(), tcp.y(), 0.0), {}});
  CollisionChecker c(robot, scene);
  auto contact = c.first_contact(robot.home());
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->second, "stove");
}

TEST_F(Collision, AttachedBodyCollidesWithTheTable) {
  // A tall box held between the fingers reaches down to the table top.
  scene.bodies.push_back(
      box_at("tall", {tcp.x(), tcp.y(), tcp.z() / 2 + 0.001}, {0.04, 0.04, tcp.z()}));
  CollisionChecker free(robot, scene);
  free.set_ignored(0, true);
  EXPECT_TRUE(free.valid(robot.home()));
  attach(scene, robot, 0);
  scene.robot.gripper = 0.04;
  CollisionChecker held(robot, scene, {kMargin});
  auto contact = held.first_contact(robot.home());
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->first, "tall");
  EXPECT_EQ(contact->second, "table");
  // Lifted 5 cm it is free: the held body does not collide with its own gripper.
  Pose up = tcp_world(scene, robot, robot.home());
  up.translation().z() += 0.05;
  Rng rng(1);
  auto q = robot.ik(up, robot.home(), rng);
  ASSERT_TRUE(q);
  EXPECT_TRUE(held.valid(*q));
  EXPECT_GT(held.payload_radius(), 0.3);
}

TEST_F(Collision, SelfCollisionIsFoundAndLimitsAreChecked) {
  scene.table.pose.translation().z() = -5.0;  // out of the way
  CollisionChecker c(robot, scene);
  Rng rng(11);
  int self = 0;
  for (int i = 0; i < 3000; ++i) {
    auto contact = c.first_contact(robot.random_configuration(rng));
    if (contact && contact->first.starts_with("panda_") && contact->second.starts_with("panda_")) {
      ++self;
    }
  }
  EXPECT_GT(self, 10);
  JointVector q = robot.home();
  q[3] = 0.1;  // above joint 4's upper limit
  EXPECT_FALSE(c.valid(q));
  EXPECT_EQ(c.first_contact(q)->first, "joint limits");
}

}  // namespace
}  // namespace di::world

// The MuJoCo model built from a scene has the geometry the collision checker (FCL) has: the same
// shapes at the same poses for the table, every fixture's slabs and walls, every body and every
// robot link; and the two agree on which robot configurations touch the scene.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/rng.h"
#include "physics/mjcf.h"
#include "physics/world.h"
#include "world/collision.h"

namespace di::physics {
namespace {

using world::Body;
using world::Fixture;
using world::Scene;

Scene mixed_scene(const world::Robot& robot) {
  Scene s = world::make_empty_scene(robot.home());
  s.robot.base = world::make_pose(0.01, -0.02, 0.0, 0.05);
  s.fixtures.push_back(
      {"sink", Fixture::Kind::Sink, {0.4, 0.4, 0.035}, world::make_pose(0.3, 0.46, 0, 0.1), {}});
  s.fixtures.push_back(
      {"stove", Fixture::Kind::Stove, {0.4, 0.4, 0.02}, world::make_pose(0.3, -0.46, 0), {}});
  s.fixtures.push_back(
      {"plate", Fixture::Kind::Plate, {0.12, 0.12, 0.015}, world::make_pose(0.55, 0.1, 0), {}});
  s.fixtures.push_back(
      {"zone", Fixture::Kind::Zone, {0.2, 0.2, 0.0}, world::make_pose(0.6, -0.2, 0), {}});
  s.fixtures.push_back(
      {"bin", Fixture::Kind::Bin, {0.36, 0.36, 0.06}, world::make_pose(-0.1, 0.5, 0), {}});
  Body box;
  box.name = "block";
  box.extents = {0.04, 0.05, 0.045};
  box.pose = world::make_pose(0.45, -0.05, 0.0225, 0.3);
  Body food;
  food.name = "food";
  food.kind = Body::Kind::Cylinder;
  food.extents = {0.044, 0.044, 0.04};
  food.pose = world::make_pose(0.3, 0.46, 0.01 + 0.02, 0.2);  // in the sink
  Body disc;
  disc.name = "disc";
  disc.kind = Body::Kind::Disc;
  disc.extents = {0.06, 0.06, 0.02};
  disc.pose = world::make_pose(0.55, 0.1, 0.015 + 0.01);  // on the plate
  s.bodies = {box, food, disc};
  return s;
}

void expect_same(const world::Shape& a, const world::Pose& pa, const world::Shape& b,
                 const world::Pose& pb, const std::string& what) {
  EXPECT_EQ(a.kind, b.kind) << what;
  EXPECT_LT((a.size - b.size).cwiseAbs().maxCoeff(), 1e-9) << what;
  EXPECT_LT((pa.translation() - pb.translation()).norm(), 1e-9) << what;
  // A cylinder may be turned about its axis, a box by half turns: compare the axes that matter.
  EXPECT_GT(pa.linear().col(2).dot(pb.linear().col(2)), 1 - 1e-9) << what;
  if (a.kind == world::Shape::Kind::Box) {
    EXPECT_GT(std::abs(pa.linear().col(0).dot(pb.linear().col(0))), 1 - 1e-9) << what;
  }
}

TEST(PhysicsGeometry, TheModelHasTheCollisionCheckersShapesAtTheirPoses) {
  const world::Robot robot = world::Robot::panda();
  Scene s = mixed_scene(robot);
  s.robot.joints = robot.home();
  s.robot.joints[1] += 0.3;
  s.robot.gripper = 0.03;
  PhysicsWorld world(robot, s);
  std::vector<world::Pose> frames;
  robot.link_frames(s.robot.joints, s.robot.gripper, frames);
  std::map<std::string, int> seen;
  for (const CompiledGeom& g : world.compiled_geometry()) {
    const auto i = static_cast<std::size_t>(g.owner.index);
    const auto k = static_cast<std::size_t>(g.owner.shape);
    switch (g.owner.kind) {
      case GeomOwner::Kind::Table:
        // The table's top: a plane at the surface the checker's box hangs below.
        EXPECT_LT((g.pose.translation() - s.table.pose.translation()).norm(), 1e-9);
        EXPECT_GT(g.pose.linear().col(2).z(), 1 - 1e-12);
        EXPECT_LT((g.shape.size.head<2>() - s.table.extents.head<2>()).norm(), 1e-9);
        ++seen["table"];
        break;
      case GeomOwner::Kind::Floor:
        EXPECT_NEAR(g.pose.translation().z(), s.table.top() - kTableHeight, 1e-9);
        ++seen["floor"];
        break;
      case GeomOwner::Kind::Fixture: {
        const auto shapes = world::fixture_geometry(s.fixtures.at(i));
        ASSERT_LT(k, shapes.size());
        expect_same(g.shape, g.pose, shapes[k].shape, s.fixtures[i].pose * shapes[k].origin,
                    s.fixtures[i].name);
        ++seen["fixture"];
        break;
      }
      case GeomOwner::Kind::Body: {
        const Body& b = s.bodies.at(i);
        if (k == 0) {
          expect_same(g.shape, g.pose, b.shape(), b.pose, b.name);
          ++seen["body"];
          break;
        }
        // A cylinder's pads (shapes 1 and 2) and grip slabs (the others) lie within it, the pads
        // flush with its bottom and top faces, the slabs its full height with their corners on
        // its circle.
        ASSERT_NE(b.kind, Body::Kind::Box);
        const world::Pose local = b.pose.inverse() * g.pose;
        for (int corner = 0; corner < 8; ++corner) {
          const Eigen::Vector3d c =
              local * Eigen::Vector3d((corner & 1 ? 0.5 : -0.5) * g.shape.size.x(),
                                      (corner & 2 ? 0.5 : -0.5) * g.shape.size.y(),
                                      (corner & 4 ? 0.5 : -0.5) * g.shape.size.z());
          EXPECT_LE(c.head<2>().norm(), b.radius() + 1e-9) << b.name;
          EXPECT_LE(std::abs(c.z()), b.height() / 2 + 1e-9) << b.name;
        }
        EXPECT_NEAR(std::abs(local.translation().z()) + g.shape.size.z() / 2, b.height() / 2, 1e-9);
        if (k > 2) {
          EXPECT_NEAR(g.shape.size.z(), b.height(), 1e-9) << b.name;
          EXPECT_NEAR(std::hypot(g.shape.size.x(), g.shape.size.y()) / 2, b.radius(), 1e-9);
          ++seen["slab"];
        } else {
          ++seen["pad"];
        }
        break;
      }
      case GeomOwner::Kind::Robot: {
        const world::RobotLink& l = robot.links().at(i);
        ASSERT_LT(k, l.geometry.size());
        expect_same(g.shape, g.pose, l.geometry[k].shape,
                    s.robot.base * frames[static_cast<std::size_t>(l.frame)] * l.geometry[k].origin,
                    l.name);
        ++seen["robot"];
        break;
      }
    }
  }
  int fixture_shapes = 0, robot_shapes = 0;
  for (const Fixture& f : s.fixtures)
    fixture_shapes += static_cast<int>(world::fixture_geometry(f).size());
  for (const world::RobotLink& l : robot.links())
    robot_shapes += static_cast<int>(l.geometry.size());
  EXPECT_EQ(seen["table"], 1);
  EXPECT_EQ(seen["floor"], 1);
  EXPECT_EQ(seen["fixture"], fixture_shapes);  // 5 + 1 + 1 + 0 + 5
  EXPECT_EQ(seen["body"], 3);
  EXPECT_EQ(seen["pad"], 4);  // two per cylinder
  EXPECT_EQ(seen["slab"], 2 * kGripSlabs);
  EXPECT_EQ(seen["robot"], robot_shapes);
}

TEST(PhysicsGeometry, MuJoCoAndTheCollisionCheckerAgreeOnWhatTheRobotTouches) {
  const world::Robot robot = world::Robot::panda();
  const Scene s = mixed_scene(robot);
  PhysicsWorld world(robot, s);
  world::CollisionChecker exact(robot, s, {.margin = 0.0});
  world::CollisionChecker wide(robot, s, {.margin = 0.001});
  Rng rng(11);
  int touching = 0, free = 0, compared = 0;
  for (int k = 0; k < 600 && (touching < 40 || free < 40); ++k) {
    // The hand pointing down near a body or a fixture's wall, at some yaw and opening.
    const Eigen::Vector3d near = k % 4 == 0   ? s.bodies[0].pose.translation()
                                 : k % 4 == 1 ? s.bodies[1].pose.translation()
                                 : k % 4 == 2 ? s.bodies[2].pose.translation()
                                              : Eigen::Vector3d(0.3, 0.46 - 0.2, 0.035);
    const Eigen::Vector3d at =
        near + Eigen::Vector3d(rng.uniform(-0.06, 0.06), rng.uniform(-0.06, 0.06),
                               rng.uniform(-0.01, 0.08));
    world::Pose tcp = world::make_pose(at.x(), at.y(), at.z(), rng.uniform(-3.1, 3.1));
    tcp.linear() = tcp.linear() * world::rpy_to_matrix(3.14159265358979, 0, 0);
    const auto q = robot.ik(s.robot.base.inverse() * tcp, robot.home(), rng);
    if (!q)
      continue;
    const double gripper = rng.uniform(0.0, 0.08);
    exact.set_gripper(gripper);
    wide.set_gripper(gripper);
    world.place_robot(*q, gripper);
    double deepest = 0.0;
    for (const RobotContact& c : world.robot_contacts())
      deepest = std::max(deepest, c.depth);
    const bool mujoco_touches = !world.robot_contacts().empty();
    const auto fcl = exact.first_contact(*q);
    // The checker also reports the arm touching itself, which MuJoCo does not model.
    const bool fcl_self = fcl && robot.find_link(fcl->second) >= 0;
    if (!wide.first_contact(*q)) {
      EXPECT_FALSE(mujoco_touches) << "k " << k << ": more than 1 mm from the scene for FCL";
      ++free;
      ++compared;
    } else if (deepest > 0.002 && !fcl_self) {
      EXPECT_TRUE(fcl.has_value()) << "k " << k << ": " << deepest * 1000 << " mm deep in MuJoCo";
      ++touching;
      ++compared;
    }
  }
  EXPECT_GE(touching, 40);
  EXPECT_GE(free, 40);
}

}  // namespace
}  // namespace di::physics

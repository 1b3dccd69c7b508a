#include "motion/skills.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <utility>

#include <fmt/format.h>

#include "test_util.h"
#include "world/render.h"
#include "world/scene_io.h"

namespace di::motion {
namespace {

using world::Body;
using world::make_pose;
using world::Scene;

Body cube(const std::string& name, double x, double y, double size = 0.05, double bottom = 0.0) {
  Body b;
  b.name = name;
  b.extents = {size, size, size};
  b.pose = make_pose(x, y, bottom + size / 2);
  return b;
}

struct SkillsTest : ::testing::Test {
  world::Robot robot = world::Robot::panda();
  MotionPlanner planner;
  Rng rng{17};
  SkillContext context{robot, planner, rng};
  Scene scene = world::make_empty_scene(robot.home());

  void SetUp() override {
    scene.bodies.push_back(cube("a", 0.5, 0.1));
    scene.bodies.push_back(cube("b", 0.45, -0.2));
    scene.fixtures.push_back(
        {"bin", world::Fixture::Kind::Bin, {0.2, 0.2, 0.08}, make_pose(0.35, 0.4, 0), {}});
  }
};

TEST_F(SkillsTest, PickAttachesTheBodyAndLiftsIt) {
  const SkillResult r = pick(scene, "a", context);
  ASSERT_TRUE(r.ok()) << r.reason;
  ASSERT_TRUE(r.scene.robot.attached);
  EXPECT_EQ(r.scene.robot.attached->body, 0);
  EXPECT_NEAR(r.scene.robot.gripper, 0.05, 1e-12);
  EXPECT_GT(world::bottom_z(r.scene.bodies[0]), 0.07);
  EXPECT_NEAR(r.scene.bodies[0].pose.translation().x(), 0.5, 1e-3);
  EXPECT_GE(r.queries, 1);
  EXPECT_EQ(planner.stats().queries, r.queries);
  const Scene end = testing::revalidate(scene, r.trajectory, robot);
  EXPECT_TRUE(end.bodies[0].pose.isApprox(r.scene.bodies[0].pose, 1e-9));
}

TEST_F(SkillsTest, PickingACoveredBodyFails) {
  scene.bodies.push_back(cube("c", 0.5, 0.1, 0.04, 0.05));
  const SkillResult r = pick(scene, "a", context);
  EXPECT_EQ(r.failure, Failure::Covered);
  EXPECT_NE(r.reason.find("covered by c"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.trajectory.segments.empty());
  EXPECT_FALSE(r.scene.robot.attached);
  EXPECT_TRUE(pick(scene, "c", context).ok());
}

TEST_F(SkillsTest, BadRequestsFailWithReasons) {
  EXPECT_EQ(pick(scene, "ghost", context).failure, Failure::BadRequest);
  EXPECT_EQ(place_on_table(scene, 0.5, 0.0, 0.0, context).failure, Failure::NotHolding);
  scene.bodies.push_back(cube("wide", 0.6, 0.3, 0.09));
  EXPECT_EQ(pick(scene, "wide", context).failure, Failure::NoGrasp);
  Scene far = scene;
  far.bodies.push_back(cube("far", 1.3, 0.0));
  far.table.extents.x() = 3.0;
  EXPECT_EQ(pick(far, "far", context).failure, Failure::NoIk);
  const SkillResult held = pick(scene, "a", context);
  ASSERT_TRUE(held.ok());
  EXPECT_EQ(pick(held.scene, "b", context).failure, Failure::AlreadyHolding);
  EXPECT_EQ(place_in(held.scene, "nowhere", context).failure, Failure::BadRequest);
}

TEST_F(SkillsTest, PlaceOnTheTable) {
  const SkillResult held = pick(scene, "a", context);
  ASSERT_TRUE(held.ok()) << held.reason;
  const SkillResult r = place_on_table(held.scene, 0.35, 0.15, 0.3, context);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_FALSE(r.scene.robot.attached);
  const Body& a = r.scene.bodies[0];
  EXPECT_NEAR(a.pose.translation().x(), 0.35, 1e-9);
  EXPECT_NEAR(a.pose.translation().y(), 0.15, 1e-9);
  EXPECT_NEAR(world::bottom_z(a), 0.0, 1e-9);
  testing::revalidate(held.scene, r.trajectory, robot);
}

TEST_F(SkillsTest, PlacingOnAnOccupiedSpotFails) {
  const SkillResult held = pick(scene, "a", context);
  ASSERT_TRUE(held.ok());
  const SkillResult r = place_on_table(held.scene, 0.46, -0.19, 0.0, context);
  EXPECT_EQ(r.failure, Failure::TargetOccupied);
  EXPECT_NE(r.reason.find("occupied by b"), std::string::npos) << r.reason;
}

TEST_F(SkillsTest, StackAndUnstack) {
  const SkillResult held = pick(scene, "a", context);
  ASSERT_TRUE(held.ok());
  const SkillResult r = place_on(held.scene, "b", context);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_TRUE(world::rests_on(r.scene.bodies[0], r.scene.bodies[1]));
  testing::revalidate(held.scene, r.trajectory, robot);
  EXPECT_EQ(pick(r.scene, "b", context).failure, Failure::Covered);
  const SkillResult top = pick(r.scene, "a", context);
  ASSERT_TRUE(top.ok()) << top.reason;
  testing::revalidate(r.scene, top.trajectory, robot);
}

TEST_F(SkillsTest, PlaceInAFixtureAndGoHome) {
  const SkillResult held = pick(scene, "b", context);
  ASSERT_TRUE(held.ok());
  const SkillResult r = place_in(held.scene, "bin", context);
  ASSERT_TRUE(r.ok()) << r.reason;
  const Eigen::Vector3d p = r.scene.bodies[1].pose.translation();
  EXPECT_LT(std::abs(p.x() - 0.35), 0.1);
  EXPECT_LT(std::abs(p.y() - 0.4), 0.1);
  EXPECT_NEAR(world::bottom_z(r.scene.bodies[1]), 0.01, 1e-9);  // on the bin's floor
  testing::revalidate(held.scene, r.trajectory, robot);
  const SkillResult home = go_home(r.scene, context);
  ASSERT_TRUE(home.ok()) << home.reason;
  EXPECT_TRUE(home.scene.robot.joints.isApprox(robot.home()));
  const SkillResult up = retreat(home.scene, context);
  ASSERT_TRUE(up.ok()) << up.reason;
  EXPECT_NEAR(world::tcp_world(up.scene, robot, up.scene.robot.joints).translation().z() -
                  world::tcp_world(home.scene, robot, robot.home()).translation().z(),
              0.08, 1e-4);
}

// A crowded container whose one free spot random sampling misses (here it samples the centre
// only): the grid over the room finds it; with no free spot the container is reported full.
struct CrowdedZone {
  world::Robot robot = world::Robot::panda();
  MotionPlanner planner;
  Rng rng{5};
  SkillOptions options = [] {
    SkillOptions o;
    o.placement_candidates = 1;
    return o;
  }();
  SkillContext context{robot, planner, rng, options};
  Scene scene = world::make_empty_scene(robot.home());

  // Cubes on a 9 cm lattice over a 30 cm zone in front of the robot, but for `hole` (if any).
  explicit CrowdedZone(std::optional<std::pair<int, int>> hole) {
    scene.fixtures.push_back(
        {"zone", world::Fixture::Kind::Zone, {0.3, 0.3, 0.0}, make_pose(0.5, 0.0, 0), {}});
    for (int i = -1; i <= 1; ++i) {
      for (int j = -1; j <= 1; ++j) {
        if (hole != std::make_pair(i, j)) {
          scene.bodies.push_back(
              cube(fmt::format("c{}{}", i + 1, j + 1), 0.5 + 0.09 * i, 0.09 * j));
        }
      }
    }
    scene.bodies.push_back(cube("held", 0.45, -0.3));
  }
};

TEST(PlaceIn, FindsTheLastFreeSpotOfACrowdedContainer) {
  for (const auto& hole : {std::make_pair(1, 1), std::make_pair(-1, 0), std::make_pair(0, -1)}) {
    CrowdedZone z(hole);
    const SkillResult held = pick(z.scene, "held", z.context);
    ASSERT_TRUE(held.ok()) << held.reason;
    const SkillResult r = place_in(held.scene, "zone", z.context);
    ASSERT_TRUE(r.ok()) << r.reason;
    const Eigen::Vector3d p = r.scene.bodies.back().pose.translation();
    EXPECT_NEAR(p.x(), 0.5 + 0.09 * hole.first, 0.035) << hole.first << "," << hole.second;
    EXPECT_NEAR(p.y(), 0.09 * hole.second, 0.035) << hole.first << "," << hole.second;
    EXPECT_GT(r.queries, 0);
    testing::revalidate(held.scene, r.trajectory, z.robot);
  }
}

TEST(PlaceIn, AFullContainerIsReportedOccupied) {
  CrowdedZone z(std::nullopt);
  const SkillResult held = pick(z.scene, "held", z.context);
  ASSERT_TRUE(held.ok()) << held.reason;
  const SkillResult r = place_in(held.scene, "zone", z.context);
  EXPECT_EQ(r.failure, Failure::TargetOccupied) << r.reason;
  EXPECT_NE(r.reason.find("occupied by c"), std::string::npos) << r.reason;
}

TEST_F(SkillsTest, SameSeedSameTrajectory) {
  auto run = [&](std::uint64_t seed) {
    MotionPlanner p;
    Rng r(seed);
    SkillContext c(robot, p, r);
    const SkillResult held = pick(scene, "a", c);
    EXPECT_TRUE(held.ok());
    const SkillResult placed = place_in(held.scene, "bin", c);
    EXPECT_TRUE(placed.ok());
    Trajectory t = held.trajectory;
    t.append(placed.trajectory);
    return t;
  };
  const Trajectory x = run(5), y = run(5);
  ASSERT_EQ(x.segments.size(), y.segments.size());
  for (std::size_t i = 0; i < x.segments.size(); ++i) {
    ASSERT_EQ(x.segments[i].path.size(), y.segments[i].path.size());
    for (std::size_t k = 0; k < x.segments[i].path.size(); ++k) {
      EXPECT_EQ(x.segments[i].path[k], y.segments[i].path[k]);
    }
  }
}

TEST_F(SkillsTest, LibraryRunsSkillsByName) {
  const SkillLibrary lib = SkillLibrary::standard();
  EXPECT_TRUE(lib.contains("pick"));
  EXPECT_TRUE(lib.contains("place_on_table"));
  const std::vector<std::string> a{"a"};
  const SkillResult held = lib.run("pick", scene, a, context);
  ASSERT_TRUE(held.ok()) << held.reason;
  const std::vector<std::string> where{"0.4", "-0.05", "0"};
  EXPECT_TRUE(lib.run("place_on_table", held.scene, where, context).ok());
  const std::vector<std::string> bad{"x", "0", "0"};
  EXPECT_EQ(lib.run("place_on_table", held.scene, bad, context).failure, Failure::BadRequest);
  EXPECT_EQ(lib.run("fly", scene, {}, context).failure, Failure::BadRequest);
  EXPECT_EQ(lib.run("pick", scene, {}, context).failure, Failure::BadRequest);
}

TEST_F(SkillsTest, TaskActionsAddEffectsOnTheSameMechanism) {
  // What a later "wash" action looks like: place in the sink, then clean the body.
  scene.fixtures.push_back(
      {"sink", world::Fixture::Kind::Sink, {0.25, 0.25, 0.06}, make_pose(0.35, -0.45, 0), {}});
  scene.bodies[0].properties["dirt"] = 1.0;
  SkillLibrary lib = SkillLibrary::standard();
  lib.add("wash", [](const Scene& s, std::span<const std::string> args, SkillContext& c) {
    SkillResult in = place_in(s, "sink", c);
    if (!in.ok()) {
      return in;
    }
    SkillBuilder b(in.scene, c);
    b.set_property(in.scene.find_body(args[0]), "dirt", 0.0, "wash");
    SkillResult done = b.succeed();
    in.trajectory.append(done.trajectory);
    in.scene = done.scene;
    return in;
  });
  const std::vector<std::string> a{"a"};
  const SkillResult held = lib.run("pick", scene, a, context);
  ASSERT_TRUE(held.ok());
  const SkillResult washed = lib.run("wash", held.scene, a, context);
  ASSERT_TRUE(washed.ok()) << washed.reason;
  EXPECT_DOUBLE_EQ(washed.scene.bodies[0].properties.at("dirt"), 0.0);
  // Frames of the whole thing render as a strip.
  Trajectory all = held.trajectory;
  all.append(washed.trajectory);
  const auto frames = trajectory_frames(scene, all, robot, 6);
  ASSERT_EQ(frames.size(), 6u);
  EXPECT_DOUBLE_EQ(frames.back().bodies[0].properties.at("dirt"), 0.0);
  const std::string path = (std::filesystem::temp_directory_path() / "di_strip.png").string();
  world::render_strip_png(frames, robot, path);
  EXPECT_TRUE(std::filesystem::file_size(path) > 1000);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace di::motion

#include "world/scene.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "tests/support/json_mutations.h"
#include "world/robot.h"
#include "world/scene_io.h"
#include "world/state.h"

namespace di::world {
namespace {

Scene kitchen() {
  Scene s = make_empty_scene(Robot::panda().home());
  s.fixtures.push_back(
      {"sink", Fixture::Kind::Sink, {0.25, 0.3, 0.08}, make_pose(0.4, 0.45, 0), {}});
  s.fixtures.push_back({"stove",
                        Fixture::Kind::Stove,
                        {0.25, 0.25, 0.02},
                        make_pose(0.4, -0.45, 0),
                        {{"temperature", 200.0}}});
  s.fixtures.push_back(
      {"zone_a", Fixture::Kind::Zone, {0.15, 0.15, 0.0}, make_pose(0.6, 0, 0), {}});
  Body cabbage;
  cabbage.name = "cabbage";
  cabbage.kind = Body::Kind::Cylinder;
  cabbage.extents = {0.06, 0.06, 0.05};
  cabbage.pose = make_pose(0.5, 0.1, 0.025, 0.3);
  cabbage.properties = {{"dirt", 1.0}, {"temperature", 20.0}};
  s.bodies.push_back(cabbage);
  Body cube;
  cube.name = "cube";
  cube.extents = {0.04, 0.05, 0.03};
  cube.pose = make_pose(0.45, -0.1, 0.015, -0.4);
  s.bodies.push_back(cube);
  return s;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("di_world_" + name)).string();
}

TEST(Scene, JsonRoundTrip) {
  Scene s = kitchen();
  set_joints(s, Robot::panda(), Robot::panda().home());
  attach(s, Robot::panda(), 1);
  const std::string path = temp_path("roundtrip.json");
  save_scene(s, path);
  const Scene t = load_scene(path);
  ASSERT_EQ(t.bodies.size(), 2u);
  ASSERT_EQ(t.fixtures.size(), 3u);
  EXPECT_EQ(t.bodies[0].name, "cabbage");
  EXPECT_EQ(t.bodies[0].kind, Body::Kind::Cylinder);
  EXPECT_NEAR(t.bodies[0].radius(), 0.03, 1e-12);
  EXPECT_DOUBLE_EQ(t.bodies[0].properties.at("dirt"), 1.0);
  EXPECT_TRUE(t.bodies[1].pose.isApprox(s.bodies[1].pose, 1e-12));
  EXPECT_EQ(t.fixtures[1].kind, Fixture::Kind::Stove);
  EXPECT_DOUBLE_EQ(t.fixtures[1].properties.at("temperature"), 200.0);
  EXPECT_TRUE(t.robot.joints.isApprox(s.robot.joints));
  ASSERT_TRUE(t.robot.attached);
  EXPECT_EQ(t.robot.attached->body, 1);
  EXPECT_TRUE(t.robot.attached->tcp_to_body.isApprox(s.robot.attached->tcp_to_body, 1e-12));
  EXPECT_TRUE(t.fixtures[0].pose.isApprox(s.fixtures[0].pose, 1e-12));
  std::filesystem::remove(path);
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    scene_from_json(parse_json(text, "bad.json"), "bad.json");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

TEST(Scene, BadJsonIsRejectedWithTheField) {
  const std::string robot = R"("robot": {"joints": [0, -0.7, 0, -2.3, 0, 1.6, 0.7]})";
  expect_error(R"({"format": "domain-infer/demonstration@1"})", "format");
  expect_error(R"({"format": "domain-infer/scene@1"})", "robot");
  expect_error(R"({"format": "domain-infer/scene@1", "robot": {"joints": [1, 2]}})", "joints");
  expect_error(R"({"format": "domain-infer/scene@1", )" + robot +
                   R"(, "bodies": [{"name": "a", "kind": "blob", "pose": {"position": [0,0,0]}}]})",
               "bodies[0].kind");
  expect_error(R"({"format": "domain-infer/scene@1", )" + robot +
                   R"(, "bodies": [{"name": "a", "kind": "box", "size": [0.1, -1, 0.1],
                     "pose": {"position": [0,0,0]}}]})",
               "bodies[0].size");
  expect_error(R"({"format": "domain-infer/scene@1", )" + robot +
                   R"(, "bodies": [{"name": "a", "kind": "cylinder", "radius": 0.02,
                     "pose": {"position": [0,0,0]}}]})",
               "height");
  expect_error(R"({"format": "domain-infer/scene@1", )" + robot +
                   R"(, "bodies": [{"name": "a", "kind": "box", "size": [0.1, 0.1, 0.1],
                     "pose": {"position": [0,"x",0]}}]})",
               "position[1]");
  expect_error(R"({"format": "domain-infer/scene@1", )" + robot +
                   R"(, "fixtures": [{"name": "a", "kind": "zone", "size": [0.1, 0.1, 0],
                     "pose": {"position": [0,0,0]}}],
                     "bodies": [{"name": "a", "kind": "box", "size": [0.1, 0.1, 0.1],
                     "pose": {"position": [0,0,0]}}]})",
               "bodies[0].name: name of a body or fixture 'a' is declared twice");
  expect_error(R"({"format": "domain-infer/scene@1", "robot": {"joints": [0,0,0,0,0,0,0],
                   "attached": {"body": "ghost", "tcp_to_body": {"position": [0,0,0]}}}})",
               "ghost");
  EXPECT_THROW(parse_json("{not json", "bad.json"), InputError);
  EXPECT_THROW(load_scene("/nonexistent/scene.json"), InputError);
}

// Every field is read through the checked readers: a value of any other kind anywhere is an
// InputError naming the file, never a library exception.
TEST(Scene, AValueOfAnyKindAnywhereIsAnInputError) {
  Scene s = kitchen();
  attach(s, Robot::panda(), 1);
  const Json j = scene_to_json(s);
  ASSERT_NO_THROW(scene_from_json(j, "good.json"));
  const int refused = di::testing::expect_only_input_errors(
      j, [](const Json& v, const std::string& source) { return scene_from_json(v, source); });
  EXPECT_GT(refused, 300);
  const Json shipped = read_json_file(data_path("scenes/tabletop.json"));
  EXPECT_GT(di::testing::expect_only_input_errors(shipped,
                                                  [](const Json& v, const std::string& source) {
                                                    return scene_from_json(v, source);
                                                  }),
            300);
}

TEST(Scene, JointLimitsAreCheckedWithTheJointAndItsLimits) {
  const Robot panda = Robot::panda();
  EXPECT_NO_THROW(panda.check_configuration(panda.home(), 0.08, "s.json: robot"));
  JointVector q = panda.home();
  q[0] = 3.5;
  try {
    panda.check_configuration(q, 0.08, "s.json: robot");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "s.json: robot: joint 1 (panda_joint1) is 3.5 rad, outside the limits of panda "
                 "[-2.8973, 2.8973]");
  }
  EXPECT_THROW(panda.check_configuration(panda.home(), 0.2, "s.json: robot"), InputError);
  EXPECT_THROW(panda.check_configuration(panda.home(), -0.01, "s.json: robot"), InputError);
  ASSERT_EQ(panda.joint_names().size(), 7u);
  EXPECT_EQ(panda.joint_names()[6], "panda_joint7");
}

TEST(Scene, RestingAndCovering) {
  Scene s = kitchen();
  Body top;
  top.name = "top";
  top.extents = {0.04, 0.04, 0.04};
  top.pose = make_pose(0.45, -0.1, 0.03 + 0.02);
  s.bodies.push_back(top);
  EXPECT_TRUE(rests_on(s.bodies[2], s.bodies[1]));
  EXPECT_FALSE(rests_on(s.bodies[1], s.bodies[2]));
  EXPECT_EQ(bodies_on(s, 1), std::vector<int>{2});
  EXPECT_TRUE(bodies_on(s, 0).empty());
}

TEST(Scene, GraspedBodyMovesWithTheGripper) {
  const Robot r = Robot::panda();
  Scene s = kitchen();
  set_joints(s, r, r.home());
  s.bodies[1].pose = tcp_world(s, r, r.home()) * make_pose(0, 0, 0.01);
  attach(s, r, 1);
  JointVector q = r.home();
  q[0] += 0.5;
  set_joints(s, r, q);
  EXPECT_TRUE(s.bodies[1].pose.isApprox(tcp_world(s, r, q) * make_pose(0, 0, 0.01), 1e-12));
  detach(s);
  set_joints(s, r, r.home());
  EXPECT_TRUE(s.bodies[1].pose.isApprox(tcp_world(s, r, q) * make_pose(0, 0, 0.01), 1e-12));
}

TEST(Scene, FixtureGeometryAndRegions) {
  const Scene s = kitchen();
  EXPECT_EQ(fixture_geometry(s.fixtures[0]).size(), 5u);  // sink: floor and walls
  EXPECT_EQ(fixture_geometry(s.fixtures[1]).size(), 1u);  // stove: a slab
  EXPECT_TRUE(fixture_geometry(s.fixtures[2]).empty());   // zone: nothing to hit
  EXPECT_NEAR(placement_region(s.fixtures[1]).floor, 0.02, 1e-12);
  EXPECT_NEAR(placement_region(s.fixtures[0]).half_extents.x(), 0.115, 1e-12);
}

TEST(Scene, TabletopSceneIsDeterministic) {
  Rng a(3), b(3);
  const Scene s = make_tabletop_scene(Robot::panda().home(), 10, a);
  const Scene t = make_tabletop_scene(Robot::panda().home(), 10, b);
  ASSERT_EQ(s.bodies.size(), 10u);
  EXPECT_EQ(scene_to_json(s).dump(), scene_to_json(t).dump());
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    for (std::size_t j = i + 1; j < s.bodies.size(); ++j) {
      EXPECT_FALSE(footprint(s.bodies[i]).overlaps(footprint(s.bodies[j])));
    }
  }
}

}  // namespace
}  // namespace di::world

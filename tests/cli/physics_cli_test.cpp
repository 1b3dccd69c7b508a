// The physical world from the command line: `solve --physics` reports the simulation (kinematic
// stays the default), `record --physics` writes a demonstration of settled poses that loads and
// abstracts as the kinematic one does, and `bench physics` times scenes and solves.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/json.h"
#include "tests/cli/cli_support.h"

namespace {

using namespace di::cli_test;

TEST(PhysicsCli, SolvePhysicsReportsTheSimulationAndKinematicStaysTheDefault) {
  const Outcome kinematic = run("solve --task stacking --objects 2 --seed 0 --json");
  ASSERT_EQ(kinematic.status, 0) << kinematic.err;
  const di::Json k = di::parse_json(kinematic.out, "stdout");
  EXPECT_EQ(k["solved"], true);
  EXPECT_TRUE(k["physics"].is_null());
  const Outcome physical = run("solve --task stacking --objects 2 --seed 0 --physics --json");
  ASSERT_EQ(physical.status, 0) << physical.err;
  const di::Json p = di::parse_json(physical.out, "stdout");
  EXPECT_EQ(p["solved"], true);
  EXPECT_EQ(p["plan"], k["plan"]);
  ASSERT_TRUE(p["physics"].is_object());
  EXPECT_GT(p["physics"]["simulated_s"].get<double>(), 1.0);
  EXPECT_TRUE(p["physics"]["failure"].is_null());
}

TEST(PhysicsCli, RecordPhysicsWritesSettledPosesThatAbstractAsTheKinematicOnes) {
  const std::string kinematic = temp_path("kinematic-demo.json");
  const std::string physical = temp_path("physical-demo.json");
  ASSERT_EQ(run("record --task stacking --objects 2 --seed 0 -o " + kinematic).status, 0);
  const Outcome r = run("record --task stacking --objects 2 --seed 0 --physics -o " + physical);
  ASSERT_EQ(r.status, 0) << r.err;
  // It loads (every frame's arm within the joint limits) and means the same actions and atoms.
  const Outcome a = run("abstract " + kinematic + " --json");
  const Outcome b = run("abstract " + physical + " --json");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(di::parse_json(a.out, "a"), di::parse_json(b.out, "b"));
  // Its poses are the simulation's: the last frame's bodies are not exactly where the skills put
  // them.
  const di::Json ka = di::read_json_file(kinematic), pa = di::read_json_file(physical);
  EXPECT_NE(ka["frames"].back(), pa["frames"].back());
  std::filesystem::remove(kinematic);
  std::filesystem::remove(physical);
}

TEST(PhysicsCli, BenchPhysicsTimesAScenesSimulationAndTheSolves) {
  const Outcome r =
      run("bench physics --task stacking --objects 2 --seconds 0.5 --solve-task stacking "
          "--solve-objects 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json j = di::parse_json(r.out, "stdout");
  ASSERT_EQ(j["scenes"].size(), 1u);
  EXPECT_EQ(j["scenes"][0]["bodies"], 2);
  EXPECT_NEAR(j["scenes"][0]["simulated_s"].get<double>(), 0.5, 0.01);
  EXPECT_GT(j["scenes"][0]["real_time_factor_cpu"].get<double>(), 0.0);
  ASSERT_EQ(j["solves"].size(), 3u);
  for (const di::Json& s : j["solves"])
    EXPECT_EQ(s["solved"], true) << s.dump();
  EXPECT_EQ(j["solves"][0]["simulated_s"], 0.0);
  EXPECT_GT(j["solves"][1]["simulated_s"].get<double>(), 1.0);
  EXPECT_EQ(j["solves"][2]["slept_s"], 0.0);
  EXPECT_TRUE(j.contains("physical_over_kinematic_cpu"));
}

TEST(PhysicsCli, BenchPhysicsRefusesAnUnknownTask) {
  expect_usage_error("bench physics --task no-such-task", "no-such-task");
}

}  // namespace

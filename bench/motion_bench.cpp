// Micro-benchmarks of the robot world: forward kinematics, IK, one full-robot collision check
// against a tabletop of 10 bodies, and a tabletop pick request (skill with its planner queries).
#include <benchmark/benchmark.h>

#include <vector>

#include "core/rng.h"
#include "motion/skills.h"
#include "world/collision.h"

namespace {

using di::world::JointVector;

void BM_ForwardKinematics(benchmark::State& state) {
  const di::world::Robot robot = di::world::Robot::panda();
  std::vector<di::world::Pose> frames;
  JointVector q = robot.home();
  for (auto _ : state) {
    robot.link_frames(q, 0.08, frames);
    benchmark::DoNotOptimize(frames.data());
    q[0] += 1e-6;
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_InverseKinematics(benchmark::State& state) {
  const di::world::Robot robot = di::world::Robot::panda();
  di::Rng rng(1);
  std::vector<di::world::Pose> targets;
  for (int i = 0; i < 64; ++i) {
    targets.push_back(robot.tcp_pose(robot.random_configuration(rng)));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    auto q = robot.ik(targets[i++ % targets.size()], robot.home(), rng);
    benchmark::DoNotOptimize(q);
  }
}
BENCHMARK(BM_InverseKinematics)->Unit(benchmark::kMicrosecond);

void BM_CollisionCheckFree(benchmark::State& state) {
  const di::world::Robot robot = di::world::Robot::panda();
  di::Rng rng(1);
  const auto scene = di::world::make_tabletop_scene(robot.home(), 10, rng);
  di::world::CollisionChecker checker(robot, scene);
  std::vector<JointVector> free;
  while (free.size() < 1024) {
    const JointVector q = robot.random_configuration(rng);
    if (checker.valid(q)) {
      free.push_back(q);
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.valid(free[i++ % free.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CollisionCheckFree);

void BM_PickRequest(benchmark::State& state) {
  const di::world::Robot robot = di::world::Robot::panda();
  di::Rng rng(1);
  di::motion::MotionPlanner planner;
  di::motion::SkillContext context(robot, planner, rng);
  std::vector<di::world::Scene> scenes;
  for (int i = 0; i < 32; ++i) {
    scenes.push_back(di::world::make_tabletop_scene(robot.home(), 10, rng));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = scenes[i++ % scenes.size()];
    auto r = di::motion::pick(s, s.bodies[i % s.bodies.size()].name, context);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PickRequest)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

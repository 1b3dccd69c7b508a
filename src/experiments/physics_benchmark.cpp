#include "experiments/physics_benchmark.h"

#include <algorithm>

#include "core/cpu_time.h"
#include "core/timer.h"
#include "physics/world.h"
#include "tamp/solver.h"
#include "tasks/tasks.h"

namespace di::experiments {

namespace {

SolveTiming time_solve(const tamp::TampProblem& problem, const std::string& execution,
                       const tamp::SolveOptions& options) {
  SolveTiming t;
  t.execution = execution;
  const Stopwatch clock;
  const double cpu = thread_cpu_seconds();
  const tamp::SolveResult r = tamp::solve(tasks::oracle_domain(problem.task), problem, options);
  t.cpu_s = thread_cpu_seconds() - cpu;
  t.wall_s = clock.seconds();
  t.solved = r.success;
  t.reason = r.reason;
  t.simulated_s = r.simulated_s;
  t.slept_s = r.slept_s;
  t.physics_s = r.physics_s;
  t.steps = static_cast<int>(r.plan.size());
  return t;
}

}  // namespace

PhysicsBenchResult run_physics_benchmark(const PhysicsBenchOptions& options) {
  PhysicsBenchResult out;
  std::vector<std::string> names = options.tasks;
  if (names.empty())
    for (const tasks::TaskInfo& t : tasks::task_list())
      names.push_back(t.name);
  const world::Robot robot = world::Robot::panda();
  for (const std::string& name : names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    const int n = std::clamp(options.objects, info.min_objects, info.max_objects);
    const tamp::TampProblem p = tasks::generate(name, n, options.seed);
    physics::PhysicsWorld world(robot, p.scene);
    world.settle();
    const double simulated = world.simulated_seconds();
    const double cpu = world.stepping_cpu_seconds();
    const double wall = world.stepping_seconds();
    world.hold(options.seconds);
    SceneRate r;
    r.task = name;
    r.bodies = static_cast<int>(p.scene.bodies.size());
    r.simulated_s = world.simulated_seconds() - simulated;
    r.cpu_s = world.stepping_cpu_seconds() - cpu;
    r.wall_s = world.stepping_seconds() - wall;
    r.peak_contacts = world.peak_contacts().first;
    out.scenes.push_back(r);
  }
  const tamp::TampProblem problem =
      tasks::generate(options.solve_task, options.solve_objects, options.solve_seed);
  out.problem = problem.name;
  tamp::SolveOptions kinematic;
  kinematic.time_limit = options.time_limit;
  kinematic.seed = options.solve_seed;
  out.solves.push_back(time_solve(problem, "kinematic", kinematic));
  tamp::SolveOptions physical = kinematic;
  physical.physics = physics::PhysicsOptions{};
  out.solves.push_back(time_solve(problem, "physical", physical));
  physical.physics->sleep_clearance = 0.0;
  out.solves.push_back(time_solve(problem, "physical, every move stepped", physical));
  return out;
}

Json physics_benchmark_json(const PhysicsBenchResult& r) {
  Json scenes = Json::array();
  for (const SceneRate& s : r.scenes)
    scenes.push_back({{"task", s.task},
                      {"bodies", s.bodies},
                      {"simulated_s", s.simulated_s},
                      {"cpu_s", s.cpu_s},
                      {"wall_s", s.wall_s},
                      {"real_time_factor_cpu", s.cpu_rate()},
                      {"real_time_factor_wall", s.wall_rate()},
                      {"peak_contacts", s.peak_contacts}});
  Json solves = Json::array();
  for (const SolveTiming& t : r.solves)
    solves.push_back({{"execution", t.execution},
                      {"solved", t.solved},
                      {"reason", t.reason},
                      {"wall_s", t.wall_s},
                      {"cpu_s", t.cpu_s},
                      {"simulated_s", t.simulated_s},
                      {"slept_s", t.slept_s},
                      {"physics_s", t.physics_s},
                      {"steps", t.steps}});
  Json out = {{"scenes", scenes}, {"problem", r.problem}, {"solves", solves}};
  if (r.solves.size() >= 2 && r.solves[0].wall_s > 0 && r.solves[0].cpu_s > 0) {
    out["physical_over_kinematic_wall"] = r.solves[1].wall_s / r.solves[0].wall_s;
    out["physical_over_kinematic_cpu"] = r.solves[1].cpu_s / r.solves[0].cpu_s;
  }
  return out;
}

}  // namespace di::experiments

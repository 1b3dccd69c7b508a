// `domain-infer bench physics`: how fast the physical world is. The real-time factor of every
// task's scene (its objects resting, the arm holding still), measured on processor time of the
// one thread that steps it and on the wall clock; and one problem solved with its oracle domain
// kinematically, physically, and physically with every move stepped (none slept through), each
// timed in the same run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"

namespace di::experiments {

struct PhysicsBenchOptions {
  std::vector<std::string> tasks;  // the scenes timed; empty: all twelve
  int objects = 9;
  std::uint64_t seed = 0;
  double seconds = 10.0;  // simulated per scene, after it settles
  std::string solve_task = "cook-and-plate";
  int solve_objects = 9;
  std::uint64_t solve_seed = 0;
  double time_limit = 120.0;  // per solve
};

struct SceneRate {
  std::string task;
  int bodies = 0;
  double simulated_s = 0.0;
  double cpu_s = 0.0;  // of the stepping thread
  double wall_s = 0.0;
  int peak_contacts = 0;
  double cpu_rate() const { return cpu_s > 0 ? simulated_s / cpu_s : 0.0; }
  double wall_rate() const { return wall_s > 0 ? simulated_s / wall_s : 0.0; }
};

struct SolveTiming {
  std::string execution;  // "kinematic", "physical", "physical, every move stepped"
  bool solved = false;
  std::string reason;
  double wall_s = 0.0;
  double cpu_s = 0.0;  // of the solving thread
  double simulated_s = 0.0;
  double slept_s = 0.0;
  double physics_s = 0.0;  // wall clock spent simulating
  int steps = 0;           // of the plan
};

struct PhysicsBenchResult {
  std::vector<SceneRate> scenes;
  std::vector<SolveTiming> solves;  // kinematic, physical, physical with every move stepped
  std::string problem;
};

PhysicsBenchResult run_physics_benchmark(const PhysicsBenchOptions& options);
Json physics_benchmark_json(const PhysicsBenchResult& result);

}  // namespace di::experiments

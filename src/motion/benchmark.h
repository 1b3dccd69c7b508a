// The motion benchmark behind `domain-infer bench motion`: collision checks per second of the whole
// robot against a tabletop of 10 bodies, and the time and success rate of tabletop pick and place
// requests (each a skill call: grasp or placement sampling, IK, motion-planner queries).
#pragma once

#include <cstdint>

namespace di::motion {

struct MotionBenchOptions {
  int bodies = 10;
  double collision_seconds = 1.0;  // how long to time collision checks
  int scenes = 100;                // each gives one pick request and one place request
  std::uint64_t seed = 1;
};

struct MotionBenchResult {
  // Checks of collision-free configurations (every pair examined: the slow case) per second.
  double collision_checks_per_s = 0.0;
  // Checks of uniformly random configurations (many stop at the first contact) per second.
  double random_checks_per_s = 0.0;
  double query_ms_median = 0.0;  // pick and place requests together
  double query_ms_p95 = 0.0;
  double pick_ms_median = 0.0;
  double place_ms_median = 0.0;
  double success_rate = 0.0;  // over all requests, every one reachable by construction
  int requests = 0;
  int succeeded = 0;
  long long planner_queries = 0;
  double planner_query_ms_median = 0.0;
  double straight_line_fraction = 0.0;
};

MotionBenchResult run_motion_benchmark(const MotionBenchOptions& options = {});

}  // namespace di::motion

#include "cli/bench_motion.h"

#include <fmt/core.h>

#include "core/json.h"
#include "motion/benchmark.h"

namespace di::cli {

int run_motion_bench(bool json) {
  const motion::MotionBenchResult r = motion::run_motion_benchmark();
  if (json) {
    const Json out = {{"collision_checks_per_s", r.collision_checks_per_s},
                      {"random_checks_per_s", r.random_checks_per_s},
                      {"query_ms_median", r.query_ms_median},
                      {"query_ms_p95", r.query_ms_p95},
                      {"pick_ms_median", r.pick_ms_median},
                      {"place_ms_median", r.place_ms_median},
                      {"success_rate", r.success_rate},
                      {"requests", r.requests},
                      {"succeeded", r.succeeded},
                      {"planner_queries", r.planner_queries},
                      {"planner_query_ms_median", r.planner_query_ms_median},
                      {"straight_line_fraction", r.straight_line_fraction}};
    fmt::print("{}\n", out.dump());
    return 0;
  }
  fmt::print("motion benchmark (one core, Panda, tabletop with 10 bodies)\n");
  fmt::print("  collision checks/s, collision-free configurations: {:>12.0f}  (target >= 200000)\n",
             r.collision_checks_per_s);
  fmt::print("  collision checks/s, random configurations:         {:>12.0f}\n",
             r.random_checks_per_s);
  fmt::print("  pick/place request time, median:                   {:>9.2f} ms  (target <= 3)\n",
             r.query_ms_median);
  fmt::print("  pick/place request time, 95th percentile:          {:>9.2f} ms\n", r.query_ms_p95);
  fmt::print("  pick median / place median:                        {:>9.2f} / {:.2f} ms\n",
             r.pick_ms_median, r.place_ms_median);
  fmt::print(
      "  success rate on reachable requests:                {:>9.1f} %  ({} of {}, target >= 99)\n",
      100.0 * r.success_rate, r.succeeded, r.requests);
  fmt::print("  motion-planner queries: {} (median {:.2f} ms, {:.0f}% straight line)\n",
             r.planner_queries, r.planner_query_ms_median, 100.0 * r.straight_line_fraction);
  return 0;
}

}  // namespace di::cli

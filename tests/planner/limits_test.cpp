// Limits hold inside grounding and search (docs/usage.md: bench planner --limits measures how
// closely): blocksworld with 200 and 400 blocks outlasts every limit tried here in grounding (400)
// or in search (200), and each call must come back close to its limit with the limit as its status.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/timer.h"
#include "planner/benchmarks.h"
#include "planner/planner.h"
#include "test_support.h"

namespace di::planner {
namespace {

// Sanitizers slow every step between two checks of the clock.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kSlack = 0.25;
#else
constexpr double kSlack = 0.1;  // a loaded machine can hold a process off the CPU that long
#endif

TEST(Limits, TimeLimitHoldsInGroundingAndSearchOnLargeProblems) {
  const std::string domain = shipped_domain("blocksworld");
  for (int blocks : {200, 400}) {
    const testing::Instance instance = testing::parse(domain, blocksworld_problem(blocks, 1));
    for (SearchKind search : {SearchKind::kGbfsFF, SearchKind::kAstar}) {
      for (double limit : {0.2, 1.0}) {
        Options options;
        options.search = search;
        options.limits.time_s = limit;
        Stopwatch clock;
        const Result r = solve(instance.domain, instance.problem, options);
        const double elapsed = clock.seconds();
        const std::string what = fmt::format("{} blocks, {}, limit {} s: {:.3f} s", blocks,
                                             to_string(search), limit, elapsed);
        EXPECT_EQ(r.status, Status::kTimeLimit) << what;
        EXPECT_TRUE(r.limit_hit()) << what;
        EXPECT_LE(elapsed, limit * 1.1 + 0.05 + kSlack) << what;
        EXPECT_GE(elapsed, limit) << what;
      }
    }
  }
}

TEST(Limits, MemoryLimitCountsGroundingToo) {
  const std::string domain = shipped_domain("blocksworld");
  const testing::Instance instance = testing::parse(domain, blocksworld_problem(400, 1));
  Options options;
  options.limits.memory_mb = 16;  // the 400-block task alone takes more
  options.limits.time_s = 60;
  const Result r = solve(instance.domain, instance.problem, options);
  EXPECT_EQ(r.status, Status::kMemoryLimit);
  EXPECT_EQ(r.stats.operators, 0);  // stopped while grounding
}

TEST(Limits, SearchMemoryAndExpansionLimitsStopTheSearch) {
  const std::string domain = shipped_domain("blocksworld");
  // A* with h_max on 20 blocks: cheap evaluations, hopelessly many states.
  const testing::Instance instance = testing::parse(domain, blocksworld_problem(20, 1));
  Options options;
  options.search = SearchKind::kAstar;
  options.admissible = AdmissibleHeuristic::kHmax;
  options.limits.memory_mb = 8;
  options.limits.time_s = 60;
  Result r = solve(instance.domain, instance.problem, options);
  EXPECT_EQ(r.status, Status::kMemoryLimit);
  EXPECT_GT(r.stats.expanded, 0);
  options.limits.memory_mb = 4096;
  options.limits.max_expansions = 100;
  r = solve(instance.domain, instance.problem, options);
  EXPECT_EQ(r.status, Status::kExpansionLimit);
  EXPECT_EQ(r.stats.expanded, 101);
}

}  // namespace
}  // namespace di::planner

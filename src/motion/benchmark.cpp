#include "motion/benchmark.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"
#include "core/timer.h"
#include "motion/skills.h"
#include "world/collision.h"

namespace di::motion {

namespace {

double percentile(std::vector<double> v, double p) {
  if (v.empty()) {
    return 0.0;
  }
  std::sort(v.begin(), v.end());
  const double rank = p * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// Rate of checker.valid over `configs`, cycled for about `seconds`.
double check_rate(const world::CollisionChecker& checker, const std::vector<JointVector>& configs,
                  double seconds) {
  long long n = 0;
  int sink = 0;
  const Stopwatch clock;
  while (clock.seconds() < seconds) {
    for (const JointVector& q : configs) {
      sink += checker.valid(q) ? 1 : 0;
    }
    n += static_cast<long long>(configs.size());
  }
  const double elapsed = clock.seconds();
  return sink >= 0 ? static_cast<double>(n) / elapsed : 0.0;
}

// A free spot for a body of this size on the table, within comfortable reach.
std::optional<Eigen::Vector2d> free_spot(const world::Scene& s, int moving, Rng& rng) {
  const world::Body& held = s.bodies[static_cast<std::size_t>(moving)];
  for (int attempt = 0; attempt < 200; ++attempt) {
    const double r = rng.uniform(0.35, 0.65);
    const double a = rng.uniform(-1.1, 1.1);
    world::Body at = held;
    at.pose = world::make_pose(r * std::cos(a), r * std::sin(a), s.table.top() + held.height() / 2);
    bool free = true;
    for (std::size_t j = 0; j < s.bodies.size() && free; ++j) {
      free = static_cast<int>(j) == moving ||
             !world::footprint(s.bodies[j]).overlaps(world::footprint(at), -0.04);
    }
    if (free) {
      return at.pose.translation().head<2>();
    }
  }
  return std::nullopt;
}

}  // namespace

MotionBenchResult run_motion_benchmark(const MotionBenchOptions& options) {
  MotionBenchResult result;
  const world::Robot robot = world::Robot::panda();
  Rng rng(options.seed);

  {
    const world::Scene scene = world::make_tabletop_scene(robot.home(), options.bodies, rng);
    world::CollisionChecker checker(robot, scene);
    std::vector<JointVector> random, free;
    while (free.size() < 2000) {
      const JointVector q = robot.random_configuration(rng);
      if (random.size() < 2000) {
        random.push_back(q);
      }
      if (checker.valid(q)) {
        free.push_back(q);
      }
    }
    result.collision_checks_per_s = check_rate(checker, free, options.collision_seconds);
    result.random_checks_per_s = check_rate(checker, random, options.collision_seconds / 2);
  }

  MotionPlanner planner;
  SkillContext context(robot, planner, rng);
  std::vector<double> all, picks, places;
  for (int i = 0; i < options.scenes; ++i) {
    const world::Scene scene = world::make_tabletop_scene(robot.home(), options.bodies, rng);
    const int target = static_cast<int>(rng.uniform_int(0, options.bodies - 1));
    const SkillResult picked =
        pick(scene, scene.bodies[static_cast<std::size_t>(target)].name, context);
    ++result.requests;
    picks.push_back(picked.milliseconds);
    all.push_back(picked.milliseconds);
    if (!picked.ok()) {
      continue;
    }
    ++result.succeeded;
    const auto spot = free_spot(picked.scene, target, rng);
    if (!spot) {
      continue;
    }
    const SkillResult placed =
        place_on_table(picked.scene, spot->x(), spot->y(), rng.uniform(-1.0, 1.0), context);
    ++result.requests;
    places.push_back(placed.milliseconds);
    all.push_back(placed.milliseconds);
    result.succeeded += placed.ok() ? 1 : 0;
  }
  result.query_ms_median = percentile(all, 0.5);
  result.query_ms_p95 = percentile(all, 0.95);
  result.pick_ms_median = percentile(picks, 0.5);
  result.place_ms_median = percentile(places, 0.5);
  result.success_rate =
      result.requests > 0 ? static_cast<double>(result.succeeded) / result.requests : 0.0;
  const QueryStats& stats = planner.stats();
  result.planner_queries = stats.queries;
  std::vector<double> q;
  for (const QueryRecord& r : stats.records) {
    q.push_back(r.milliseconds);
  }
  result.planner_query_ms_median = percentile(q, 0.5);
  result.straight_line_fraction = stats.queries > 0 ? static_cast<double>(stats.straight_line) /
                                                          static_cast<double>(stats.queries)
                                                    : 0.0;
  return result;
}

}  // namespace di::motion

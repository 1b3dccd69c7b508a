#include "motion/planner.h"

#include <fmt/format.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <cmath>
#include <deque>
#include <memory>

#include "core/enum_names.h"
#include "core/timer.h"

namespace di::motion {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr EnumName<QueryOutcome> kQueryOutcomeNames[] = {
    {QueryOutcome::Solved, "solved"},
    {QueryOutcome::InvalidStart, "invalid start"},
    {QueryOutcome::InvalidGoal, "invalid goal"},
    {QueryOutcome::NoPath, "no path"}};

}  // namespace

std::string_view to_string(QueryOutcome outcome) {
  return enum_name<QueryOutcome>(kQueryOutcomeNames, outcome);
}

void QueryStats::add(const QueryRecord& r) {
  ++queries;
  solved += r.outcome == QueryOutcome::Solved ? 1 : 0;
  straight_line += r.straight_line ? 1 : 0;
  total_ms += r.milliseconds;
  records.push_back(r);
}

int segment_steps(const world::CollisionChecker& checker, const JointVector& a,
                  const JointVector& b, double step) {
  const JointVector radii = checker.robot().sweep_radii(checker.payload_radius());
  const double travel = ((b - a).cwiseAbs().array() * radii.array()).sum();
  return std::max(1, static_cast<int>(std::ceil(travel / step)));
}

namespace {

// Checks the interior states of a segment cut into n pieces, midpoints first.
bool check_interior(const world::CollisionChecker& checker, const JointVector& a,
                    const JointVector& b, int n) {
  if (n < 2) {
    return true;
  }
  std::deque<std::pair<int, int>> queue{{0, n}};
  while (!queue.empty()) {
    const auto [lo, hi] = queue.front();
    queue.pop_front();
    if (hi - lo < 2) {
      continue;
    }
    const int mid = (lo + hi) / 2;
    const double t = static_cast<double>(mid) / n;
    if (!checker.valid(a + t * (b - a))) {
      return false;
    }
    queue.emplace_back(lo, mid);
    queue.emplace_back(mid, hi);
  }
  return true;
}

JointVector to_joints(const ob::State* s) {
  const auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
  JointVector q;
  for (int i = 0; i < world::kArmDof; ++i) {
    q[i] = rv->values[i];
  }
  return q;
}

void from_joints(const JointVector& q, ob::State* s) {
  auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < world::kArmDof; ++i) {
    rv->values[i] = q[i];
  }
}

// OMPL's samplers and planners seed themselves from a process-wide generator; these take a seed
// from the query's rng instead, so that a query is reproducible on its own.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed)
      : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const world::CollisionChecker& checker,
                   double step)
      : ob::MotionValidator(si), checker_(checker), step_(step) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const JointVector a = to_joints(s1), b = to_joints(s2);
    // RRT-Connect has checked s1 already; s2 is the new state.
    const bool ok =
        checker_.valid(b) && check_interior(checker_, a, b, segment_steps(checker_, a, b, step_));
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const JointVector a = to_joints(s1), b = to_joints(s2);
    const int n = segment_steps(checker_, a, b, step_);
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      if (!checker_.valid(a + t * (b - a))) {
        const double t_ok = static_cast<double>(k - 1) / n;
        if (last_valid.first != nullptr) {
          from_joints(a + t_ok * (b - a), last_valid.first);
        }
        last_valid.second = t_ok;
        invalid_++;
        return false;
      }
    }
    valid_++;
    return true;
  }

 private:
  const world::CollisionChecker& checker_;
  double step_;
};

// Random shortcuts between path states, kept when the direct segment is valid.
void shortcut(const world::CollisionChecker& checker, Path& path, int attempts, double step,
              Rng& rng) {
  for (int k = 0; k < attempts && path.size() > 2; ++k) {
    const auto n = static_cast<std::int64_t>(path.size());
    std::int64_t i = rng.uniform_int(0, n - 3);
    std::int64_t j = rng.uniform_int(i + 2, n - 1);
    if (check_interior(checker, path[static_cast<std::size_t>(i)],
                       path[static_cast<std::size_t>(j)],
                       segment_steps(checker, path[static_cast<std::size_t>(i)],
                                     path[static_cast<std::size_t>(j)], step))) {
      path.erase(path.begin() + i + 1, path.begin() + j);
    }
  }
}

}  // namespace

bool check_segment(const world::CollisionChecker& checker, const JointVector& a,
                   const JointVector& b, double step) {
  return checker.valid(a) && checker.valid(b) &&
         check_interior(checker, a, b, segment_steps(checker, a, b, step));
}

int check_path(const world::CollisionChecker& checker, const Path& path, double step) {
  if (path.size() == 1) {
    return checker.valid(path[0]) ? -1 : 0;
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const bool ok = (i == 0 ? checker.valid(path[0]) : true) && checker.valid(path[i + 1]) &&
                    check_interior(checker, path[i], path[i + 1],
                                   segment_steps(checker, path[i], path[i + 1], step));
    if (!ok) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

Path densify(const world::CollisionChecker& checker, const Path& path, double step) {
  Path out;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = segment_steps(checker, path[i], path[i + 1], step);
    for (int k = 0; k < n; ++k) {
      out.push_back(path[i] + (static_cast<double>(k) / n) * (path[i + 1] - path[i]));
    }
  }
  if (!path.empty()) {
    out.push_back(path.back());
  }
  return out;
}

MotionPlanner::MotionPlanner(PlannerOptions options) : options_(options) {
  // OMPL's own messages (e.g. "unable to sample any valid states for goal tree" when the budget
  // ends a search during its set-up) say nothing the query's outcome and detail do not.
  static const bool quiet = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    return true;
  }();
  (void)quiet;
}

MotionResult MotionPlanner::plan(const world::CollisionChecker& checker, const JointVector& start,
                                 const JointVector& goal, Rng& rng) {
  const Stopwatch clock;
  MotionResult result;
  QueryRecord record;
  const auto seed = static_cast<std::uint_fast32_t>(rng.uniform_int(1, (1LL << 31) - 1));
  auto finish = [&](QueryOutcome outcome, std::string detail) {
    result.outcome = outcome;
    result.detail = std::move(detail);
    result.milliseconds = clock.milliseconds();
    record.outcome = outcome;
    record.milliseconds = result.milliseconds;
    stats_.add(record);
    if (outcome != QueryOutcome::Solved) {
      result.path.clear();
    }
    return result;
  };

  if (auto c = checker.first_contact(start)) {
    return finish(QueryOutcome::InvalidStart,
                  fmt::format("start configuration in collision: {} / {}", c->first, c->second));
  }
  if (auto c = checker.first_contact(goal)) {
    return finish(QueryOutcome::InvalidGoal,
                  fmt::format("goal configuration in collision: {} / {}", c->first, c->second));
  }
  // The direct connection is checked at the dense resolution, so it needs no re-check.
  if (check_interior(checker, start, goal,
                     segment_steps(checker, start, goal, options_.check_step))) {
    result.path = {start, goal};
    record.straight_line = true;
    return finish(QueryOutcome::Solved, {});
  }

  const world::Robot& robot = checker.robot();
  auto space = std::make_shared<ob::RealVectorStateSpace>(world::kArmDof);
  ob::RealVectorBounds bounds(world::kArmDof);
  for (int i = 0; i < world::kArmDof; ++i) {
    bounds.setLow(i, robot.lower()[i]);
    bounds.setHigh(i, robot.upper()[i]);
  }
  space->setBounds(bounds);
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&checker](const ob::State* s) { return checker.valid(to_joints(s)); });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, checker, options_.planning_step));
  si->setup();

  ob::ScopedState<> s(space), g(space);
  from_joints(start, s.get());
  from_joints(goal, g.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  auto planner = std::make_shared<SeededRRTConnect>(si, seed ^ 0x9e3779b9u);
  planner->setNearestNeighbors<ompl::NearestNeighborsSqrtApprox>();
  planner->setProblemDefinition(pdef);
  planner->setup();

  // Ends the search after max_iterations evaluations of the condition (RRT-Connect evaluates it
  // once per iteration, so the count is a property of the query, not of the machine), or at the
  // time limit. Either way the answer is the same "no path" with the same words, so that a result
  // read by a test or an experiment does not depend on which of the two came first.
  const double deadline = options_.time_limit;
  long long& iterations = record.iterations;
  const ob::PlannerTerminationCondition stop([&] {
    return ++iterations > options_.max_iterations || clock.seconds() >= deadline ||
           options_.deadline.expired();
  });
  auto no_path = [&] {
    return finish(QueryOutcome::NoPath,
                  fmt::format("no collision-free path found ({} RRT-Connect iterations or "
                              "{:.3g} s)",
                              options_.max_iterations, options_.time_limit));
  };
  while (true) {
    if (iterations >= options_.max_iterations || clock.seconds() >= deadline ||
        options_.deadline.expired())
      return no_path();
    const ob::PlannerStatus status = planner->solve(stop);
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
      return no_path();
    const auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
    Path path;
    for (std::size_t i = 0; i < solution.getStateCount(); ++i) {
      path.push_back(to_joints(solution.getState(i)));
    }
    Rng shortcut_rng(seed);
    shortcut(checker, path, options_.shortcut_attempts, options_.planning_step, shortcut_rng);
    if (check_path(checker, path, options_.check_step) < 0) {
      result.path = std::move(path);
      return finish(QueryOutcome::Solved, {});
    }
    // The dense re-check found what the coarser exploration missed: search on.
    pdef->clearSolutionPaths();
  }
}

}  // namespace di::motion

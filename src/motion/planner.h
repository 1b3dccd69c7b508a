// Motion planning in the arm's 7-D joint space: the straight line first, then OMPL's RRT-Connect,
// shortcut simplification and a dense re-check of the returned path. Every call to
// MotionPlanner::plan is one motion-planner query, the unit of cost the experiments count; the
// planner keeps a record of each (time, outcome) for its caller to read.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "core/timer.h"
#include "world/collision.h"

namespace di::motion {

using world::JointVector;
using Path = std::vector<JointVector>;

enum class QueryOutcome { Solved, InvalidStart, InvalidGoal, NoPath };
std::string_view to_string(QueryOutcome outcome);

struct QueryRecord {
  double milliseconds = 0.0;
  QueryOutcome outcome = QueryOutcome::NoPath;
  bool straight_line = false;  // solved by the direct connection, without sampling
  long long iterations = 0;    // RRT-Connect iterations (0 for the direct connection)
};

struct QueryStats {
  long long queries = 0;
  long long solved = 0;
  long long straight_line = 0;
  double total_ms = 0.0;
  std::vector<QueryRecord> records;

  void add(const QueryRecord& r);
};

struct PlannerOptions {
  // RRT-Connect iterations per query (one iteration grows both trees once). This is the budget
  // that ends a query, so that its outcome depends only on the query and its seed, never on how
  // loaded the machine is; `time_limit` stays as a safety net, and a feasible query it cuts short
  // is the only kind that is not reproducible. On the twelve tasks' oracle solves (2-9 objects),
  // every solved query that needed RRT-Connect took at most 11 iterations (bench tasks, 2026-12).
  long long max_iterations = 100;
  double time_limit = 1.0;  // seconds per query
  // The caller's deadline (a solve's, a domain search's): a query stops there as at time_limit.
  Deadline deadline = Deadline::never();
  // Largest motion of any point of the robot (or the grasped body) between two checked states of
  // a returned path, metres.
  double check_step = 0.01;
  // The same bound while RRT-Connect explores; the path it finds is re-checked at check_step.
  double planning_step = 0.02;
  int shortcut_attempts = 60;
};

struct MotionResult {
  QueryOutcome outcome = QueryOutcome::NoPath;
  Path path;  // start ... goal, waypoints joined by straight joint-space segments
  double milliseconds = 0.0;
  std::string detail;  // why it failed, for people
  bool ok() const { return outcome == QueryOutcome::Solved; }
};

class MotionPlanner {
 public:
  explicit MotionPlanner(PlannerOptions options = {});

  // One query: a collision-free path from start to goal under `checker` (its scene, gripper and
  // grasped body). Deterministic for the rng's state unless the time limit cuts the search short
  // before max_iterations does.
  MotionResult plan(const world::CollisionChecker& checker, const JointVector& start,
                    const JointVector& goal, Rng& rng);

  const QueryStats& stats() const { return stats_; }
  void reset_stats() { stats_ = {}; }
  const PlannerOptions& options() const { return options_; }
  // Moves the deadline of the queries to come (PlannerOptions::deadline).
  void set_deadline(const Deadline& deadline) { options_.deadline = deadline; }

 private:
  PlannerOptions options_;
  QueryStats stats_;
};

// Number of pieces the segment a-b is cut into so that no point of the robot or a grasped body
// moves more than `step` metres between consecutive states (a bound from Robot::sweep_radii).
int segment_steps(const world::CollisionChecker& checker, const JointVector& a,
                  const JointVector& b, double step);
// True when every state on the straight segment from a to b (ends included), at that resolution,
// is valid. Interior states are visited coarse to fine so that collisions show up early.
bool check_segment(const world::CollisionChecker& checker, const JointVector& a,
                   const JointVector& b, double step);
// Index of the first segment of `path` that fails check_segment, -1 when the whole path is valid.
int check_path(const world::CollisionChecker& checker, const Path& path, double step);
// The path with intermediate states inserted at that resolution (for execution and pictures).
Path densify(const world::CollisionChecker& checker, const Path& path, double step);

}  // namespace di::motion

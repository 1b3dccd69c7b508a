// The placement machinery every task generator shares, the twelve compiled ones and the task files
// (task_file.h) alike: a seeded random source, the layout of free spots in front of the robot,
// fixtures, bodies of the standard kinds, towers, bodies inside a fixture, and goal atoms. Every
// body it places keeps the room that a top grasp of it, and of each neighbour, needs
// (motion::placement_blocks_grasp), and a layout that cannot hold another body is refused with
// an InputError saying so.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/rng.h"
#include "tamp/problem.h"
#include "world/scene.h"

namespace di::motion {
class MotionPlanner;
class SkillContext;
}  // namespace di::motion

namespace di::tasks {

// Clearance from a body's centre that keeps a tall neighbour out of the way of the hand, which
// reaches 10 cm to either side of the fingers (plus the collision margin and some slack).
inline constexpr double kHandReach = 0.115;

// The paper's largest problem. Problems of up to this many objects keep the paper-sized layout
// below exactly (the shipped data, demonstrations, models and measured figures depend on them);
// larger ones get a denser layout over a wider region.
inline constexpr int kPaperMaxObjects = 9;

// Where free spots for bodies on the table are drawn: radius and bearing from the robot base, and
// the clearance between a new body's edge and a neighbour's centre.
struct Layout {
  double r_min = 0.36;
  double r_max = 0.64;
  double bearing = 0.6;
  double clearance = 0.075;
  double tower_clearance = kHandReach;
};

// The paper's layout up to kPaperMaxObjects; beyond, a wider band in front of the robot, still
// within comfortable reach of a top grasp, and less room between bodies (the fingers still fit
// beside a neighbour at some yaw). A tower's neighbours keep the hand's reach.
Layout layout_for(int objects);

// A circle on the table that new bodies keep out of (where a tall tower or pile will grow).
struct KeepAway {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double distance = 0.0;
};

class Builder {
 public:
  // The problem "<task>-n<objects>-s<seed>" of an empty scene; the random source is seeded from
  // the three.
  Builder(std::string_view task, int objects, std::uint64_t seed);
  ~Builder();
  Builder(const Builder&) = delete;
  Builder& operator=(const Builder&) = delete;

  tamp::TampProblem p;
  Rng rng;
  Layout layout;
  std::vector<KeepAway> keep_away;

  void fixture(const std::string& name, world::Fixture::Kind kind, Eigen::Vector3d size, double x,
               double y, const std::string& type, double yaw = 0.0);

  // The standard bodies: a cube of 4–4.6 cm and 0.1–0.5 kg; a food item, a cylinder of 3.8–4.6
  // cm across and 3.5–4.2 cm high with dirt 0.5–1, 20 °C, raw, 0.05–0.4 kg.
  world::Body block(const std::string& name);
  world::Body food(const std::string& name);

  // Puts a body on the table at a free spot (at least `clearance` from a neighbour's centre beyond
  // its radius, the layout's when negative), or on top of `below` when given. `standing` is the
  // height of what will stand on the spot when it is a tower's base (0: the body's own).
  void place(world::Body b, const std::string& type, const world::Body* below = nullptr,
             double clearance = -1.0, double standing = 0.0);
  // Bodies in towers of at most `height`, far enough apart for the hand to reach between them;
  // returns the towers bottom first (indices into `bodies`).
  std::vector<std::vector<int>> towers(std::vector<world::Body> bodies, const std::string& type,
                                       int height);
  // Puts a body inside a fixture, at a free spot of its placement region where the open fingers
  // can take it out again.
  void place_inside(world::Body b, const std::string& type, const std::string& fixture);

  void goal(std::string predicate, std::vector<std::string> args);

  // The paper's sink (beyond its sizes larger and moved in from the table's edge, to hold up to
  // 20 food items side by side) and stove.
  void sink(int objects);
  void stove();

 private:
  // A free spot for a footprint of `radius` (see place); throws InputError when there is none.
  Eigen::Vector2d spot(double radius, double clearance);
  // Why `b` at its pose would leave itself or a neighbour ungraspable from above (nullopt: it
  // does not).
  std::optional<std::string> blocks_grasp(const world::Body& b);
  [[noreturn]] void no_room(const std::string& what) const;
  // The skills' options and robot, for the grasp checks (made on first use).
  motion::SkillContext& context();

  int objects_;
  std::unique_ptr<motion::MotionPlanner> planner_;  // for the grasp checks, which plan nothing
  Rng check_rng_{0};                                // and draw nothing
  std::unique_ptr<motion::SkillContext> context_;
};

std::string item_name(const char* prefix, int i);

}  // namespace di::tasks

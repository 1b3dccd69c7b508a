// Skills: pick (top grasp), place (on the table, on another body, in a fixture), retreat and home.
// Each samples grasps or placements, solves IK, plans motions (every plan is a counted query) and
// returns the joint trajectory with the scene it leaves behind, or fails with a reason.
//
// Later layers add task actions (wash, grill, paint, label, ...) the same way: a function that uses
// a SkillBuilder (move_to, move_straight, grasp, release, set_property) and is registered by name
// in a SkillLibrary.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/timer.h"
#include "motion/planner.h"
#include "world/collision.h"
#include "world/scene.h"

namespace di::motion {

enum class Failure {
  None,
  BadRequest,      // unknown body or fixture, wrong arguments
  NotHolding,      // place without a grasped body
  AlreadyHolding,  // pick with a full gripper
  Covered,         // another body rests on the one to pick
  NoGrasp,         // the body does not fit between the fingers
  NoIk,            // no collision-free configuration reaches the grasp or placement
  NoPath,          // the motion planner found no collision-free path
  TargetOccupied,  // another body is where this one would go, or so near that one of the two
                   // could no longer be grasped from above
};
std::string_view to_string(Failure f);

struct TrajectorySegment {
  enum class Kind { Move, Grasp, Release, Effect };
  Kind kind = Kind::Move;
  std::string label;  // "approach", "transfer", "lift", "wash", ...
  Path path;          // Move: waypoints joined by straight joint-space segments
  double gripper = 0.08;
  int body = -1;  // Move: the grasped body carried along; Grasp/Release/Effect: the body acted on
  world::Pose body_pose = world::Pose::Identity();  // Grasp: where it is lifted to; Release: rests
  std::vector<int>
      ignored;           // Move: bodies the motion may touch (the one being grasped or released)
  std::string property;  // Effect: the property set on `body`, and its new value
  double value = 0.0;
};

struct Trajectory {
  std::vector<TrajectorySegment> segments;
  void append(const Trajectory& other);
  // Joint states of all moves, segment by segment (waypoints only).
  std::size_t waypoint_count() const;
};

struct SkillResult {
  Failure failure = Failure::None;
  std::string reason;
  Trajectory trajectory;
  world::Scene scene;  // after the skill; the start scene when it failed
  long long queries = 0;
  double milliseconds = 0.0;
  bool ok() const { return failure == Failure::None; }
};

struct SkillOptions {
  double approach_height = 0.08;  // pre-grasp and pre-place offset above the final pose
  int grasp_candidates = 8;
  // Pre-grasp (pre-place) configurations tried per candidate until one has a valid configuration
  // at the grasp (placement) near it.
  int pre_pose_attempts = 4;
  int placement_candidates = 16;
  world::IkOptions ik{.restarts = 12};
  world::CollisionOptions collision;
  // Fingers must fit around a body with this much room on each side when open.
  double finger_clearance = 0.005;
  // The open fingers keep this much room on each side of the body on the way down.
  double grasp_opening_clearance = 0.01;
};

// What the skills share: robot, planner (and its query counter), random source, options. Keeps one
// collision checker that skills re-point at each scene they plan in.
class SkillContext {
 public:
  SkillContext(const world::Robot& robot, MotionPlanner& planner, Rng& rng,
               SkillOptions options = {});

  const world::Robot& robot() const { return robot_; }
  MotionPlanner& planner() { return planner_; }
  Rng& rng() { return rng_; }
  const SkillOptions& options() const { return options_; }
  // The shared checker, set to `scene` with nothing ignored.
  world::CollisionChecker& checker_for(const world::Scene& scene);

 private:
  world::Robot robot_;
  MotionPlanner& planner_;
  Rng& rng_;
  SkillOptions options_;
  std::optional<world::CollisionChecker> checker_;
};

// Accumulates a skill's segments and the evolving scene.
class SkillBuilder {
 public:
  SkillBuilder(const world::Scene& start, SkillContext& context);

  const world::Scene& scene() const { return scene_; }
  SkillContext& context() { return context_; }

  // A planned motion (one query) to `goal`; false (with the reason kept) when it fails.
  bool move_to(const JointVector& goal, std::string label);
  // A straight joint-space motion, checked densely, with `ignored` bodies treated as absent.
  bool move_straight(const JointVector& goal, std::string label, std::span<const int> ignored = {});
  // Closes the gripper on a body and attaches it; it is lifted `lift` metres off its support so
  // that it clears it by the collision margin.
  void grasp(int body, double width, double lift);
  // Opens the gripper and lets the grasped body settle at `final_pose`.
  void release(const world::Pose& final_pose, double width);
  // Opens or closes the empty gripper (a Release segment without a body).
  void set_gripper(double width, std::string label);
  void set_property(int body, const std::string& name, double value, std::string label);

  SkillResult succeed();
  SkillResult fail(Failure failure, std::string reason);
  // The reason of the last failed move_to / move_straight.
  const std::string& last_problem() const { return problem_; }

 private:
  const world::Scene start_;
  world::Scene scene_;
  SkillContext& context_;
  Trajectory trajectory_;
  long long queries_at_start_;
  Stopwatch clock_;
  std::string problem_;
};

SkillResult pick(const world::Scene& scene, std::string_view body, SkillContext& context);
// Puts the grasped body upright on the table with its centre at (x, y) and the given yaw.
SkillResult place_on_table(const world::Scene& scene, double x, double y, double yaw,
                           SkillContext& context);
// Puts the grasped body on top of another body, centred.
SkillResult place_on(const world::Scene& scene, std::string_view support, SkillContext& context);
// Where in a fixture a body may come to rest so that the open fingers can take it out again: its
// centre within ±room of the fixture's centre (fixture frame), on the floor `floor` above the
// fixture's pose, released `drop` above it (over a container's walls; 0 on a flat fixture).
// nullopt when the body does not fit.
struct ContainerRoom {
  Eigen::Vector2d room = Eigen::Vector2d::Zero();
  double floor = 0.0;
  double drop = 0.0;
};
std::optional<ContainerRoom> container_room(const SkillContext& context,
                                            const world::Fixture& fixture, const world::Body& body);
// Puts the grasped body inside a fixture's placement region (sink, bin, tray, zone, stove, ...).
SkillResult place_in(const world::Scene& scene, std::string_view fixture, SkillContext& context);
// Moves the gripper straight up by the approach height.
SkillResult retreat(const world::Scene& scene, SkillContext& context);
// Plans back to the robot's home configuration (carrying a grasped body along).
SkillResult go_home(const world::Scene& scene, SkillContext& context);

// Skills by name with string arguments, for the task layers.
using SkillFunction =
    std::function<SkillResult(const world::Scene&, std::span<const std::string>, SkillContext&)>;

class SkillLibrary {
 public:
  // pick BODY; place_on_table X Y YAW; place_on BODY; place_in FIXTURE; retreat; home.
  static SkillLibrary standard();

  void add(const std::string& name, SkillFunction function);
  bool contains(std::string_view name) const;
  std::vector<std::string> names() const;
  // Unknown names fail with Failure::BadRequest.
  SkillResult run(std::string_view name, const world::Scene& scene,
                  std::span<const std::string> args, SkillContext& context) const;

 private:
  std::map<std::string, SkillFunction, std::less<>> skills_;
};

// Scenes along a trajectory (the start, then one per `every`-th dense state) for pictures.
std::vector<world::Scene> trajectory_frames(const world::Scene& start, const Trajectory& trajectory,
                                            const world::Robot& robot, int max_frames);

}  // namespace di::motion

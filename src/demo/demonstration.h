// Demonstrations (demonstration@1): the objects of a scene (name, vocabulary type, shape and size),
// the fixed setting (table, fixtures, robot base), frames (time, every movable object's pose and
// properties, robot joints and gripper width) and action segments (name, args, first and last
// frame). A simulated recording and a real pose track with action labels look the same: the
// logical state of a frame is computed from the frame alone (the scene is rebuilt from poses,
// properties and the gripper; what the hand holds is decided from the gripper width and the
// objects' poses relative to the tool centre point).
//
// Segments: frame `first` is the scene when the action is triggered (its pre-image, paper
// Definition IV.1), frame `last` the scene when it has completed (its post-image, Definition IV.2);
// consecutive segments may share a boundary frame but not overlap.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "demo/logical.h"
#include "tamp/problem.h"
#include "world/robot.h"
#include "world/scene.h"

namespace di::tamp {
struct SolveResult;  // tamp/solver.h, kept out of this header: the loader needs none of it
}  // namespace di::tamp

namespace di::demo {

struct DemoObject {
  std::string name;
  std::string type;  // a type of the vocabulary's hierarchy
  bool fixture = false;
  std::string shape;  // box, cylinder, disc; for fixtures their kind (sink, stove, ...)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full extents (cylinders: 2r, 2r, h)
};

struct Frame {
  double time = 0.0;
  std::vector<world::Pose> poses;  // one per movable object, in the order of Demonstration::objects
  std::vector<world::Properties> properties;
  world::JointVector joints = world::JointVector::Zero();
  double gripper = 0.08;
};

struct ActionSegment {
  std::string action;
  std::vector<std::string> args;
  int first = 0;
  int last = 0;
  bool operator==(const ActionSegment&) const = default;
};

struct Demonstration {
  std::string task;                 // may be empty (a real recording)
  std::vector<DemoObject> objects;  // movable objects first, then fixtures
  world::Scene setting;             // table, fixtures, robot base; no bodies
  std::vector<Frame> frames;
  std::vector<ActionSegment> actions;

  std::vector<ObjectDecl> declarations() const;
  int movable_count() const;
};

// From a solve run with keep_trajectory; `frames_per_action` bounds the frames sampled per step.
Demonstration record_demonstration(const tamp::TampProblem& problem,
                                   const tamp::SolveResult& solved, const world::Robot& robot,
                                   int frames_per_action = 8);

Json demonstration_to_json(const Demonstration& d);
// Checks every field (format, objects and their types, frames, actions against the vocabulary's
// signature, segments as frame indices) through the checked readers; throws InputError naming
// `source` and the offending field. Neither the task's name nor the robot configurations are
// checked here (no task list, no robot below this layer's loaders): load_demonstration checks the
// configurations; the CLI checks the name with tasks::find_task.
Demonstration demonstration_from_json(const JsonField& json);
Demonstration demonstration_from_json(const Json& json, const std::string& source);
// The file, with every robot configuration (the setting's and each frame's) checked against the
// robot's joint and gripper limits (default: the shipped Panda).
Demonstration load_demonstration(const std::string& path, const world::Robot& robot);
Demonstration load_demonstration(const std::string& path);
void save_demonstration(const Demonstration& d, const std::string& path);  // atomic

// The scene of a frame, rebuilt from the frame alone.
world::Scene scene_at(const Demonstration& d, int frame, const world::Robot& robot);

// Pre- and post-image of every action (over all of P, or over the predicates named in `only`).
LogicalTrajectory logical_trajectory(const Demonstration& d, const world::Robot& robot,
                                     std::span<const std::string> only = {});
LogicalTrajectory logical_trajectory(const Demonstration& d);

}  // namespace di::demo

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
//
// Demonstrations imported from pose tracks (track_import.h) say what the hand holds in every
// frame (decided from the gripper log over time, with hysteresis) instead of leaving it to the
// tool centre point, and carry the hysteresis margins of their classifiers: their logical states
// are filtered over all frames (logical_states) rather than read off one frame each.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/json.h"
#include "demo/logical.h"
#include "tamp/problem.h"
#include "tamp/slack.h"
#include "world/robot.h"
#include "world/scene.h"

namespace di::tamp {
struct SolveResult;  // tamp/solver.h, kept out of this header: the loader needs none of it
class Vocabulary;    // tamp/vocabulary.h, likewise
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
  // What the hand holds, when the frame says so: -1 nothing, else an index into the movable
  // objects. Unset: decided from the gripper width and the tool centre point (recordings).
  std::optional<int> held;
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
  // Set for tracked demonstrations: the classifiers' hysteresis margins (see logical_states).
  std::optional<tamp::Slack> hysteresis;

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
// The check load_demonstration makes: every configuration within `robot`'s limits; throws
// InputError "<source>: frames[3].robot: joint 1 (panda_joint1) is 100 rad, outside ...".
void check_robot_configurations(const Demonstration& d, const world::Robot& robot,
                                const std::string& source);
// An action segment's fields ({"name", "args", "first", "last"}), read without the checks below
// (frame numbers only from 0 to max_frame); throws InputError naming the field.
ActionSegment action_segment_from_json(const JsonField& j,
                                       std::int64_t max_frame = std::numeric_limits<int>::max());
// The checks of one action segment (name and arity in the vocabulary, declared arguments of the
// parameters' types, within `frames`, not before `previous_last`); throws InputError naming
// `where` ("demo.json: actions[2]").
void check_action(const ActionSegment& a, std::span<const DemoObject> objects, int frames,
                  int previous_last, const std::string& where);
void save_demonstration(const Demonstration& d, const std::string& path);  // atomic

// Whether a gripper opened `width` wide is closed on a body of these extents: about as wide as
// the body across (between its smaller horizontal extent less 1 cm and its larger plus 3 mm).
// `margin` widens the band on both sides (the hysteresis of tracked grasps).
bool gripper_closed_on(double width, const Eigen::Vector3d& extents, double margin = 0.0);

// The scene of a frame, rebuilt from the frame alone.
world::Scene scene_at(const Demonstration& d, int frame, const world::Robot& robot);

// The logical states of a demonstration's frames, as bits over its ground atoms.
class StateSequence {
 public:
  StateSequence() = default;
  StateSequence(std::vector<NamedAtom> atoms, int frames);

  int frames() const { return frames_; }
  const std::vector<NamedAtom>& atoms() const { return atoms_; }
  bool holds(int frame, std::size_t atom) const { return bits_[index(frame, atom)] != 0; }
  void set(int frame, std::size_t atom, bool value) { bits_[index(frame, atom)] = value ? 1 : 0; }
  LogicalState at(int frame) const;

 private:
  std::size_t index(int frame, std::size_t atom) const {
    return static_cast<std::size_t>(frame) * atoms_.size() + atom;
  }
  std::vector<NamedAtom> atoms_;
  int frames_ = 0;
  std::vector<char> bits_;
};

// The logical state of every frame (over all of P, or the predicates named in `only`). Without
// d.hysteresis each frame is abstracted alone. With margins m, frame 0 is abstracted as it is
// and every later frame t keeps an atom of frame t-1 while it holds under the lenient
// classifiers (slack +m) and gains one only when it holds under the strict ones (slack -m), so a
// pose jittering around a threshold does not make atoms flicker.
StateSequence logical_states(const tamp::Vocabulary& vocabulary, const Demonstration& d,
                             const world::Robot& robot, std::span<const std::string> only = {});

// One step of that filter on named states: the state after `previous` given a frame's strict and
// lenient states.
LogicalState hysteresis_step(const LogicalState& previous, const LogicalState& strict,
                             const LogicalState& lenient);

// Pre- and post-image of every action (over all of P, or over the predicates named in `only`),
// read from logical_states; without a robot, with the shipped Panda.
LogicalTrajectory logical_trajectory(const tamp::Vocabulary& vocabulary, const Demonstration& d,
                                     const world::Robot& robot,
                                     std::span<const std::string> only = {});
LogicalTrajectory logical_trajectory(const tamp::Vocabulary& vocabulary, const Demonstration& d);

}  // namespace di::demo

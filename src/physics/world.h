// The physical world: a MuJoCo simulation of a scene (physics/mjcf.h) in which the motion layer's
// trajectories are executed by a position-controlled arm and a gripper that holds bodies by
// friction alone, and bodies fall, slide, topple and settle. MuJoCo stays behind the pimpl: no
// header of this layer includes it.
//
// Not thread-safe: give each thread its own world.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "motion/skills.h"
#include "physics/options.h"
#include "world/robot.h"
#include "world/scene.h"

namespace di::physics {

// What a trajectory's execution saw besides where things ended.
struct ExecutionReport {
  double seconds = 0.0;  // simulated
  // The body the fingers closed on at the trajectory's grasp (-1: none, or no grasp), and whether
  // they held it: in contact with both fingers when they stopped.
  int grasped = -1;
  bool grasp_held = false;
  // The largest displacement (metres) of a grasped body relative to the fingers while they held
  // it, from where it was when they closed; and the body that was lost from the fingers before
  // its release, -1 when none was.
  double slip = 0.0;
  int lost = -1;
  // The largest distance (metres) between where the tool centre point was and where the reference
  // put it, over the moves.
  double tracking_error = 0.0;
  // Simulated seconds of moves slept through (PhysicsOptions::sleep_clearance), part of `seconds`.
  double slept_s = 0.0;
};

struct SettleReport {
  bool settled = false;  // at rest before the cap
  double seconds = 0.0;  // simulated
};

// What a geom of the model belongs to.
struct GeomOwner {
  enum class Kind { Table, Floor, Fixture, Body, Robot };
  Kind kind = Kind::Table;
  int index = 0;  // the fixture, body or robot link
  int shape = 0;  // the shape's position in its owner's geometry (a body's pads: 1, 2)
  bool operator==(const GeomOwner&) const = default;
};

// A geom of the compiled model where MuJoCo has it, in the world's shape vocabulary, for checks
// against the collision checker's geometry. The table and the floor are planes: a box of their
// (drawn) extents and no height, posed at their surface.
struct CompiledGeom {
  GeomOwner owner;
  world::Shape shape;
  world::Pose pose = world::Pose::Identity();  // world frame
};

// A contact between a robot link and something else, with how deep they overlap (m, >= 0).
struct RobotContact {
  int link = 0;
  GeomOwner other;
  double depth = 0.0;
};

class PhysicsWorld {
 public:
  // Builds and compiles the model of `scene` with the robot at its joints and gripper opening (a
  // grasped body is held closed on). Throws std::runtime_error when MuJoCo refuses the model
  // (a bug: scenes that load are valid models).
  PhysicsWorld(const world::Robot& robot, const world::Scene& scene, PhysicsOptions options = {});
  ~PhysicsWorld();
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Runs a skill's trajectory: each move time-parameterised within the joints' limits and tracked
  // by the arm; a grasp closes the fingers with the grip force until they stop; a release opens
  // them to the segment's width; effects set the body's property. With `frames`, a scene every
  // `frame_period` simulated seconds and at the end is appended to it.
  ExecutionReport execute(const motion::Trajectory& trajectory,
                          std::vector<world::Scene>* frames = nullptr, double frame_period = 0.2);
  // Lets everything come to rest, the arm holding its last reference: until every free body moves
  // slower than the options' thresholds (with `frames`, as in execute).
  SettleReport settle(std::vector<world::Scene>* frames = nullptr, double frame_period = 0.2);
  // Simulates `seconds` more with the arm holding still.
  void hold(double seconds);
  // Puts the arm at `q` and the fingers at `gripper` (their opening) at rest, without simulating,
  // and finds the contacts there (for a start configuration, and for checks of the geometry).
  void place_robot(const world::JointVector& q, double gripper);
  // The robot's contacts with the table, fixtures and bodies as they are now.
  std::vector<RobotContact> robot_contacts() const;

  // The scene as it is now: bodies where they are, the arm's joints and the fingers' opening, the
  // body held between both closed fingers as the grasped one, properties as the effects set them.
  world::Scene scene() const;
  // The scene's body between both closed fingers, -1 when none.
  int held_body() const;

  // Simulated seconds so far; of them, those of moves slept through (not stepped).
  double simulated_seconds() const;
  double slept_seconds() const;
  // Wall-clock and processor seconds spent inside MuJoCo's steps, and their number.
  double stepping_seconds() const;
  double stepping_cpu_seconds() const;
  long long steps() const;
  // The most contacts, and constraint rows, of any step so far.
  std::pair<int, int> peak_contacts() const;
  const std::string& mjcf() const;
  std::vector<CompiledGeom> compiled_geometry() const;
  const PhysicsOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace di::physics

// The robot arm: a URDF read with urdfdom into a KDL chain (base link to tool centre point),
// forward kinematics of every link, and inverse kinematics of the gripper pose with joint limits.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "world/geometry.h"

namespace di::world {

// The joint that moves a link relative to its parent link, as the URDF gives it: for engines that
// rebuild the robot's kinematic tree (the physics layer's MuJoCo model).
struct RobotJoint {
  enum class Kind { Fixed, Revolute, Prismatic };
  std::string name;  // empty for the base link
  Kind kind = Kind::Fixed;
  // The joint frame in the parent link's frame at zero joint value (the child link's frame then).
  Pose origin = Pose::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  double lower = 0.0, upper = 0.0;                  // radians or metres
  double velocity = 0.0;                            // the URDF's limit, rad/s or m/s; 0 if none
  double effort = 0.0;                              // N m or N; 0 if none
  // The joint this one mimics, if any: its value times the multiplier plus the offset.
  std::string mimic;
  double mimic_multiplier = 1.0, mimic_offset = 0.0;
};

// One rigid body of the robot with its collision geometry (in the link frame).
struct RobotLink {
  std::string name;
  // Index of the link's frame in the vector Robot::link_frames fills.
  int frame = 0;
  // Index of the parent link in Robot::links(), -1 for the base.
  int parent = -1;
  // Fingers move with the gripper width instead of the arm joints.
  bool finger = false;
  std::vector<PlacedShape> geometry;
  RobotJoint joint;  // from the parent link; Fixed with an identity origin for the base
};

struct IkOptions {
  // Random restarts after the attempt from the seed configuration.
  int restarts = 30;
  double position_tolerance = 1e-4;     // metres
  double orientation_tolerance = 1e-3;  // radians
};

class Robot {
 public:
  // Reads a URDF file; throws InputError naming the file when it is missing or not a serial arm
  // with seven revolute joints from `base_link` to `tcp_link`.
  static Robot load(const std::string& urdf_path, const std::string& base_link = "panda_link0",
                    const std::string& tcp_link = "panda_hand_tcp");
  // The shipped Panda (robots/panda.urdf of the data directory, core/data_dir.h), loaded once.
  static Robot panda();
  static std::string default_urdf_path();

  const std::string& name() const;
  const JointVector& lower() const;
  const JointVector& upper() const;
  // A comfortable configuration above the table, gripper pointing down.
  const JointVector& home() const;
  double max_gripper_width() const;
  // Within the joint limits, up to kLimitTolerance.
  bool within_limits(const JointVector& q) const;
  static constexpr double kLimitTolerance = 1e-9;
  // The revolute joints' names, base first (the order of JointVector).
  const std::vector<std::string>& joint_names() const;
  // The URDF's velocity and effort limits of the revolute joints (0 where it gives none).
  const JointVector& velocity_limits() const;
  const JointVector& effort_limits() const;
  // Throws InputError "<where>: joint 4 (panda_joint4) is 0.5 rad, outside the limits of panda
  // [-3.0718, -0.0698]" unless q is within the joint limits and the gripper opening within
  // [0, max_gripper_width()]. For loaders of configurations (a scene's start, a demonstration's
  // frames), so that bad input is refused at load with the joint and its limits.
  void check_configuration(const JointVector& q, double gripper, const std::string& where) const;

  const std::vector<RobotLink>& links() const;
  // Index into links(), -1 when absent.
  int find_link(const std::string& name) const;
  int hand_link() const;
  // Links joined by a joint (geometry-less links in between are looked through) never count as
  // colliding: their shapes overlap at the joint by design.
  bool adjacent(int link_a, int link_b) const;

  // Frames of all links in the robot base frame, indexed by RobotLink::frame; the last one is the
  // tool centre point. `frames` is resized as needed (reuse it to avoid allocation).
  void link_frames(const JointVector& q, double gripper_width, std::vector<Pose>& frames) const;
  int tcp_frame() const;
  // Tool centre point in the robot base frame.
  Pose tcp_pose(const JointVector& q) const;

  // A configuration within the joint limits whose tool centre point is `target` (base frame): first
  // from `seed`, then from random restarts drawn from `rng` (deterministic for the rng's state).
  std::optional<JointVector> ik(const Pose& target, const JointVector& seed, Rng& rng,
                                const IkOptions& options = {}) const;
  // As ik, but a solution must also pass `accept` (e.g. be collision-free) to end the restarts.
  std::optional<JointVector> ik_filtered(const Pose& target, const JointVector& seed, Rng& rng,
                                         const std::function<bool(const JointVector&)>& accept,
                                         const IkOptions& options = {}) const;

  // Upper bound, per joint, on how far (metres) any point of the arm, gripper or a grasped body of
  // at most `payload_radius` moves per radian of that joint: used to bound the motion between
  // collision-checked states.
  JointVector sweep_radii(double payload_radius) const;

  JointVector random_configuration(Rng& rng) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace di::world

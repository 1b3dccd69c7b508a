// Collision checking of robot configurations against themselves and a scene (FCL). The robot's link
// shapes and a grasped body are inflated by a safety margin; fixtures, the table and free bodies
// are not, so a configuration is valid when every robot part keeps `margin` from the scene (and 2
// margin from the robot's own non-adjacent links).
//
// Not thread-safe: a checker keeps scratch state; give each thread its own.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "world/robot.h"
#include "world/scene.h"

namespace di::world {

struct CollisionOptions {
  double margin = 0.005;  // metres
};

class CollisionChecker {
 public:
  CollisionChecker(const Robot& robot, const Scene& scene, CollisionOptions options = {});
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // Takes the table, fixtures, bodies, robot base, gripper opening and grasped body from `scene`.
  void set_scene(const Scene& scene);
  // An ignored body is treated as absent: the one the fingers are closing around, or the one just
  // released. Indices into Scene::bodies.
  void set_ignored(int body, bool ignored);
  void clear_ignored();
  void set_gripper(double width);

  // Within joint limits and free of collision.
  bool valid(const JointVector& q) const;
  // The first colliding pair found (names of links, bodies or fixtures), nullopt if `q` is valid.
  // "joint limits" names a configuration outside the limits.
  std::optional<std::pair<std::string, std::string>> first_contact(const JointVector& q) const;

  // What the hand and the fingers alone (opened `gripper_width` wide), with their tool centre point
  // at `tcp` (world frame), would touch: the name of a fixture, a body (not ignored) or "table";
  // nullopt when they are free. The arm behind the hand is not placed, so this answers where
  // the hand can be without a configuration (whether a body can be reached between its
  // neighbours), cheaply and without inverse kinematics.
  std::optional<std::string> hand_contact(const Pose& tcp, double gripper_width) const;

  // Number of valid() / first_contact() calls so far.
  long long checks() const;
  const Robot& robot() const;
  const CollisionOptions& options() const;
  // Radius of the grasped body's bounding sphere, 0 when the gripper is empty.
  double payload_radius() const;
  // Pairs of robot shapes checked for self-collision (adjacent links and pairs touching at the home
  // configuration are excluded).
  int self_pairs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace di::world

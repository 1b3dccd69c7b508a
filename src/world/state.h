// Scene updates that need the robot's kinematics: where the gripper is, grasping and releasing.
#pragma once

#include "world/robot.h"
#include "world/scene.h"

namespace di::world {

// Tool centre point in the world frame for the scene's robot at `q`.
inline Pose tcp_world(const Scene& s, const Robot& r, const JointVector& q) {
  return s.robot.base * r.tcp_pose(q);
}

// Moves the grasped body (if any) to where the gripper holds it at the scene's joints.
inline void sync_attached(Scene& s, const Robot& r) {
  if (s.robot.attached) {
    s.bodies.at(static_cast<std::size_t>(s.robot.attached->body)).pose =
        tcp_world(s, r, s.robot.joints) * s.robot.attached->tcp_to_body;
  }
}

// Sets the joints and carries the grasped body along.
inline void set_joints(Scene& s, const Robot& r, const JointVector& q) {
  s.robot.joints = q;
  sync_attached(s, r);
}

// The body becomes rigidly attached to the gripper where it is now.
inline void attach(Scene& s, const Robot& r, int body) {
  Attachment a;
  a.body = body;
  a.tcp_to_body =
      tcp_world(s, r, s.robot.joints).inverse() * s.bodies.at(static_cast<std::size_t>(body)).pose;
  s.robot.attached = a;
}

inline void detach(Scene& s) {
  s.robot.attached.reset();
}

}  // namespace di::world

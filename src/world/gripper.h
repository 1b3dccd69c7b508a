// The gripper's fingers as the robot model gives them (their collision boxes in the URDF), so that
// skills that reason about the fingers (how low a grasp may go, how much room the open fingers
// need beside a body) read them from the robot instead of repeating numbers that drift.
#pragma once

#include "world/robot.h"

namespace di::world {

struct FingerGeometry {
  // Of one finger, along the direction the fingers close (the tool's y axis): metres.
  double thickness = 0.0;
  // How far the finger tips reach beyond the tool centre point along the tool axis: metres.
  double reach = 0.0;
};

// Measured on the finger links' collision geometry with the gripper closed, in the tool centre
// point's frame (bounding boxes of cylinders and spheres); zero for a robot without fingers.
FingerGeometry finger_geometry(const Robot& robot);

}  // namespace di::world

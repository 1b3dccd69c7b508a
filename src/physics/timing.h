// Time-parameterisation of the motion layer's joint paths for a position-controlled arm: each
// straight joint-space segment of a path is run with a trapezoidal velocity profile along it,
// starting and ending at rest, as fast as the joints' velocity and acceleration limits allow. The
// arm therefore follows exactly the segments the motion planner checked for collisions (no
// blending that would cut corners).
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "motion/planner.h"
#include "world/robot.h"

namespace di::physics {

using world::JointVector;

struct JointLimits {
  JointVector velocity = JointVector::Zero();      // rad/s
  JointVector acceleration = JointVector::Zero();  // rad/s^2
};

// Franka Emika's published joint acceleration limits of the Panda (rad/s^2, joints 1-7); the URDF
// carries only velocity limits.
JointVector panda_acceleration_limits();

// The robot's URDF velocity limits and the Panda's acceleration limits, each scaled (0, 1].
JointLimits scaled_limits(const world::Robot& robot, double velocity_scale,
                          double acceleration_scale);

// Where the arm should be at a time: joint positions, velocities and accelerations.
struct JointReference {
  JointVector q = JointVector::Zero();
  JointVector qd = JointVector::Zero();
  JointVector qdd = JointVector::Zero();
};

class TimedPath {
 public:
  // Throws std::invalid_argument for an empty path or limits that are not all > 0. With `turns`
  // (one per segment: how far the tool turns along it, radians), no segment turns the tool faster
  // than max_turn_rate (rad/s) on average.
  TimedPath(const motion::Path& path, const JointLimits& limits, std::span<const double> turns = {},
            double max_turn_rate = std::numeric_limits<double>::infinity());
  double duration() const { return end_times_.empty() ? 0.0 : end_times_.back(); }
  // The reference at time t (clamped to [0, duration()]: at rest at either end).
  JointReference at(double t) const;

 private:
  struct Piece {
    JointVector from, delta;
    double accel = 0.0;   // of the path parameter s in [0, 1], 1/s^2
    double cruise = 0.0;  // peak ds/dt, 1/s
    double ramp = 0.0;    // seconds of acceleration (and of deceleration)
    double total = 0.0;   // seconds
  };
  std::vector<Piece> pieces_;
  std::vector<double> end_times_;
  JointVector last_ = JointVector::Zero();
};

}  // namespace di::physics

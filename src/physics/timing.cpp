#include "physics/timing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace di::physics {

JointVector panda_acceleration_limits() {
  JointVector a;
  a << 15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0;
  return a;
}

JointLimits scaled_limits(const world::Robot& robot, double velocity_scale,
                          double acceleration_scale) {
  JointLimits out;
  out.velocity = robot.velocity_limits() * velocity_scale;
  out.acceleration = panda_acceleration_limits() * acceleration_scale;
  return out;
}

TimedPath::TimedPath(const motion::Path& path, const JointLimits& limits,
                     std::span<const double> turns, double max_turn_rate) {
  if (path.empty())
    throw std::invalid_argument("TimedPath: empty path");
  if (!turns.empty() && turns.size() + 1 != path.size())
    throw std::invalid_argument("TimedPath: not one turn per segment");
  if (!((limits.velocity.array() > 0).all() && (limits.acceleration.array() > 0).all()))
    throw std::invalid_argument("TimedPath: every velocity and acceleration limit must be > 0");
  last_ = path.back();
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    Piece p;
    p.from = path[i];
    p.delta = path[i + 1] - path[i];
    // The path parameter's limits: every joint within its own.
    double v = std::numeric_limits<double>::infinity();
    double a = std::numeric_limits<double>::infinity();
    for (int j = 0; j < world::kArmDof; ++j) {
      const double d = std::abs(p.delta[j]);
      if (d > 1e-12) {
        v = std::min(v, limits.velocity[j] / d);
        a = std::min(a, limits.acceleration[j] / d);
      }
    }
    if (!std::isfinite(v))
      continue;  // a segment of zero length
    if (!turns.empty() && turns[i] > 1e-12)
      v = std::min(v, max_turn_rate / turns[i]);
    p.accel = a;
    if (v * v / a >= 1.0) {
      // Triangular: accelerate over half the segment, decelerate over the other half.
      p.ramp = std::sqrt(1.0 / a);
      p.cruise = a * p.ramp;
      p.total = 2 * p.ramp;
    } else {
      p.ramp = v / a;
      p.cruise = v;
      p.total = 2 * p.ramp + (1.0 - v * v / a) / v;
    }
    t += p.total;
    pieces_.push_back(p);
    end_times_.push_back(t);
  }
}

JointReference TimedPath::at(double t) const {
  JointReference r;
  r.q = last_;
  if (pieces_.empty() || t >= duration())
    return r;
  t = std::max(t, 0.0);
  const auto k = static_cast<std::size_t>(
      std::upper_bound(end_times_.begin(), end_times_.end(), t) - end_times_.begin());
  const Piece& p = pieces_[std::min(k, pieces_.size() - 1)];
  const double local = t - (k == 0 ? 0.0 : end_times_[k - 1]);
  double s, sd, sdd;
  if (local < p.ramp) {
    s = 0.5 * p.accel * local * local;
    sd = p.accel * local;
    sdd = p.accel;
  } else if (local < p.total - p.ramp) {
    s = 0.5 * p.accel * p.ramp * p.ramp + p.cruise * (local - p.ramp);
    sd = p.cruise;
    sdd = 0.0;
  } else {
    const double left = p.total - local;
    s = 1.0 - 0.5 * p.accel * left * left;
    sd = p.accel * left;
    sdd = -p.accel;
  }
  r.q = p.from + s * p.delta;
  r.qd = sd * p.delta;
  r.qdd = sdd * p.delta;
  return r;
}

}  // namespace di::physics

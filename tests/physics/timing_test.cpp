#include "physics/timing.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace di::physics {
namespace {

JointLimits unit_limits() {
  return {JointVector::Constant(1.0), JointVector::Constant(2.0)};
}

TEST(TimedPath, FollowsEverySegmentWithinTheLimitsFromRestToRest) {
  const world::Robot robot = world::Robot::panda();
  const JointLimits limits = scaled_limits(robot, 0.5, 0.4);
  JointVector a = robot.home(), b = a, c = a;
  b[0] += 0.8;
  b[3] -= 0.3;
  c[5] -= 0.05;  // a short segment: triangular profile
  const TimedPath t({a, b, c}, limits);
  ASSERT_GT(t.duration(), 0.0);
  EXPECT_TRUE(t.at(0.0).q.isApprox(a));
  EXPECT_TRUE(t.at(t.duration()).q.isApprox(c));
  EXPECT_NEAR(t.at(0.0).qd.norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.at(t.duration()).qd.norm(), 0.0, 1e-12);
  double previous_s = -1.0;
  bool passed_b = false;
  const double dt = t.duration() / 4000;
  JointReference last = t.at(0.0);
  for (int k = 0; k <= 4000; ++k) {
    const JointReference r = t.at(k * dt);
    EXPECT_TRUE((r.qd.cwiseAbs().array() <= limits.velocity.array() + 1e-9).all()) << k;
    EXPECT_TRUE((r.qdd.cwiseAbs().array() <= limits.acceleration.array() + 1e-9).all()) << k;
    // On the straight segments: before b the reference lies on a-b, after it on b-c.
    if (!passed_b) {
      const double s = (r.q[0] - a[0]) / (b[0] - a[0]);
      EXPECT_TRUE(r.q.isApprox(a + s * (b - a), 1e-9)) << k;
      EXPECT_GE(s, previous_s - 1e-12);
      previous_s = s;
      passed_b = s >= 1.0 - 1e-12;
    } else {
      const double s = (r.q[5] - b[5]) / (c[5] - b[5]);
      EXPECT_TRUE(r.q.isApprox(b + s * (c - b), 1e-9)) << k;
    }
    // Positions follow the velocities (no jumps).
    EXPECT_LE((r.q - last.q).cwiseAbs().maxCoeff(), limits.velocity.maxCoeff() * dt + 1e-9);
    last = r;
  }
  EXPECT_TRUE(passed_b);
}

TEST(TimedPath, TakesTheTimeOfTheSlowestJoint) {
  // One joint, 1 rad at 1 rad/s and 2 rad/s^2: 0.5 s up to speed, 0.5 s cruising, 0.5 s down.
  JointVector a = JointVector::Zero(), b = a;
  b[2] = 1.0;
  EXPECT_NEAR(TimedPath({a, b}, unit_limits()).duration(), 1.5, 1e-12);
  // 0.25 rad never reaches 1 rad/s: 2 sqrt(0.25 / 2) s.
  b[2] = 0.25;
  EXPECT_NEAR(TimedPath({a, b}, unit_limits()).duration(), 2 * std::sqrt(0.125), 1e-12);
  // A point, and repeated waypoints, take no time.
  EXPECT_EQ(TimedPath({a}, unit_limits()).duration(), 0.0);
  EXPECT_NEAR(TimedPath({a, a, b, b}, unit_limits()).duration(), 2 * std::sqrt(0.125), 1e-12);
}

// A segment that turns the tool by 2 rad takes at least 2 s at 1 rad/s; one that turns it by
// nothing keeps the joints' own pace.
TEST(TimedPath, KeepsTheToolsTurnWithinItsRate) {
  const JointVector a = JointVector::Zero(), b = JointVector::Constant(0.5), c = b * 2;
  const TimedPath free({a, b, c}, unit_limits());
  const double turns[] = {2.0, 0.0};
  const TimedPath slow({a, b, c}, unit_limits(), turns, 1.0);
  EXPECT_LT(free.duration(), 3.0);
  EXPECT_NEAR(slow.duration() - free.duration(), 2.0 - free.duration() / 2, 0.3);
  EXPECT_GE(slow.duration(), 2.0 + free.duration() / 2 - 1e-9);
  // At its cruise, the first segment's parameter moves at 1/2 per second: the tool at 1 rad/s.
  EXPECT_NEAR(slow.at(1.2).qd.norm() / (b - a).norm(), 0.5, 1e-9);
  const double one[] = {1.0};
  EXPECT_THROW(TimedPath({a, b, c}, unit_limits(), one, 1.0), std::invalid_argument);
}

TEST(TimedPath, RefusesAnEmptyPathAndLimitsThatAreNotPositive) {
  EXPECT_THROW(TimedPath({}, unit_limits()), std::invalid_argument);
  JointLimits zero = unit_limits();
  zero.acceleration[4] = 0.0;
  EXPECT_THROW(TimedPath({JointVector::Zero()}, zero), std::invalid_argument);
}

TEST(TimedPath, ScalesThePandasLimits) {
  const world::Robot robot = world::Robot::panda();
  const JointLimits l = scaled_limits(robot, 0.5, 0.25);
  EXPECT_NEAR(l.velocity[0], 0.5 * 2.175, 1e-12);  // the URDF's
  EXPECT_NEAR(l.velocity[6], 0.5 * 2.61, 1e-12);
  EXPECT_NEAR(l.acceleration[1], 0.25 * 7.5, 1e-12);  // Franka's published
  EXPECT_NEAR(l.acceleration[6], 0.25 * 20.0, 1e-12);
}

}  // namespace
}  // namespace di::physics

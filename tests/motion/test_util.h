// Shared by the motion tests: re-validating a skill's trajectory by replaying it.
#pragma once

#include <gtest/gtest.h>

#include "motion/planner.h"
#include "motion/skills.h"
#include "world/state.h"

namespace di::motion::testing {

// Largest tool centre point travel between consecutive states of the densified path.
inline double max_tcp_step(const world::CollisionChecker& checker, const Path& path, double step) {
  const Path dense = densify(checker, path, step);
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < dense.size(); ++i) {
    worst = std::max(worst, (checker.robot().tcp_pose(dense[i]).translation() -
                             checker.robot().tcp_pose(dense[i + 1]).translation())
                                .norm());
  }
  return worst;
}

// Replays the trajectory from `start`, re-checking every move densely against the scene of its
// time; returns the scene at the end.
inline world::Scene revalidate(const world::Scene& start, const Trajectory& t,
                               const world::Robot& robot, double step = 0.01) {
  world::Scene s = start;
  for (const TrajectorySegment& seg : t.segments) {
    switch (seg.kind) {
      case TrajectorySegment::Kind::Move: {
        EXPECT_TRUE(seg.path.front().isApprox(s.robot.joints, 1e-12)) << seg.label;
        world::CollisionChecker checker(robot, s);
        for (int i : seg.ignored) {
          checker.set_ignored(i, true);
        }
        EXPECT_EQ(check_path(checker, seg.path, step), -1) << "segment " << seg.label;
        EXPECT_LE(max_tcp_step(checker, seg.path, step), step + 1e-9) << seg.label;
        world::set_joints(s, robot, seg.path.back());
        break;
      }
      case TrajectorySegment::Kind::Grasp:
        s.robot.gripper = seg.gripper;
        s.bodies[static_cast<std::size_t>(seg.body)].pose = seg.body_pose;
        world::attach(s, robot, seg.body);
        break;
      case TrajectorySegment::Kind::Release:
        if (seg.body >= 0) {
          world::detach(s);
          s.bodies[static_cast<std::size_t>(seg.body)].pose = seg.body_pose;
        }
        s.robot.gripper = seg.gripper;
        break;
      case TrajectorySegment::Kind::Effect:
        s.bodies[static_cast<std::size_t>(seg.body)].properties[seg.property] = seg.value;
        break;
    }
  }
  return s;
}

}  // namespace di::motion::testing

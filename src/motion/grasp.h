// Grasp geometry, in one place for every skill (motion's pick and place, the vocabulary's task
// actions): the yaw the arm reaches most comfortably, the order in which other tool yaws are
// tried, how far the fingers open around a body, and IK for a tool centre point pose that accepts
// only collision-free configurations, and the tool pose of a top grasp. The fingers' size comes
// from the robot model (world/gripper.h).
#pragma once

#include <numbers>
#include <optional>
#include <vector>

#include "motion/skills.h"
#include "world/gripper.h"

namespace di::motion {

// The tool centre point pose of a top grasp: pointing straight down, its x axis at `yaw`, the
// fingers closing along its y axis.
world::Pose top_grasp_pose(const Eigen::Vector3d& position, double yaw);

// Yaw of the tool that the arm reaches most comfortably at `at` (world frame): the yaw of the tool
// at the robot's home configuration, turned about the base to face `at`.
double natural_yaw(const world::Robot& robot, const world::Scene& scene, const Eigen::Vector3d& at);

// `count` yaws alternating about `centre`: centre, centre - step, centre + step, centre - 2 step,
// centre + 2 step, ... (the nearest first, so that the comfortable ones are tried first).
std::vector<double> alternating_yaws(double centre, int count, double step = std::numbers::pi / 4);

// How far the fingers open to grasp (or release) a body `width` across: with the options' room to
// spare on each side, but no wider than the gripper opens, so that a body near a wall or a
// neighbour can be grasped.
double grasp_opening(const SkillContext& context, double width);

// IK for a world tool centre point pose from `seed` (then `restarts` random restarts), accepting
// only configurations the checker finds valid and, with `near`, within 1 rad of it in every joint,
// so that the straight joint motion between them stays short.
std::optional<JointVector> solve_ik(SkillContext& context, world::CollisionChecker& checker,
                                    const world::Scene& scene, const world::Pose& tcp,
                                    const JointVector& seed, const JointVector* near, int restarts);

}  // namespace di::motion

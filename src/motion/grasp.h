// Grasp geometry, in one place for every skill (motion's pick and place, the vocabulary's task
// actions): the yaw the arm reaches most comfortably, the order in which other tool yaws are
// tried, how far the fingers open around a body, and IK for a tool centre point pose that accepts
// only collision-free configurations, and the tool pose of a top grasp. The fingers' size comes
// from the robot model (world/gripper.h).
#pragma once

#include <numbers>
#include <optional>
#include <string>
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

// Straight moves in space (a pick's descent when the joint-space one sways into a neighbour) go
// in steps of this length, and grasp_blocker checks the hand's way down at the same steps.
inline constexpr double kCartesianStep = 0.01;

// A top grasp of a body: where the tool centre point goes (world frame) and how wide the body is
// across the fingers there.
struct Grasp {
  world::Pose tcp;
  double width = 0.0;
};

// The top grasps pick() tries on body `index`, in its order: the yaws nearest the natural one
// first (a box: its four sides; a round body: alternating yaws), at most the options'
// grasp_candidates, only those the gripper opens around.
std::vector<Grasp> top_grasps(const world::Scene& scene, int index, const SkillContext& context);

// Why the hand cannot come down on body `index` from above: the name of what the hand or its
// open fingers touch at every top grasp, at the grasp or on the straight way down from the
// pre-grasp pose above it; nullopt when one grasp is clear (or the body is covered, held, or too
// wide: pick refuses those for their own reasons). Only the hand is checked (the arm is left to
// inverse kinematics and the motion planner), so this is cheap and draws no random numbers.
// Points the context's shared checker at `scene`.
std::optional<std::string> grasp_blocker(SkillContext& context, const world::Scene& scene,
                                         int index);

// Whether putting body `placed` where it rests in `after` (released) keeps every body graspable
// from above that was so in `before` (the scene it was placed from): itself, and each clear
// neighbour near enough for the hand to meet it. The reason when it does not ("b3 could no longer
// be grasped: the hand would touch b7"). Points the context's shared checker at the scenes.
std::optional<std::string> placement_blocks_grasp(SkillContext& context, const world::Scene& before,
                                                  const world::Scene& after, int placed);

// IK for a world tool centre point pose from `seed` (then `restarts` random restarts), accepting
// only configurations the checker finds valid and, with `near`, within 1 rad of it in every joint,
// so that the straight joint motion between them stays short.
std::optional<JointVector> solve_ik(SkillContext& context, world::CollisionChecker& checker,
                                    const world::Scene& scene, const world::Pose& tcp,
                                    const JointVector& seed, const JointVector* near, int restarts);

}  // namespace di::motion

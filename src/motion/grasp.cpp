#include "motion/grasp.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "world/state.h"

namespace di::motion {

namespace {

double angle_diff(double a, double b) {
  return std::abs(std::remainder(a - b, 2 * std::numbers::pi));
}

// Horizontal distance between two bodies' centres beyond which the hand at one cannot touch the
// other: the hand's half length across the fingers is about 10 cm; with both bodies' radii and
// slack, 30 cm is far on the safe side.
constexpr double kNeighbourhood = 0.30;

}  // namespace

world::Pose top_grasp_pose(const Eigen::Vector3d& position, double yaw) {
  world::Pose p = world::Pose::Identity();
  const Eigen::Vector3d x(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  p.linear().col(0) = x;
  p.linear().col(1) = z.cross(x);
  p.linear().col(2) = z;
  p.translation() = position;
  return p;
}

double natural_yaw(const world::Robot& robot, const world::Scene& scene,
                   const Eigen::Vector3d& at) {
  const world::Pose home = world::tcp_world(scene, robot, robot.home());
  const Eigen::Vector3d rel = scene.robot.base.inverse() * at;
  return world::yaw_of(home) + std::atan2(rel.y(), rel.x());
}

std::vector<double> alternating_yaws(double centre, int count, double step) {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int k = 0; k < count; ++k) {
    const int n = (k + 1) / 2 * (k % 2 == 0 ? 1 : -1);  // 0, -1, 1, -2, 2 ...
    out.push_back(centre + n * step);
  }
  return out;
}

double grasp_opening(const SkillContext& context, double width) {
  return std::min(context.robot().max_gripper_width(),
                  width + 2 * context.options().grasp_opening_clearance);
}

std::vector<Grasp> top_grasps(const world::Scene& s, int index, const SkillContext& c) {
  const world::Body& b = s.bodies[static_cast<std::size_t>(index)];
  const double max_width = c.robot().max_gripper_width() - 2 * c.options().finger_clearance;
  const double natural = natural_yaw(c.robot(), s, b.pose.translation());
  const double body_yaw = world::yaw_of(b.pose);
  std::vector<std::pair<double, double>> options;  // (tool yaw, width across the fingers)
  if (b.kind == world::Body::Kind::Box) {
    for (int k = 0; k < 4; ++k) {
      // k even: fingers across the body's y extent; odd: across its x extent.
      const double width = k % 2 == 0 ? b.extents.y() : b.extents.x();
      options.emplace_back(body_yaw + k * std::numbers::pi / 2, width);
    }
  } else {
    for (double yaw : alternating_yaws(natural, std::max(1, c.options().grasp_candidates))) {
      options.emplace_back(yaw, b.extents.x());
    }
  }
  std::stable_sort(options.begin(), options.end(), [&](const auto& a, const auto& o) {
    return angle_diff(a.first, natural) < angle_diff(o.first, natural);
  });
  const double depth = std::min(b.height() / 2.0, 0.03);
  // The finger tips reach beyond the tcp and must keep the margin from the support.
  const double lowest = world::bottom_z(b) + world::finger_geometry(c.robot()).reach +
                        c.options().collision.margin + 0.003;
  Eigen::Vector3d at = b.pose.translation();
  at.z() = std::max(world::top_z(b) - depth, lowest);
  std::vector<Grasp> out;
  for (const auto& [yaw, width] : options) {
    if (width <= max_width && static_cast<int>(out.size()) < c.options().grasp_candidates) {
      out.push_back({top_grasp_pose(at, yaw), width});
    }
  }
  return out;
}

namespace {

// grasp_blocker with `checker` already pointed at `scene` and nothing ignored.
std::optional<std::string> blocker_in(const SkillContext& c, world::CollisionChecker& checker,
                                      const world::Scene& scene, int index) {
  if (scene.holding(index) || !world::bodies_on(scene, index).empty())
    return std::nullopt;
  const std::vector<Grasp> grasps = top_grasps(scene, index, c);
  checker.set_ignored(index, true);
  std::optional<std::string> blocker;
  for (const Grasp& g : grasps) {
    const double open = grasp_opening(c, g.width);
    std::optional<std::string> hit;
    for (double up = 0.0; !hit && up < c.options().approach_height + kCartesianStep;
         up += kCartesianStep) {
      world::Pose at = g.tcp;
      at.translation().z() += std::min(up, c.options().approach_height);
      hit = checker.hand_contact(at, open);
    }
    if (!hit) {
      blocker.reset();
      break;
    }
    if (!blocker)
      blocker = hit;
  }
  checker.set_ignored(index, false);
  return blocker;
}

}  // namespace

std::optional<std::string> grasp_blocker(SkillContext& c, const world::Scene& scene, int index) {
  return blocker_in(c, c.checker_for(scene), scene, index);
}

std::optional<std::string> placement_blocks_grasp(SkillContext& c, const world::Scene& before,
                                                  const world::Scene& after, int placed) {
  const world::Body& p = after.bodies[static_cast<std::size_t>(placed)];
  world::CollisionChecker& checker = c.checker_for(after);
  if (const auto hit = blocker_in(c, checker, after, placed))
    return fmt::format("{} could not be grasped there: the hand would touch {}", p.name, *hit);
  std::vector<std::pair<int, std::string>> blocked;  // neighbours blocked after, and by what
  for (std::size_t j = 0; j < after.bodies.size(); ++j) {
    const int i = static_cast<int>(j);
    const double apart =
        (after.bodies[j].pose.translation() - p.pose.translation()).head<2>().norm();
    if (i == placed || apart > kNeighbourhood)
      continue;
    if (auto hit = blocker_in(c, checker, after, i))
      blocked.emplace_back(i, std::move(*hit));
  }
  if (blocked.empty())
    return std::nullopt;
  // Only what this placement did counts: a neighbour no grasp reached before stays as it was.
  checker.set_scene(before);
  for (const auto& [i, hit] : blocked) {
    if (!blocker_in(c, checker, before, i)) {
      return fmt::format("{} could no longer be grasped: the hand would touch {}",
                         after.bodies[static_cast<std::size_t>(i)].name, hit);
    }
  }
  return std::nullopt;
}

std::optional<JointVector> solve_ik(SkillContext& context, world::CollisionChecker& checker,
                                    const world::Scene& scene, const world::Pose& tcp,
                                    const JointVector& seed, const JointVector* near,
                                    int restarts) {
  world::IkOptions ik = context.options().ik;
  ik.restarts = restarts;
  return context.robot().ik_filtered(
      scene.robot.base.inverse() * tcp, seed, context.rng(),
      [&](const JointVector& q) {
        return (near == nullptr || (q - *near).cwiseAbs().maxCoeff() < 1.0) && checker.valid(q);
      },
      ik);
}

}  // namespace di::motion

#include "motion/grasp.h"

#include <algorithm>
#include <cmath>

#include "world/state.h"

namespace di::motion {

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

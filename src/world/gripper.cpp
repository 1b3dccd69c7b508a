#include "world/gripper.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace di::world {

namespace {

// Half extents of a shape's bounding box in its own frame.
Eigen::Vector3d half_box(const Shape& s) {
  switch (s.kind) {
    case Shape::Kind::Box:
      return s.size / 2;
    case Shape::Kind::Cylinder:
      return {s.size.x(), s.size.y(), s.size.z() / 2};
    case Shape::Kind::Sphere:
      return s.size;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace

FingerGeometry finger_geometry(const Robot& robot) {
  std::vector<Pose> frames;
  robot.link_frames(robot.home(), 0.0, frames);
  const Pose to_tcp = frames[static_cast<std::size_t>(robot.tcp_frame())].inverse();
  FingerGeometry out;
  for (const RobotLink& link : robot.links()) {
    if (!link.finger || link.geometry.empty()) {
      continue;
    }
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double y_min = kInf;
    double y_max = -kInf;
    for (const PlacedShape& ps : link.geometry) {
      const Pose shape_to_tcp = to_tcp * frames[static_cast<std::size_t>(link.frame)] * ps.origin;
      const Eigen::Vector3d h = half_box(ps.shape);
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local((corner & 1) ? h.x() : -h.x(), (corner & 2) ? h.y() : -h.y(),
                                    (corner & 4) ? h.z() : -h.z());
        const Eigen::Vector3d p = shape_to_tcp * local;
        y_min = std::min(y_min, p.y());
        y_max = std::max(y_max, p.y());
        out.reach = std::max(out.reach, p.z());
      }
    }
    out.thickness = std::max(out.thickness, y_max - y_min);
  }
  return out;
}

}  // namespace di::world

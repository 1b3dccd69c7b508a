// Geometric vocabulary of the world layer: poses, joint vectors and primitive shapes.
#pragma once

#include <Eigen/Geometry>

namespace di::world {

// A rigid transform; a pose of frame B in frame A maps B coordinates to A coordinates.
using Pose = Eigen::Isometry3d;

inline constexpr int kArmDof = 7;
using JointVector = Eigen::Matrix<double, kArmDof, 1>;

// A primitive solid centred on its frame's origin. Cylinders stand along their local z axis.
struct Shape {
  enum class Kind { Box, Cylinder, Sphere };
  Kind kind = Kind::Box;
  // Box: full extents; cylinder: (radius, radius, length); sphere: (radius, radius, radius).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();

  static Shape box(double x, double y, double z) { return {Kind::Box, {x, y, z}}; }
  static Shape cylinder(double radius, double length) {
    return {Kind::Cylinder, {radius, radius, length}};
  }
  static Shape sphere(double radius) { return {Kind::Sphere, {radius, radius, radius}}; }
};

// A shape placed in some frame.
struct PlacedShape {
  Shape shape;
  Pose origin = Pose::Identity();
};

inline Pose make_pose(double x, double y, double z, double yaw = 0.0) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

// Roll-pitch-yaw as URDF defines it: R = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d rpy_to_matrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Yaw of a pose's x axis projected on the horizontal plane.
inline double yaw_of(const Pose& p) {
  const Eigen::Vector3d x = p.linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace di::world

// The tabletop world: a table, fixtures (sink, stove, bin, plate, tray, zones, pegs, pen holder),
// movable bodies with continuous properties, and the robot's state (joints, gripper, grasped body).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "world/geometry.h"

namespace di::world {

// Continuous properties skills change: "temperature", "dirt", "paint", "label", ...
using Properties = std::map<std::string, double, std::less<>>;

struct Body {
  enum class Kind { Box, Cylinder, Disc };
  std::string name;
  Kind kind = Kind::Box;
  // Box: full extents; cylinder and disc: (2 radius, 2 radius, height). Always the body's bounding
  // box in its own frame, whose origin is the body's centre.
  Eigen::Vector3d extents{0.05, 0.05, 0.05};
  Pose pose = Pose::Identity();
  Properties properties;

  double radius() const { return extents.x() / 2.0; }
  double height() const { return extents.z(); }
  Shape shape() const;
};

// Fixtures do not move. Their pose is the centre of their footprint on the surface they stand on.
struct Fixture {
  enum class Kind { Zone, Plate, Tray, Sink, Stove, Bin, PenHolder, Peg };
  std::string name;
  Kind kind = Kind::Zone;
  Eigen::Vector3d extents{0.2, 0.2, 0.0};
  Pose pose = Pose::Identity();
  Properties properties;
};

std::string_view to_string(Body::Kind kind);
std::string_view to_string(Fixture::Kind kind);
std::optional<Body::Kind> body_kind_from_string(std::string_view s);
std::optional<Fixture::Kind> fixture_kind_from_string(std::string_view s);

// The collision shapes of a fixture, in the fixture frame. Zones have none; containers (tray, sink,
// bin, pen holder) are a floor and four walls; plates, stoves and pegs a slab.
std::vector<PlacedShape> fixture_geometry(const Fixture& f);

// Where a body can be put "in" or "on" a fixture: a rectangle (half extents in the fixture frame)
// and the height of its floor above the fixture's base.
struct PlacementRegion {
  Eigen::Vector2d half_extents;
  double floor = 0.0;
};
PlacementRegion placement_region(const Fixture& f);

struct Table {
  // Pose of the centre of the top surface; the table's box hangs below it.
  Pose pose = make_pose(0.35, 0.0, 0.0);
  Eigen::Vector3d extents{1.2, 1.4, 0.05};
  double top() const { return pose.translation().z(); }
};

struct Attachment {
  int body = -1;                        // index into Scene::bodies
  Pose tcp_to_body = Pose::Identity();  // the body's pose in the tool centre point frame
};

struct RobotState {
  Pose base = Pose::Identity();  // robot base in the world frame
  JointVector joints = JointVector::Zero();
  double gripper = 0.08;  // opening between the fingers
  std::optional<Attachment> attached;
};

struct Scene {
  Table table;
  std::vector<Fixture> fixtures;
  std::vector<Body> bodies;
  RobotState robot;

  // Index into bodies / fixtures, -1 when absent.
  int find_body(std::string_view name) const;
  int find_fixture(std::string_view name) const;
  bool holding(int body) const { return robot.attached && robot.attached->body == body; }
};

// An empty table with the robot at `home`.
Scene make_empty_scene(const JointVector& home);

// World pose of the tool centre point from a tcp pose in the base frame.
inline Pose world_from_base(const Scene& s, const Pose& in_base) {
  return s.robot.base * in_base;
}

// Axis-aligned footprint test and "resting on" relations used by the skills and, later, by the
// classifiers of predicates.
struct Footprint {
  Eigen::Vector2d min, max;
  bool overlaps(const Footprint& o, double slack = 0.0) const {
    return min.x() < o.max.x() - slack && o.min.x() < max.x() - slack &&
           min.y() < o.max.y() - slack && o.min.y() < max.y() - slack;
  }
};
Footprint footprint(const Body& b);
// Height of the body's lowest and highest point (world z).
double bottom_z(const Body& b);
double top_z(const Body& b);
// True when `upper` rests on `lower`: its bottom is at lower's top (within tolerance) and their
// footprints overlap (by more than `overlap_slack`; a negative slack accepts a near miss).
bool rests_on(const Body& upper, const Body& lower, double tolerance = 0.005,
              double overlap_slack = 0.0);
// Bodies resting on bodies[index] (not counting a grasped body), with rests_on's parameters.
std::vector<int> bodies_on(const Scene& s, int index, double tolerance = 0.005,
                           double overlap_slack = 0.0);

}  // namespace di::world

namespace di {
class Rng;
}

namespace di::world {

// A table with `cubes` 4-5 cm boxes at random non-overlapping poses in front of the robot, within
// comfortable reach (0.3-0.7 m from the base), and the robot at `home`. For tests and benchmarks.
Scene make_tabletop_scene(const JointVector& home, int cubes, Rng& rng);

}  // namespace di::world

#include "physics/mjcf.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace di::physics {

namespace {

// Contact classes, one bit each. MuJoCo collides two geoms when the contype of either meets the
// conaffinity of the other; here the moving side (robot, bodies) names what it meets, so that a
// body that leaves the table can stop meeting it alone (and meet the floor instead: until then
// the floor, a plane, would cost a contact test per body geom in every step).
constexpr int kRobot = 1, kTable = kTableBit, kFloor = kFloorBit, kSupport = 8, kWall = 16,
              kBox = 32, kCylinder = 64, kPad = 128, kGrip = 256;
// Not the table: the arm's links stay well above it (its base stands on it, welded), and each
// would cost a contact test against the plane in every step.
constexpr int kRobotMeets = kSupport | kWall;
// Cylinders (food, discs, the pen) stand on supports, on the table and on each other through pads
// (cylinder_pads): MuJoCo 2.2.2 collides a cylinder with a box or another cylinder by MPR, one
// contact point per pair, on which a cylinder standing on a flat face rocks, and with a plane
// through a triangle of three points on its rim (the pads meet the table too). The cylinder itself
// meets the walls and the table (lying on its side, it rolls), and the robot through its grip
// slabs (cylinder_grip_slabs): with the cylinder itself, MPR's one point per finger wandered along
// the line each finger touches it on, and light discs and pens turned and slid out of the fingers.
constexpr int kCylinderMeets = kTable | kWall;
constexpr int kGripMeets = kRobot;
constexpr int kPadMeets = kTable | kSupport | kWall | kPad;
constexpr int kBoxMeets = kRobot | kTable | kSupport | kWall | kBox | kPad;

// A fixture's shape is a wall when it is taller than it is thick; else it is something to stand on
// (a container's floor, a plate, a stove, a peg).
bool is_wall(const world::Shape& s) {
  return std::min(s.size.x(), s.size.y()) < s.size.z();
}

std::string num(double v) {
  return fmt::format("{:.17g}", v);
}

// pos="x y z" quat="w x y z" of a pose.
std::string frame_attributes(const world::Pose& p) {
  const Eigen::Vector3d t = p.translation();
  Eigen::Quaterniond q(p.linear());
  q.normalize();
  return fmt::format(R"(pos="{} {} {}" quat="{} {} {} {}")", num(t.x()), num(t.y()), num(t.z()),
                     num(q.w()), num(q.x()), num(q.y()), num(q.z()));
}

// type="..." size="..." of a world shape (MuJoCo sizes are half extents; a cylinder's are its
// radius and half length).
std::string shape_attributes(const world::Shape& s) {
  switch (s.kind) {
    case world::Shape::Kind::Box:
      return fmt::format(R"(type="box" size="{} {} {}")", num(s.size.x() / 2), num(s.size.y() / 2),
                         num(s.size.z() / 2));
    case world::Shape::Kind::Cylinder:
      return fmt::format(R"(type="cylinder" size="{} {}")", num(s.size.x()), num(s.size.z() / 2));
    case world::Shape::Kind::Sphere:
      return fmt::format(R"(type="sphere" size="{}")", num(s.size.x()));
  }
  return "";
}

double volume(const world::Shape& s) {
  switch (s.kind) {
    case world::Shape::Kind::Box:
      return s.size.x() * s.size.y() * s.size.z();
    case world::Shape::Kind::Cylinder:
      return std::numbers::pi * s.size.x() * s.size.x() * s.size.z();
    case world::Shape::Kind::Sphere:
      return 4.0 / 3.0 * std::numbers::pi * s.size.x() * s.size.x() * s.size.x();
  }
  return 0.0;
}

double positive_property(const world::Body& b, const char* name, double otherwise) {
  const auto it = b.properties.find(name);
  return it != b.properties.end() && it->second > 0 ? it->second : otherwise;
}

struct RobotWriter {
  const world::Robot& robot;
  const PhysicsOptions& options;
  std::string out;

  void link(int index, const world::Pose& in_parent, int depth) {
    const world::RobotLink& l = robot.links()[static_cast<std::size_t>(index)];
    const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
    out += fmt::format("{}<body name=\"{}\" {}>\n", indent, link_element(index),
                       frame_attributes(in_parent));
    const world::RobotJoint& j = l.joint;
    if (j.kind != world::RobotJoint::Kind::Fixed) {
      const bool slide = j.kind == world::RobotJoint::Kind::Prismatic;
      // Finger joints: damped so that a finger pushed with the grip force moves at finger_speed
      // (MuJoCo's Euler integrator takes joint damping implicitly; PhysicsWorld scales it with the
      // force of each grasp), with a reflected inertia that keeps the stiff finger servo stable at
      // the timestep.
      const double damping = slide ? options.grip_force / options.finger_speed : 0.0;
      const double armature = slide ? 1.0 : 0.1;
      out += fmt::format(
          "{}  <joint name=\"{}\" type=\"{}\" axis=\"{} {} {}\" range=\"{} {}\" damping=\"{}\" "
          "armature=\"{}\"/>\n",
          indent, link_element(index), slide ? "slide" : "hinge", num(j.axis.x()), num(j.axis.y()),
          num(j.axis.z()), num(j.lower), num(j.upper), num(damping), num(armature));
      if (l.geometry.empty())
        out += fmt::format(
            "{}  <inertial pos=\"0 0 0\" mass=\"0.01\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n", indent);
    }
    for (std::size_t k = 0; k < l.geometry.size(); ++k) {
      const world::PlacedShape& ps = l.geometry[k];
      std::string contact;
      if (l.finger)
        contact = fmt::format(R"( condim="4" friction="{} {} 0.0001")",
                              num(options.finger_friction), num(options.torsional_friction));
      out += fmt::format("{}  <geom name=\"{}\" {} {} contype=\"{}\" conaffinity=\"{}\"{}/>\n",
                         indent, link_geom(index, static_cast<int>(k)), shape_attributes(ps.shape),
                         frame_attributes(ps.origin), kRobot, kRobotMeets, contact);
    }
    for (std::size_t c = 0; c < robot.links().size(); ++c) {
      const world::RobotLink& child = robot.links()[c];
      if (child.parent == index)
        link(static_cast<int>(c), child.joint.origin, depth + 1);
    }
    out += fmt::format("{}</body>\n", indent);
  }
};

}  // namespace

std::vector<world::PlacedShape> cylinder_pads(const world::Body& body) {
  const double r = body.radius(), h = body.height();
  const double thickness = std::min(kPadThickness, h / 4);
  const double side = r * std::numbers::sqrt2;  // the square inscribed in the circle
  std::vector<world::PlacedShape> out;
  for (const double z : {-h / 2 + thickness / 2, h / 2 - thickness / 2})
    out.push_back({world::Shape::box(side, side, thickness), world::make_pose(0, 0, z)});
  return out;
}

std::vector<world::PlacedShape> cylinder_grip_slabs(const world::Body& body) {
  const double r = body.radius(), h = body.height();
  const double thickness = std::min(kGripSlabThickness, r / 2);
  // Corners on the circle: the slabs lie within the cylinder.
  const double length = 2 * std::sqrt(r * r - thickness * thickness / 4);
  std::vector<world::PlacedShape> out;
  for (int k = 0; k < kGripSlabs; ++k)
    out.push_back({world::Shape::box(length, thickness, h),
                   world::make_pose(0, 0, 0, k * std::numbers::pi / kGripSlabs)});
  return out;
}

std::string body_element(int body) {
  return fmt::format("b{}", body);
}
std::string fixture_geom(int fixture, int shape) {
  return fmt::format("f{}_{}", fixture, shape);
}
std::string link_element(int link) {
  return fmt::format("r{}", link);
}
std::string link_geom(int link, int shape) {
  return fmt::format("r{}_{}", link, shape);
}

double body_mass(const world::Body& body, const PhysicsOptions& options) {
  return positive_property(body, "mass", options.body_density * volume(body.shape()));
}

double body_friction(const world::Body& body, const PhysicsOptions& options) {
  return positive_property(body, "friction", options.body_friction);
}

double grip_force(const world::Body& body, const PhysicsOptions& options) {
  constexpr double kGravity = 9.81;  // m/s^2, MuJoCo's default
  return std::min(options.grip_force, options.grip_weights * kGravity * body_mass(body, options));
}

std::string scene_mjcf(const world::Robot& robot, const world::Scene& scene,
                       const PhysicsOptions& o) {
  std::string x;
  x += "<mujoco model=\"domain-infer\">\n";
  x += "  <compiler angle=\"radian\" inertiafromgeom=\"true\" autolimits=\"true\"/>\n";
  x += fmt::format(
      "  <option timestep=\"{}\" cone=\"elliptic\" impratio=\"{}\" solver=\"Newton\" "
      "iterations=\"{}\" tolerance=\"{}\" noslip_iterations=\"{}\"/>\n",
      num(o.timestep), num(o.impratio), o.solver_iterations, num(o.solver_tolerance),
      o.noslip_iterations);
  const int bodies = static_cast<int>(scene.bodies.size());
  // Room for the contacts and constraint rows (three or four per contact) of a scene with margin,
  // and a stack for the solver to match, instead of MuJoCo 2.2.2's defaults, which are far larger
  // (and which mj_makeData clears for every world). A full buffer is an error (PhysicsWorld).
  const int njmax = 300 + 60 * bodies;
  x += fmt::format("  <size nconmax=\"{}\" njmax=\"{}\" nstack=\"{}\"/>\n", 100 + 20 * bodies,
                   njmax, 50000 + 400 * njmax);
  x += fmt::format(
      "  <default>\n    <geom condim=\"3\" friction=\"{} 0.005 0.0001\" solref=\"{} 1\" "
      "solimp=\"{}\"/>\n"
      "  </default>\n",
      num(o.table_friction), num(o.contact_timeconst),
      fmt::format("{} {} 0.001", num(o.contact_impedance),
                  num(1 - (1 - o.contact_impedance) / 10)));
  x += "  <worldbody>\n";
  // The table's top is a plane (MuJoCo collides cylinders with a plane analytically, with a box
  // only by multi-point MPR at twice the cost of the whole step); a body whose centre leaves the
  // table's footprint stops meeting it (PhysicsWorld) and falls to the floor below.
  x += fmt::format(
      "    <geom name=\"{}\" type=\"plane\" size=\"{} {} 0.01\" {} contype=\"{}\" "
      "conaffinity=\"{}\"/>\n",
      kTableGeom, num(scene.table.extents.x() / 2), num(scene.table.extents.y() / 2),
      frame_attributes(scene.table.pose), kTable, 0);
  world::Pose floor = scene.table.pose;
  floor.translation().z() -= kTableHeight;
  x += fmt::format(
      "    <geom name=\"{}\" type=\"plane\" size=\"3 3 0.01\" {} contype=\"{}\" "
      "conaffinity=\"0\"/>\n",
      kFloorGeom, frame_attributes(floor), kFloor);
  for (std::size_t f = 0; f < scene.fixtures.size(); ++f) {
    const std::vector<world::PlacedShape> shapes = world::fixture_geometry(scene.fixtures[f]);
    for (std::size_t k = 0; k < shapes.size(); ++k)
      x += fmt::format("    <geom name=\"{}\" {} {} contype=\"{}\" conaffinity=\"0\"/>\n",
                       fixture_geom(static_cast<int>(f), static_cast<int>(k)),
                       shape_attributes(shapes[k].shape),
                       frame_attributes(scene.fixtures[f].pose * shapes[k].origin),
                       is_wall(shapes[k].shape) ? kWall : kSupport);
  }
  RobotWriter writer{robot, o, {}};
  writer.link(0, scene.robot.base, 2);
  x += writer.out;
  for (int b = 0; b < bodies; ++b) {
    const world::Body& body = scene.bodies[static_cast<std::size_t>(b)];
    const bool round = body.kind != world::Body::Kind::Box;
    const std::string friction = fmt::format("{} 0.005 0.0001", num(body_friction(body, o)));
    x += fmt::format(
        "    <body name=\"{0}\" {1}>\n      <freejoint name=\"{0}\"/>\n"
        "      <geom name=\"{0}\" {2} mass=\"{3}\" friction=\"{4}\" contype=\"{5}\" "
        "conaffinity=\"{6}\"/>\n",
        body_element(b), frame_attributes(body.pose), shape_attributes(body.shape()),
        num(body_mass(body, o)), friction, round ? kCylinder : kBox,
        round ? kCylinderMeets : kBoxMeets);
    if (round) {
      int k = 1;
      for (const world::PlacedShape& pad : cylinder_pads(body))
        x += fmt::format(
            "      <geom name=\"{}_{}\" {} {} mass=\"1e-6\" friction=\"{}\" contype=\"{}\" "
            "conaffinity=\"{}\"/>\n",
            body_element(b), k++, shape_attributes(pad.shape), frame_attributes(pad.origin),
            friction, kPad, kPadMeets);
      for (const world::PlacedShape& slab : cylinder_grip_slabs(body))
        x += fmt::format(
            "      <geom name=\"{}_{}\" {} {} mass=\"1e-6\" friction=\"{}\" contype=\"{}\" "
            "conaffinity=\"{}\"/>\n",
            body_element(b), k++, shape_attributes(slab.shape), frame_attributes(slab.origin),
            friction, kGrip, kGripMeets);
    }
    x += "    </body>\n";
  }
  x += "  </worldbody>\n";
  // Mimic joints (the Panda's second finger): an equality constraint, so that the fingers move
  // together as the gripper's rack does (two fingers pushed by equal forces alone would let a held
  // body slide between them).
  std::string equalities;
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const world::RobotJoint& j = robot.links()[l].joint;
    if (j.mimic.empty())
      continue;
    for (std::size_t m = 0; m < robot.links().size(); ++m)
      if (robot.links()[m].joint.name == j.mimic)
        equalities += fmt::format(
            "    <joint joint1=\"{}\" joint2=\"{}\" polycoef=\"{} {} 0 0 0\" solref=\"{} 1\"/>\n",
            link_element(static_cast<int>(l)), link_element(static_cast<int>(m)),
            num(j.mimic_offset), num(j.mimic_multiplier), num(o.contact_timeconst));
  }
  if (!equalities.empty())
    x += "  <equality>\n" + equalities + "  </equality>\n";
  x += "  <actuator>\n";
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    const world::RobotJoint& j = robot.links()[l].joint;
    if (j.kind == world::RobotJoint::Kind::Fixed)
      continue;
    const double effort = j.effort > 0 ? j.effort : 100.0;
    x += fmt::format("    <motor name=\"{0}\" joint=\"{0}\" ctrlrange=\"{1} {2}\"/>\n",
                     link_element(static_cast<int>(l)), num(-effort), num(effort));
  }
  x += "  </actuator>\n</mujoco>\n";
  return x;
}

}  // namespace di::physics

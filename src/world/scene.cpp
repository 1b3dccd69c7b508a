#include "world/scene.h"

#include <array>
#include <cmath>
#include <utility>

namespace di::world {

namespace {

constexpr std::array<std::pair<Body::Kind, std::string_view>, 3> kBodyKinds{{
    {Body::Kind::Box, "box"},
    {Body::Kind::Cylinder, "cylinder"},
    {Body::Kind::Disc, "disc"},
}};

constexpr std::array<std::pair<Fixture::Kind, std::string_view>, 8> kFixtureKinds{{
    {Fixture::Kind::Zone, "zone"},
    {Fixture::Kind::Plate, "plate"},
    {Fixture::Kind::Tray, "tray"},
    {Fixture::Kind::Sink, "sink"},
    {Fixture::Kind::Stove, "stove"},
    {Fixture::Kind::Bin, "bin"},
    {Fixture::Kind::PenHolder, "pen_holder"},
    {Fixture::Kind::Peg, "peg"},
}};

constexpr double kWall = 0.01;

bool is_container(Fixture::Kind k) {
  return k == Fixture::Kind::Tray || k == Fixture::Kind::Sink || k == Fixture::Kind::Bin ||
         k == Fixture::Kind::PenHolder;
}

// Half extents of the world-axis-aligned box around a rotated box.
Eigen::Vector3d aligned_half_extents(const Pose& pose, const Eigen::Vector3d& extents) {
  return pose.linear().cwiseAbs() * (extents / 2.0);
}

}  // namespace

Shape Body::shape() const {
  if (kind == Kind::Box) {
    return Shape::box(extents.x(), extents.y(), extents.z());
  }
  return Shape::cylinder(radius(), height());
}

std::string_view to_string(Body::Kind kind) {
  for (const auto& [k, s] : kBodyKinds) {
    if (k == kind) {
      return s;
    }
  }
  return "?";
}

std::string_view to_string(Fixture::Kind kind) {
  for (const auto& [k, s] : kFixtureKinds) {
    if (k == kind) {
      return s;
    }
  }
  return "?";
}

std::optional<Body::Kind> body_kind_from_string(std::string_view s) {
  for (const auto& [k, name] : kBodyKinds) {
    if (name == s) {
      return k;
    }
  }
  return std::nullopt;
}

std::optional<Fixture::Kind> fixture_kind_from_string(std::string_view s) {
  for (const auto& [k, name] : kFixtureKinds) {
    if (name == s) {
      return k;
    }
  }
  return std::nullopt;
}

std::vector<PlacedShape> fixture_geometry(const Fixture& f) {
  const double x = f.extents.x(), y = f.extents.y(), h = f.extents.z();
  std::vector<PlacedShape> out;
  if (f.kind == Fixture::Kind::Zone || h <= 0.0) {
    return out;
  }
  if (!is_container(f.kind)) {
    out.push_back({Shape::box(x, y, h), make_pose(0, 0, h / 2)});
    return out;
  }
  out.push_back({Shape::box(x, y, kWall), make_pose(0, 0, kWall / 2)});
  out.push_back({Shape::box(x, kWall, h), make_pose(0, y / 2 - kWall / 2, h / 2)});
  out.push_back({Shape::box(x, kWall, h), make_pose(0, -y / 2 + kWall / 2, h / 2)});
  out.push_back({Shape::box(kWall, y - 2 * kWall, h), make_pose(x / 2 - kWall / 2, 0, h / 2)});
  out.push_back({Shape::box(kWall, y - 2 * kWall, h), make_pose(-x / 2 + kWall / 2, 0, h / 2)});
  return out;
}

PlacementRegion placement_region(const Fixture& f) {
  PlacementRegion r;
  const double h = std::max(0.0, f.extents.z());
  if (f.kind == Fixture::Kind::Zone || h <= 0.0) {
    r.half_extents = f.extents.head<2>() / 2.0;
    r.floor = 0.0;
  } else if (is_container(f.kind)) {
    r.half_extents = f.extents.head<2>() / 2.0 - Eigen::Vector2d(kWall, kWall);
    r.floor = kWall;
  } else {
    r.half_extents = f.extents.head<2>() / 2.0;
    r.floor = h;
  }
  return r;
}

int Scene::find_body(std::string_view name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

int Scene::find_fixture(std::string_view name) const {
  for (std::size_t i = 0; i < fixtures.size(); ++i) {
    if (fixtures[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

Scene make_empty_scene(const JointVector& home) {
  Scene s;
  s.robot.joints = home;
  return s;
}

Footprint footprint(const Body& b) {
  const Eigen::Vector3d half = aligned_half_extents(b.pose, b.extents);
  const Eigen::Vector2d c = b.pose.translation().head<2>();
  return {c - half.head<2>(), c + half.head<2>()};
}

double bottom_z(const Body& b) {
  return b.pose.translation().z() - aligned_half_extents(b.pose, b.extents).z();
}

double top_z(const Body& b) {
  return b.pose.translation().z() + aligned_half_extents(b.pose, b.extents).z();
}

bool rests_on(const Body& upper, const Body& lower, double tolerance, double overlap_slack) {
  return std::abs(bottom_z(upper) - top_z(lower)) <= tolerance &&
         footprint(upper).overlaps(footprint(lower), overlap_slack);
}

std::vector<int> bodies_on(const Scene& s, int index, double tolerance, double overlap_slack) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    if (static_cast<int>(i) != index && !s.holding(static_cast<int>(i)) &&
        rests_on(s.bodies[i], s.bodies[static_cast<std::size_t>(index)], tolerance,
                 overlap_slack)) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

}  // namespace di::world

#include "core/rng.h"

namespace di::world {

Scene make_tabletop_scene(const JointVector& home, int cubes, Rng& rng) {
  Scene s = make_empty_scene(home);
  for (int i = 0; i < cubes; ++i) {
    Body b;
    b.name = "cube" + std::to_string(i);
    const double size = rng.uniform(0.04, 0.05);
    b.extents = Eigen::Vector3d(size, size, size);
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const double r = rng.uniform(0.3, 0.7);
      const double a = rng.uniform(-1.2, 1.2);
      b.pose = make_pose(r * std::cos(a), r * std::sin(a), s.table.top() + size / 2,
                         rng.uniform(-0.8, 0.8));
      bool free = true;
      for (const Body& o : s.bodies) {
        free = free && !footprint(o).overlaps(footprint(b), -0.03);
      }
      if (free) {
        break;
      }
    }
    s.bodies.push_back(b);
  }
  return s;
}

}  // namespace di::world

#include "tasks/builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "motion/grasp.h"
#include "motion/planner.h"
#include "motion/skills.h"
#include "world/robot.h"

namespace di::tasks {

using world::Body;
using world::Fixture;
using world::make_pose;

namespace {

std::uint64_t fnv(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : s)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

// Free spots drawn before a layout is declared full, and spots tried that keep the grasps free.
constexpr int kSpotAttempts = 4000;
constexpr int kGraspableAttempts = 200;

double footprint_radius(const Body& b) {
  return std::max(b.extents.x(), b.extents.y()) / 2;
}

}  // namespace

Layout layout_for(int n) {
  if (n <= kPaperMaxObjects)
    return {};
  return {0.32, 0.68, 0.95, 0.06, kHandReach};
}

std::string item_name(const char* prefix, int i) {
  return fmt::format("{}{}", prefix, i);
}

Builder::Builder(std::string_view task, int n, std::uint64_t seed)
    : rng(fnv(task) ^ (seed * 0x9E3779B97F4A7C15ull) ^ (static_cast<std::uint64_t>(n) << 40)),
      layout(layout_for(n)),
      objects_(n) {
  p.task = std::string(task);
  p.name = fmt::format("{}-n{}-s{}", task, n, seed);
  p.scene = world::make_empty_scene(world::Robot::panda().home());
}

Builder::~Builder() = default;

void Builder::fixture(const std::string& name, Fixture::Kind kind, Eigen::Vector3d size, double x,
                      double y, const std::string& type, double yaw) {
  p.scene.fixtures.push_back({name, kind, size, make_pose(x, y, p.scene.table.top(), yaw), {}});
  p.objects.push_back({name, type});
}

Body Builder::block(const std::string& name) {
  Body b;
  b.name = name;
  const double s = rng.uniform(0.04, 0.046);
  b.extents = {s, s, s};
  b.properties = {{"mass", rng.uniform(0.1, 0.5)}};
  return b;
}

Body Builder::food(const std::string& name) {
  Body b;
  b.name = name;
  b.kind = Body::Kind::Cylinder;
  const double r = rng.uniform(0.019, 0.023);
  b.extents = {2 * r, 2 * r, rng.uniform(0.035, 0.042)};
  b.properties = {{"dirt", rng.uniform(0.5, 1.0)},
                  {"temperature", 20.0},
                  {"doneness", 0.0},
                  {"mass", rng.uniform(0.05, 0.4)}};
  return b;
}

void Builder::no_room(const std::string& what) const {
  throw InputError(
      fmt::format("{}: {} (the layout cannot hold {} objects)", p.name, what, objects_));
}

Eigen::Vector2d Builder::spot(double radius, double clearance) {
  if (clearance < 0.0)
    clearance = layout.clearance;
  for (int attempt = 0; attempt < kSpotAttempts; ++attempt) {
    const double r = rng.uniform(layout.r_min, layout.r_max);
    const double a = rng.uniform(-layout.bearing, layout.bearing);
    const Eigen::Vector2d q(r * std::cos(a), r * std::sin(a));
    bool free = true;
    for (const Body& o : p.scene.bodies) {
      free = free && (o.pose.translation().head<2>() - q).norm() > radius + clearance;
    }
    for (const KeepAway& k : keep_away)
      free = free && (k.centre - q).norm() > k.distance;
    for (const Fixture& f : p.scene.fixtures) {
      // The hand reaches 10 cm to either side of the fingers, low enough to hit a tall fixture.
      const double keep = std::max(radius + 0.04, f.extents.z() > 0.04 ? kHandReach : 0.0);
      const Eigen::Vector3d local = f.pose.inverse() * Eigen::Vector3d(q.x(), q.y(), 0.0);
      free = free && (std::abs(local.x()) > f.extents.x() / 2 + keep ||
                      std::abs(local.y()) > f.extents.y() / 2 + keep);
    }
    if (free)
      return q;
  }
  no_room(fmt::format("no free spot on the table for another body of radius {:.3f} m", radius));
}

motion::SkillContext& Builder::context() {
  if (!context_) {
    planner_ = std::make_unique<motion::MotionPlanner>();
    context_ = std::make_unique<motion::SkillContext>(world::Robot::panda(), *planner_, check_rng_);
  }
  return *context_;
}

std::optional<std::string> Builder::blocks_grasp(const Body& b) {
  world::Scene after = p.scene;
  after.bodies.push_back(b);
  return motion::placement_blocks_grasp(context(), p.scene, after,
                                        static_cast<int>(after.bodies.size()) - 1);
}

void Builder::place(Body b, const std::string& type, const Body* below, double clearance,
                    double standing) {
  const double yaw = rng.uniform(-0.6, 0.6);
  if (below) {
    const Eigen::Vector3d c = below->pose.translation();
    b.pose =
        make_pose(c.x(), c.y(), world::top_z(*below) + b.height() / 2, world::yaw_of(below->pose));
  } else {
    // What stands on the spot in the end: a tower's base stands for the whole tower.
    Body stand = b;
    stand.extents.z() = std::max(standing, b.height());
    std::string blocked;
    for (int attempt = 0;; ++attempt) {
      if (attempt == kGraspableAttempts) {
        no_room(fmt::format("every free spot for {} leaves a body ungraspable from above ({})",
                            b.name, blocked));
      }
      const Eigen::Vector2d q = spot(footprint_radius(b), clearance);
      b.pose = make_pose(q.x(), q.y(), p.scene.table.top() + b.height() / 2, yaw);
      stand.pose = make_pose(q.x(), q.y(), p.scene.table.top() + stand.height() / 2, yaw);
      const auto why = blocks_grasp(stand);
      if (!why)
        break;
      blocked = *why;
    }
  }
  p.objects.push_back({b.name, type});
  p.scene.bodies.push_back(std::move(b));
}

std::vector<std::vector<int>> Builder::towers(std::vector<Body> bodies, const std::string& type,
                                              int height) {
  std::vector<std::vector<int>> out;
  const int n = static_cast<int>(bodies.size());
  const int count = (n + height - 1) / height;
  for (int t = 0; t < count; ++t)
    out.emplace_back();
  for (int i = 0; i < n; ++i)
    out[static_cast<std::size_t>(i % count)].push_back(i);
  for (const auto& tower : out) {
    double standing = 0.0;
    for (const int i : tower)
      standing += bodies[static_cast<std::size_t>(i)].height();
    const Body* below = nullptr;
    for (const int i : tower) {
      place(bodies[static_cast<std::size_t>(i)], type, below, layout.tower_clearance, standing);
      below = &p.scene.bodies.back();
    }
  }
  return out;
}

void Builder::place_inside(Body b, const std::string& type, const std::string& fixture) {
  const int f = p.scene.find_fixture(fixture);
  if (f < 0)
    throw InputError(fmt::format("{}: no fixture '{}' to put {} in", p.name, fixture, b.name));
  const Fixture& fx = p.scene.fixtures[static_cast<std::size_t>(f)];
  const std::optional<motion::ContainerRoom> room = motion::container_room(context(), fx, b);
  if (!room)
    no_room(fmt::format("{} does not fit in {}", b.name, fixture));
  const double yaw = world::yaw_of(fx.pose) + rng.uniform(-0.6, 0.6);
  const double radius = b.kind == Body::Kind::Box ? b.extents.head<2>().norm() / 2 : b.radius();
  std::string blocked = "no room beside the bodies in it";
  for (int attempt = 0; attempt < kSpotAttempts; ++attempt) {
    const Eigen::Vector2d local(rng.uniform(-room->room.x(), room->room.x()),
                                rng.uniform(-room->room.y(), room->room.y()));
    const Eigen::Vector3d at = fx.pose * Eigen::Vector3d(local.x(), local.y(), room->floor);
    b.pose = make_pose(at.x(), at.y(), at.z() + b.height() / 2, yaw);
    bool free = true;
    for (const Body& o : p.scene.bodies) {
      const double o_radius =
          o.kind == Body::Kind::Box ? o.extents.head<2>().norm() / 2 : o.radius();
      free = free && (o.pose.translation() - b.pose.translation()).head<2>().norm() >
                         radius + o_radius + 0.01;
    }
    if (!free)
      continue;
    const auto why = blocks_grasp(b);
    if (!why) {
      p.objects.push_back({b.name, type});
      p.scene.bodies.push_back(std::move(b));
      return;
    }
    blocked = *why;
    if (attempt >= kGraspableAttempts)
      break;
  }
  no_room(fmt::format("no spot in {} for {}: {}", fixture, b.name, blocked));
}

void Builder::goal(std::string predicate, std::vector<std::string> args) {
  p.goal.push_back({std::move(predicate), std::move(args)});
}

void Builder::sink(int n) {
  if (n > kPaperMaxObjects)
    fixture("sink", Fixture::Kind::Sink, {0.48, 0.48, 0.035}, 0.28, 0.44, "sink");
  else
    fixture("sink", Fixture::Kind::Sink, {0.40, 0.40, 0.035}, 0.3, 0.46, "sink");
}

void Builder::stove() {
  fixture("stove", Fixture::Kind::Stove, {0.40, 0.40, 0.02}, 0.3, -0.46, "stove");
}

}  // namespace di::tasks

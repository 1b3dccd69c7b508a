#include "tasks/file_generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "motion/skills.h"
#include "tasks/builder.h"
#include "world/robot.h"

namespace di::tasks {

using world::Body;

namespace {

// How far from the robot base a fixture's centre and a scattered region may be: the Panda
// reaches down to the table from about 0.25 m to 0.8 m out.
constexpr double kNearest = 0.2;
constexpr double kFarthest = 0.8;

double draw(Rng& rng, const ValueRange& r) {
  return r.constant() ? r.lo : rng.uniform(r.lo, r.hi);
}

// One object of a kind: its size, then its properties in alphabetical order, drawn in that order
// (the compiled tasks' block and food draw the same way).
Body make_body(Rng& rng, const ObjectKindSpec& k, const std::string& name,
               const std::map<std::string, std::vector<double>>& balanced, std::size_t j) {
  Body b;
  b.name = name;
  b.kind = k.shape;
  if (k.shape == Body::Kind::Box) {
    if (k.cube) {
      const double s = draw(rng, k.size_x);
      b.extents = {s, s, s};
    } else {
      const double x = draw(rng, k.size_x);
      const double y = draw(rng, k.size_y);
      b.extents = {x, y, draw(rng, k.size_z)};
    }
  } else {
    const double r = draw(rng, k.size_x);
    b.extents = {2 * r, 2 * r, draw(rng, k.size_z)};
  }
  for (const PropertySpec& p : k.properties) {
    double v = 0.0;
    if (p.values.empty())
      v = draw(rng, p.range);
    else if (p.balanced)
      v = balanced.at(p.name)[j];
    else
      v = p.values[static_cast<std::size_t>(
          rng.uniform_int(0, static_cast<std::int64_t>(p.values.size()) - 1))];
    b.properties[p.name] = v;
  }
  return b;
}

std::vector<std::string> bind(const AtomTemplate& atom, const std::string& object) {
  std::vector<std::string> args(atom.begin() + 1, atom.end());
  for (std::string& a : args)
    if (a == "?")
      a = object;
  return args;
}

// Half extents of a fixture's footprint, turned by its yaw, along the world axes.
Eigen::Vector2d half_footprint(const FixtureSpec& f) {
  const double c = std::abs(std::cos(f.yaw)), s = std::abs(std::sin(f.yaw));
  return {c * f.size.x() / 2 + s * f.size.y() / 2, s * f.size.x() / 2 + c * f.size.y() / 2};
}

std::string field(const TaskDefinition& d, const std::string& path) {
  return fmt::format("{}: {}", d.source, path);
}

}  // namespace

void check_definition(const TaskDefinition& d) {
  const world::Robot& robot = world::Robot::panda();
  motion::SkillOptions options;
  const double widest = robot.max_gripper_width() - 2 * options.finger_clearance;
  for (std::size_t i = 0; i < d.kinds.size(); ++i) {
    const ObjectKindSpec& k = d.kinds[i];
    const double across = k.shape == Body::Kind::Box
                              ? (k.cube ? k.size_x.hi : std::min(k.size_x.hi, k.size_y.hi))
                              : 2 * k.size_x.hi;
    if (across > widest) {
      throw InputError(
          fmt::format("{}: up to {:.3f} m across, wider than the gripper grasps ({:.3f} m)",
                      field(d, fmt::format("kinds[{}] ({})", i, k.name)), across, widest));
    }
    const Arrangement& a = k.arrangement;
    if (a.radius && (a.radius->lo < kNearest || a.radius->hi > kFarthest)) {
      throw InputError(fmt::format(
          "{}: [{}, {}] m from the base, outside the Panda's reach of the table ({} to {} m)",
          field(d, fmt::format("kinds[{}].arrangement.scattered.radius", i)), a.radius->lo,
          a.radius->hi, kNearest, kFarthest));
    }
  }
  const world::Scene empty = world::make_empty_scene(robot.home());
  const Eigen::Vector2d table_min =
      empty.table.pose.translation().head<2>() - empty.table.extents.head<2>() / 2;
  const Eigen::Vector2d table_max =
      empty.table.pose.translation().head<2>() + empty.table.extents.head<2>() / 2;
  for (std::size_t i = 0; i < d.fixtures.size(); ++i) {
    const FixtureSpec& f = d.fixtures[i];
    const std::string where = field(d, fmt::format("fixtures[{}] ({})", i, f.name));
    const Eigen::Vector2d half = half_footprint(f);
    const Eigen::Vector2d centre(f.x, f.y);
    if ((centre - half - table_min).minCoeff() < 0 || (table_max - centre - half).minCoeff() < 0)
      throw InputError(fmt::format("{}: it does not stand on the table", where));
    const double out = (centre - empty.robot.base.translation().head<2>()).norm();
    if (out < kNearest || out > kFarthest) {
      throw InputError(fmt::format(
          "{}: its centre is {:.2f} m from the robot base, outside the Panda's reach of the "
          "table ({} to {} m)",
          where, out, kNearest, kFarthest));
    }
    for (std::size_t j = 0; j < i; ++j) {
      const FixtureSpec& o = d.fixtures[j];
      const bool same_counts =
          std::max(o.objects.min, f.objects.min) <= std::min(o.objects.max, f.objects.max);
      // Their footprints' bounding boxes (conservative for turned fixtures).
      const Eigen::Vector2d gap = (centre - Eigen::Vector2d(o.x, o.y)).cwiseAbs();
      const Eigen::Vector2d room = half + half_footprint(o);
      if (same_counts && gap.x() < room.x() && gap.y() < room.y())
        throw InputError(fmt::format("{}: it overlaps {}", where, o.name));
    }
  }
  if (!d.reference_domain_path.empty() &&
      !std::filesystem::is_regular_file(d.reference_domain_path))
    throw InputError(fmt::format("{}: no such file '{}'", field(d, "reference_domain"),
                                 d.reference_domain_path));
}

tamp::TampProblem generate_from_definition(const TaskDefinition& d, int n, std::uint64_t seed) {
  if (n < d.min_objects || n > d.max_objects) {
    throw InputError(fmt::format("task '{}' takes {} to {} objects, not {}", d.name, d.min_objects,
                                 d.max_objects, n));
  }
  Builder b(d.name, n, seed);
  for (const FixtureSpec& f : d.fixtures)
    if (f.objects.contains(n))
      b.fixture(f.name, f.kind, f.size, f.x, f.y, f.type, f.yaw);
  for (const KeepAwaySpec& k : d.keep_away)
    if (k.objects.contains(n))
      b.keep_away.push_back({{k.x, k.y}, k.distance});
  // Which of the kinds that share the --objects count each object is.
  std::vector<std::size_t> counted;
  for (std::size_t i = 0; i < d.kinds.size(); ++i)
    if (d.kinds[i].counted)
      counted.push_back(i);
  std::vector<std::size_t> kind_of(static_cast<std::size_t>(n), counted.front());
  if (counted.size() > 1)
    for (std::size_t& k : kind_of)
      k = counted[static_cast<std::size_t>(
          b.rng.uniform_int(0, static_cast<std::int64_t>(counted.size()) - 1))];
  std::map<std::string, std::vector<std::string>> objects;  // kind -> object names, in order
  for (std::size_t i = 0; i < d.kinds.size(); ++i) {
    const ObjectKindSpec& k = d.kinds[i];
    std::vector<std::string>& names = objects[k.name];
    if (k.counted) {
      for (int o = 0; o < n; ++o)
        if (kind_of[static_cast<std::size_t>(o)] == i)
          names.push_back(item_name(k.prefix.c_str(), o));
    } else {
      const int count = k.extra.min == k.extra.max
                            ? k.extra.min
                            : static_cast<int>(b.rng.uniform_int(k.extra.min, k.extra.max));
      for (int o = 0; o < count; ++o)
        names.push_back(k.single_name() ? *k.single_name() : item_name(k.prefix.c_str(), o));
    }
    for (const std::string& name : names) {
      if (b.p.scene.find_body(name) >= 0 || b.p.scene.find_fixture(name) >= 0)
        throw InputError(fmt::format("{}: two objects would be named '{}'",
                                     field(d, fmt::format("kinds[{}] ({})", i, k.name)), name));
    }
    std::map<std::string, std::vector<double>> balanced;
    for (const PropertySpec& p : k.properties) {
      if (!p.balanced)
        continue;
      std::vector<double>& v = balanced[p.name];
      for (std::size_t j = 0; j < names.size(); ++j)
        v.push_back(p.values[j % p.values.size()]);
      b.rng.shuffle(std::span<double>(v));
    }
    const Arrangement& a = k.arrangement;
    switch (a.kind) {
      case Arrangement::Kind::kScattered: {
        const Layout layout = b.layout;
        if (a.radius) {
          b.layout.r_min = a.radius->lo;
          b.layout.r_max = a.radius->hi;
        }
        if (a.bearing)
          b.layout.bearing = *a.bearing;
        for (std::size_t j = 0; j < names.size(); ++j)
          b.place(make_body(b.rng, k, names[j], balanced, j), k.type, nullptr,
                  a.clearance.value_or(-1.0));
        b.layout = layout;
        break;
      }
      case Arrangement::Kind::kTowers: {
        std::vector<Body> bodies;
        for (std::size_t j = 0; j < names.size(); ++j)
          bodies.push_back(make_body(b.rng, k, names[j], balanced, j));
        if (!bodies.empty())
          b.towers(std::move(bodies), k.type, a.height);
        break;
      }
      case Arrangement::Kind::kInside:
        for (std::size_t j = 0; j < names.size(); ++j)
          b.place_inside(make_body(b.rng, k, names[j], balanced, j), k.type, a.fixture);
        break;
    }
  }
  for (const GoalTemplate& t : d.goal) {
    const std::vector<std::string>& of = objects.at(t.of);
    switch (t.kind) {
      case GoalTemplate::Kind::kEach:
        for (const std::string& o : of)
          b.goal(t.atom[0], bind(t.atom, o));
        break;
      case GoalTemplate::Kind::kTower:
        if (!of.empty() && t.base)
          b.goal((*t.base)[0], bind(*t.base, of.front()));
        for (std::size_t i = 1; i < of.size(); ++i)
          b.goal("on", {of[i], of[i - 1]});
        break;
      case GoalTemplate::Kind::kByProperty:
        for (const std::string& o : of) {
          const Body& body = b.p.scene.bodies[static_cast<std::size_t>(b.p.scene.find_body(o))];
          const double v = body.properties.at(t.property);
          for (const auto& [value, atom] : t.cases)
            if (value == v)
              b.goal(atom[0], bind(atom, o));
        }
        break;
    }
  }
  // A goal atom naming a fixture absent at this count (one present only beyond nine objects).
  for (const tamp::NamedAtom& g : b.p.goal) {
    for (const std::string& arg : g.args) {
      if (b.p.scene.find_body(arg) < 0 && b.p.scene.find_fixture(arg) < 0)
        throw InputError(fmt::format("{}: the goal names '{}', which is not there at {} objects",
                                     field(d, "goal"), arg, n));
    }
  }
  return b.p;
}

}  // namespace di::tasks

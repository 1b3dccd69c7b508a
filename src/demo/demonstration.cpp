#include "demo/demonstration.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "demo/fields.h"
#include "motion/skills.h"
#include "tamp/vocabulary.h"
#include "world/scene_io.h"
#include "world/state.h"

namespace di::demo {

namespace {

constexpr int kFormatVersion = 1;

using field::fail;
using field::integer;
using field::member;
using field::number;
using field::text;

world::Pose pose(const Json& j, const std::string& where) {
  const Json& p = member(j, "position", where);
  const Json& q = member(j, "quaternion", where);
  const Eigen::Vector3d t = vec3_from_json(p, where + ".position");
  if (!q.is_array() || q.size() != 4)
    fail(where + ".quaternion", "expected 4 numbers [x, y, z, w]");
  const std::string w = where + ".quaternion";
  Eigen::Quaterniond quat(number(q[3], w + "[3]"), number(q[0], w + "[0]"), number(q[1], w + "[1]"),
                          number(q[2], w + "[2]"));
  if (quat.norm() < 1e-6)
    fail(w, "not a rotation (zero quaternion)");
  world::Pose out = world::Pose::Identity();
  out.linear() = quat.normalized().toRotationMatrix();
  out.translation() = t;
  return out;
}

world::Body body_of(const DemoObject& o) {
  world::Body b;
  b.name = o.name;
  b.kind = *world::body_kind_from_string(o.shape);
  b.extents = o.size;
  return b;
}

// The body the closed gripper holds: between the fingers, closed to about its width.
std::optional<int> held_body(const world::Scene& s, const world::Robot& robot) {
  const world::Pose tcp = world::tcp_world(s, robot, s.robot.joints);
  std::optional<int> best;
  double best_d = 1e9;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const world::Body& b = s.bodies[i];
    const Eigen::Vector3d local = tcp.inverse() * b.pose.translation();
    const bool between = std::hypot(local.x(), local.y()) < 0.02 && local.z() > -0.01 &&
                         local.z() < b.height() / 2 + 0.03;
    const bool closed = gripper_closed_on(s.robot.gripper, b.extents);
    const double d = local.norm();
    if (between && closed && d < best_d) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

Json slack_to_json(const tamp::Slack& s) {
  return {{"distance", s.distance}, {"angle", s.angle}, {"fraction", s.fraction}};
}

tamp::Slack slack_from_json(const Json& j, const std::string& where) {
  tamp::Slack s;
  s.distance = number(member(j, "distance", where), where + ".distance");
  s.angle = number(member(j, "angle", where), where + ".angle");
  s.fraction = number(member(j, "fraction", where), where + ".fraction");
  if (s.distance < 0 || s.angle < 0 || s.fraction < 0 || s.fraction >= 1)
    fail(where, "margins must not be negative (and the fraction below 1)");
  return s;
}

}  // namespace

bool gripper_closed_on(double width, const Eigen::Vector3d& extents, double margin) {
  const double across = std::min(extents.x(), extents.y());
  const double wide = std::max(extents.x(), extents.y());
  return width <= wide + 0.003 + margin && width >= across - 0.01 - margin;
}

std::vector<ObjectDecl> Demonstration::declarations() const {
  std::vector<ObjectDecl> out;
  for (const DemoObject& o : objects)
    out.push_back({o.name, o.type});
  return out;
}

int Demonstration::movable_count() const {
  int n = 0;
  for (const DemoObject& o : objects)
    n += o.fixture ? 0 : 1;
  return n;
}

Demonstration record_demonstration(const tamp::TampProblem& problem,
                                   const tamp::SolveResult& solved, const world::Robot& robot,
                                   int frames_per_action) {
  Demonstration d;
  d.task = problem.task;
  d.setting = problem.scene;
  d.setting.bodies.clear();
  d.setting.robot.attached.reset();
  std::vector<std::string> movable;
  for (const ObjectDecl& o : problem.objects) {
    const int b = problem.scene.find_body(o.name);
    if (b < 0)
      continue;
    const world::Body& body = problem.scene.bodies[static_cast<std::size_t>(b)];
    d.objects.push_back(
        {o.name, o.type, false, std::string(world::to_string(body.kind)), body.extents});
    movable.push_back(o.name);
  }
  for (const ObjectDecl& o : problem.objects) {
    const int f = problem.scene.find_fixture(o.name);
    if (f < 0)
      continue;
    const world::Fixture& fx = problem.scene.fixtures[static_cast<std::size_t>(f)];
    d.objects.push_back({o.name, o.type, true, std::string(world::to_string(fx.kind)), fx.extents});
  }
  auto add_frame = [&](const world::Scene& s) {
    Frame fr;
    fr.time = d.frames.empty() ? 0.0 : d.frames.back().time + 0.1;
    for (const std::string& name : movable) {
      const world::Body& b = s.bodies[static_cast<std::size_t>(s.find_body(name))];
      fr.poses.push_back(b.pose);
      fr.properties.push_back(b.properties);
    }
    fr.joints = s.robot.joints;
    fr.gripper = s.robot.gripper;
    d.frames.push_back(std::move(fr));
  };
  add_frame(problem.scene);
  for (const tamp::ExecutedStep& step : solved.steps) {
    const std::vector<world::Scene> frames = motion::trajectory_frames(
        step.before, step.trajectory, robot, std::max(2, frames_per_action));
    ActionSegment seg{step.action, step.args, static_cast<int>(d.frames.size()) - 1, 0};
    for (std::size_t k = 1; k < frames.size(); ++k)
      add_frame(frames[k]);
    seg.last = static_cast<int>(d.frames.size()) - 1;
    d.actions.push_back(std::move(seg));
  }
  return d;
}

Json demonstration_to_json(const Demonstration& d) {
  Json objects = Json::array();
  for (const DemoObject& o : d.objects) {
    objects.push_back({{"name", o.name},
                       {"type", o.type},
                       {"fixture", o.fixture},
                       {"shape", o.shape},
                       {"size", {o.size.x(), o.size.y(), o.size.z()}}});
  }
  std::vector<const DemoObject*> movable;
  for (const DemoObject& o : d.objects)
    if (!o.fixture)
      movable.push_back(&o);
  Json frames = Json::array();
  for (const Frame& f : d.frames) {
    Json objs = Json::object();
    for (std::size_t i = 0; i < movable.size(); ++i) {
      Json o = world::pose_to_json(f.poses[i]);
      o["properties"] = Json::object();
      for (const auto& [k, v] : f.properties[i])
        o["properties"][k] = v;
      objs[movable[i]->name] = o;
    }
    Json robot = {{"joints", std::vector<double>(f.joints.data(), f.joints.data() + 7)},
                  {"gripper", f.gripper}};
    if (f.held) {
      robot["held"] =
          *f.held < 0 ? Json(nullptr) : Json(movable[static_cast<std::size_t>(*f.held)]->name);
    }
    frames.push_back({{"time", f.time}, {"objects", objs}, {"robot", robot}});
  }
  Json actions = Json::array();
  for (const ActionSegment& a : d.actions) {
    actions.push_back({{"name", a.action}, {"args", a.args}, {"first", a.first}, {"last", a.last}});
  }
  Json out = {{"format", format_tag("demonstration", kFormatVersion)},
              {"task", d.task},
              {"objects", objects},
              {"setting", world::scene_to_json(d.setting)},
              {"frames", frames},
              {"actions", actions}};
  if (d.hysteresis)
    out["hysteresis"] = slack_to_json(*d.hysteresis);
  return out;
}

ActionSegment action_segment_from_json(const Json& j, const std::string& w) {
  ActionSegment a;
  a.action = text(member(j, "name", w), w + ".name");
  const Json& args = member(j, "args", w);
  if (!args.is_array())
    fail(w + ".args", "expected an array of object names");
  for (std::size_t k = 0; k < args.size(); ++k)
    a.args.push_back(text(args[k], fmt::format("{}.args[{}]", w, k)));
  a.first = integer(member(j, "first", w), w + ".first");
  a.last = integer(member(j, "last", w), w + ".last");
  return a;
}

void check_action(const ActionSegment& a, std::span<const DemoObject> objects, int frames,
                  int previous_last, const std::string& w) {
  const tamp::Vocabulary& v = tamp::Vocabulary::standard();
  const auto id = v.signature().find_action(a.action);
  if (!id)
    fail(w + ".name", fmt::format("unknown action '{}'", a.action));
  const auto& types = v.signature().actions[static_cast<std::size_t>(*id)].parameter_types;
  if (a.args.size() != types.size()) {
    fail(w + ".args",
         fmt::format("'{}' takes {} argument(s), got {}", a.action, types.size(), a.args.size()));
  }
  for (std::size_t k = 0; k < a.args.size(); ++k) {
    const std::string& name = a.args[k];
    const auto it = std::find_if(objects.begin(), objects.end(),
                                 [&](const DemoObject& o) { return o.name == name; });
    if (it == objects.end())
      fail(fmt::format("{}.args[{}]", w, k), fmt::format("unknown object '{}'", name));
    if (!v.is_a(it->type, types[k])) {
      fail(fmt::format("{}.args[{}]", w, k),
           fmt::format("'{}' is a {}, '{}' needs a {}", name, it->type, a.action, types[k]));
    }
  }
  if (a.first < 0 || a.last >= frames) {
    fail(w, fmt::format("segment [{}, {}] is out of range (frames 0 to {})", a.first, a.last,
                        frames - 1));
  }
  if (a.first > a.last)
    fail(w, fmt::format("segment [{}, {}] ends before it starts", a.first, a.last));
  if (a.first < previous_last) {
    fail(w, fmt::format("segment [{}, {}] starts before the previous one ends (frame {})", a.first,
                        a.last, previous_last));
  }
}

Demonstration demonstration_from_json(const Json& json, const std::string& source) {
  check_format(json, "demonstration", kFormatVersion, source);
  const tamp::Vocabulary& v = tamp::Vocabulary::standard();
  Demonstration d;
  if (json.contains("task") && json["task"].is_string())
    d.task = json["task"].get<std::string>();
  d.setting = world::scene_from_json(member(json, "setting", source), source + ": setting");
  d.setting.bodies.clear();
  const Json& objects = member(json, "objects", source);
  if (!objects.is_array() || objects.empty())
    fail(source + ": objects", "expected a non-empty array");
  std::set<std::string> names;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string w = fmt::format("{}: objects[{}]", source, i);
    DemoObject o;
    o.name = text(member(objects[i], "name", w), w + ".name");
    if (!names.insert(o.name).second)
      fail(w, fmt::format("object '{}' declared twice", o.name));
    o.type = text(member(objects[i], "type", w), w + ".type");
    if (!v.signature().types.find_type(o.type)) {
      fail(w + ".type", fmt::format("'{}' is not a type of the vocabulary", o.type));
    }
    o.fixture = objects[i].value("fixture", false);
    o.shape = text(member(objects[i], "shape", w), w + ".shape");
    o.size = vec3_from_json(member(objects[i], "size", w), w + ".size");
    if ((o.size.array() < 0).any())
      fail(w + ".size", "extents must not be negative");
    if (o.fixture) {
      if (d.setting.find_fixture(o.name) < 0) {
        fail(w, fmt::format("fixture '{}' is not in the setting", o.name));
      }
    } else {
      if (!world::body_kind_from_string(o.shape)) {
        fail(w + ".shape", fmt::format("unknown shape '{}' (box, cylinder or disc)", o.shape));
      }
      if ((o.size.array() <= 0).any())
        fail(w + ".size", "extents must be positive");
    }
    d.objects.push_back(std::move(o));
  }
  std::vector<const DemoObject*> movable;
  for (const DemoObject& o : d.objects)
    if (!o.fixture)
      movable.push_back(&o);
  const Json& frames = member(json, "frames", source);
  if (!frames.is_array() || frames.empty())
    fail(source + ": frames", "expected a non-empty array");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const std::string w = fmt::format("{}: frames[{}]", source, k);
    Frame f;
    f.time = number(member(frames[k], "time", w), w + ".time");
    if (!d.frames.empty() && f.time < d.frames.back().time)
      fail(w + ".time", "time goes backwards");
    const Json& objs = member(frames[k], "objects", w);
    for (const DemoObject* o : movable) {
      const std::string wo = w + ".objects." + o->name;
      if (!objs.is_object() || !objs.contains(o->name))
        fail(wo, "missing pose of a declared object");
      f.poses.push_back(pose(objs[o->name], wo));
      world::Properties props;
      if (objs[o->name].contains("properties")) {
        const Json& p = objs[o->name]["properties"];
        if (!p.is_object())
          fail(wo + ".properties", "expected an object");
        for (const auto& [key, value] : p.items())
          props[key] = number(value, wo + ".properties." + key);
      }
      f.properties.push_back(std::move(props));
    }
    for (const auto& [key, value] : objs.items()) {
      if (!names.contains(key))
        fail(w + ".objects", fmt::format("unknown object '{}'", key));
    }
    const Json& robot = member(frames[k], "robot", w);
    const Json& joints = member(robot, "joints", w + ".robot");
    if (!joints.is_array() || joints.size() != 7)
      fail(w + ".robot.joints", "expected 7 numbers");
    for (int j = 0; j < 7; ++j) {
      f.joints[j] =
          number(joints[static_cast<std::size_t>(j)], fmt::format("{}.robot.joints[{}]", w, j));
    }
    f.gripper = number(member(robot, "gripper", w + ".robot"), w + ".robot.gripper");
    if (f.gripper < 0)
      fail(w + ".robot.gripper", "negative gripper width");
    if (robot.contains("held")) {
      const Json& h = robot["held"];
      if (h.is_null()) {
        f.held = -1;
      } else {
        const std::string name = text(h, w + ".robot.held");
        const auto it = std::find_if(movable.begin(), movable.end(),
                                     [&](const DemoObject* o) { return o->name == name; });
        if (it == movable.end())
          fail(w + ".robot.held", fmt::format("'{}' is not a movable object", name));
        f.held = static_cast<int>(it - movable.begin());
      }
    }
    d.frames.push_back(std::move(f));
  }
  if (json.contains("hysteresis"))
    d.hysteresis = slack_from_json(json["hysteresis"], source + ": hysteresis");
  const Json& actions = member(json, "actions", source);
  if (!actions.is_array())
    fail(source + ": actions", "expected an array");
  int previous_last = 0;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const std::string w = fmt::format("{}: actions[{}]", source, i);
    ActionSegment a = action_segment_from_json(actions[i], w);
    check_action(a, d.objects, static_cast<int>(d.frames.size()), previous_last, w);
    previous_last = a.last;
    d.actions.push_back(std::move(a));
  }
  return d;
}

Demonstration load_demonstration(const std::string& path) {
  return demonstration_from_json(read_json_file(path), path);
}

void save_demonstration(const Demonstration& d, const std::string& path) {
  write_json_file(path, demonstration_to_json(d));
}

namespace {

// Sets a scene built by scene_at for `d` to another frame of it (no allocation per frame).
void set_frame(world::Scene& s, const Demonstration& d, int frame, const world::Robot& robot) {
  const Frame& f = d.frames.at(static_cast<std::size_t>(frame));
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    s.bodies[k].pose = f.poses[k];
    s.bodies[k].properties = f.properties[k];
  }
  s.robot.joints = f.joints;
  s.robot.gripper = f.gripper;
  s.robot.attached.reset();
  if (f.held) {
    if (*f.held >= 0)
      world::attach(s, robot, *f.held);
  } else if (const auto held = held_body(s, robot)) {
    world::attach(s, robot, *held);
  }
}

}  // namespace

world::Scene scene_at(const Demonstration& d, int frame, const world::Robot& robot) {
  world::Scene s = d.setting;
  s.bodies.clear();
  for (const DemoObject& o : d.objects)
    if (!o.fixture)
      s.bodies.push_back(body_of(o));
  set_frame(s, d, frame, robot);
  return s;
}

LogicalState hysteresis_step(const LogicalState& previous, const LogicalState& strict,
                             const LogicalState& lenient) {
  LogicalState out = strict;
  for (const NamedAtom& a : previous)
    if (lenient.contains(a))
      out.insert(a);
  return out;
}

StateSequence::StateSequence(std::vector<NamedAtom> atoms, int frames)
    : atoms_(std::move(atoms)),
      frames_(frames),
      bits_(static_cast<std::size_t>(frames) * atoms_.size(), 0) {}

LogicalState StateSequence::at(int frame) const {
  LogicalState out;
  for (std::size_t i = 0; i < atoms_.size(); ++i)
    if (holds(frame, i))
      out.insert(atoms_[i]);
  return out;
}

StateSequence logical_states(const Demonstration& d, const world::Robot& robot,
                             std::span<const std::string> only) {
  const tamp::Vocabulary& v = tamp::Vocabulary::standard();
  const int n = static_cast<int>(d.frames.size());
  const std::vector<ObjectDecl> objects = d.declarations();
  world::Scene s = scene_at(d, 0, robot);
  const std::vector<tamp::GroundAtom> ground = v.ground_atoms(s, objects, only);
  std::vector<NamedAtom> names;
  for (const tamp::GroundAtom& g : ground)
    names.push_back(g.atom);
  StateSequence out(std::move(names), n);
  const tamp::Slack plain{};
  for (int k = 0; k < n; ++k) {
    if (k > 0)
      set_frame(s, d, k, robot);
    for (std::size_t i = 0; i < ground.size(); ++i) {
      const tamp::GroundAtom& g = ground[i];
      bool value;
      if (!d.hysteresis || k == 0) {
        value = v.holds(g.predicate, s, g.args, plain);
      } else {
        // Gained under the strict classifiers, kept under the lenient ones.
        value = v.holds(g.predicate, s, g.args, -*d.hysteresis) ||
                (out.holds(k - 1, i) && v.holds(g.predicate, s, g.args, *d.hysteresis));
      }
      out.set(k, i, value);
    }
  }
  return out;
}

LogicalTrajectory logical_trajectory(const Demonstration& d, const world::Robot& robot,
                                     std::span<const std::string> only) {
  const tamp::Vocabulary& v = tamp::Vocabulary::standard();
  LogicalTrajectory t;
  t.objects = d.declarations();
  StateSequence filtered;
  if (d.hysteresis)
    filtered = logical_states(d, robot, only);
  auto state = [&](int frame) {
    if (d.hysteresis)
      return filtered.at(frame);
    return v.abstract(scene_at(d, frame, robot), t.objects, only);
  };
  t.initial = state(0);
  for (const ActionSegment& a : d.actions) {
    t.steps.push_back({a.action, a.args, state(a.first), state(a.last)});
  }
  t.final = state(static_cast<int>(d.frames.size()) - 1);
  return t;
}

LogicalTrajectory logical_trajectory(const Demonstration& d) {
  return logical_trajectory(d, world::Robot::panda());
}

}  // namespace di::demo

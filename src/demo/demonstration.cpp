#include "demo/demonstration.h"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "demo/fields.h"
#include "motion/skills.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "world/scene_io.h"
#include "world/state.h"

namespace di::demo {

namespace {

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

void check_robot_configurations(const Demonstration& d, const world::Robot& robot,
                                const std::string& source) {
  robot.check_configuration(d.setting.robot.joints, d.setting.robot.gripper,
                            source + ": setting.robot");
  for (std::size_t k = 0; k < d.frames.size(); ++k) {
    robot.check_configuration(d.frames[k].joints, d.frames[k].gripper,
                              fmt::format("{}: frames[{}].robot", source, k));
  }
}

Demonstration load_demonstration(const std::string& path, const world::Robot& robot) {
  Demonstration d = demonstration_from_json(read_json_file(path), path);
  check_robot_configurations(d, robot, path);
  return d;
}

void save_demonstration(const Demonstration& d, const std::string& path) {
  // What is written is what load_demonstration will read: checked with the same checks first.
  write_json_file_checked(path, demonstration_to_json(d), "demonstration", [&](const Json& j) {
    check_robot_configurations(demonstration_from_json(j, path), world::Robot::panda(), path);
  });
}

Demonstration load_demonstration(const std::string& path) {
  return load_demonstration(path, world::Robot::panda());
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

StateSequence logical_states(const tamp::Vocabulary& v, const Demonstration& d,
                             const world::Robot& robot, std::span<const std::string> only) {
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

LogicalTrajectory logical_trajectory(const tamp::Vocabulary& v, const Demonstration& d,
                                     const world::Robot& robot, std::span<const std::string> only) {
  LogicalTrajectory t;
  t.objects = d.declarations();
  StateSequence filtered;
  if (d.hysteresis)
    filtered = logical_states(v, d, robot, only);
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

LogicalTrajectory logical_trajectory(const tamp::Vocabulary& vocabulary, const Demonstration& d) {
  return logical_trajectory(vocabulary, d, world::Robot::panda());
}

}  // namespace di::demo

#include "motion/skills.h"

#include "core/enum_names.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "motion/grasp.h"
#include "world/gripper.h"
#include "world/state.h"

namespace di::motion {

using world::Body;
using world::Pose;
using world::Scene;

namespace {

Pose raised(Pose p, double dz) {
  p.translation().z() += dz;
  return p;
}

// The lift that makes a grasped body (inflated by the margin) clear the surface it rested on.
double lift_offset(const SkillContext& c) {
  return c.options().collision.margin + 0.001;
}

// A body (not `moving`, not held) that overlaps `at` in height and comes within `clearance` of it
// in footprint.
int occupant(const Scene& s, int moving, const Body& at, double clearance) {
  for (std::size_t j = 0; j < s.bodies.size(); ++j) {
    const int i = static_cast<int>(j);
    if (i == moving || s.holding(i)) {
      continue;
    }
    const Body& o = s.bodies[j];
    if (world::footprint(o).overlaps(world::footprint(at), -clearance) &&
        world::bottom_z(o) < world::top_z(at) - 1e-4 &&
        world::top_z(o) > world::bottom_z(at) + 1e-4) {
      return i;
    }
  }
  return -1;
}

// Configurations for a pre-pose and for the target pose straight below it, the second close to the
// first so that the straight move between them is short; `ignored_at_target` (a body index, or -1)
// may be touched at the target. A pre-pose configuration can be valid while no target configuration
// near it is (the wrist folds onto the forearm): then another one is sought from a random seed.
std::optional<std::pair<JointVector, JointVector>> approach_configurations(
    SkillContext& c, world::CollisionChecker& checker, const Scene& s, const Pose& pre,
    const Pose& target, int ignored_at_target) {
  for (int attempt = 0; attempt < c.options().pre_pose_attempts; ++attempt) {
    if (ignored_at_target >= 0) {
      checker.set_ignored(ignored_at_target, false);
    }
    const JointVector seed =
        attempt == 0 ? s.robot.joints : c.robot().random_configuration(c.rng());
    const auto q_pre = solve_ik(c, checker, s, pre, seed, nullptr, c.options().ik.restarts);
    if (!q_pre) {
      return std::nullopt;
    }
    if (ignored_at_target >= 0) {
      checker.set_ignored(ignored_at_target, true);
    }
    if (const auto q_target = solve_ik(c, checker, s, target, *q_pre, &*q_pre, 4)) {
      return std::pair{*q_pre, *q_target};
    }
  }
  return std::nullopt;
}

// When the straight joint-space motion from where the arm is to `goal` is blocked (it sways
// sideways on its way down or up, and a neighbour is near), the same move made straight in space:
// the tool centre point from `from` to `to` in steps of kCartesianStep, each step's configuration
// found by IK from the previous one (no random restarts, so no random numbers are drawn), each
// short joint segment checked densely. The moves of a straight descent are what grasp_blocker
// (motion/grasp.h) checks the hand along. False when a step has no configuration near the last
// or is blocked itself.
bool move_straight_in_space(SkillBuilder& b, const Pose& from, const Pose& to,
                            const std::string& label, std::span<const int> ignored) {
  SkillContext& c = b.context();
  const double length = (to.translation() - from.translation()).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kCartesianStep)));
  for (int k = 1; k <= steps; ++k) {
    Pose at = from;
    at.translation() += (static_cast<double>(k) / steps) * (to.translation() - from.translation());
    const Scene& now = b.scene();
    world::CollisionChecker& checker = c.checker_for(now);
    for (const int i : ignored) {
      checker.set_ignored(i, true);
    }
    const auto q = solve_ik(c, checker, now, at, now.robot.joints, &now.robot.joints, 0);
    if (!q || !b.move_straight(*q, label, ignored)) {
      return false;
    }
  }
  return true;
}

// Puts the held body at one of `targets` (final resting poses), trying them in order.
struct Placement {
  Pose final_pose;    // where the body comes to rest
  double drop = 0.0;  // released this high above it (over a container's walls) and falls
};

// Whether a placement must keep every body graspable from above (grasp_blocker) that was so
// before: required where the skill chooses the spot among many (on the table), preferred where
// the spot is given or the room is short (on a body, in a container: the other targets are tried
// first, then these as a last resort, so that a full bin still takes one more item).
enum class KeepGraspable { kRequired, kPreferred };

SkillResult place_at(const Scene& scene, const std::vector<Placement>& targets, SkillContext& c,
                     const std::string& what, KeepGraspable keep) {
  SkillBuilder b(scene, c);
  if (!scene.robot.attached) {
    return b.fail(Failure::NotHolding, fmt::format("cannot place {}: the gripper is empty", what));
  }
  const int index = scene.robot.attached->body;
  const Body& held = scene.bodies[static_cast<std::size_t>(index)];
  const Pose tcp_to_body = scene.robot.attached->tcp_to_body;
  const double held_width = scene.robot.gripper;
  const double open = grasp_opening(c, held_width);
  Failure failure = Failure::NoIk;
  std::string reason = fmt::format("no collision-free configuration puts {} {}", held.name, what);
  int occupied = 0;
  // The motion of one placement, or nullopt (with failure and reason updated) when it fails.
  const auto place = [&](const Placement& placement) -> std::optional<SkillResult> {
    const Pose& target = placement.final_pose;
    const Pose tcp = raised(target, lift_offset(c) + placement.drop) * tcp_to_body.inverse();
    const Pose pre = raised(tcp, c.options().approach_height);
    world::CollisionChecker& checker = c.checker_for(scene);
    const auto q = approach_configurations(c, checker, scene, pre, tcp, -1);
    if (!q) {
      return std::nullopt;
    }
    const auto& [q_pre, q_place] = *q;
    SkillBuilder attempt(b);
    if (!attempt.move_to(q_pre, "transfer")) {
      failure = Failure::NoPath;
      reason = fmt::format("no path to above the target {}: {}", what, attempt.last_problem());
      return std::nullopt;
    }
    if (!attempt.move_straight(q_place, "lower")) {
      failure = Failure::NoPath;
      reason = fmt::format("cannot lower {} {}: {}", held.name, what, attempt.last_problem());
      return std::nullopt;
    }
    attempt.release(target, open);
    const int ignored[] = {index};
    if (!attempt.move_straight(q_pre, "retreat", ignored)) {
      failure = Failure::NoPath;
      reason =
          fmt::format("cannot retreat after placing {}: {}", held.name, attempt.last_problem());
      return std::nullopt;
    }
    return attempt.succeed();
  };
  std::vector<const Placement*> last_resort;
  for (const Placement& placement : targets) {
    Body at = held;
    at.pose = placement.final_pose;
    // A body set down within the collision margin of another could not be lifted again.
    const double clearance = c.options().collision.margin + 0.002;
    if (const int o = occupant(scene, index, at, clearance); o >= 0) {
      ++occupied;
      reason = fmt::format("the target {} is occupied by {}", what,
                           scene.bodies[static_cast<std::size_t>(o)].name);
      continue;
    }
    Scene after = scene;
    world::detach(after);
    after.bodies[static_cast<std::size_t>(index)].pose = placement.final_pose;
    if (const auto blocks = placement_blocks_grasp(c, scene, after, index)) {
      if (keep == KeepGraspable::kPreferred) {
        last_resort.push_back(&placement);
      } else {
        ++occupied;
        reason =
            fmt::format("putting {} {} would leave it too close: {}", held.name, what, *blocks);
      }
      continue;
    }
    if (auto done = place(placement)) {
      return std::move(*done);
    }
  }
  for (const Placement* placement : last_resort) {
    if (auto done = place(*placement)) {
      return std::move(*done);
    }
  }
  if (occupied == static_cast<int>(targets.size()) && occupied > 0) {
    failure = Failure::TargetOccupied;
  }
  return b.fail(failure, reason);
}

// Upright resting pose of a body with its centre above (x, y) and its bottom at height z.
Pose resting_pose(const Body& b, double x, double y, double bottom, double yaw) {
  return world::make_pose(x, y, bottom + b.height() / 2, yaw);
}

// Yaws under which a body looks the same (boxes: half turns, quarter turns when square; round
// bodies: any, so a few).
std::vector<double> yaw_variants(const Body& b, double yaw, bool quarter_turns) {
  if (b.kind != Body::Kind::Box) {
    return alternating_yaws(yaw, 8);
  }
  std::vector<double> out;
  const bool square = std::abs(b.extents.x() - b.extents.y()) < 1e-6;
  const int n = quarter_turns || square ? 4 : 2;
  for (int k = 0; k < n; ++k) {
    out.push_back(yaw + k * 2 * std::numbers::pi / n);
  }
  return out;
}

}  // namespace

namespace {

constexpr EnumName<Failure> kFailureNames[] = {{Failure::None, "none"},
                                               {Failure::BadRequest, "bad request"},
                                               {Failure::NotHolding, "not holding"},
                                               {Failure::AlreadyHolding, "already holding"},
                                               {Failure::Covered, "covered"},
                                               {Failure::NoGrasp, "no grasp"},
                                               {Failure::NoIk, "no ik"},
                                               {Failure::NoPath, "no path"},
                                               {Failure::TargetOccupied, "target occupied"}};

}  // namespace

std::string_view to_string(Failure f) {
  return enum_name<Failure>(kFailureNames, f);
}

void Trajectory::append(const Trajectory& other) {
  segments.insert(segments.end(), other.segments.begin(), other.segments.end());
}

std::size_t Trajectory::waypoint_count() const {
  std::size_t n = 0;
  for (const auto& s : segments) {
    n += s.path.size();
  }
  return n;
}

SkillContext::SkillContext(const world::Robot& robot, MotionPlanner& planner, Rng& rng,
                           SkillOptions options)
    : robot_(robot), planner_(planner), rng_(rng), options_(options) {}

world::CollisionChecker& SkillContext::checker_for(const Scene& scene) {
  if (!checker_) {
    checker_.emplace(robot_, scene, options_.collision);
  } else {
    checker_->set_scene(scene);
  }
  return *checker_;
}

SkillBuilder::SkillBuilder(const Scene& start, SkillContext& context)
    : start_(start),
      scene_(start),
      context_(context),
      queries_at_start_(context.planner().stats().queries) {}

bool SkillBuilder::move_to(const JointVector& goal, std::string label) {
  world::CollisionChecker& checker = context_.checker_for(scene_);
  MotionResult r = context_.planner().plan(checker, scene_.robot.joints, goal, context_.rng());
  if (!r.ok()) {
    problem_ = r.detail;
    return false;
  }
  TrajectorySegment seg;
  seg.kind = TrajectorySegment::Kind::Move;
  seg.label = std::move(label);
  seg.path = std::move(r.path);
  seg.gripper = scene_.robot.gripper;
  seg.body = scene_.robot.attached ? scene_.robot.attached->body : -1;
  trajectory_.segments.push_back(std::move(seg));
  world::set_joints(scene_, context_.robot(), goal);
  return true;
}

bool SkillBuilder::move_straight(const JointVector& goal, std::string label,
                                 std::span<const int> ignored) {
  world::CollisionChecker& checker = context_.checker_for(scene_);
  for (int i : ignored) {
    checker.set_ignored(i, true);
  }
  const bool ok =
      check_segment(checker, scene_.robot.joints, goal, context_.planner().options().check_step);
  if (!ok) {
    const int n =
        segment_steps(checker, scene_.robot.joints, goal, context_.planner().options().check_step);
    // Name what is hit, for the reason.
    for (int k = 0; k <= n; ++k) {
      const JointVector q =
          scene_.robot.joints + (static_cast<double>(k) / n) * (goal - scene_.robot.joints);
      if (auto c = checker.first_contact(q)) {
        problem_ = fmt::format("{} collides with {}", c->first, c->second);
        break;
      }
    }
    return false;
  }
  TrajectorySegment seg;
  seg.kind = TrajectorySegment::Kind::Move;
  seg.label = std::move(label);
  seg.path = {scene_.robot.joints, goal};
  seg.ignored.assign(ignored.begin(), ignored.end());
  seg.gripper = scene_.robot.gripper;
  seg.body = scene_.robot.attached ? scene_.robot.attached->body : -1;
  trajectory_.segments.push_back(std::move(seg));
  world::set_joints(scene_, context_.robot(), goal);
  return true;
}

void SkillBuilder::grasp(int body, double width, double lift) {
  scene_.robot.gripper = width;
  Body& b = scene_.bodies.at(static_cast<std::size_t>(body));
  b.pose = raised(b.pose, lift);
  world::attach(scene_, context_.robot(), body);
  TrajectorySegment seg;
  seg.kind = TrajectorySegment::Kind::Grasp;
  seg.label = "grasp";
  seg.gripper = width;
  seg.body = body;
  seg.body_pose = b.pose;
  trajectory_.segments.push_back(std::move(seg));
}

void SkillBuilder::release(const Pose& final_pose, double width) {
  TrajectorySegment seg;
  seg.kind = TrajectorySegment::Kind::Release;
  seg.label = "release";
  seg.gripper = width;
  seg.body = scene_.robot.attached ? scene_.robot.attached->body : -1;
  seg.body_pose = final_pose;
  if (seg.body >= 0) {
    scene_.bodies[static_cast<std::size_t>(seg.body)].pose = final_pose;
  }
  world::detach(scene_);
  scene_.robot.gripper = width;
  trajectory_.segments.push_back(std::move(seg));
}

void SkillBuilder::set_gripper(double width, std::string label) {
  scene_.robot.gripper = width;
  TrajectorySegment seg;
  seg.kind = TrajectorySegment::Kind::Release;
  seg.label = std::move(label);
  seg.gripper = width;
  seg.body = -1;
  trajectory_.segments.push_back(std::move(seg));
}

void SkillBuilder::set_property(int body, const std::string& name, double value,
                                std::string label) {
  scene_.bodies.at(static_cast<std::size_t>(body)).properties[name] = value;
  TrajectorySegment seg;
  seg.kind = TrajectorySegment::Kind::Effect;
  seg.label = std::move(label);
  seg.gripper = scene_.robot.gripper;
  seg.body = body;
  seg.property = name;
  seg.value = value;
  trajectory_.segments.push_back(std::move(seg));
}

SkillResult SkillBuilder::succeed() {
  SkillResult r;
  r.trajectory = trajectory_;
  r.scene = scene_;
  r.queries = context_.planner().stats().queries - queries_at_start_;
  r.milliseconds = clock_.milliseconds();
  return r;
}

SkillResult SkillBuilder::fail(Failure failure, std::string reason) {
  SkillResult r;
  r.failure = failure;
  r.reason = std::move(reason);
  r.scene = start_;
  r.queries = context_.planner().stats().queries - queries_at_start_;
  r.milliseconds = clock_.milliseconds();
  return r;
}

SkillResult pick(const Scene& scene, std::string_view name, SkillContext& c) {
  SkillBuilder b(scene, c);
  if (scene.robot.attached) {
    return b.fail(
        Failure::AlreadyHolding,
        fmt::format("cannot pick {}: already holding {}", name,
                    scene.bodies[static_cast<std::size_t>(scene.robot.attached->body)].name));
  }
  const int index = scene.find_body(name);
  if (index < 0) {
    return b.fail(Failure::BadRequest, fmt::format("cannot pick {}: no such body", name));
  }
  if (const auto on = world::bodies_on(scene, index); !on.empty()) {
    return b.fail(Failure::Covered,
                  fmt::format("cannot pick {}: it is covered by {}", name,
                              scene.bodies[static_cast<std::size_t>(on[0])].name));
  }
  const std::vector<Grasp> grasps = top_grasps(scene, index, c);
  if (grasps.empty()) {
    return b.fail(Failure::NoGrasp,
                  fmt::format("cannot pick {}: it is wider than the gripper opens", name));
  }
  Scene open = scene;
  Failure failure = Failure::NoIk;
  std::string reason = fmt::format("cannot pick {}: no collision-free grasp configuration", name);
  for (const Grasp& g : grasps) {
    open.robot.gripper = grasp_opening(c, g.width);
    world::CollisionChecker& checker = c.checker_for(open);
    const Pose pre = raised(g.tcp, c.options().approach_height);
    const auto q = approach_configurations(c, checker, open, pre, g.tcp, index);
    if (!q) {
      continue;
    }
    const auto& [q_pre, q_grasp] = *q;
    SkillBuilder attempt(b);
    // The descent is checked with the opening the grasp configurations were found for.
    if (scene.robot.gripper != open.robot.gripper) {
      attempt.set_gripper(open.robot.gripper, "open");
    }
    if (!attempt.move_to(q_pre, "approach")) {
      failure = Failure::NoPath;
      reason =
          fmt::format("cannot pick {}: no path to the pre-grasp: {}", name, attempt.last_problem());
      continue;
    }
    const int ignored[] = {index};
    // A failed move leaves the attempt where it was (above the grasp), to go on from.
    if (!attempt.move_straight(q_grasp, "descend", ignored)) {
      const std::string blocked = attempt.last_problem();
      if (!move_straight_in_space(attempt, pre, g.tcp, "descend", ignored)) {
        failure = Failure::NoPath;
        reason = fmt::format("cannot pick {}: cannot descend: {}", name, blocked);
        continue;
      }
    }
    const Pose grasped = world::tcp_world(attempt.scene(), c.robot(), attempt.scene().robot.joints);
    attempt.grasp(index, g.width, lift_offset(c));
    if (!attempt.move_straight(q_pre, "lift")) {
      const std::string blocked = attempt.last_problem();
      if (!move_straight_in_space(attempt, grasped, raised(grasped, c.options().approach_height),
                                  "lift", {})) {
        failure = Failure::NoPath;
        reason = fmt::format("cannot pick {}: cannot lift: {}", name, blocked);
        continue;
      }
    }
    return attempt.succeed();
  }
  return b.fail(failure, reason);
}

SkillResult place_on_table(const Scene& scene, double x, double y, double yaw, SkillContext& c) {
  if (!scene.robot.attached) {
    return SkillBuilder(scene, c).fail(Failure::NotHolding, "cannot place: the gripper is empty");
  }
  const Body& held = scene.bodies[static_cast<std::size_t>(scene.robot.attached->body)];
  std::vector<Placement> targets;
  for (double a : yaw_variants(held, yaw, false)) {
    targets.push_back({resting_pose(held, x, y, scene.table.top(), a)});
  }
  return place_at(scene, targets, c, fmt::format("on the table at ({:.3f}, {:.3f})", x, y),
                  KeepGraspable::kRequired);
}

SkillResult place_on(const Scene& scene, std::string_view support, SkillContext& c) {
  SkillBuilder b(scene, c);
  if (!scene.robot.attached) {
    return b.fail(Failure::NotHolding, "cannot place: the gripper is empty");
  }
  const int s = scene.find_body(support);
  if (s < 0 || scene.holding(s)) {
    return b.fail(Failure::BadRequest,
                  fmt::format("cannot place on {}: no such free body", support));
  }
  if (const auto on = world::bodies_on(scene, s); !on.empty()) {
    return b.fail(Failure::TargetOccupied,
                  fmt::format("cannot place on {}: {} is already on it", support,
                              scene.bodies[static_cast<std::size_t>(on[0])].name));
  }
  const Body& held = scene.bodies[static_cast<std::size_t>(scene.robot.attached->body)];
  const Body& base = scene.bodies[static_cast<std::size_t>(s)];
  std::vector<Placement> targets;
  for (double a : yaw_variants(held, world::yaw_of(base.pose), true)) {
    targets.push_back({resting_pose(held, base.pose.translation().x(), base.pose.translation().y(),
                                    world::top_z(base), a)});
  }
  return place_at(scene, targets, c, fmt::format("on {}", support), KeepGraspable::kPreferred);
}

namespace {
// Half the widest footprint of a body over its yaws: how far its centre keeps from a wall.
double container_footprint_half(const Body& body) {
  return body.kind == Body::Kind::Box ? body.extents.head<2>().norm() / 2 : body.radius();
}
}  // namespace

std::optional<ContainerRoom> container_room(const SkillContext& c, const world::Fixture& fx,
                                            const Body& body) {
  const world::PlacementRegion region = world::placement_region(fx);
  const double half = container_footprint_half(body);
  ContainerRoom out;
  out.floor = region.floor;
  out.room = region.half_extents - Eigen::Vector2d(half, half);
  if (out.room.x() < 0 || out.room.y() < 0) {
    return std::nullopt;
  }
  // Into a container the body is dropped from just above its walls, as the hand cannot reach in.
  double wall_top = 0.0;
  for (const world::PlacedShape& ps : world::fixture_geometry(fx)) {
    wall_top = std::max(wall_top, ps.origin.translation().z() + ps.shape.size.z() / 2);
  }
  out.drop = wall_top > region.floor + 1e-6 ? wall_top - region.floor + 0.01 : 0.0;
  if (out.drop > 0.0) {
    // Keep room for the open fingers between the body and the walls, so that it can be picked
    // out again (a body dropped against a wall cannot be grasped from above).
    const double widest =
        body.kind == Body::Kind::Box ? body.extents.head<2>().maxCoeff() : body.extents.x();
    // The open fingers (as thick as the robot model's) keep the collision margin.
    const double fingers =
        std::max(0.0, grasp_opening(c, widest) / 2 + world::finger_geometry(c.robot()).thickness +
                          c.options().collision.margin - half);
    out.room = (out.room - Eigen::Vector2d(fingers, fingers)).cwiseMax(0.0);
  }
  return out;
}

SkillResult place_in(const Scene& scene, std::string_view fixture, SkillContext& c) {
  SkillBuilder b(scene, c);
  if (!scene.robot.attached) {
    return b.fail(Failure::NotHolding, "cannot place: the gripper is empty");
  }
  const int f = scene.find_fixture(fixture);
  if (f < 0) {
    return b.fail(Failure::BadRequest, fmt::format("cannot place in {}: no such fixture", fixture));
  }
  const world::Fixture& fx = scene.fixtures[static_cast<std::size_t>(f)];
  const Body& held = scene.bodies[static_cast<std::size_t>(scene.robot.attached->body)];
  const std::optional<ContainerRoom> slot = container_room(c, fx, held);
  if (!slot) {
    return b.fail(Failure::BadRequest,
                  fmt::format("cannot place {} in {}: it does not fit", held.name, fixture));
  }
  const Eigen::Vector2d room = slot->room;
  const double drop = slot->drop;
  const double yaw = world::yaw_of(fx.pose);
  const auto target = [&](const Eigen::Vector2d& local, int k) -> Placement {
    const Eigen::Vector3d at = fx.pose * Eigen::Vector3d(local.x(), local.y(), slot->floor);
    return {resting_pose(held, at.x(), at.y(), at.z(), yaw + (k % 2) * std::numbers::pi / 2), drop};
  };
  std::vector<Placement> sampled;
  for (int k = 0; k < c.options().placement_candidates; ++k) {
    const Eigen::Vector2d local = k == 0 ? Eigen::Vector2d::Zero()
                                         : Eigen::Vector2d(c.rng().uniform(-room.x(), room.x()),
                                                           c.rng().uniform(-room.y(), room.y()));
    sampled.push_back(target(local, k));
  }
  const std::string where = fmt::format("in {}", fixture);
  SkillResult first = place_at(scene, sampled, c, where, KeepGraspable::kPreferred);
  if (first.ok()) {
    return first;
  }
  // Random spots miss the last holes of a crowded container (20 items on a stove): before saying
  // it is full, every spot of a grid over the room, a quarter of the body's width apart, nearest
  // the centre first. No random numbers are drawn, so a placement that sampling finds is
  // unchanged.
  const double step = std::max(0.005, container_footprint_half(held) / 2);
  const int nx = static_cast<int>(std::floor(room.x() / step));
  const int ny = static_cast<int>(std::floor(room.y() / step));
  std::vector<Eigen::Vector2d> spots;
  for (int i = -nx; i <= nx; ++i) {
    for (int j = -ny; j <= ny; ++j) {
      spots.emplace_back(i * step, j * step);
    }
  }
  std::stable_sort(spots.begin(), spots.end(),
                   [](const auto& a, const auto& o) { return a.squaredNorm() < o.squaredNorm(); });
  std::vector<Placement> grid;
  for (std::size_t k = 0; k < spots.size(); ++k) {
    grid.push_back(target(spots[k], static_cast<int>(k)));
  }
  SkillResult exhaustive = place_at(scene, grid, c, where, KeepGraspable::kPreferred);
  exhaustive.queries += first.queries;
  exhaustive.milliseconds += first.milliseconds;
  return exhaustive;
}

SkillResult retreat(const Scene& scene, SkillContext& c) {
  SkillBuilder b(scene, c);
  const Pose up =
      raised(world::tcp_world(scene, c.robot(), scene.robot.joints), c.options().approach_height);
  world::CollisionChecker& checker = c.checker_for(scene);
  const auto q = solve_ik(c, checker, scene, up, scene.robot.joints, &scene.robot.joints, 4);
  if (!q) {
    return b.fail(Failure::NoIk, "cannot retreat: no collision-free configuration above");
  }
  if (!b.move_straight(*q, "retreat")) {
    return b.fail(Failure::NoPath, "cannot retreat: " + b.last_problem());
  }
  return b.succeed();
}

SkillResult go_home(const Scene& scene, SkillContext& c) {
  SkillBuilder b(scene, c);
  if (!b.move_to(c.robot().home(), "home")) {
    return b.fail(Failure::NoPath, "cannot go home: " + b.last_problem());
  }
  return b.succeed();
}

void SkillLibrary::add(const std::string& name, SkillFunction function) {
  skills_[name] = std::move(function);
}

bool SkillLibrary::contains(std::string_view name) const {
  return skills_.contains(name);
}

std::vector<std::string> SkillLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : skills_) {
    out.push_back(k);
  }
  return out;
}

SkillResult SkillLibrary::run(std::string_view name, const Scene& scene,
                              std::span<const std::string> args, SkillContext& context) const {
  auto it = skills_.find(name);
  if (it == skills_.end()) {
    return SkillBuilder(scene, context)
        .fail(Failure::BadRequest, fmt::format("no skill '{}'", name));
  }
  return it->second(scene, args, context);
}

SkillLibrary SkillLibrary::standard() {
  SkillLibrary lib;
  auto arity = [](std::string_view name, std::size_t n, std::span<const std::string> args,
                  const Scene& s, SkillContext& c) -> std::optional<SkillResult> {
    if (args.size() != n) {
      return SkillBuilder(s, c).fail(
          Failure::BadRequest,
          fmt::format("{} takes {} argument(s), got {}", name, n, args.size()));
    }
    return std::nullopt;
  };
  lib.add("pick", [arity](const Scene& s, std::span<const std::string> a, SkillContext& c) {
    if (auto bad = arity("pick", 1, a, s, c)) {
      return *bad;
    }
    return pick(s, a[0], c);
  });
  lib.add("place_on", [arity](const Scene& s, std::span<const std::string> a, SkillContext& c) {
    if (auto bad = arity("place_on", 1, a, s, c)) {
      return *bad;
    }
    return place_on(s, a[0], c);
  });
  lib.add("place_in", [arity](const Scene& s, std::span<const std::string> a, SkillContext& c) {
    if (auto bad = arity("place_in", 1, a, s, c)) {
      return *bad;
    }
    return place_in(s, a[0], c);
  });
  lib.add("place_on_table",
          [arity](const Scene& s, std::span<const std::string> a, SkillContext& c) {
            if (auto bad = arity("place_on_table", 3, a, s, c)) {
              return *bad;
            }
            double v[3];
            for (int i = 0; i < 3; ++i) {
              char* end = nullptr;
              v[i] = std::strtod(a[static_cast<std::size_t>(i)].c_str(), &end);
              if (end == a[static_cast<std::size_t>(i)].c_str() || *end != '\0') {
                return SkillBuilder(s, c).fail(Failure::BadRequest,
                                               fmt::format("place_on_table: '{}' is not a number",
                                                           a[static_cast<std::size_t>(i)]));
              }
            }
            return place_on_table(s, v[0], v[1], v[2], c);
          });
  lib.add("retreat", [arity](const Scene& s, std::span<const std::string> a, SkillContext& c) {
    if (auto bad = arity("retreat", 0, a, s, c)) {
      return *bad;
    }
    return retreat(s, c);
  });
  lib.add("home", [arity](const Scene& s, std::span<const std::string> a, SkillContext& c) {
    if (auto bad = arity("home", 0, a, s, c)) {
      return *bad;
    }
    return go_home(s, c);
  });
  return lib;
}

std::vector<Scene> trajectory_frames(const Scene& start, const Trajectory& trajectory,
                                     const world::Robot& robot, int max_frames) {
  std::vector<Scene> all{start};
  Scene s = start;
  for (const TrajectorySegment& seg : trajectory.segments) {
    switch (seg.kind) {
      case TrajectorySegment::Kind::Move: {
        for (std::size_t i = 0; i + 1 < seg.path.size(); ++i) {
          const double dist = (seg.path[i + 1] - seg.path[i]).cwiseAbs().maxCoeff();
          const int n = std::max(1, static_cast<int>(std::ceil(dist / 0.1)));
          for (int k = 1; k <= n; ++k) {
            world::set_joints(
                s, robot,
                seg.path[i] + (static_cast<double>(k) / n) * (seg.path[i + 1] - seg.path[i]));
            all.push_back(s);
          }
        }
        break;
      }
      case TrajectorySegment::Kind::Grasp:
        s.robot.gripper = seg.gripper;
        s.bodies.at(static_cast<std::size_t>(seg.body)).pose = seg.body_pose;
        world::attach(s, robot, seg.body);
        all.push_back(s);
        break;
      case TrajectorySegment::Kind::Release:
        if (seg.body >= 0) {
          world::detach(s);
          s.bodies.at(static_cast<std::size_t>(seg.body)).pose = seg.body_pose;
        }
        s.robot.gripper = seg.gripper;
        all.push_back(s);
        break;
      case TrajectorySegment::Kind::Effect:
        s.bodies.at(static_cast<std::size_t>(seg.body)).properties[seg.property] = seg.value;
        all.push_back(s);
        break;
    }
  }
  return thin_frames(std::move(all), max_frames);
}

std::vector<Scene> thin_frames(std::vector<Scene> all, int max_frames) {
  if (max_frames <= 1 || static_cast<int>(all.size()) <= max_frames) {
    return all;
  }
  std::vector<Scene> out;
  for (int k = 0; k < max_frames; ++k) {
    const auto i = static_cast<std::size_t>(std::llround(
        static_cast<double>(k) * static_cast<double>(all.size() - 1) / (max_frames - 1)));
    out.push_back(all[i]);
  }
  return out;
}

}  // namespace di::motion

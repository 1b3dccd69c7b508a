// Execution in the physical world (SolveOptions::physics): a plan is solved on settled physical
// states, and a step whose settled state lacks its effects fails with what happened.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "core/rng.h"
#include "motion/grasp.h"
#include "physics/mjcf.h"
#include "tamp/physical_check.h"
#include "tamp/solver.h"
#include "tasks/tasks.h"
#include "world/state.h"

namespace di::tamp {
namespace {

using world::Body;
using world::Scene;

SolveOptions physical() {
  SolveOptions o;
  o.physics = physics::PhysicsOptions{};
  return o;
}

world::Pose raised(world::Pose p, double dz) {
  p.translation().z() += dz;
  return p;
}

// `stack`, but the held block comes to rest with its centre `overhang` of the support's width
// beyond the support's centre (0.5: on its edge), released as the standard skill does, 6 mm up.
motion::SkillFunction overhanging_stack(double overhang) {
  return [overhang](const Scene& s, std::span<const std::string> a,
                    motion::SkillContext& c) -> motion::SkillResult {
    motion::SkillBuilder b(s, c);
    const int held = s.robot.attached->body;
    const Body& base = s.bodies[static_cast<std::size_t>(s.find_body(a[1]))];
    const Body& block = s.bodies[static_cast<std::size_t>(held)];
    const Eigen::Vector3d over = base.pose.linear().col(0) * overhang * base.extents.x();
    world::Pose target = base.pose;
    target.translation() += over;
    target.translation().z() = world::top_z(base) + block.height() / 2;
    const world::Pose tcp = raised(target, 0.006) * s.robot.attached->tcp_to_body.inverse();
    world::CollisionChecker& checker = c.checker_for(s);
    const auto q_pre = motion::solve_ik(c, checker, s, raised(tcp, 0.08), s.robot.joints, nullptr,
                                        c.options().ik.restarts);
    if (!q_pre)
      return b.fail(motion::Failure::NoIk, "no configuration above");
    const auto q_place = motion::solve_ik(c, checker, s, tcp, *q_pre, &*q_pre, 4);
    if (!q_place || !b.move_to(*q_pre, "transfer") || !b.move_straight(*q_place, "lower"))
      return b.fail(motion::Failure::NoPath, "cannot lower");
    b.release(target, s.robot.gripper + 0.02);
    const int ignored[] = {held};
    if (!b.move_straight(*q_pre, "retreat", ignored))
      return b.fail(motion::Failure::NoPath, "cannot retreat");
    return b.succeed();
  };
}

Vocabulary with_stack(motion::SkillFunction stack) {
  VocabularyDefinition d = standard_definition();
  for (ActionDefinition& a : d.actions)
    if (a.declaration.name == "stack")
      a.skill = std::move(stack);
  return Vocabulary(std::move(d));
}

TEST(PhysicalExecution, SolvesStackingOnSettledStatesAndEndsAtTheGoal) {
  const TampProblem p = tasks::generate("stacking", 3, 0);
  SolveOptions o = physical();
  o.keep_trajectory = true;
  const SolveResult r = solve(tasks::oracle_domain("stacking"), p, o);
  ASSERT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.plan.size(), 4u);
  EXPECT_TRUE(r.physical_failure.empty());
  EXPECT_TRUE(goal_holds(Vocabulary::standard(), p, r.final_scene));
  // Settled physically: the tower's blocks rest where physics left them, not exactly where the
  // skills put them.
  ASSERT_EQ(r.steps.size(), 4u);
  EXPECT_GT(r.simulated_s, 3.0);
  EXPECT_GT(r.physics_s, 0.0);
  for (const ExecutedStep& s : r.steps) {
    ASSERT_FALSE(s.frames.empty());
    EXPECT_EQ(s.frames.back().bodies[0].pose.translation(), s.after.bodies[0].pose.translation());
  }
  const Scene& end = r.final_scene;
  EXPECT_NE(end.bodies[2].pose.translation(), r.steps.back().before.bodies[2].pose.translation());
  // The kinematic solve of the same problem puts the same plan's blocks exactly.
  const SolveResult kinematic = solve(tasks::oracle_domain("stacking"), p);
  ASSERT_TRUE(kinematic.success);
  EXPECT_EQ(kinematic.plan, r.plan);
  EXPECT_EQ(kinematic.simulated_s, 0.0);
}

TEST(PhysicalExecution, ABlockPlacedHalfOffItsSupportTopplesAndTheStepFails) {
  const Vocabulary overhanging = with_stack(overhanging_stack(0.6));
  TampProblem p = tasks::generate("stacking", 2, 0);
  const TampSolver solver(overhanging);
  // Kinematically the block rests on its support's edge and the goal holds.
  const SolveResult kinematic = solver.solve(tasks::oracle_domain("stacking"), p);
  ASSERT_TRUE(kinematic.success) << kinematic.reason;
  const SolveResult r = solver.solve(tasks::oracle_domain("stacking"), p, physical());
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.physical_failure, "toppled");
  EXPECT_NE(r.reason.find("step 2 (stack b1 b0) failed in the physical world: b1 toppled"),
            std::string::npos)
      << r.reason;
  EXPECT_NE(r.reason.find("(on b1 b0) is false"), std::string::npos) << r.reason;
  // The bodies are where they ended: b1 fell off b0.
  EXPECT_FALSE(overhanging.holds(r.final_scene, {"on", {"b1", "b0"}}));
  EXPECT_EQ(r.plan.size(), 2u);
  // With its centre over the support it stands.
  const Vocabulary nearly_centred = with_stack(overhanging_stack(0.1));
  const TampSolver centred(nearly_centred);
  const SolveResult ok = centred.solve(tasks::oracle_domain("stacking"), p, physical());
  EXPECT_TRUE(ok.success) << ok.reason;
}

TEST(PhysicalExecution, AGraspThatSlipsFailsThePickWithSlipped) {
  const TampProblem p = tasks::generate("stacking", 2, 0);
  SolveOptions o = physical();
  o.physics->finger_friction = 0.01;
  o.physics->body_friction = 0.01;
  const SolveResult r = solve(tasks::oracle_domain("stacking"), p, o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.physical_failure, "slipped");
  EXPECT_NE(r.reason.find("step 1 (pick b1) failed in the physical world: b1 slipped"),
            std::string::npos)
      << r.reason;
  // What failed is recorded as having run: the world moved on.
  EXPECT_EQ(r.plan.size(), 1u);
}

// The lightest and the thinnest body each task's generator makes (over its sizes and a few
// seeds): picked, carried 30 cm and put down on an empty table, every one is held without
// slipping, and lands where it was put, upright. (A 10.8 g pen squeezed by the full grip force
// made the simulation diverge: issue 26, labeling n=5 seed 2.)
TEST(PhysicalExecution, TheLightestAndThinnestBodiesOfEveryGeneratorAreHeldCarriedAndReleased) {
  const physics::PhysicsOptions options;
  std::vector<Body> extremes;
  const auto add = [&](const Body& b) {
    for (const Body& e : extremes)
      if (e.kind == b.kind && e.extents.isApprox(b.extents, 1e-9) &&
          std::abs(physics::body_mass(e, options) - physics::body_mass(b, options)) < 1e-9)
        return;
    extremes.push_back(b);
  };
  for (const tasks::TaskInfo& t : tasks::task_list()) {
    std::optional<Body> lightest, thinnest;
    for (const int n : {t.min_objects, std::min(9, t.max_objects)}) {
      for (std::uint64_t seed = 0; seed < 3; ++seed) {
        for (const Body& b : tasks::generate(t.name, n, seed).scene.bodies) {
          if (!lightest || physics::body_mass(b, options) < physics::body_mass(*lightest, options))
            lightest = b;
          if (!thinnest || b.extents.minCoeff() < thinnest->extents.minCoeff())
            thinnest = b;
        }
      }
    }
    ASSERT_TRUE(lightest && thinnest) << t.name;
    add(*lightest);
    add(*thinnest);
  }
  // The pen (10.8 g, 1.4 cm across) and the smallest disc (8.6 g) among them.
  EXPECT_GE(extremes.size(), 3u);
  const world::Robot robot = world::Robot::panda();
  for (Body b : extremes) {
    SCOPED_TRACE(fmt::format("{} ({:.1f} g, {:.1f} x {:.1f} cm)", b.name,
                             1000 * physics::body_mass(b, options), 100 * b.extents.x(),
                             100 * b.extents.z()));
    Scene s = world::make_empty_scene(robot.home());
    b.pose = world::make_pose(0.45, -0.15, s.table.top() + b.height() / 2, 0.3);
    s.bodies = {b};
    Rng rng(3);
    motion::MotionPlanner planner;
    motion::SkillContext context{robot, planner, rng};
    physics::PhysicsWorld world(robot, s, options);
    ASSERT_TRUE(world.settle().settled);
    const motion::SkillResult pick = motion::pick(world.scene(), b.name, context);
    ASSERT_TRUE(pick.ok()) << pick.reason;
    const physics::ExecutionReport picked = world.execute(pick.trajectory);
    world.settle();
    ASSERT_TRUE(picked.grasp_held);
    ASSERT_EQ(world.held_body(), 0);
    const motion::SkillResult place =
        motion::place_on_table(world.scene(), 0.45, 0.15, 0.0, context);
    ASSERT_TRUE(place.ok()) << place.reason;
    const physics::ExecutionReport carried = world.execute(place.trajectory);
    EXPECT_TRUE(world.settle().settled);
    EXPECT_LT(carried.slip, 0.005);
    EXPECT_EQ(carried.lost, -1);
    const Body end = world.scene().bodies[0];
    const Body& meant = place.scene.bodies[0];
    EXPECT_EQ(world.held_body(), -1);
    EXPECT_LT((end.pose.translation() - meant.pose.translation()).norm(), 0.005);
    EXPECT_GT(end.pose.linear()(2, 2), std::cos(5.0 * std::numbers::pi / 180));
  }
}

TEST(PhysicalExecution, TheCheckFindsEffectsMissingAndGoalsBroken) {
  const Vocabulary& v = Vocabulary::standard();
  const world::Robot robot = world::Robot::panda();
  TampProblem p = tasks::generate("stacking", 3, 0);
  p.goal = {{"on", {"b1", "b0"}}, {"on", {"b2", "b1"}}};
  // Before: b1 on b0, b2 in the hand above the tower.
  Scene before = p.scene;
  const Body& b0 = before.bodies[0];
  Body& b1 = before.bodies[1];
  b1.pose = world::make_pose(b0.pose.translation().x(), b0.pose.translation().y(),
                             world::top_z(b0) + b1.height() / 2, world::yaw_of(b0.pose));
  before.bodies[2].pose = raised(b1.pose, 0.1);
  world::attach(before, robot, 2);
  ASSERT_TRUE(v.holds(before, {"on", {"b1", "b0"}}));
  ASSERT_TRUE(before.holding(2));
  // The step puts b2 on b1.
  Scene planned = before;
  world::detach(planned);
  planned.bodies[2].pose = raised(b1.pose, (b1.height() + planned.bodies[2].height()) / 2);
  ASSERT_TRUE(v.holds(planned, {"on", {"b2", "b1"}}));
  const physics::ExecutionReport report;
  // Settled a little aside: within the slack.
  Scene settled = planned;
  settled.bodies[2].pose.translation().x() += 0.002;
  EXPECT_TRUE(check_physical_step(v, p, {before, planned, settled, report}).ok());
  // The landing pushed b1 (and b2 on it) off b0: b1 is another body than the one handled.
  settled = planned;
  for (const int i : {1, 2}) {
    settled.bodies[static_cast<std::size_t>(i)].pose.translation().x() += 0.08;
    settled.bodies[static_cast<std::size_t>(i)].pose.translation().z() -= b0.height();
  }
  const PhysicalVerdict pushed = check_physical_step(v, p, {before, planned, settled, report});
  EXPECT_EQ(pushed.failure, PhysicalFailure::kPushed) << pushed.reason;
  EXPECT_NE(pushed.reason.find("pushed another body: b1 moved"), std::string::npos)
      << pushed.reason;
  EXPECT_NE(pushed.reason.find("the goal atom (on b1 b0), reached before, is false"),
            std::string::npos)
      << pushed.reason;
  // b2 fell to the table beside the tower: the goal atom it was to make is the one named.
  settled = planned;
  settled.bodies[2].pose =
      world::make_pose(0.3, 0.3, settled.table.top() + settled.bodies[2].height() / 2);
  const PhysicalVerdict fell = check_physical_step(v, p, {before, planned, settled, report});
  EXPECT_EQ(fell.failure, PhysicalFailure::kFell) << fell.reason;
  EXPECT_NE(fell.reason.find("b2 fell"), std::string::npos) << fell.reason;
  EXPECT_NE(fell.reason.find("(on b2 b1) is false"), std::string::npos) << fell.reason;
  // b2 still in the hand: it slipped... the other way; the deletion of (holding b2) is not done.
  settled = planned;
  world::attach(settled, robot, 2);
  const PhysicalVerdict stuck = check_physical_step(v, p, {before, planned, settled, report});
  EXPECT_FALSE(stuck.ok());
}

}  // namespace
}  // namespace di::tamp

#include "tasks/tasks.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "motion/planner.h"
#include "motion/skills.h"
#include "pddl/parser.h"
#include "pddl/validator.h"
#include "pddl/writer.h"
#include "planner/planner.h"
#include "tamp/problem_io.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/benchmark.h"
#include "world/robot.h"
#include "world/scene.h"

namespace di::tasks {
namespace {

// The oracle's outcome is decided by the solver's budgets (iterations per motion query, the task
// planner's expansions), never by the clock: the time limit only guards against a hang, far above
// what a solve takes under the sanitizers on a loaded machine (with 30 s, Hanoi's 9-disc problems
// hit the limit under ASan while other builds ran, after 493-542 of their 511 moves).
constexpr double kHangGuardSeconds = 600.0;

TEST(Tasks, TwelveTasksNineBasicThreeComposed) {
  ASSERT_EQ(task_list().size(), 12u);
  int basic = 0;
  for (const TaskInfo& t : task_list()) {
    basic += t.kind == "basic";
    EXPECT_EQ(t.min_objects, 2) << t.name;
    EXPECT_EQ(t.paper_max_objects, 9) << t.name;
    // Every generator goes beyond the paper's sizes; one that stops short of 20 says why.
    EXPECT_GE(t.max_objects, 10) << t.name;
    EXPECT_LE(t.max_objects, 20) << t.name;
    EXPECT_EQ(t.limit_reason.empty(), t.max_objects >= 20) << t.name;
    EXPECT_NO_THROW(generate(t.name, t.max_objects, 0)) << t.name;
    EXPECT_THROW(generate(t.name, t.max_objects + 1, 0), InputError) << t.name;
    EXPECT_THROW(generate(t.name, 1, 0), InputError) << t.name;
  }
  EXPECT_EQ(basic, 9);
  EXPECT_THROW(find_task("juggling"), InputError);
  EXPECT_THROW(generate("stacking", 21, 0), InputError);
  try {
    generate("hanoi", 21, 0);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("task 'hanoi' takes 2 to "), std::string::npos)
        << e.what();
  }
}

double bounding_radius(const world::Body& b) {
  return b.kind == world::Body::Kind::Box ? b.extents.head<2>().norm() / 2 : b.radius();
}

// What is wrong with a generated scene: two bodies overlapping, a body off the table or inside a
// fixture's footprint, or a clear body (nothing on it) that the arm cannot pick from the start
// with a top grasp. Empty when nothing is.
std::string scene_problem(const tamp::TampProblem& p, motion::SkillContext& context) {
  const world::Scene& s = p.scene;
  const world::Table& table = s.table;
  const Eigen::Vector2d table_min =
      table.pose.translation().head<2>() - table.extents.head<2>() / 2;
  const Eigen::Vector2d table_max =
      table.pose.translation().head<2>() + table.extents.head<2>() / 2;
  constexpr double kEps = 1e-4;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const world::Body& a = s.bodies[i];
    const world::Footprint fa = world::footprint(a);
    if ((fa.min - table_min).minCoeff() < 0 || (table_max - fa.max).minCoeff() < 0)
      return a.name + " is off the table";
    for (std::size_t j = i + 1; j < s.bodies.size(); ++j) {
      const world::Body& b = s.bodies[j];
      const double z_overlap = std::min(world::top_z(a), world::top_z(b)) -
                               std::max(world::bottom_z(a), world::bottom_z(b));
      // Footprints as their bounding circles (a box's half diagonal): conservative for turned
      // boxes, which the generators keep further apart than that.
      const double apart = (a.pose.translation().head<2>() - b.pose.translation().head<2>()).norm();
      if (z_overlap > kEps && apart < bounding_radius(a) + bounding_radius(b))
        return a.name + " overlaps " + b.name;
    }
    if (std::abs(world::bottom_z(a) - table.top()) < kEps) {
      for (const world::Fixture& f : s.fixtures) {
        if (f.extents.z() <= 0.0)
          continue;  // a zone: a region of the table, no body
        const Eigen::Matrix2d r = f.pose.linear().topLeftCorner<2, 2>().cwiseAbs();
        const Eigen::Vector2d half = r * f.extents.head<2>() / 2;
        const world::Footprint ff{f.pose.translation().head<2>() - half,
                                  f.pose.translation().head<2>() + half};
        if (fa.overlaps(ff, kEps))
          return a.name + " stands in " + f.name;
      }
    }
    if (world::bodies_on(s, static_cast<int>(i)).empty()) {
      const motion::SkillResult picked = motion::pick(s, a.name, context);
      if (!picked.ok())
        return "cannot pick " + a.name + ": " + picked.reason;
    }
  }
  return {};
}

// Every count each generator makes, the paper's and the larger ones, gives valid scenes whose goal
// does not hold yet. Under the sanitizers one seed per count (the same code paths); three in
// Release.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSceneSeeds = 1;
#else
constexpr int kSceneSeeds = 3;
#endif

// The paper's twelve and the shipped task files.
std::vector<TaskInfo> every_task() {
  std::vector<TaskInfo> out = task_list();
  for (const TaskInfo& t : shipped_tasks())
    out.push_back(t);
  return out;
}

TEST(Tasks, ScenesAreValidAtEveryObjectCount) {
  const world::Robot robot = world::Robot::panda();
  for (const TaskInfo& t : every_task()) {
    for (int n = t.min_objects; n <= t.max_objects; ++n) {
      for (int seed = 0; seed < kSceneSeeds; ++seed) {
        const std::string id = t.name + " n=" + std::to_string(n) + " seed=" + std::to_string(seed);
        const tamp::TampProblem p = generate(t.name, n, static_cast<std::uint64_t>(seed));
        motion::MotionPlanner planner;
        Rng rng(static_cast<std::uint64_t>(seed));
        motion::SkillContext context(robot, planner, rng);
        EXPECT_EQ(scene_problem(p, context), "") << id;
        EXPECT_FALSE(tamp::goal_holds(tamp::Vocabulary::standard(), p, p.scene)) << id;
        for (const auto& o : p.objects)
          EXPECT_TRUE(tamp::resolve(p.scene, o.name)) << id << ": " << o.name;
      }
    }
  }
}

TEST(Tasks, OracleDomainsUseTheVocabulary) {
  for (const TaskInfo& t : every_task()) {
    EXPECT_NO_THROW(
        tamp::check_domain(tamp::Vocabulary::standard().signature(), oracle_domain(t.name)))
        << t.name;
  }
}

TEST(Tasks, GeneratorsAreDeterministicAndGoalsStartFalse) {
  for (const TaskInfo& t : every_task()) {
    const tamp::TampProblem a = generate(t.name, 4, 7);
    const tamp::TampProblem b = generate(t.name, 4, 7);
    ASSERT_EQ(a.scene.bodies.size(), b.scene.bodies.size());
    for (std::size_t i = 0; i < a.scene.bodies.size(); ++i) {
      EXPECT_TRUE(a.scene.bodies[i].pose.isApprox(b.scene.bodies[i].pose)) << t.name;
    }
    EXPECT_FALSE(tamp::goal_holds(tamp::Vocabulary::standard(), a, a.scene)) << t.name;
    for (const auto& o : a.objects) {
      EXPECT_TRUE(tamp::resolve(a.scene, o.name)) << o.name;
    }
  }
}

TEST(Tasks, OnlyHanoiHasRules) {
  for (const TaskInfo& t : task_list()) {
    EXPECT_EQ(task_rules(t.name).size(), t.name == "hanoi" ? 1u : 0u) << t.name;
    EXPECT_EQ(generate(t.name, 3, 0).rules.size(), task_rules(t.name).size()) << t.name;
  }
  try {
    task_rules("juggling");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown task 'juggling' (known: stacking, unstacking"),
              std::string::npos)
        << e.what();
  }
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("di-tasks-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

TEST(Tasks, LoadedHanoiProblemGetsItsRule) {
  const tamp::TampProblem p = generate("hanoi", 3, 0);
  const std::string path = temp_path("hanoi.json");
  tamp::save_problem_file(p, path);
  const tamp::TampProblem back = load_problem(path);
  ASSERT_EQ(back.rules.size(), 1u);
  EXPECT_EQ(back.rules[0].name, p.rules[0].name);
  EXPECT_FALSE(back.rules[0].violated(back.scene));  // the tower starts largest at the bottom
  // Swap the sizes of the bottom disc (d3) and the top one (d1): larger discs on smaller ones.
  world::Scene wrong = back.scene;
  const int d1 = wrong.find_body("d1");
  const int d3 = wrong.find_body("d3");
  ASSERT_GE(d1, 0);
  ASSERT_GE(d3, 0);
  std::swap(wrong.bodies[static_cast<std::size_t>(d1)].extents,
            wrong.bodies[static_cast<std::size_t>(d3)].extents);
  const auto why = back.rules[0].violated(wrong);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("rests on the smaller"), std::string::npos) << *why;
  std::filesystem::remove(path);
}

// A task's name in a file is a label: a problem of no task or of a task nobody knows loads, with
// no rules.
TEST(Tasks, LoadedProblemsOfNoTaskOrAnUnknownOneHaveNoRules) {
  const std::string path = temp_path("task.json");
  Json j = tamp::problem_to_json(generate("hanoi", 2, 0));
  j.erase("task");
  write_file_atomically(path, j.dump());
  const tamp::TampProblem own = load_problem(path);
  EXPECT_TRUE(own.rules.empty());
  EXPECT_EQ(own.task, "");
  j["task"] = "juggling";
  write_file_atomically(path, j.dump());
  const tamp::TampProblem juggling = load_problem(path);
  EXPECT_EQ(juggling.task, "juggling");
  EXPECT_TRUE(juggling.rules.empty());
  std::filesystem::remove(path);
}

// The oracle solves 10 problems at every object count with plans the validator accepts. Under the
// sanitizers, which make a solve several times slower (Hanoi's grid alone took 350 s), the grid
// takes the first 3 seeds per count: the same code paths, checked for memory errors and undefined
// behaviour, while the Release run checks all 10.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSeedsPerCount = 3;
#else
constexpr int kSeedsPerCount = 10;
#endif

// A problem that stops on an error of domain-infer's own (here the simulation diverging, with a
// negative timestep, in every problem) is that problem's failed row, with the error as its
// reason, and the grid goes on to the next.
TEST(TasksBenchmark, AProblemsInternalErrorIsItsFailedRowAndTheGridGoesOn) {
  TasksBenchOptions options;
  options.tasks = {"stacking"};
  options.min_objects = options.max_objects = 2;
  options.problems = 2;
  options.physics = physics::PhysicsOptions{};
  options.physics->timestep = -0.005;
  int reported = 0;
  const TasksBenchResult r = run_tasks_benchmark(tamp::Vocabulary::standard(), options,
                                                 [&](const ProblemOutcome&) { ++reported; });
  EXPECT_EQ(reported, 2);
  ASSERT_EQ(r.problems.size(), 2u);
  for (const ProblemOutcome& o : r.problems) {
    EXPECT_TRUE(o.internal_error);
    EXPECT_FALSE(o.success);
    EXPECT_EQ(o.task, "stacking");
    EXPECT_EQ(o.objects, 2);
    EXPECT_NE(
        o.reason.find("internal error (a bug in domain-infer): physics: the simulation diverged"),
        std::string::npos)
        << o.reason;
  }
  EXPECT_EQ(r.problems[1].seed, 1u);
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_EQ(r.tasks[0].problems, 2);
  EXPECT_EQ(r.tasks[0].solved, 0);
  // The same grid without the fault solves both.
  options.physics->timestep = physics::PhysicsOptions{}.timestep;
  const TasksBenchResult fine = run_tasks_benchmark(tamp::Vocabulary::standard(), options);
  EXPECT_EQ(fine.tasks[0].solved, 2);
  EXPECT_FALSE(fine.problems[0].internal_error);
}

class OracleGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(OracleGrid, SolvesTenProblemsAtEveryObjectCount) {
  const TaskInfo& info = find_task(GetParam());
  const tamp::TampSolver solver(tamp::Vocabulary::standard());
  // The paper's range; tasks_scale_test solves the larger problems.
  for (int n = info.min_objects; n <= info.paper_max_objects; ++n) {
    for (int seed = 0; seed < kSeedsPerCount; ++seed) {
      const ProblemOutcome o = run_oracle_problem(
          solver, info.name, n, static_cast<std::uint64_t>(seed), kHangGuardSeconds);
      const std::string id =
          info.name + " n=" + std::to_string(n) + " seed=" + std::to_string(seed);
      EXPECT_TRUE(o.success && o.valid_plan) << id << ": " << o.reason;
    }
  }
}

// Every task of task_list(), so that a new task cannot escape the grid.
std::vector<std::string> task_names() {
  std::vector<std::string> out;
  for (const TaskInfo& t : task_list())
    out.push_back(t.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllTasks, OracleGrid, ::testing::ValuesIn(task_names()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             c = c == '-' ? '_' : c;
                           return s;
                         });

// Each shipped task file's problems are solved by its reference domain at every count the file
// allows (one seed per count, two in Release), with plans the validator accepts.
class ShippedTaskGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedTaskGrid, TheReferenceDomainSolvesEveryCount) {
  const TaskInfo& info = find_task(GetParam());
  const tamp::TampSolver solver(tamp::Vocabulary::standard());
  for (int n = info.min_objects; n <= info.max_objects; ++n) {
#if defined(__SANITIZE_ADDRESS__)
    const int seeds = n <= info.paper_max_objects ? 1 : 0;  // the same paths, under the sanitizers
#else
    const int seeds = 2;
#endif
    for (int seed = 0; seed < seeds; ++seed) {
      const ProblemOutcome o = run_oracle_problem(
          solver, info.name, n, static_cast<std::uint64_t>(seed), kHangGuardSeconds);
      EXPECT_TRUE(o.success && o.valid_plan)
          << info.name << " n=" << n << " seed=" << seed << ": " << o.reason;
    }
  }
}

std::vector<std::string> shipped_task_names() {
  std::vector<std::string> out;
  for (const TaskInfo& t : shipped_tasks())
    out.push_back(t.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(TaskFiles, ShippedTaskGrid, ::testing::ValuesIn(shipped_task_names()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             c = c == '-' ? '_' : c;
                           return s;
                         });

// The symbolic problem of every task as standard PDDL (what `generate --pddl` writes): the domain
// and problem texts parse with our parser, our planner's plan for them validates, and executing
// that plan with the skills (what `solve --plan` does) solves the TAMP problem.
TEST(Tasks, EveryTaskAsPlainPddlPlansValidatesAndExecutes) {
  for (const TaskInfo& t : every_task()) {
    const tamp::TampProblem problem = generate(t.name, 3, 1);
    const pddl::Domain& oracle = oracle_domain(t.name);
    pddl::Problem symbolic;
    std::string why;
    ASSERT_TRUE(tamp::build_planning_problem(tamp::Vocabulary::standard(), oracle, problem,
                                             problem.scene, symbolic, why))
        << t.name << ": " << why;
    const pddl::Domain domain = pddl::parse_domain(pddl::write_domain(oracle), t.name + ".pddl");
    const pddl::Problem parsed =
        pddl::parse_problem(pddl::write_problem(domain, symbolic), domain, t.name + "-p.pddl");
    EXPECT_EQ(parsed, symbolic) << t.name;
    const planner::Result planned = planner::solve(domain, parsed);
    ASSERT_TRUE(planned.solved()) << t.name;
    const pddl::Plan plan = pddl::parse_plan(pddl::write_plan(domain, parsed, planned.plan), domain,
                                             parsed, t.name + ".plan");
    EXPECT_TRUE(pddl::validate(domain, parsed, plan).valid) << t.name;
    const tamp::SolveResult executed = tamp::execute(domain, problem, plan);
    EXPECT_TRUE(executed.success) << t.name << ": " << executed.reason;
  }
}

}  // namespace
}  // namespace di::tasks

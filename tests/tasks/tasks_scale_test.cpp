// Beyond the paper's sizes: the oracle strict-solves every task at 10, 12, 15 and 20 objects (those
// within the task's range) and at its own largest count, two seeds each, with plans the validator
// accepts. Hanoi at 12 discs alone takes about 25 s, hence its own program, labelled "slow" (not
// run under the sanitizers).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "core/rng.h"
#include "motion/grasp.h"
#include "motion/planner.h"
#include "motion/skills.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/benchmark.h"
#include "tasks/tasks.h"
#include "world/scene.h"

namespace di::tasks {
namespace {

class ScaleGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(ScaleGrid, OracleSolvesTheLargerProblems) {
  const TaskInfo& info = find_task(GetParam());
  std::set<int> counts{info.max_objects};
  for (const int n : {10, 12, 15, 20})
    if (n <= info.max_objects)
      counts.insert(n);
  const tamp::TampSolver solver(tamp::Vocabulary::standard());
  for (const int n : counts) {
    for (int seed = 0; seed < 2; ++seed) {
      const ProblemOutcome o =
          run_oracle_problem(solver, info.name, n, static_cast<std::uint64_t>(seed), 30.0);
      EXPECT_TRUE(o.success && o.valid_plan)
          << info.name << " n=" << n << " seed=" << seed << ": " << o.reason;
    }
  }
}

// A put-down spot (the skill's choice among many) never leaves a body ungraspable that was
// graspable before: the class of labeling at 20 objects, seed 90001, whose oracle plan failed at
// step 17, (pick pen), "cannot descend: panda_hand collides with b17", after the pen had been put
// down beside the tower of b17. The tasks that put things down, at 15 and 20 objects, ten seeds
// nobody tuned to each: every solve succeeds, and after every put-down the put-down body and
// every neighbour that the pick skill could take before can still be taken.
TEST(PutDown, KeepsEveryBodyGraspableOverManySeeds) {
  const tamp::TampSolver solver(tamp::Vocabulary::standard());
  const world::Robot robot = world::Robot::panda();
  motion::MotionPlanner planner;
  Rng rng(0);
  motion::SkillContext context(robot, planner, rng);
  int put_downs = 0, picks = 0;
  for (const char* task : {"labeling", "unstacking"}) {
    for (const int n : {15, 20}) {
      for (std::uint64_t seed = 90000; seed < 90010; ++seed) {
        const std::string id =
            std::string(task) + " n=" + std::to_string(n) + " seed=" + std::to_string(seed);
        const tamp::TampProblem p = generate(task, n, seed);
        tamp::SolveOptions o;
        o.seed = seed;
        o.keep_trajectory = true;
        const tamp::SolveResult r = solver.solve(oracle_domain(task), p, o);
        EXPECT_TRUE(r.success) << id << ": " << r.reason;
        for (std::size_t i = 0; i < r.steps.size(); ++i) {
          if (r.steps[i].action != "put-down")
            continue;
          ++put_downs;
          // Before the put-down, without the body in the hand.
          world::Scene before = r.steps[i].before;
          const int held = before.find_body(r.steps[i].args[0]);
          ASSERT_GE(held, 0);
          before.bodies.erase(before.bodies.begin() + held);
          before.robot.attached.reset();
          const world::Scene& after =
              i + 1 < r.steps.size() ? r.steps[i + 1].before : r.final_scene;
          // The placed body and its neighbours that the hand could take before: the pick skill
          // itself takes them after.
          const int placed = after.find_body(r.steps[i].args[0]);
          const Eigen::Vector3d at =
              after.bodies[static_cast<std::size_t>(placed)].pose.translation();
          for (std::size_t b = 0; b < after.bodies.size(); ++b) {
            const int body = static_cast<int>(b);
            const std::string& name = after.bodies[b].name;
            if ((after.bodies[b].pose.translation() - at).head<2>().norm() > 0.3 ||
                !world::bodies_on(after, body).empty())
              continue;
            if (body != placed && !motion::pick(before, name, context).ok())
              continue;
            ++picks;
            const motion::SkillResult picked = motion::pick(after, name, context);
            if (!picked.ok())
              ADD_FAILURE() << id << ": step " << i + 1 << " (put-down " << r.steps[i].args[0]
                            << ") leaves " << name << " ungraspable: " << picked.reason;
          }
        }
      }
    }
  }
  EXPECT_GT(put_downs, 200);
  EXPECT_GT(picks, put_downs);
}

std::vector<std::string> task_names() {
  std::vector<std::string> out;
  for (const TaskInfo& t : task_list())
    out.push_back(t.name);
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllTasks, ScaleGrid, ::testing::ValuesIn(task_names()),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             c = c == '-' ? '_' : c;
                           return s;
                         });

}  // namespace
}  // namespace di::tasks

#include "tasks/tasks.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/benchmark.h"

namespace di::tasks {
namespace {

TEST(Tasks, TwelveTasksNineBasicThreeComposed) {
  ASSERT_EQ(task_list().size(), 12u);
  int basic = 0;
  for (const TaskInfo& t : task_list()) {
    basic += t.kind == "basic";
    EXPECT_EQ(t.min_objects, 2);
    EXPECT_EQ(t.max_objects, 9);
  }
  EXPECT_EQ(basic, 9);
  EXPECT_THROW(find_task("juggling"), InputError);
  EXPECT_THROW(generate("stacking", 12, 0), InputError);
}

TEST(Tasks, OracleDomainsUseTheVocabulary) {
  for (const TaskInfo& t : task_list()) {
    EXPECT_NO_THROW(tamp::check_domain(oracle_domain(t.name))) << t.name;
  }
}

TEST(Tasks, GeneratorsAreDeterministicAndGoalsStartFalse) {
  for (const TaskInfo& t : task_list()) {
    const tamp::TampProblem a = generate(t.name, 4, 7);
    const tamp::TampProblem b = generate(t.name, 4, 7);
    ASSERT_EQ(a.scene.bodies.size(), b.scene.bodies.size());
    for (std::size_t i = 0; i < a.scene.bodies.size(); ++i) {
      EXPECT_TRUE(a.scene.bodies[i].pose.isApprox(b.scene.bodies[i].pose)) << t.name;
    }
    EXPECT_FALSE(tamp::goal_holds(a, a.scene)) << t.name;
    for (const auto& o : a.objects) {
      EXPECT_TRUE(tamp::resolve(a.scene, o.name)) << o.name;
    }
  }
}

// The oracle solves 10 problems at every object count with plans the validator accepts.
class OracleGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(OracleGrid, SolvesTenProblemsAtEveryObjectCount) {
  const TaskInfo& info = find_task(GetParam());
  for (int n = info.min_objects; n <= info.max_objects; ++n) {
    for (int seed = 0; seed < 10; ++seed) {
      const ProblemOutcome o =
          run_oracle_problem(info.name, n, static_cast<std::uint64_t>(seed), 30.0);
      const std::string id =
          info.name + " n=" + std::to_string(n) + " seed=" + std::to_string(seed);
      EXPECT_TRUE(o.success && o.valid_plan) << id << ": " << o.reason;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, OracleGrid,
                         ::testing::Values("stacking", "unstacking", "sorting", "washing",
                                           "grilling", "cooking", "table-cleaning", "painting",
                                           "hanoi", "unpack-and-cook", "cook-and-plate",
                                           "labeling"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             c = c == '-' ? '_' : c;
                           return s;
                         });

}  // namespace
}  // namespace di::tasks

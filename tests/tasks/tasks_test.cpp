#include "tasks/tasks.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/files.h"
#include "pddl/parser.h"
#include "pddl/validator.h"
#include "pddl/writer.h"
#include "planner/planner.h"
#include "tamp/problem_io.h"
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
    EXPECT_NO_THROW(
        tamp::check_domain(tamp::Vocabulary::standard().signature(), oracle_domain(t.name)))
        << t.name;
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

TEST(Tasks, LoadedProblemsOfNoTaskHaveNoRulesAndUnknownTasksAreRefused) {
  const std::string path = temp_path("task.json");
  Json j = tamp::problem_to_json(generate("hanoi", 2, 0));
  j.erase("task");
  write_file_atomically(path, j.dump());
  const tamp::TampProblem own = load_problem(path);
  EXPECT_TRUE(own.rules.empty());
  EXPECT_EQ(own.task, "");
  j["task"] = "juggling";
  write_file_atomically(path, j.dump());
  try {
    load_problem(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": task: unknown task 'juggling' (known: stacking"),
              std::string::npos)
        << e.what();
  }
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

class OracleGrid : public ::testing::TestWithParam<std::string> {};

TEST_P(OracleGrid, SolvesTenProblemsAtEveryObjectCount) {
  const TaskInfo& info = find_task(GetParam());
  const tamp::TampSolver solver(tamp::Vocabulary::standard());
  for (int n = info.min_objects; n <= info.max_objects; ++n) {
    for (int seed = 0; seed < kSeedsPerCount; ++seed) {
      const ProblemOutcome o =
          run_oracle_problem(solver, info.name, n, static_cast<std::uint64_t>(seed), 30.0);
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

// The symbolic problem of every task as standard PDDL (what `generate --pddl` writes): the domain
// and problem texts parse with our parser, our planner's plan for them validates, and executing
// that plan with the skills (what `solve --plan` does) solves the TAMP problem.
TEST(Tasks, EveryTaskAsPlainPddlPlansValidatesAndExecutes) {
  for (const TaskInfo& t : task_list()) {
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

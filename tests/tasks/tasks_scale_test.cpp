// Beyond the paper's sizes: the oracle strict-solves every task at 10, 12, 15 and 20 objects (those
// within the task's range) and at its own largest count, two seeds each, with plans the validator
// accepts. Hanoi at 12 discs alone takes about 25 s, hence its own program, labelled "slow" (not
// run under the sanitizers).
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/benchmark.h"
#include "tasks/tasks.h"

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

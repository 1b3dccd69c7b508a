#include "experiments/generalisation.h"

#include <gtest/gtest.h>

#include "inference/domain_set.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {
namespace {

GeneralisationOptions unstacking(int tie_breakings, int rebound_plans) {
  GeneralisationOptions o;
  o.tasks = {"unstacking"};
  o.demo_seeds = {0, 1};
  o.demo_objects = 4;
  o.fresh = 3;
  o.tie_breakings = tie_breakings;
  o.rebound_plans = rebound_plans;
  return o;
}

// Issue 10: a 4-block demonstration and 3-block validation towers give an unstacking domain without
// `on` that solves Q_v by luck and no 9-block problem; the rebound plans reject it.
TEST(GeneralisationBenchmark, TheDefaultTesterKeepsOnAndSolvesFreshUnstackingProblems) {
  const auto lucky = run_generalisation_benchmark(unstacking(1, 0));
  ASSERT_EQ(lucky.size(), 1u);
  EXPECT_EQ(lucky[0].fresh_total(0).solved, 0);
  for (const auto& run : lucky[0].runs) {
    ASSERT_FALSE(run.free_parameters.empty());
    EXPECT_EQ(inference::to_string(run.free_parameters[0]).rfind("unstack ?x2", 0), 0u);
    // The first refused step: "cannot unstack b7 from b0: it is not on it", or a block taken
    // from under the one in the hand when the domain also lost hand-empty.
    EXPECT_NE(run.fresh[0].failures.front().reason.find(") failed: cannot unstack"),
              std::string::npos)
        << run.fresh[0].failures.front().reason;
  }

  const GeneralisationOptions options =
      unstacking(inference::kDefaultTieBreakings, inference::kDefaultReboundPlans);
  const auto rows = run_generalisation_benchmark(options);
  ASSERT_EQ(rows.size(), 1u);
  const GeneralisationRow& row = rows[0];
  EXPECT_EQ(row.validation_objects, 3);
  ASSERT_EQ(row.sizes, (std::vector<int>{9, 8}));  // the largest size, twice the demonstration's
  for (std::size_t s = 0; s < row.sizes.size(); ++s) {
    EXPECT_EQ(row.fresh_total(s).tried, 6);
    EXPECT_EQ(row.fresh_total(s).solved, 6) << row.sizes[s];
  }
  ASSERT_EQ(row.distinct_domains().size(), 1u);
  EXPECT_NE(row.distinct_domains()[0].find("{on, "), std::string::npos);
  EXPECT_GT(row.motion_queries(), 0);

  const Json j = to_json(options, rows);
  EXPECT_EQ(j["scores_source"], "oracle");
  EXPECT_EQ(j["tasks"][0]["fresh"][0]["rate"], 1.0);
  EXPECT_EQ(j["tasks"][0]["runs"].size(), 2u);
  EXPECT_TRUE(j["tasks"][0]["runs"][0]["fresh"][0]["failures"].empty());
}

TEST(GeneralisationBenchmark, ScoresComeFromTheProviderAndItsNameIsReported) {
  GeneralisationOptions options;
  options.tasks = {"painting"};
  options.demo_seeds = {3};
  options.fresh = 1;
  int calls = 0;
  const auto oracle = oracle_scores(0.0, 0).provide;
  options.scores = {"counting",
                    [&](const std::string& task, const std::vector<demo::Demonstration>& demos) {
                      ++calls;
                      EXPECT_EQ(task, "painting");
                      EXPECT_EQ(demos.size(), 1u);
                      return oracle(task, demos);
                    }};
  const auto rows = run_generalisation_benchmark(options);
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].runs[0].solved) << rows[0].runs[0].failure;
  EXPECT_EQ(to_json(options, rows)["scores_source"], "counting");
}

TEST(GeneralisationBenchmark, OracleScoresAreSeededByTheDemonstrations) {
  const auto provide = oracle_scores(0.1, 0).provide;
  const std::vector<demo::Demonstration> a{record_oracle_demonstration("stacking", 3, 0)};
  const std::vector<demo::Demonstration> b{record_oracle_demonstration("stacking", 3, 1)};
  const inference::Scores sa = provide("stacking", a);
  EXPECT_EQ(provide("stacking", a).predicates, sa.predicates);  // the same on every call
  EXPECT_NE(provide("stacking", b).predicates, sa.predicates);
  const tamp::Signature& sig = tamp::Vocabulary::standard().signature();
  EXPECT_EQ(inference::top_domain_set(sig, sa),
            inference::domain_set_of(sig, tasks::oracle_domain("stacking")));
}

}  // namespace
}  // namespace di::experiments

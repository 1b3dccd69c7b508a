#include "experiments/generalisation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

#include "inference/domain_set.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {
namespace {

// On oracle-made scores (0.85 for the oracle's elements, noise 0.1).
GeneralisationOptions unstacking(int tie_breakings, int rebound_plans) {
  GeneralisationOptions o;
  o.scores = oracle_scores(0.1, 0);
  o.tasks = {"unstacking"};
  o.demo_seeds = {0, 1};
  o.demo_objects = {4};
  o.fresh = 3;
  o.inference.tester.tie_breakings = tie_breakings;
  o.inference.tester.rebound_plans = rebound_plans;
  return o;
}

// Issue 10: a 4-block demonstration and 3-block validation towers give an unstacking domain without
// `on` that solves Q_v by luck and no 9-block problem; the rebound plans reject it.
TEST(GeneralisationBenchmark, OnOracleScoresTheDefaultTesterKeepsOnAndSolvesFreshUnstacking) {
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

// The scores are a required option: no default, oracle-made or otherwise, stands in for them.
TEST(GeneralisationBenchmark, WithoutAScoresProviderItRefusesToRun) {
  GeneralisationOptions options;
  options.tasks = {"painting"};
  options.demo_seeds = {3};
  EXPECT_THROW(run_generalisation_benchmark(options), InputError);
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

// Issue 23's sweep: one demonstration of each size. The two-block ones stack onto, and unstack
// from, a block on the table only; Algorithm 1 alone finds nothing from them, the refinement finds
// the domain of the larger demonstrations, and the sizes where Algorithm 1 succeeds are run as it
// runs them.
TEST(GeneralisationBenchmark, OnOracleScoresTheSweepRefinesTheSmallDemonstrationsOnly) {
  GeneralisationOptions options;
  options.scores = oracle_scores(0.1, 0);
  options.tasks = {"stacking", "unstacking"};
  options.demo_seeds = {20000};
  options.demo_objects = {2, 3};
  options.fresh = 2;
  options.fresh_at_largest = true;
  GeneralisationOptions plain = options;
  plain.inference.search.refine.enabled = false;
  const auto refined = run_generalisation_benchmark(options);
  const auto alone = run_generalisation_benchmark(plain);
  ASSERT_EQ(refined.size(), 2u);
  for (std::size_t t = 0; t < refined.size(); ++t) {
    const GeneralisationRow& row = refined[t];
    SCOPED_TRACE(row.task);
    ASSERT_EQ(row.sizes.size(), 2u);  // the paper's largest size and the task's own
    EXPECT_EQ(row.sizes[1], tasks::find_task(row.task).max_objects);
    EXPECT_EQ(row.largest, 1);
    ASSERT_EQ(row.runs.size(), 2u);
    EXPECT_EQ(row.domains_found(), 2);
    EXPECT_EQ(row.fresh_total(0).solved, row.fresh_total(0).tried);
    EXPECT_EQ(row.fresh_total(1).solved, row.fresh_total(1).tried);
    // Two blocks: refined; three: Algorithm 1's own run, query for query.
    EXPECT_EQ(row.runs[0].demo_objects, 2);
    EXPECT_FALSE(alone[t].runs[0].solved);
    EXPECT_TRUE(row.runs[0].refined);
    EXPECT_EQ(row.runs[0].dropped.size(), 1u);
    EXPECT_FALSE(row.runs[1].refined);
    ASSERT_TRUE(alone[t].runs[1].solved);
    EXPECT_EQ(row.runs[1].domain_set, alone[t].runs[1].domain_set);
    EXPECT_EQ(row.runs[1].motion_queries, alone[t].runs[1].motion_queries);
    EXPECT_EQ(row.runs[1].tests, alone[t].runs[1].tests);
    EXPECT_EQ(row.distinct_domains().size(), 1u);
    EXPECT_FALSE(std::isnan(row.refinement_query_ratio()));
  }
  const Json j = to_json(options, refined);
  EXPECT_EQ(j["demo_objects"], Json::array({2, 3}));
  EXPECT_EQ(j["refine"], "prior");
  EXPECT_EQ(j["totals"]["runs"], 4);
  EXPECT_EQ(j["totals"]["domains_found"], 4);
  EXPECT_TRUE(j["tasks"][0]["runs"][0]["refined"].get<bool>());
  EXPECT_EQ(to_json(plain, alone)["refine"], "none");
}

}  // namespace
}  // namespace di::experiments

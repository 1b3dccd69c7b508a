#include "experiments/inference_benchmark.h"

#include <gtest/gtest.h>

#include <map>

#include "core/error.h"

#include "inference/scores.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {
namespace {

using inference::Method;

TEST(InferenceBenchmark, OnOracleScoresOneDemonstrationPerBasicTaskSolvesLargerProblems) {
  InferenceBenchOptions options;
  options.scores = oracle_scores(0.1, 0);
  options.methods = {Method::kOurs};
  options.demos = 1;
  options.fresh_per_count = 2;  // 16 fresh problems with 2..9 objects per task
  options.demo_seed_sets = 3;   // and Algorithm 1 from two more demonstrations each
  options.fresh_at_max = 2;
  const auto rows = run_inference_benchmark(options);
  ASSERT_EQ(rows.size(), 9u);  // the basic tasks
  const auto& sig = tamp::Vocabulary::standard().signature();
  int oracle_minimal = 0;
  for (const auto& r : rows) {
    // Where the oracle's elements solve Q_v with none to spare, the search finds exactly them.
    if (r.oracle_minimal) {
      ++oracle_minimal;
      EXPECT_TRUE(r.equals_oracle) << r.task << " " << r.domain_set;
    }
    EXPECT_TRUE(r.solved) << r.task << ": " << r.failure;
    EXPECT_GT(r.motion_queries, 0) << r.task;
    EXPECT_EQ(r.fresh_solved, r.fresh_tried) << r.task << " " << r.domain_set;
    EXPECT_GE(r.fresh_tried, 10) << r.task;
    // The domains found from the other demonstrations solve fresh 9-object problems too.
    EXPECT_EQ(r.fresh_max_tried, 6) << r.task;
    EXPECT_EQ(r.fresh_max_solved, r.fresh_max_tried) << r.task << ": " << r.fresh_max_failure;
    EXPECT_FALSE(r.seed_set_domains.empty()) << r.task;
    // Never more than the oracle: what the search keeps, the oracle has.
    auto oracle = inference::domain_set_of(sig, tasks::oracle_domain(r.task));
    EXPECT_LE(r.size, oracle.size()) << r.task << " " << r.domain_set;
  }
  // Unstacking, cooking, painting and Hanoi; the others' oracles keep an element (on-table) that
  // no validation problem needs.
  EXPECT_GE(oracle_minimal, 4);
}

TEST(InferenceBenchmark, OnOracleScoresContractionFromOneDemonstrationFindsTheSameDomains) {
  InferenceBenchOptions options;
  options.scores = oracle_scores(0.1, 0);
  options.methods = {Method::kOurs, Method::kContraction};
  options.demos = 1;
  options.fresh_per_count = 1;
  options.inference.tester.memoize = true;  // exact; Contraction asks the same queries often
  options.demo_seed_sets = 1;
  const auto rows = run_inference_benchmark(options);
  std::map<std::string, const InferenceBenchRow*> ours;
  for (const auto& r : rows)
    if (r.method == Method::kOurs)
      ours[r.task] = &r;
  int solved = 0;
  for (const auto& r : rows) {
    if (r.method != Method::kContraction)
      continue;
    if (!r.solved) {
      // Over all of P, a precondition keeps atoms that held by coincidence in every demonstrated
      // instance; then the full domain plans nothing and there is nothing to contract.
      EXPECT_NE(r.failure.find("the full domain P ∪ A does not solve Q_v"), std::string::npos)
          << r.task << ": " << r.failure;
      continue;
    }
    ++solved;
    EXPECT_EQ(r.domain_set, ours.at(r.task)->domain_set) << r.task;
    EXPECT_EQ(r.fresh_solved, r.fresh_tried) << r.task;
    EXPECT_GT(r.memoized_motion_queries, 0) << r.task;
  }
  EXPECT_GE(solved, 7);  // all but stacking and sorting
}

// The scores are a required option: no default, oracle-made or otherwise, stands in for them.
TEST(InferenceBenchmark, WithoutAScoresProviderItRefusesToRun) {
  InferenceBenchOptions options;
  options.tasks = {"painting"};
  EXPECT_THROW(run_inference_benchmark(options), InputError);
}

TEST(InferenceBenchmark, AlgorithmOneNeedsAtMostAFifthOfContractionsQueries) {
  InferenceBenchOptions options;
  options.methods = {Method::kOurs, Method::kContraction};
  options.demos = 3;
  options.fresh_per_count = 1;
  options.demo_seed_sets = 1;
  options.scores = model_scores();  // the shipped estimators: nothing known in advance
  const auto rows = run_inference_benchmark(options);
  std::map<std::string, const InferenceBenchRow*> ours, contraction;
  for (const auto& r : rows)
    (r.method == Method::kOurs ? ours : contraction)[r.task] = &r;
  ASSERT_EQ(ours.size(), 9u);
  for (const auto& [task, o] : ours) {
    const InferenceBenchRow* c = contraction.at(task);
    ASSERT_TRUE(o->solved && c->solved) << task << ": " << o->failure << c->failure;
    EXPECT_EQ(o->domain_set, c->domain_set) << task;  // both reach the same minimal domain
    EXPECT_LE(o->motion_queries * 5, c->motion_queries) << task;
  }
  Json j = to_json(options, rows);
  EXPECT_EQ(j["scores_source"], "model");
  EXPECT_EQ(j["ratios"].size(), 9u);
}

// The composed tasks were never trained on: the estimator misses what only they use (labeling's
// goal predicate and action score near 0), and goal support puts those in D before the first test.
// From one demonstration each, Algorithm 1 with the shipped estimators finds a domain that solves
// fresh problems, with at most half the queries of Contraction where Contraction finds one at all.
TEST(InferenceBenchmark, ComposedTasksFromOneDemonstrationWithTheLearnedScores) {
  InferenceBenchOptions options;
  options.tasks = {"unpack-and-cook", "cook-and-plate", "labeling"};
  options.methods = {Method::kOurs, Method::kContraction};
  options.demos = 1;
  options.fresh_per_count = 1;
  options.demo_seed_sets = 2;
  options.fresh_at_max = 2;
  options.scores = model_scores();
  const auto rows = run_inference_benchmark(options);
  std::map<std::string, const InferenceBenchRow*> ours, contraction;
  for (const auto& r : rows)
    (r.method == Method::kOurs ? ours : contraction)[r.task] = &r;
  ASSERT_EQ(ours.size(), 3u);
  for (const auto& [task, o] : ours) {
    ASSERT_TRUE(o->solved) << task << ": " << o->failure;
    EXPECT_EQ(o->fresh_solved, o->fresh_tried) << task << ": " << o->fresh_failure;
    EXPECT_EQ(o->fresh_max_solved, o->fresh_max_tried) << task << ": " << o->fresh_max_failure;
    EXPECT_EQ(o->fresh_max_tried, 4) << task;
    const InferenceBenchRow* c = contraction.at(task);
    if (c->solved) {
      EXPECT_LE(o->motion_queries * 2, c->motion_queries) << task;
    }
  }
}

}  // namespace
}  // namespace di::experiments

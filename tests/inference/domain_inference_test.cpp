// The pipeline's front door on the real stack: the shipped stacking demonstration, strict TAMP
// validation, scores from a provider.
#include "inference/domain_inference.h"

#include <gtest/gtest.h>

#include "core/data_dir.h"
#include "core/error.h"
#include "tasks/tasks.h"

namespace di::inference::front_door_test {
namespace {

const tamp::Vocabulary& vocabulary() {
  return tamp::Vocabulary::standard();
}

std::vector<demo::LogicalTrajectory> stacking_demonstration() {
  return logical_trajectories(vocabulary(),
                              {demo::load_demonstration(data_path("demos/stacking-n3-s0.json"))});
}

// Noisy scores around the stacking oracle, counting how often they are asked for.
ScoresProvider oracle_stacking_scores(int& calls) {
  return [&calls](const std::vector<demo::LogicalTrajectory>& demonstrations) {
    ++calls;
    EXPECT_EQ(demonstrations.size(), 1u);
    const tamp::Signature& sig = vocabulary().signature();
    return scores_around(sig, domain_set_of(sig, tasks::oracle_domain("stacking")), 0.85, 0.15, 0.1,
                         3);
  };
}

std::vector<tamp::TampProblem> validation() {
  return tasks::generate_many("stacking", 3, 2, 300);
}

TEST(DomainInference, OnOracleScoresRunsTheSearchAsWiredByHand) {
  int calls = 0;
  InferenceOptions options;
  options.tester.memoize = true;
  DomainInference inference(vocabulary(), stacking_demonstration(), validation(),
                            oracle_stacking_scores(calls), options);
  const InferenceResult inferred = inference.run();
  ASSERT_TRUE(inferred.answered()) << inferred.search.failure;
  ASSERT_TRUE(inferred.scores.has_value());

  const DomainBuilder builder(vocabulary().signature(), stacking_demonstration());
  TampTester tester(vocabulary(), validation(), options.tester);
  const SearchResult by_hand = search(builder, &*inferred.scores, tester, options.search);
  EXPECT_EQ(inferred.search.domain_set, by_hand.domain_set);
  EXPECT_EQ(inferred.search.tests, by_hand.tests);
  EXPECT_EQ(inferred.search.motion_queries, by_hand.motion_queries);
  EXPECT_EQ(inferred.search.memoized_motion_queries, by_hand.memoized_motion_queries);
  EXPECT_EQ(inferred.search.trace.size(), by_hand.trace.size());
  EXPECT_GT(inferred.search.motion_queries + inferred.search.memoized_motion_queries, 0);
}

InferenceOptions memoized() {
  InferenceOptions options;
  options.tester.memoize = true;
  return options;
}

TEST(DomainInference, AsksTheProviderOnceAcrossRunsAndEachRunHasItsOwnTester) {
  int calls = 0;
  DomainInference inference(vocabulary(), stacking_demonstration(), validation(),
                            oracle_stacking_scores(calls), memoized());
  const InferenceResult first = inference.run();
  const InferenceResult second = inference.run();
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(first.search.domain_set, second.search.domain_set);
  // No memo is shared between runs: the second poses the same queries again.
  EXPECT_EQ(first.search.motion_queries, second.search.motion_queries);
  EXPECT_GT(second.search.motion_queries, 0);
}

TEST(DomainInference, ABlindBaselineNeedsNoProviderAndAlgorithmOneDoes) {
  InferenceOptions options;
  options.search.method = Method::kContraction;
  options.search.budget.max_tests = 2;
  DomainInference inference(vocabulary(), stacking_demonstration(), validation(), {}, options);
  const InferenceResult blind = inference.run();
  EXPECT_FALSE(blind.scores.has_value());
  EXPECT_EQ(blind.search.method, Method::kContraction);
  EXPECT_GT(blind.search.tests, 0);
  inference.options().search.method = Method::kOurs;
  EXPECT_THROW(inference.run(), InputError);
}

// The deadline covers the run: one already passed stops the search before its first test.
TEST(DomainInference, APassedDeadlineStopsTheSearch) {
  int calls = 0;
  DomainInference inference(vocabulary(), stacking_demonstration(), validation(),
                            oracle_stacking_scores(calls));
  const InferenceResult r = inference.run(Deadline::after_seconds(0));
  EXPECT_TRUE(r.search.budget_exhausted);
  EXPECT_EQ(r.search.budget_reason, "time limit");
  EXPECT_FALSE(r.answered());
}

}  // namespace
}  // namespace di::inference::front_door_test

// The TAMP tester and the domain search on the real stack: demonstrations recorded in the world,
// candidate domains tested by strict TAMP solves.
#include "inference/tamp_tester.h"

#include <gtest/gtest.h>

#include "demo/demonstration.h"
#include "inference/domain_builder.h"
#include "inference/scores.h"
#include "inference/search.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::inference {
namespace {

const tamp::Signature& signature() {
  return tamp::Vocabulary::standard().signature();
}

TEST(TampTester, OracleDomainSolvesValidationProblemsAndCountsTheirCost) {
  const pddl::Domain& oracle = tasks::oracle_domain("stacking");
  TampTester tester(tasks::generate_many("stacking", 3, 3, 100));
  TestOutcome outcome = tester.test(domain_set_of(signature(), oracle), oracle);
  EXPECT_TRUE(outcome.solved) << outcome.failure;
  EXPECT_EQ(outcome.problems_solved, 3);
  EXPECT_EQ(outcome.problems_tried, 3);
  EXPECT_GT(outcome.motion_queries, 0);
  EXPECT_GE(outcome.planner_calls, 3);
}

// A demonstration recorded now: solve a generated problem with the oracle domain.
demo::LogicalTrajectory recorded(const std::string& task, int objects, std::uint64_t seed) {
  tamp::TampProblem p = tasks::generate(task, objects, seed);
  tamp::SolveOptions keep;
  keep.keep_trajectory = true;
  tamp::TampSolver solver;
  tamp::SolveResult r = solver.solve(tasks::oracle_domain(task), p, keep);
  EXPECT_TRUE(r.success) << r.reason;
  return demo::logical_trajectory(demo::record_demonstration(p, r, solver.robot()));
}

TEST(TampTester, UnstackingWithoutClearFailsInExecution) {
  DomainBuilder builder(signature(), {recorded("unstacking", 4, 7)});
  DomainSet oracle = domain_set_of(signature(), tasks::oracle_domain("unstacking"));
  Element clear = Element::predicate(*signature().find_predicate("clear"));
  ASSERT_TRUE(oracle.contains(clear));
  TampTester tester(tasks::generate_many("unstacking", 4, 5, 200));
  TestOptions all;
  all.stop_at_first_failure = false;
  TestOutcome with = tester.test(oracle, builder.build(oracle).domain, all);
  TestOutcome without =
      tester.test(oracle.without(clear), builder.build(oracle.without(clear)).domain, all);
  EXPECT_TRUE(with.solved) << with.failure;
  EXPECT_EQ(with.problems_solved, 5);
  // The plan picks a covered block; the world refuses, and the test says so.
  EXPECT_FALSE(without.solved);
  EXPECT_LT(without.problems_solved, with.problems_solved);
  EXPECT_NE(without.failure.find("covered"), std::string::npos) << without.failure;
}

// The shipped stacking demonstration (3 blocks) and noisy scores around the stacking oracle.
DomainBuilder shipped_stacking_demonstration() {
  demo::Demonstration d =
      demo::load_demonstration(std::string(DI_SOURCE_DIR) + "/data/demos/stacking-n3-s0.json");
  return DomainBuilder(signature(), {demo::logical_trajectory(d)});
}
Scores stacking_scores() {
  DomainSet oracle = domain_set_of(signature(), tasks::oracle_domain("stacking"));
  return scores_around(signature(), oracle, 0.85, 0.15, 0.1, 3);
}

TEST(TampSearch, AlgorithmOneInfersTheStackingDomainFromOneDemonstration) {
  const DomainBuilder builder = shipped_stacking_demonstration();
  const Scores scores = stacking_scores();
  TampTester tester(tasks::generate_many("stacking", 3, 3, 300));
  SearchOptions options;
  options.method = Method::kOurs;
  SearchResult result = search(builder, &scores, tester, options);
  ASSERT_TRUE(result.solved) << result.failure;
  EXPECT_GT(result.motion_queries, 0);
  // The inferred domain solves fresh, larger problems.
  TampTester fresh(tasks::generate_many("stacking", 6, 5, 400));
  TestOutcome outcome = fresh.test(result.domain_set, result.domain);
  EXPECT_TRUE(outcome.solved) << outcome.failure << "\n"
                              << to_string(signature(), result.domain_set);
}

TEST(TampSearch, MemoizedQueriesChangeNothingButTheCount) {
  const DomainBuilder builder = shipped_stacking_demonstration();
  const Scores scores = stacking_scores();
  SearchOptions options;
  options.method = Method::kOurs;
  TampTester plain_tester(tasks::generate_many("stacking", 3, 3, 300));
  TampTester memo_tester(tasks::generate_many("stacking", 3, 3, 300), {}, true);
  const SearchResult plain = search(builder, &scores, plain_tester, options);
  const SearchResult memo = search(builder, &scores, memo_tester, options);
  ASSERT_TRUE(plain.solved) << plain.failure;
  EXPECT_EQ(memo.solved, plain.solved);
  EXPECT_EQ(memo.domain_set, plain.domain_set);
  ASSERT_EQ(memo.trace.size(), plain.trace.size());
  for (std::size_t i = 0; i < plain.trace.size(); ++i)
    EXPECT_EQ(memo.trace[i].outcome.solved, plain.trace[i].outcome.solved) << i;
  EXPECT_EQ(plain.memoized_motion_queries, 0);
  EXPECT_GT(memo.memoized_motion_queries, 0);
  EXPECT_EQ(memo.motion_queries + memo.memoized_motion_queries, plain.motion_queries);
}

}  // namespace
}  // namespace di::inference

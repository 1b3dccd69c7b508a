#include "inference/symbolic_tester.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "fixtures.h"
#include "inference/domain_builder.h"

namespace di::inference {
namespace {

using testing::demonstration;
using testing::oracle_set;
using testing::random_problems;
using testing::reference_domain;

class SymbolicTesterTest : public ::testing::Test {
 protected:
  pddl::Domain world = reference_domain();
  tamp::Signature sig = signature_of(world);
  demo::LogicalTrajectory demo = demonstration(world);
  DomainBuilder builder{sig, {demo}};
};

TEST_F(SymbolicTesterTest, SignatureOfReferenceDomain) {
  ASSERT_EQ(sig.predicates.size(), 10u);
  ASSERT_EQ(sig.actions.size(), 8u);
  EXPECT_EQ(sig.predicates[0], (tamp::ElementSignature{"on", {"block", "block"}}));
  EXPECT_EQ(sig.predicates[4], (tamp::ElementSignature{"handempty", {}}));
  EXPECT_EQ(sig.actions[2], (tamp::ElementSignature{"stack", {"block", "block"}}));
  EXPECT_TRUE(sig.types.find_type("block").has_value());
  EXPECT_TRUE(sig.types.predicates.empty());
}

TEST_F(SymbolicTesterTest, RecordTrajectoryKeepsEveryState) {
  ASSERT_EQ(demo.steps.size(), 9u);
  EXPECT_EQ(demo.objects.size(), 4u);
  EXPECT_EQ(demo.steps[0].action, "unstack");
  EXPECT_EQ(demo.steps[0].args, (std::vector<std::string>{"b3", "b2"}));
  EXPECT_EQ(demo.steps[0].pre_image, demo.initial);
  EXPECT_TRUE(demo.steps[0].post_image.count({"holding", {"b3"}}));
  for (std::size_t i = 1; i < demo.steps.size(); ++i)
    EXPECT_EQ(demo.steps[i].pre_image, demo.steps[i - 1].post_image);
  EXPECT_EQ(demo.steps.back().post_image, demo.final);
  EXPECT_TRUE(demo.final.count({"on", {"b1", "b2"}}));
  EXPECT_TRUE(demo.final.count({"painted", {"b1"}}));
}

TEST_F(SymbolicTesterTest, RecordTrajectoryRejectsInapplicableStep) {
  pddl::Problem p = pddl::parse_problem(testing::kDemoProblem, world, "demo");
  pddl::Plan plan = pddl::parse_plan("(pick-up b2)", world, p, "plan");
  EXPECT_THROW(record_trajectory(world, p, plan), InputError);
}

TEST_F(SymbolicTesterTest, OracleDomainSolvesAndCountsExecutedSteps) {
  SymbolicTester tester(world, random_problems("v", 4, 3, 5, 7));
  DomainSet oracle = oracle_set(sig);
  TestOutcome o = tester.test(oracle, builder.build(oracle).domain);
  EXPECT_TRUE(o.solved) << o.failure;
  EXPECT_EQ(o.problems_solved, 4);
  EXPECT_EQ(o.problems_tried, 4);
  EXPECT_EQ(o.planner_calls, 4);
  EXPECT_GT(o.motion_queries, 4);
  EXPECT_EQ(o.memoized_motion_queries, 0);
  EXPECT_TRUE(o.failure.empty());
}

TEST_F(SymbolicTesterTest, ReferenceDomainItselfSolves) {
  SymbolicTester tester(world, random_problems("v", 3, 3, 6, 11));
  TestOutcome o = tester.test(DomainSet::full(sig), world);
  EXPECT_TRUE(o.solved) << o.failure;
}

TEST_F(SymbolicTesterTest, MissingGoalPredicateFailsWithoutPlannerCall) {
  SymbolicTester tester(world, random_problems("v", 3, 3, 5, 7));
  DomainSet set = oracle_set(sig).without(Element::predicate(*sig.find_predicate("on")));
  TestOutcome o = tester.test(set, builder.build(set).domain);
  EXPECT_FALSE(o.solved);
  EXPECT_EQ(o.problems_tried, 1);  // stops at the first failure
  EXPECT_EQ(o.planner_calls, 0);
  EXPECT_EQ(o.motion_queries, 0);
  EXPECT_NE(o.failure.find("outside the domain set"), std::string::npos) << o.failure;
}

TEST_F(SymbolicTesterTest, UnsoundDomainFailsInTheWorld) {
  // Without handempty the candidate lets the robot pick a block while holding another; without
  // ontable it may pick a block from a tower. Some of these plans break in the world.
  SymbolicTester tester(world, random_problems("v", 6, 4, 6, 3));
  DomainSet set = oracle_set(sig).without(Element::predicate(*sig.find_predicate("holding")));
  TestOutcome o = tester.test(set, builder.build(set).domain);
  EXPECT_FALSE(o.solved);
  EXPECT_NE(o.failure.find("fails in the world"), std::string::npos) << o.failure;
  EXPECT_GE(o.motion_queries, 1);
}

TEST_F(SymbolicTesterTest, NoEarlyStopMeasuresEveryProblem) {
  SymbolicTester tester(world, random_problems("v", 4, 3, 5, 7));
  DomainSet set = oracle_set(sig).without(Element::predicate(*sig.find_predicate("on")));
  TestOutcome o = tester.test(set, builder.build(set).domain, {.stop_at_first_failure = false});
  EXPECT_EQ(o.problems_tried, 4);
  EXPECT_EQ(o.problems_solved, 0);
}

TEST_F(SymbolicTesterTest, MemoizationCountsRepeatedQueriesSeparately) {
  SymbolicTesterOptions opts;
  opts.memoize_queries = true;
  SymbolicTester tester(world, random_problems("v", 3, 3, 5, 7), opts);
  DomainSet oracle = oracle_set(sig);
  pddl::Domain d = builder.build(oracle).domain;
  TestOutcome first = tester.test(oracle, d);
  TestOutcome second = tester.test(oracle, d);
  EXPECT_TRUE(second.solved);
  EXPECT_EQ(second.motion_queries, 0);
  EXPECT_EQ(second.memoized_motion_queries, first.motion_queries + first.memoized_motion_queries);
}

TEST_F(SymbolicTesterTest, StopsAtThePassedDeadline) {
  SymbolicTester tester(world, random_problems("v", 3, 3, 5, 7));
  DomainSet oracle = oracle_set(sig);
  TestOutcome o =
      tester.test(oracle, builder.build(oracle).domain, {.deadline = Deadline::after_seconds(0)});
  EXPECT_TRUE(o.timed_out);
  EXPECT_FALSE(o.solved);
  EXPECT_EQ(o.problems_tried, 0);
}

TEST_F(SymbolicTesterTest, RejectsProblemsOutsideTheReference) {
  LogicalProblem p;
  p.name = "bad";
  p.objects = {{"b1", "block"}};
  p.goal = {{"levitating", {"b1"}}};
  EXPECT_THROW(SymbolicTester(world, {p}), InputError);
  p.goal = {{"clear", {"b9"}}};
  EXPECT_THROW(SymbolicTester(world, {p}), InputError);
}

}  // namespace
}  // namespace di::inference

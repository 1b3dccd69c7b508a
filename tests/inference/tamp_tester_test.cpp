// The TAMP tester and the domain search on the real stack: demonstrations recorded in the world,
// candidate domains tested by strict TAMP solves.
#include "inference/tamp_tester.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/data_dir.h"
#include "demo/demonstration.h"
#include "inference/domain_builder.h"
#include "inference/scores.h"
#include "inference/search.h"
#include "pddl/parser.h"
#include "pddl/validator.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::inference {
namespace {

const tamp::Vocabulary& vocabulary() {
  return tamp::Vocabulary::standard();
}
const tamp::Signature& signature() {
  return vocabulary().signature();
}

TEST(TampTester, OracleDomainSolvesValidationProblemsAndCountsTheirCost) {
  const pddl::Domain& oracle = tasks::oracle_domain("stacking");
  TampTester tester(vocabulary(), tasks::generate_many("stacking", 3, 3, 100));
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
  tamp::TampSolver solver(vocabulary());
  tamp::SolveResult r = solver.solve(tasks::oracle_domain(task), p, keep);
  EXPECT_TRUE(r.success) << r.reason;
  return demo::logical_trajectory(solver.vocabulary(),
                                  demo::record_demonstration(p, r, solver.robot()));
}

TEST(TampTester, UnstackingWithoutClearFailsInExecution) {
  DomainBuilder builder(signature(), {recorded("unstacking", 4, 7)});
  DomainSet oracle = domain_set_of(signature(), tasks::oracle_domain("unstacking"));
  Element clear = Element::predicate(*signature().find_predicate("clear"));
  ASSERT_TRUE(oracle.contains(clear));
  TampTester tester(vocabulary(), tasks::generate_many("unstacking", 4, 5, 200));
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

// The oracle unstacking domain with `on` dropped: unstack ?x ?y then binds ?y to nothing, and the
// planner may name any block there.
pddl::Domain unstacking_without_on() {
  return pddl::parse_domain(R"((define (domain unstacking-without-on)
  (:requirements :strips :typing)
  (:types item place - object
          block food disc pen - item
          zone sink stove bin plate peg - place)
  (:predicates (on-table ?x - item) (clear ?x - object) (holding ?x - item) (hand-empty))
  (:action unstack
    :parameters (?x - item ?y - item)
    :precondition (and (hand-empty) (clear ?x))
    :effect (and (holding ?x) (clear ?y) (not (hand-empty)) (not (clear ?x))))
  (:action put-down
    :parameters (?x - item)
    :precondition (holding ?x)
    :effect (and (on-table ?x) (clear ?x) (hand-empty) (not (holding ?x))))))",
                            "unstacking-without-on");
}

TampTesterOptions plain_options(int tie_breakings, int rebound_plans, bool memoize = false) {
  TampTesterOptions o;
  o.tie_breakings = tie_breakings;
  o.rebound_plans = rebound_plans;
  o.memoize = memoize;
  return o;
}

// infer's default Q_v for unstacking: three one-tower problems of 3 blocks.
std::vector<tamp::TampProblem> unstacking_validation() {
  return tasks::generate_many("unstacking", tasks::default_validation_objects("unstacking"), 3,
                              1000);
}

TEST(TampTester, UnderConstrainedUnstackingIsRejectedOnThreeObjectProblems) {
  const pddl::Domain lucky = unstacking_without_on();
  const DomainSet set = domain_set_of(signature(), lucky);
  // One plan per problem: in a tower of three the only block worth clearing is the one under the
  // top, so the planner names the right ?y and the domain passes by luck.
  EXPECT_TRUE(TampTester(vocabulary(), unstacking_validation(), plain_options(1, 0))
                  .test(set, lucky)
                  .solved);
  // More tie-breakings do not help here: the heuristic, not a tie, picks ?y.
  EXPECT_TRUE(TampTester(vocabulary(), unstacking_validation(), plain_options(3, 0))
                  .test(set, lucky)
                  .solved);
  // A plan the domain admits as well, with another block as ?y, is refused by the world.
  TampTester tester(vocabulary(), unstacking_validation());
  const TestOutcome o = tester.test(set, lucky);
  EXPECT_FALSE(o.solved);
  EXPECT_NE(o.failure.find("a plan the domain admits as well"), std::string::npos) << o.failure;
  EXPECT_NE(o.failure.find("it is not on it"), std::string::npos) << o.failure;
  // The oracle, which binds ?y with (on ?x ?y), passes the same tester.
  const pddl::Domain& oracle = tasks::oracle_domain("unstacking");
  const TestOutcome right = tester.test(domain_set_of(signature(), oracle), oracle);
  EXPECT_TRUE(right.solved) << right.failure;
}

TEST(TampTester, ReboundPlansChangeOneUnconstrainedArgumentAndStayValid) {
  const pddl::Domain lucky = unstacking_without_on();
  const tamp::TampProblem problem = unstacking_validation().front();
  const std::optional<pddl::Problem> task =
      tamp::initial_planning_problem(vocabulary(), lucky, problem);
  ASSERT_TRUE(task);
  const std::optional<pddl::Plan> plan = tamp::initial_task_plan(vocabulary(), lucky, problem);
  ASSERT_TRUE(plan);
  const std::vector<pddl::Plan> variants = rebound_plans(lucky, *task, *plan);
  ASSERT_FALSE(variants.empty());
  const auto unstack = static_cast<pddl::ActionId>(*lucky.find_action("unstack"));
  for (const pddl::Plan& v : variants) {
    EXPECT_TRUE(pddl::validate(lucky, *task, v).valid);
    ASSERT_EQ(v.size(), plan->size());
    int changed = 0;
    for (std::size_t s = 0; s < v.size(); ++s) {
      if (v[s] == (*plan)[s])
        continue;
      ++changed;
      EXPECT_EQ(v[s].action, unstack);
      EXPECT_EQ(v[s].args[0], (*plan)[s].args[0]);  // ?x is constrained by (clear ?x)
    }
    EXPECT_EQ(changed, 1);
  }
  // The oracle's unstack binds both arguments: nothing to rebind.
  const pddl::Domain& oracle = tasks::oracle_domain("unstacking");
  const auto oracle_task = tamp::initial_planning_problem(vocabulary(), oracle, problem);
  EXPECT_TRUE(
      rebound_plans(oracle, *oracle_task, *tamp::initial_task_plan(vocabulary(), oracle, problem))
          .empty());
}

// Sorting: the blocks can go in any order, so other tie-breakings give other plans.
TEST(TampTester, KTieBreakingsWithTheMemoPoseAtMostKTimesTheQueriesOfOneRun) {
  const pddl::Domain& oracle = tasks::oracle_domain("sorting");
  const DomainSet set = domain_set_of(signature(), oracle);
  const auto problems = tasks::generate_many("sorting", 4, 3, 1000);
  const TestOutcome one =
      TampTester(vocabulary(), problems, plain_options(1, 0, true)).test(set, oracle);
  ASSERT_TRUE(one.solved) << one.failure;
  ASSERT_GT(one.motion_queries, 0);
  for (const int k : {2, 3}) {
    const TestOutcome o =
        TampTester(vocabulary(), problems, plain_options(k, 0, true)).test(set, oracle);
    EXPECT_TRUE(o.solved) << o.failure;
    // Every problem was planned again under each further tie-breaking.
    EXPECT_EQ(o.planner_calls, k * one.planner_calls);
    EXPECT_GT(o.motion_queries, one.motion_queries) << "some tie-breaking gave another plan";
    EXPECT_LE(o.motion_queries, k * one.motion_queries);
    EXPECT_GT(o.memoized_motion_queries, 0) << "plans share their first steps";
  }
}

TEST(TampTester, ACandidateThatFailsTheFirstPlanCostsWhatItCostWithOnePlan) {
  DomainBuilder builder(signature(), {recorded("unstacking", 4, 7)});
  DomainSet oracle = domain_set_of(signature(), tasks::oracle_domain("unstacking"));
  const DomainSet set = oracle.without(Element::predicate(*signature().find_predicate("clear")));
  const pddl::Domain domain = builder.build(set).domain;
  const auto problems = tasks::generate_many("unstacking", 4, 5, 200);
  const TestOutcome one = TampTester(vocabulary(), problems, plain_options(1, 0)).test(set, domain);
  const TestOutcome robust =
      TampTester(vocabulary(), problems, plain_options(3, 2)).test(set, domain);
  ASSERT_FALSE(one.solved);
  EXPECT_EQ(robust, one);
}

// The shipped stacking demonstration (3 blocks) and noisy scores around the stacking oracle.
DomainBuilder shipped_stacking_demonstration() {
  demo::Demonstration d = demo::load_demonstration(data_path("demos/stacking-n3-s0.json"));
  return DomainBuilder(signature(), {demo::logical_trajectory(vocabulary(), d)});
}
Scores stacking_scores() {
  DomainSet oracle = domain_set_of(signature(), tasks::oracle_domain("stacking"));
  return scores_around(signature(), oracle, 0.85, 0.15, 0.1, 3);
}

TEST(TampSearch, AlgorithmOneInfersTheStackingDomainFromOneDemonstration) {
  const DomainBuilder builder = shipped_stacking_demonstration();
  const Scores scores = stacking_scores();
  TampTester tester(vocabulary(), tasks::generate_many("stacking", 3, 3, 300));
  SearchOptions options;
  options.method = Method::kOurs;
  SearchResult result = search(builder, &scores, tester, options);
  ASSERT_TRUE(result.solved) << result.failure;
  EXPECT_GT(result.motion_queries, 0);
  // The inferred domain solves fresh, larger problems.
  TampTester fresh(vocabulary(), tasks::generate_many("stacking", 6, 5, 400));
  TestOutcome outcome = fresh.test(result.domain_set, result.domain);
  EXPECT_TRUE(outcome.solved) << outcome.failure << "\n"
                              << to_string(signature(), result.domain_set);
}

TEST(TampSearch, MemoizedQueriesChangeNothingButTheCount) {
  const DomainBuilder builder = shipped_stacking_demonstration();
  const Scores scores = stacking_scores();
  SearchOptions options;
  options.method = Method::kOurs;
  TampTester plain_tester(vocabulary(), tasks::generate_many("stacking", 3, 3, 300));
  TampTester memo_tester(vocabulary(), tasks::generate_many("stacking", 3, 3, 300),
                         {.memoize = true});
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

// Issue 10's case: one 4-block demonstration and infer's default Q_v (three 3-block towers).
TEST(TampSearch, UnstackingFromOneDemonstrationKeepsWhatBindsUnstacksSecondArgument) {
  DomainBuilder builder(signature(), {recorded("unstacking", 4, 0)});
  const Scores scores =
      scores_around(signature(), domain_set_of(signature(), tasks::oracle_domain("unstacking")),
                    0.85, 0.15, 0.1, 0);
  TampTester tester(vocabulary(), unstacking_validation(),
                    plain_options(kDefaultTieBreakings, kDefaultReboundPlans, true));
  const SearchResult result = search(builder, &scores, tester);
  ASSERT_TRUE(result.solved) << result.failure;
  for (const FreeParameter& f : result.free_parameters)
    EXPECT_NE(f.action, "unstack") << to_string(f);
  const pddl::Action& unstack =
      result.domain.actions.at(static_cast<std::size_t>(*result.domain.find_action("unstack")));
  EXPECT_TRUE(pddl::unconstrained_parameters(unstack).empty());
  EXPECT_TRUE(result.domain_set.contains_predicate(*signature().find_predicate("on")));
  TampTester fresh(vocabulary(), tasks::generate_many("unstacking", 9, 4, 5000),
                   plain_options(1, 0));
  TestOptions all;
  all.stop_at_first_failure = false;
  const TestOutcome o = fresh.test(result.domain_set, result.domain, all);
  EXPECT_EQ(o.problems_solved, 4) << o.failure;
}

}  // namespace
}  // namespace di::inference

namespace di::inference {
namespace {

// The refusal and the planner's verdict come with the outcome, for the precondition refinement.
TEST(TampTester, ReportsTheRefusedStepInItsStateAndWhetherAProblemHasNoPlan) {
  DomainBuilder builder(signature(), {recorded("unstacking", 4, 7)});
  const DomainSet oracle = domain_set_of(signature(), tasks::oracle_domain("unstacking"));
  const DomainSet without_clear =
      oracle.without(Element::predicate(*signature().find_predicate("clear")));
  TampTester tester(vocabulary(), tasks::generate_many("unstacking", 4, 5, 200));
  const TestOutcome refused = tester.test(without_clear, builder.build(without_clear).domain);
  ASSERT_FALSE(refused.solved);
  EXPECT_FALSE(refused.no_plan);
  ASSERT_TRUE(refused.refused) << refused.failure;
  EXPECT_EQ(refused.refused->problem, refused.failed_problem);
  EXPECT_EQ(refused.refused->action, "unstack");
  // The state it was tried in, over all of P: the block it took is covered.
  ASSERT_EQ(refused.refused->args.size(), 2u);
  EXPECT_FALSE(refused.refused->state.count({"clear", {refused.refused->args[0]}}));
  EXPECT_TRUE(refused.refused->state.count({"hand-empty", {}}));

  // Without put-down nothing can be taken apart: the planner proves there is no plan.
  const DomainSet no_put_down =
      oracle.without(Element::action(*signature().find_action("put-down")));
  const pddl::Domain stuck = builder.build(no_put_down).domain;
  const TestOutcome none = tester.test(no_put_down, stuck);
  EXPECT_TRUE(none.no_plan) << none.failure;
  EXPECT_FALSE(none.refused);
  EXPECT_EQ(none.failed_problem, 0);
  EXPECT_EQ(none.motion_queries, 0);
  EXPECT_EQ(tester.plannable(stuck, 0), Tester::Plannable::kNo);
  EXPECT_EQ(tester.plannable(builder.build(oracle).domain, 0), Tester::Plannable::kYes);
}

// Issue 23 on the real stack: in a demonstration of two blocks, the one block stacked onto stood
// on the table, so `stack` requires (on-table ?x2) and no tower of three has a plan whatever
// Algorithm 1 adds. The refinement drops that atom, through the strict TAMP tester, and the domain
// builds towers of nine.
TEST(TampSearch, ATwoBlockStackingDemonstrationIsRefinedToADomainThatBuildsTallTowers) {
  DomainBuilder builder(signature(), {recorded("stacking", 2, 20000)});
  const Scores scores = stacking_scores();
  const auto validation = tasks::generate_many("stacking", 3, 3, 1000);
  SearchOptions off;
  off.refine.enabled = false;
  TampTester plain_tester(vocabulary(), validation, {.memoize = true});
  const SearchResult plain = search(builder, &scores, plain_tester, off);
  EXPECT_FALSE(plain.solved);
  TampTester tester(vocabulary(), validation, {.memoize = true});
  const SearchResult result = search(builder, &scores, tester);
  ASSERT_TRUE(result.solved) << result.failure;
  const PreconditionAtom on_table{*signature().find_action("stack"),
                                  {*signature().find_predicate("on-table"), {1}}};
  ASSERT_EQ(result.refinement.dropped.size(), 1u);
  EXPECT_EQ(result.refinement.dropped[0].atom, on_table);
  TampTester fresh(vocabulary(), tasks::generate_many("stacking", 9, 2, 5000));
  const TestOutcome outcome = fresh.test(result.domain_set, result.domain);
  EXPECT_TRUE(outcome.solved) << outcome.failure << "\n"
                              << to_string(signature(), result.domain_set);
}

// Cook-and-plate without `clear`: the planner's plan for three items stacks them in the order the
// grounding lists them and passes; another order stacks onto an item still on the stove, which the
// world refuses (at 18 items the first plan does that too). A test against the domain with `clear`
// runs the plans of further orders that it rejects, and fails; a test against a domain that rejects
// none of them costs what the plain test costs, but for the planner calls.
TEST(TampTester, ATestAgainstATighterDomainRunsThePlansOnlyTheLooserOneAdmits) {
  DomainBuilder builder(signature(), {recorded("cook-and-plate", 3, 0)});
  const DomainSet with_clear = domain_set_of(signature(), tasks::oracle_domain("cook-and-plate"));
  const DomainSet without_clear =
      with_clear.without(Element::predicate(*signature().find_predicate("clear")));
  ASSERT_NE(with_clear, without_clear);
  const pddl::Domain tight = builder.build(with_clear).domain;
  const pddl::Domain loose = builder.build(without_clear).domain;
  const auto validation = tasks::generate_many(
      "cook-and-plate", tasks::default_validation_objects("cook-and-plate"), 3, 1000);
  const TestOutcome lucky =
      TampTester(vocabulary(), validation, {.memoize = true}).test(without_clear, loose);
  EXPECT_TRUE(lucky.solved) << lucky.failure;

  TestOptions against_tight;
  against_tight.loosened_from = &tight;
  const TestOutcome caught = TampTester(vocabulary(), validation, {.memoize = true})
                                 .test(without_clear, loose, against_tight);
  EXPECT_FALSE(caught.solved);
  EXPECT_NE(caught.failure.find("a domain with more preconditions rejects"), std::string::npos)
      << caught.failure;
  EXPECT_NE(caught.failure.find("covered"), std::string::npos) << caught.failure;
  ASSERT_TRUE(caught.refused);
  EXPECT_EQ(caught.refused->action, "take-out");

  // Against itself: no plan of another order is rejected, so none runs.
  const TestOutcome plain =
      TampTester(vocabulary(), validation, {.memoize = true}).test(with_clear, tight);
  TestOptions against_itself;
  against_itself.loosened_from = &tight;
  const TestOutcome same = TampTester(vocabulary(), validation, {.memoize = true})
                               .test(with_clear, tight, against_itself);
  ASSERT_TRUE(plain.solved) << plain.failure;
  EXPECT_TRUE(same.solved) << same.failure;
  EXPECT_EQ(same.motion_queries, plain.motion_queries);
  EXPECT_EQ(same.memoized_motion_queries, plain.memoized_motion_queries);
  EXPECT_EQ(same.planner_calls, plain.planner_calls + (kDefaultLooseningOrders - 1) *
                                                          static_cast<int>(validation.size()));

  // With one order (--loosening-orders 1) there is no loosening plan: the loose domain passes, as
  // it does without a tighter one, at the same cost.
  const TestOutcome off =
      TampTester(vocabulary(), validation, {.memoize = true, .loosening_orders = 1})
          .test(without_clear, loose, against_tight);
  EXPECT_TRUE(off.solved) << off.failure;
  EXPECT_EQ(off.motion_queries, lucky.motion_queries);
  EXPECT_EQ(off.planner_calls, lucky.planner_calls);
}

// The search on the same demonstration, with scores that leave `clear` out of the first domain and
// put it first among the rest: that domain solves Q_v under the planner's plans, and a plan of
// another order that the expansion's last domain rejects fails it in the world; the search goes on
// to add `clear` and keeps it through the contraction. The domain stacks 18 items.
TEST(TampSearch, CookAndPlateKeepsClearWhichOnlyAnotherOrderOfThreeItemsShowsIsNeeded) {
  DomainBuilder builder(signature(), {recorded("cook-and-plate", 3, 0)});
  const DomainSet oracle = domain_set_of(signature(), tasks::oracle_domain("cook-and-plate"));
  const int clear = *signature().find_predicate("clear");
  Scores scores =
      scores_around(signature(), oracle.without(Element::predicate(clear)), 0.85, 0.15, 0, 0);
  scores.predicates[static_cast<std::size_t>(clear)] = 0.3;
  const auto validation = tasks::generate_many(
      "cook-and-plate", tasks::default_validation_objects("cook-and-plate"), 3, 1000);
  TampTester tester(vocabulary(), validation, {.memoize = true});
  const SearchResult result = search(builder, &scores, tester);
  ASSERT_TRUE(result.solved) << result.failure;
  EXPECT_TRUE(result.domain_set.contains_predicate(clear))
      << to_string(signature(), result.domain_set);
  const bool first_solve_lacked_clear =
      std::any_of(result.trace.begin(), result.trace.end(), [&](const TraceEntry& t) {
        return (t.stage == "initial" || t.stage == "expand") && !t.set.contains_predicate(clear) &&
               t.outcome.failure.find("a domain with more preconditions rejects") !=
                   std::string::npos;
      });
  EXPECT_TRUE(first_solve_lacked_clear);
  TampTester fresh(vocabulary(), tasks::generate_many("cook-and-plate", 18, 1, 5000));
  const TestOutcome outcome = fresh.test(result.domain_set, result.domain);
  EXPECT_TRUE(outcome.solved) << outcome.failure << "\n"
                              << to_string(signature(), result.domain_set);
}

}  // namespace
}  // namespace di::inference

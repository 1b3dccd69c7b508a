#include "inference/search.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/error.h"
#include "fixtures.h"
#include "inference/symbolic_tester.h"

namespace di::inference {
namespace {

using testing::demonstration;
using testing::oracle_scores;
using testing::oracle_set;
using testing::random_problems;
using testing::reference_domain;
using testing::set_score;

class SearchTest : public ::testing::Test {
 protected:
  pddl::Domain world = reference_domain();
  tamp::Signature sig = signature_of(world);
  DomainBuilder builder{sig, {demonstration(world)}};
  std::vector<LogicalProblem> validation = random_problems("v", 5, 3, 6, 2024);
  DomainSet oracle = oracle_set(sig);

  SearchResult run(Method m, const Scores* scores, std::uint64_t seed = 1, Budget budget = {}) {
    SymbolicTester tester(world, validation);
    SearchOptions o;
    o.method = m;
    o.seed = seed;
    o.budget = budget;
    return search(builder, scores, tester, o);
  }

  // A solved domain set is minimal if no single element can be removed.
  bool minimal(const DomainSet& set) {
    SymbolicTester tester(world, validation);
    if (!tester.test(set, builder.build(set).domain).solved)
      return false;
    for (Element e : set.elements()) {
      DomainSet smaller = set.without(e);
      if (tester.test(smaller, builder.build(smaller).domain).solved)
        return false;
    }
    return true;
  }

  // Honest counts: the totals are the sums over the trace, which holds one entry per test.
  static void expect_consistent(const SearchResult& r) {
    EXPECT_EQ(static_cast<std::int64_t>(r.trace.size()), r.tests);
    std::int64_t queries = 0, calls = 0;
    for (const TraceEntry& t : r.trace) {
      queries += t.outcome.motion_queries;
      calls += t.outcome.planner_calls;
      EXPECT_EQ(t.motion_queries_total, queries);
      EXPECT_EQ(t.planner_calls_total, calls);
    }
    EXPECT_EQ(r.motion_queries, queries);
    EXPECT_EQ(r.planner_calls, calls);
    EXPECT_EQ(r.size, r.domain_set.size());
  }
};

TEST(SearchMethods, EveryNamedMethodHasARunnerAndItsNameParsesBack) {
  ASSERT_FALSE(methods().empty());
  for (const MethodInfo& info : methods()) {
    EXPECT_TRUE(has_runner(info.method)) << info.name;
    EXPECT_EQ(to_string(info.method), info.name);
    EXPECT_EQ(parse_method(info.name), info.method);
  }
  EXPECT_EQ(method_names().size(), methods().size());
  EXPECT_THROW(parse_method("simulated-annealing"), InputError);
}

TEST_F(SearchTest, OracleIsMinimalOnTheValidationSet) {
  EXPECT_TRUE(minimal(oracle));
}

TEST_F(SearchTest, FullDomainIsComplete) {
  SymbolicTester tester(world, validation);
  DomainSet full = DomainSet::full(sig);
  TestOutcome o = tester.test(full, builder.build(full).domain);
  EXPECT_TRUE(o.solved) << o.failure;
}

TEST_F(SearchTest, OursExpandsAndContractsToTheOracle) {
  Scores s = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  set_score(sig, s, "unstack", 0.45);  // an oracle element outside ω_top: expansion must add it
  set_score(sig, s, "painted", 0.7);   // a distractor inside ω_top: contraction must drop it
  SearchResult r = run(Method::kOurs, &s);
  EXPECT_TRUE(r.solved) << r.failure;
  EXPECT_FALSE(r.budget_exhausted);
  EXPECT_EQ(r.domain_set, oracle) << to_string(sig, r.domain_set);
  EXPECT_TRUE(r.unbuilt_actions.empty());
  ASSERT_GE(r.trace.size(), 2u);
  EXPECT_EQ(r.trace[0].stage, "initial");
  EXPECT_FALSE(r.trace[0].outcome.solved);
  EXPECT_EQ(r.trace[1].stage, "expand");
  EXPECT_EQ(r.trace[1].change, "+action unstack");
  EXPECT_TRUE(r.trace[1].outcome.solved);
  EXPECT_TRUE(r.goal_support.empty());  // ω_top holds the goal predicates and their achievers
  // Contraction tries every element of ω_top ∪ {unstack} once, except the goal predicates (on,
  // ontable).
  EXPECT_EQ(r.tests, 2 + oracle.size() + 1 - 2);
  for (const TraceEntry& t : r.trace)
    EXPECT_TRUE(t.change != "-predicate on" && t.change != "-predicate ontable") << t.change;
  expect_consistent(r);
}

// Whatever element of the oracle domain the estimator misses (scored 0.01, below every
// distractor), Algorithm 1 still finds the oracle domain. A goal predicate (on, ontable) or the
// only action that adds one (stack, put-down) costs no expansion at all: goal support puts it in D
// before the first test.
TEST_F(SearchTest, GoalSupportAddsMissedGoalPredicatesAndTheirAchieversWithoutATest) {
  const std::vector<std::string> goal_elements = {"on", "ontable", "stack", "put-down"};
  for (Element missed : oracle.elements()) {
    const std::string name = element_name(sig, missed);
    SCOPED_TRACE(name);
    Scores s = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
    set_score(sig, s, name, 0.01);
    SearchResult r = run(Method::kOurs, &s);
    ASSERT_TRUE(r.solved) << r.failure;
    EXPECT_EQ(r.domain_set, oracle) << to_string(sig, r.domain_set);
    expect_consistent(r);
    const bool goal_element =
        std::find(goal_elements.begin(), goal_elements.end(), name) != goal_elements.end();
    EXPECT_EQ(r.goal_support, goal_element ? std::vector<Element>{missed} : std::vector<Element>{});
    EXPECT_EQ(r.trace[0].outcome.solved, goal_element);
  }
}

// With every goal predicate and every achiever missed at once, goal support restores all four.
TEST_F(SearchTest, GoalSupportListsGoalPredicatesThenAchievers) {
  Scores s = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  for (const char* name : {"on", "ontable", "stack", "put-down"})
    set_score(sig, s, name, 0.01);
  const DomainSet top = top_domain_set(sig, s);
  SymbolicTester tester(world, validation);
  EXPECT_EQ(tester.goal_predicates(), (std::vector<std::string>{"on", "ontable"}));
  GoalSupport g = goal_support(builder, s, top, tester.goal_predicates());
  auto p = [&](const char* n) { return Element::predicate(*sig.find_predicate(n)); };
  auto a = [&](const char* n) { return Element::action(*sig.find_action(n)); };
  EXPECT_EQ(g.predicates, (std::vector<Element>{p("on"), p("ontable")}));
  EXPECT_EQ(g.added, (std::vector<Element>{p("on"), p("ontable"), a("stack"), a("put-down")}));
  // With ω_top already holding them, nothing is added.
  EXPECT_TRUE(goal_support(builder, s, oracle, tester.goal_predicates()).added.empty());
  EXPECT_THROW(goal_support(builder, s, top, {"no-such-predicate"}), InputError);
}

TEST_F(SearchTest, OursWithNoisyScoresFindsTheOracleAndGeneralizes) {
  std::vector<LogicalProblem> fresh = random_problems("fresh", 10, 2, 9, 99);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scores s = oracle_scores(sig, 0.75, 0.25, 0.15, seed);
    SearchResult r = run(Method::kOurs, &s);
    ASSERT_TRUE(r.solved) << "seed " << seed << ": " << r.failure;
    EXPECT_EQ(r.domain_set, oracle) << "seed " << seed << ": " << to_string(sig, r.domain_set);
    expect_consistent(r);
    SymbolicTester check(world, fresh);
    TestOutcome o = check.test(r.domain_set, r.domain, {.stop_at_first_failure = false});
    EXPECT_EQ(o.problems_solved, 10) << o.failure;
  }
}

TEST_F(SearchTest, ContractionFindsAMinimalDomainAtHigherCost) {
  SearchResult c = run(Method::kContraction, nullptr, 3);
  ASSERT_TRUE(c.solved) << c.failure;
  EXPECT_TRUE(minimal(c.domain_set)) << to_string(sig, c.domain_set);
  EXPECT_EQ(c.domain_set, oracle);
  EXPECT_EQ(c.tests, 1 + static_cast<std::int64_t>(all_elements(sig).size()));
  expect_consistent(c);

  Scores s = oracle_scores(sig, 0.75, 0.25, 0.1, 4);
  SearchResult ours = run(Method::kOurs, &s);
  ASSERT_TRUE(ours.solved);
  // The target: at most a fifth of Contraction's motion queries with informative scores.
  EXPECT_LE(ours.motion_queries * 5, c.motion_queries)
      << "ours " << ours.motion_queries << " vs contraction " << c.motion_queries;
}

TEST_F(SearchTest, RibTerminatesWithHonestCounts) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SearchResult r = run(Method::kRib, nullptr, seed);
    EXPECT_FALSE(r.budget_exhausted);
    expect_consistent(r);
    if (r.solved) {
      EXPECT_TRUE(minimal(r.domain_set)) << to_string(sig, r.domain_set);
    }
    SearchResult again = run(Method::kRib, nullptr, seed);
    EXPECT_EQ(again.domain_set, r.domain_set);
    EXPECT_EQ(again.motion_queries, r.motion_queries);
  }
}

TEST_F(SearchTest, HillClimbingTerminatesWithHonestCounts) {
  SearchResult r = run(Method::kHillClimbing, nullptr, 5);
  EXPECT_FALSE(r.budget_exhausted);
  expect_consistent(r);
  EXPECT_EQ(r.trace[0].set, DomainSet());
  if (r.solved) {
    EXPECT_TRUE(minimal(r.domain_set)) << to_string(sig, r.domain_set);
  }
  for (const TraceEntry& t : r.trace) {
    if (t.stage == "climb") {
      EXPECT_EQ(t.outcome.problems_tried, static_cast<int>(validation.size()));
    }
  }
}

TEST_F(SearchTest, StrictHillClimbingStopsOnAPlateau) {
  SymbolicTester tester(world, validation);
  SearchOptions o;
  o.method = Method::kHillClimbing;
  o.plateau_moves = 0;
  SearchResult r = search(builder, nullptr, tester, o);
  // From ∅ no single element solves any problem, so the strict climb stops after one round.
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.tests, 1 + static_cast<std::int64_t>(all_elements(sig).size()));
  EXPECT_NE(r.failure.find("no single addition"), std::string::npos);
}

TEST_F(SearchTest, BudgetsStopTheSearch) {
  Scores s = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  set_score(sig, s, "put-down", 0.45);
  SearchResult r = run(Method::kOurs, &s, 1, Budget{.max_tests = 3});
  EXPECT_TRUE(r.budget_exhausted);
  EXPECT_EQ(r.budget_reason, "max tests");
  EXPECT_EQ(r.tests, 3);
  EXPECT_TRUE(r.solved);  // expansion succeeded at test 2: the best set so far is complete
  expect_consistent(r);

  SearchResult q = run(Method::kContraction, nullptr, 1, Budget{.max_motion_queries = 1});
  EXPECT_TRUE(q.budget_exhausted);
  EXPECT_EQ(q.budget_reason, "max motion queries");
  EXPECT_EQ(q.tests, 1);
  EXPECT_TRUE(q.solved);
  EXPECT_EQ(q.domain_set, DomainSet::full(sig));

  SearchResult t = run(Method::kHillClimbing, nullptr, 1, Budget{.time_s = 0});
  EXPECT_TRUE(t.budget_exhausted);
  EXPECT_EQ(t.budget_reason, "time limit");
  EXPECT_EQ(t.tests, 0);
  EXPECT_FALSE(t.solved);
}

TEST_F(SearchTest, MemoizedQueriesAreReportedSeparately) {
  SymbolicTesterOptions memo;
  memo.memoize_queries = true;
  SymbolicTester tester(world, validation, memo);
  SearchOptions o;
  o.method = Method::kContraction;
  SearchResult r = search(builder, nullptr, tester, o);
  SearchResult plain = run(Method::kContraction, nullptr, 0);
  EXPECT_EQ(r.domain_set, plain.domain_set);
  // Removing an unused element replays the same plans: those queries come from the memo.
  EXPECT_GT(r.memoized_motion_queries, 0);
  EXPECT_EQ(r.motion_queries + r.memoized_motion_queries, plain.motion_queries);
}

TEST_F(SearchTest, OursNeedsScores) {
  SymbolicTester tester(world, validation);
  EXPECT_THROW(search(builder, nullptr, tester, {}), InputError);
}

TEST_F(SearchTest, MethodNames) {
  for (Method m : {Method::kOurs, Method::kRib, Method::kContraction, Method::kHillClimbing})
    EXPECT_EQ(parse_method(to_string(m)), m);
  EXPECT_THROW(parse_method("greedy"), InputError);
}

TEST_F(SearchTest, JsonReport) {
  Scores s = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  SearchResult r = run(Method::kOurs, &s);
  Json j = to_json(sig, r);
  EXPECT_EQ(j["solved"], true);
  EXPECT_EQ(j["method"], "ours");
  EXPECT_EQ(j["predicates"], Json(testing::kOraclePredicates));
  EXPECT_EQ(j["actions"].size(), 4u);
  EXPECT_EQ(j["motion_queries"], r.motion_queries);
  EXPECT_EQ(j["trace"].size(), r.trace.size());
  EXPECT_TRUE(j["trace"][0].contains("problems_solved"));
}

}  // namespace
}  // namespace di::inference

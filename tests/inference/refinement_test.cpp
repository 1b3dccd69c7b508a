// The precondition refinement (inference/refinement.h) on the symbolic blocksworld of fixtures.h:
// demonstrations whose instances of an action all carry an atom of a needed predicate by
// coincidence, in every argument role, for every action of the domain; the motion level's safety
// net (a wrongly dropped atom is put back when the world refuses a step without it); what it
// reports when nothing works; and that it never runs where Algorithm 1 alone succeeds.
#include "inference/refinement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "fixtures.h"
#include "inference/search.h"
#include "inference/symbolic_tester.h"
#include "pddl/parser.h"
#include "pddl/writer.h"

namespace di::inference {
namespace {

using testing::demonstration;
using testing::oracle_scores;
using testing::oracle_set;
using testing::random_problems;
using testing::reference_domain;
using testing::set_score;

PreconditionAtom atom_of(const tamp::Signature& sig, const std::string& action,
                         const std::string& predicate, std::vector<int> params) {
  return {*sig.find_action(action), {*sig.find_predicate(predicate), std::move(params)}};
}

// Whether the built domain's action lists the atom in its precondition.
bool requires_atom(const pddl::Domain& domain, const tamp::Signature& sig,
                   const PreconditionAtom& a) {
  const auto id = domain.find_action(sig.actions[static_cast<std::size_t>(a.action)].name);
  if (!id)
    return false;
  const std::string& name = sig.predicates[static_cast<std::size_t>(a.atom.predicate)].name;
  for (const pddl::Literal& l : domain.actions[static_cast<std::size_t>(*id)].precondition) {
    if (domain.predicates[static_cast<std::size_t>(l.atom.predicate)].name != name)
      continue;
    std::vector<int> params;
    for (const pddl::Term& t : l.atom.args)
      params.push_back(t.index);
    if (params == a.atom.params)
      return true;
  }
  return false;
}

// The demonstration with `atom` true before and after every instance of its action, as if it had
// held there by chance: added to the instances whose pre- and post-images both lack it. nullopt
// when some instance has it on one side only (adding it would change the action's effects) or
// every instance has it already (then it is not a coincidence made here).
std::optional<demo::LogicalTrajectory> with_coincidence(demo::LogicalTrajectory t,
                                                        const tamp::Signature& sig,
                                                        const PreconditionAtom& atom) {
  const std::string& action = sig.actions[static_cast<std::size_t>(atom.action)].name;
  bool added = false;
  for (demo::LogicalStep& step : t.steps) {
    if (step.action != action)
      continue;
    const tamp::NamedAtom g = ground(sig, atom.atom, step.args);
    const bool before = step.pre_image.count(g) > 0, after = step.post_image.count(g) > 0;
    if (before != after)
      return std::nullopt;
    if (before)
      continue;
    step.pre_image.insert(g);
    step.post_image.insert(g);
    added = true;
  }
  if (!added)
    return std::nullopt;
  return t;
}

// Every lifted atom of `predicate` over the parameters of `action`: one per map of the predicate's
// argument positions to the action's parameters.
std::vector<PreconditionAtom> every_role(const tamp::Signature& sig, int action, int predicate) {
  const int k =
      static_cast<int>(sig.actions[static_cast<std::size_t>(action)].parameter_types.size());
  const int m =
      static_cast<int>(sig.predicates[static_cast<std::size_t>(predicate)].parameter_types.size());
  std::vector<PreconditionAtom> out;
  std::vector<int> params(static_cast<std::size_t>(m), 0);
  while (true) {
    out.push_back({action, {predicate, params}});
    int j = 0;
    while (j < m && ++params[static_cast<std::size_t>(j)] == k)
      params[static_cast<std::size_t>(j++)] = 0;
    if (j == m)
      break;
  }
  return out;
}

bool same_tests(const SearchResult& a, const SearchResult& b) {
  if (a.trace.size() != b.trace.size())
    return false;
  for (std::size_t i = 0; i < a.trace.size(); ++i) {
    const TraceEntry &x = a.trace[i], &y = b.trace[i];
    if (x.stage != y.stage || x.change != y.change || x.set != y.set || x.dropped != y.dropped ||
        !(x.outcome == y.outcome))
      return false;
  }
  return a.domain_set == b.domain_set && a.motion_queries == b.motion_queries &&
         a.tests == b.tests && a.planner_calls == b.planner_calls;
}

class RefinementTest : public ::testing::Test {
 protected:
  pddl::Domain world = reference_domain();
  tamp::Signature sig = signature_of(world);
  DomainSet oracle = oracle_set(sig);
  std::vector<LogicalProblem> validation = random_problems("v", 5, 3, 6, 2024);
  std::vector<LogicalProblem> fresh = random_problems("fresh", 10, 5, 9, 77);

  SearchResult run(std::vector<demo::LogicalTrajectory> demos, const Scores& scores, bool refine,
                   std::shared_ptr<const PreconditionPrior> prior = nullptr,
                   std::vector<LogicalProblem> problems = {}) {
    const DomainBuilder builder(sig, std::move(demos));
    SymbolicTester tester(world, problems.empty() ? validation : problems);
    SearchOptions o;
    o.refine.enabled = refine;
    o.refine.prior = std::move(prior);
    return search(builder, &scores, tester, o);
  }

  bool solves_fresh(const SearchResult& r) {
    SymbolicTester check(world, fresh);
    return check.test(r.domain_set, r.domain).solved;
  }
};

// The class of failures of issue 23: for every action of the domain, every needed predicate and
// every argument role, a demonstration whose instances all carry that atom by coincidence. Where
// the atom blocks the validation problems, Algorithm 1 alone fails and the refinement finds a
// domain without it, which also solves larger fresh problems; where it does not block, the
// refinement never runs and the search is Algorithm 1's, test for test.
TEST_F(RefinementTest, ACoincidentalAtomOfANeededPredicateInAnyRoleOfAnyActionIsRefinedAway) {
  const Scores scores = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  const demo::LogicalTrajectory base = demonstration(world);
  int blocking = 0;
  std::set<std::string> refined_actions, refined;
  for (const int action : oracle.actions()) {
    for (const int predicate : oracle.predicates()) {
      for (const PreconditionAtom& c : every_role(sig, action, predicate)) {
        const std::optional<demo::LogicalTrajectory> demo = with_coincidence(base, sig, c);
        if (!demo)
          continue;
        SCOPED_TRACE(to_string(sig, c));
        const SearchResult plain = run({*demo}, scores, false);
        const SearchResult with = run({*demo}, scores, true);
        ASSERT_TRUE(with.solved) << with.failure;
        EXPECT_TRUE(solves_fresh(with));
        if (plain.solved) {
          EXPECT_FALSE(with.refinement.ran);
          EXPECT_TRUE(same_tests(plain, with));
          continue;
        }
        ++blocking;
        refined.insert(to_string(sig, c));
        refined_actions.insert(sig.actions[static_cast<std::size_t>(action)].name);
        EXPECT_TRUE(with.refinement.ran);
        EXPECT_FALSE(requires_atom(with.domain, sig, c)) << pddl::write_domain(with.domain);
        const auto dropped =
            std::find_if(with.refinement.dropped.begin(), with.refinement.dropped.end(),
                         [&](const DroppedPrecondition& d) { return d.atom == c; });
        EXPECT_NE(dropped, with.refinement.dropped.end());
        // Only coincidences go: the domain is the oracle's elements and every precondition of
        // the reference world stays.
        EXPECT_EQ(with.domain_set, oracle) << to_string(sig, with.domain_set);
        const SearchResult from_base = run({base}, scores, false);
        for (const PreconditionRecord& p : from_base.preconditions)
          EXPECT_TRUE(requires_atom(with.domain, sig, p.atom) ||
                      !with.domain_set.contains_predicate(p.atom.atom.predicate))
              << to_string(sig, p.atom);
      }
    }
  }
  EXPECT_GE(blocking, 12);
  // Both roles of both binary actions, on the table (the cases of issue 23 are the second ones).
  for (const char* c : {"stack (ontable ?x1)", "stack (ontable ?x2)", "unstack (ontable ?x1)",
                        "unstack (ontable ?x2)"})
    EXPECT_TRUE(refined.count(c)) << c;
  EXPECT_EQ(refined_actions, (std::set<std::string>{"pick-up", "put-down", "stack", "unstack"}));
}

// Bound to fail without the refinement, and lacking the action it needs: the expansion adds that
// action next (Refiner::action_that_unblocks) rather than every better-scored distractor before
// it, which the contraction would then test out one by one.
TEST_F(RefinementTest, TheActionARefinementLacksComesBeforeTheDistractorsScoredAboveIt) {
  Scores scores = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  set_score(sig, scores, "unstack", 0.2);
  const std::vector<std::string> distractors = {"painted", "paint", "dry", "wet", "push"};
  for (std::size_t k = 0; k < distractors.size(); ++k)
    set_score(sig, scores, distractors[k], 0.45 - 0.03 * static_cast<double>(k));
  const PreconditionAtom coincidence = atom_of(sig, "unstack", "ontable", {1});
  const std::optional<demo::LogicalTrajectory> demo =
      with_coincidence(demonstration(world), sig, coincidence);
  ASSERT_TRUE(demo);
  const SearchResult plain = run({*demo}, scores, false);
  ASSERT_FALSE(plain.solved);
  const SearchResult with = run({*demo}, scores, true);
  ASSERT_TRUE(with.solved) << with.failure;
  EXPECT_EQ(with.domain_set, oracle) << to_string(sig, with.domain_set);
  ASSERT_EQ(with.refinement.dropped.size(), 1u);
  EXPECT_EQ(with.refinement.dropped[0].atom, coincidence);
  EXPECT_TRUE(solves_fresh(with));
  const auto first_expansion =
      std::find_if(with.trace.begin(), with.trace.end(),
                   [](const TraceEntry& t) { return t.stage == "expand"; });
  ASSERT_NE(first_expansion, with.trace.end());
  EXPECT_EQ(first_expansion->change, "+action unstack");
  const auto element = [&](const std::string& name) {
    const std::optional<int> p = sig.find_predicate(name);
    return p ? Element::predicate(*p) : Element::action(*sig.find_action(name));
  };
  for (const TraceEntry& t : with.trace)
    for (const std::string& name : distractors)
      EXPECT_FALSE(t.set.contains(element(name))) << name << " in " << to_string(sig, t.set);
  // Algorithm 1's order added every distractor first: each was in some test of the plain search.
  for (const std::string& name : distractors)
    EXPECT_TRUE(std::any_of(plain.trace.begin(), plain.trace.end(), [&](const TraceEntry& t) {
      return t.set.contains(element(name));
    })) << name;
}

// Each kept and each dropped atom names the demonstrated steps it came from; a dropped one names
// the validation problem it blocked, and the trace holds the refinement's tests.
TEST_F(RefinementTest, ProvenanceNamesTheStepsAndWhyAnAtomWasDropped) {
  const PreconditionAtom c = atom_of(sig, "stack", "ontable", {1});
  const auto demo = with_coincidence(demonstration(world), sig, c);
  ASSERT_TRUE(demo);
  const SearchResult r = run({*demo}, oracle_scores(sig, 0.85, 0.15, 0.0, 0), true);
  ASSERT_TRUE(r.solved) << r.failure;
  ASSERT_EQ(r.refinement.dropped.size(), 1u);
  EXPECT_EQ(r.refinement.dropped[0].atom, c);
  bool saw_dropped = false, saw_kept = false;
  for (const PreconditionRecord& p : r.preconditions) {
    const int instances = static_cast<int>(
        std::count_if(demo->steps.begin(), demo->steps.end(), [&](const demo::LogicalStep& s) {
          return s.action == sig.actions[static_cast<std::size_t>(p.atom.action)].name;
        }));
    EXPECT_EQ(static_cast<int>(p.steps.size()), instances) << to_string(sig, p.atom);
    for (const DemonstratedStep& s : p.steps) {
      const demo::LogicalStep& step = demo->steps.at(static_cast<std::size_t>(s.step));
      EXPECT_TRUE(step.pre_image.count(ground(sig, p.atom.atom, step.args))) << s.atom;
    }
    if (p.atom == c) {
      saw_dropped = true;
      EXPECT_FALSE(p.kept);
      EXPECT_NE(p.reason.find(r.refinement.dropped[0].problem), std::string::npos) << p.reason;
      EXPECT_EQ(p.steps[0].action, "(stack b2 b4)");
      EXPECT_EQ(p.steps[0].atom, "(ontable b4)");
    } else {
      saw_kept = saw_kept || p.kept;
      EXPECT_TRUE(p.kept);
    }
  }
  EXPECT_TRUE(saw_dropped);
  EXPECT_TRUE(saw_kept);
  const auto refine_test = std::find_if(r.trace.begin(), r.trace.end(),
                                        [](const TraceEntry& t) { return t.stage == "refine"; });
  ASSERT_NE(refine_test, r.trace.end());
  EXPECT_EQ(refine_test->change, "-precondition stack (ontable ?x2)");
  EXPECT_TRUE(refine_test->outcome.solved);
  // Every contraction test after it leaves the atom out as well.
  for (auto t = refine_test; t != r.trace.end(); ++t)
    EXPECT_EQ(t->dropped, std::vector<PreconditionAtom>{c});
}

// Two demonstrations combine as before: one in which the atom is false takes it out of the
// intersection, and the refinement does not run; two that both carry it still need it.
TEST_F(RefinementTest, TwoDemonstrationsIntersectFirstAndRefinementOnlyStartsWhereThatFails) {
  const Scores scores = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  const PreconditionAtom c = atom_of(sig, "unstack", "ontable", {1});
  const auto coincidental = with_coincidence(demonstration(world), sig, c);
  ASSERT_TRUE(coincidental);
  const SearchResult both = run({*coincidental, demonstration(world)}, scores, true);
  ASSERT_TRUE(both.solved) << both.failure;
  EXPECT_FALSE(both.refinement.ran);
  EXPECT_TRUE(same_tests(both, run({*coincidental, demonstration(world)}, scores, false)));
  const SearchResult twice = run({*coincidental, *coincidental}, scores, true);
  ASSERT_TRUE(twice.solved) << twice.failure;
  EXPECT_TRUE(twice.refinement.ran);
  EXPECT_FALSE(run({*coincidental, *coincidental}, scores, false).solved);
}

// Where Algorithm 1 alone succeeds (it expands by an action and contracts a distractor), the
// search with the refinement on is the same, test for test.
TEST_F(RefinementTest, DoesNotRunWhereAlgorithmOneSucceeds) {
  Scores s = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  set_score(sig, s, "unstack", 0.45);
  set_score(sig, s, "painted", 0.7);
  const SearchResult on = run({demonstration(world)}, s, true);
  const SearchResult off = run({demonstration(world)}, s, false);
  ASSERT_TRUE(on.solved);
  EXPECT_FALSE(on.refinement.ran);
  EXPECT_TRUE(same_tests(on, off));
  EXPECT_EQ(pddl::write_domain(on.domain), pddl::write_domain(off.domain));
  // At most one check: whether the failed first test's problem has a plan once unstack is added.
  EXPECT_LE(on.refinement.planner_calls, 1);
}

// The safety net. With a prior that trusts the coincidence ((ontable ?x2) of unstack) and
// distrusts a needed atom ((clear ?x1) of heat), the deletion filter first drops the needed one:
// heating the covered block needs no unstacking then. The world refuses that step, the atom false
// there goes back, and the next attempt drops the coincidence instead.
TEST_F(RefinementTest, AnAtomWhoseAbsenceTheWorldRefusesIsPutBack) {
  const pddl::Problem demo_problem = pddl::parse_problem(R"(
    (define (problem heat-demo) (:domain bw-world)
      (:objects b1 b2 b3 - block)
      (:init (ontable b1) (on b2 b1) (clear b2) (ontable b3) (clear b3) (handempty))
      (:goal (and (hot b3) (on b1 b2))))
  )",
                                                         world, "heat-demo");
  const pddl::Plan plan =
      pddl::parse_plan("(heat b3)\n(unstack b2 b1)\n(put-down b2)\n(pick-up b1)\n(stack b1 b2)\n",
                       world, demo_problem, "heat-plan");
  const demo::LogicalTrajectory demo = record_trajectory(world, demo_problem, plan);
  const std::vector<LogicalProblem> heat_validation = {
      logical_problem_of(world, pddl::parse_problem(R"(
        (define (problem heat-3) (:domain bw-world) (:objects b1 b2 b3 - block)
          (:init (ontable b1) (on b2 b1) (on b3 b2) (clear b3) (handempty))
          (:goal (hot b1))))",
                                                    world, "heat-3"))};
  Scores s = oracle_scores(sig, 0.85, 0.15, 0.0, 0);
  set_score(sig, s, "heat", 0.85);
  set_score(sig, s, "hot", 0.85);
  const PreconditionAtom coincidence = atom_of(sig, "unstack", "ontable", {1});
  const PreconditionAtom needed = atom_of(sig, "heat", "clear", {0});
  auto prior = std::make_shared<PreconditionPrior>();
  prior->set_count(coincidence, {10, 10});
  prior->set_count(needed, {10, 0});
  ASSERT_GT(prior->plausibility(coincidence), 0.8);
  ASSERT_LT(prior->plausibility(needed), 0.2);

  EXPECT_FALSE(run({demo}, s, false, nullptr, heat_validation).solved);
  const SearchResult r = run({demo}, s, true, prior, heat_validation);
  ASSERT_TRUE(r.solved) << r.failure;
  ASSERT_EQ(r.refinement.needed.size(), 1u);
  EXPECT_EQ(r.refinement.needed[0].atom, needed);
  EXPECT_NE(r.refinement.needed[0].refusal.find("(heat b1)"), std::string::npos)
      << r.refinement.needed[0].refusal;
  EXPECT_TRUE(requires_atom(r.domain, sig, needed));
  EXPECT_FALSE(requires_atom(r.domain, sig, coincidence));
  int refine_tests = 0;
  for (const TraceEntry& t : r.trace)
    refine_tests += t.stage == "refine";
  EXPECT_EQ(refine_tests, 2);  // the refused one, then the one that solves Q_v
  for (const PreconditionRecord& p : r.preconditions) {
    if (p.atom == needed) {
      EXPECT_NE(p.reason.find("needed"), std::string::npos) << p.reason;
    }
  }
}

// When nothing works: a world in which unstacking really needs the lower block on the table, and
// a validation tower of three that no domain can take apart. The search fails, names the atom
// that blocks it, says the world needed it, and which demonstration would take it out.
TEST_F(RefinementTest, WhenNothingWorksTheBlockingAtomsAndTheDemonstrationThatWouldHelpAreNamed) {
  std::string text = testing::kReferenceDomain;
  const std::string unstack = ":precondition (and (on ?x ?y) (clear ?x) (handempty))";
  text.replace(text.find(unstack), unstack.size(),
               ":precondition (and (on ?x ?y) (clear ?x) (handempty) (ontable ?y))");
  world = pddl::parse_domain(text, "world");
  const std::vector<LogicalProblem> tower = {
      logical_problem_of(world, pddl::parse_problem(R"(
      (define (problem tower-3) (:domain bw-world) (:objects b1 b2 b3 - block)
        (:init (ontable b1) (on b2 b1) (on b3 b2) (clear b3) (handempty))
        (:goal (and (ontable b3) (ontable b2))))
  )",
                                                    world, "t"))};
  // Every unstack of the demonstration takes a block off one on the table: all this world allows.
  const pddl::Problem demo_problem = pddl::parse_problem(R"(
    (define (problem table-demo) (:domain bw-world) (:objects b1 b2 b3 - block)
      (:init (ontable b1) (on b2 b1) (clear b2) (ontable b3) (clear b3) (handempty))
      (:goal (and (on b1 b2) (on b3 b1))))
  )",
                                                         world, "table-demo");
  const demo::LogicalTrajectory demo = record_trajectory(
      world, demo_problem,
      pddl::parse_plan("(unstack b2 b1)\n(put-down b2)\n(pick-up b1)\n(stack b1 b2)\n"
                       "(pick-up b3)\n(stack b3 b1)\n",
                       world, demo_problem, "table-plan"));
  const SearchResult r = run({demo}, oracle_scores(sig, 0.85, 0.15, 0.0, 0), true, nullptr, tower);
  EXPECT_FALSE(r.solved);
  EXPECT_TRUE(r.refinement.ran);
  EXPECT_NE(r.failure.find("precondition refinement"), std::string::npos) << r.failure;
  const PreconditionAtom c = atom_of(sig, "unstack", "ontable", {1});
  const auto blocking = std::find_if(r.refinement.blocking.begin(), r.refinement.blocking.end(),
                                     [&](const BlockingPrecondition& b) { return b.atom == c; });
  ASSERT_NE(blocking, r.refinement.blocking.end());
  EXPECT_NE(blocking->needed.find("(unstack b3 b2)"), std::string::npos) << blocking->needed;
  EXPECT_EQ(demonstration_needed(sig, c),
            "a demonstration of (unstack ?x1 ?x2) in which (ontable ?x2) is false");
  // The failed search's domain is the demonstrations' own, every atom kept.
  for (const PreconditionRecord& p : r.preconditions)
    EXPECT_TRUE(p.kept);
  const Json j = to_json(sig, r);
  EXPECT_EQ(j["refinement"]["blocking"][0]["demonstration_needed"],
            demonstration_needed(sig, r.refinement.blocking[0].atom));
}

}  // namespace
}  // namespace di::inference

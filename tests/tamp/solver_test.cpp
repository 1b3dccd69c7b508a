#include "tamp/solver.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "pddl/parser.h"
#include "tasks/tasks.h"

namespace di::tamp {
namespace {

// The stacking oracle with `clear` taken out of every action.
const char* kStackingWithoutClear = R"(
(define (domain stacking-no-clear)
  (:requirements :strips :typing)
  (:types item place - object block - item)
  (:predicates (on ?x - item ?y - object) (on-table ?x - item) (holding ?x - item) (hand-empty))
  (:action pick :parameters (?x - item)
    :precondition (and (hand-empty) (on-table ?x))
    :effect (and (holding ?x) (not (hand-empty)) (not (on-table ?x))))
  (:action stack :parameters (?x - item ?y - item)
    :precondition (and (holding ?x))
    :effect (and (on ?x ?y) (hand-empty) (not (holding ?x)))))
)";

TEST(Solver, OracleSolvesAndReportsItsWork) {
  const TampProblem p = tasks::generate("stacking", 4, 0);
  const SolveResult r = solve(tasks::oracle_domain("stacking"), p);
  ASSERT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.plan.size(), 6u);
  EXPECT_EQ(r.executed.size(), 6u);
  EXPECT_GT(r.motion_queries, 0);
  EXPECT_EQ(r.planner_calls, 1);
  EXPECT_EQ(r.replans, 0);
  EXPECT_TRUE(goal_holds(Vocabulary::standard(), p, r.final_scene));
  EXPECT_FALSE(goal_holds(Vocabulary::standard(), p, p.scene));
}

TEST(Solver, ADomainWithoutClearFailsInExecution) {
  const pddl::Domain d = pddl::parse_domain(kStackingWithoutClear);
  for (int seed = 0; seed < 5; ++seed) {
    // b2 starts on b1, which the goal wants on b0: b1 is on the table but covered.
    TampProblem p = tasks::generate("stacking", 3, static_cast<std::uint64_t>(seed));
    world::Body& b1 = p.scene.bodies[static_cast<std::size_t>(p.scene.find_body("b1"))];
    world::Body& b2 = p.scene.bodies[static_cast<std::size_t>(p.scene.find_body("b2"))];
    b2.pose = world::make_pose(b1.pose.translation().x(), b1.pose.translation().y(),
                               world::top_z(b1) + b2.height() / 2, world::yaw_of(b1.pose));
    p.goal = {{"on", {"b1", "b0"}}};
    const SolveResult r = solve(d, p);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.reason.find("covered by b2"), std::string::npos) << r.reason;
    EXPECT_EQ(r.plan.size(), 0u);
    // The oracle (with clear, without unstack) knows it cannot: no plan, no motion.
    const SolveResult o = solve(tasks::oracle_domain("stacking"), p);
    EXPECT_FALSE(o.success);
    EXPECT_NE(o.reason.find("no plan"), std::string::npos) << o.reason;
  }
  // From generated problems the incomplete domain never passes without the goal being true.
  for (int seed = 0; seed < 5; ++seed) {
    const TampProblem p = tasks::generate("stacking", 5, static_cast<std::uint64_t>(seed));
    const SolveResult r = solve(d, p);
    if (r.success) {
      EXPECT_TRUE(goal_holds(Vocabulary::standard(), p, r.final_scene));
    }
  }
}

TEST(Solver, GoalOutsideTheDomainIsUnsolvable) {
  const TampProblem p = tasks::generate("washing", 2, 0);
  const SolveResult r = solve(tasks::oracle_domain("grilling"), p);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("clean"), std::string::npos) << r.reason;
  EXPECT_EQ(r.motion_queries, 0);
}

TEST(Solver, UnknownNamesAreRefused) {
  const pddl::Domain d = pddl::parse_domain(R"(
(define (domain bad) (:requirements :strips)
  (:predicates (levitating ?x))
  (:action fly :parameters (?x) :precondition (levitating ?x) :effect (not (levitating ?x)))))");
  EXPECT_THROW(check_domain(standard_signature(), d), InputError);
  try {
    check_domain(standard_signature(), d);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("levitating"), std::string::npos) << e.what();
  }
}

// A domain error says where the declaration is: file:line:column.
TEST(Solver, DomainErrorsCarryTheDeclarationsLocation) {
  pddl::DomainSource source;
  const pddl::Domain d = pddl::parse_domain(R"((define (domain bad) (:requirements :strips :typing)
  (:types item)
  (:predicates (holding ?x - item)
               (ontable ?x - item))
  (:action pick :parameters (?x - item) :precondition (ontable ?x) :effect (holding ?x))))",
                                            "bad.pddl", &source);
  try {
    check_domain(standard_signature(), d, &source);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.pddl:4:17: predicate 'ontable' is not in the vocabulary");
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.where().column, 17);
  }
  const pddl::Domain a = pddl::parse_domain(R"((define (domain bad) (:requirements :strips)
  (:predicates (hand-empty))
  (:action juggle :parameters () :precondition (hand-empty) :effect (not (hand-empty)))))",
                                            "a.pddl", &source);
  try {
    check_domain(standard_signature(), a, &source);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "a.pddl:3:12: action 'juggle' is not in the vocabulary");
  }
  // Without a source the domain is named.
  EXPECT_THROW(check_domain(standard_signature(), a), InputError);
}

// Any planner's plan is executed step by step; the first step the world refuses ends it.
TEST(Solver, ExecutesAGivenPlanAndReportsTheFirstRefusedStep) {
  const TampProblem p = tasks::generate("stacking", 3, 0);
  const pddl::Domain& domain = tasks::oracle_domain("stacking");
  const SolveResult planned = solve(domain, p);
  ASSERT_TRUE(planned.success) << planned.reason;
  const SolveResult executed = execute(domain, p, planned.executed);
  EXPECT_TRUE(executed.success) << executed.reason;
  EXPECT_EQ(executed.plan, planned.plan);
  EXPECT_EQ(executed.planner_calls, 0);
  // Without its first step, the second (stack) has nothing in hand.
  pddl::Plan broken(planned.executed.begin() + 1, planned.executed.end());
  const SolveResult refused = execute(domain, p, broken);
  EXPECT_FALSE(refused.success);
  EXPECT_EQ(refused.reason.rfind("step 1 ", 0), 0u) << refused.reason;
  EXPECT_NE(refused.reason.find("failed"), std::string::npos) << refused.reason;
  // A plan that stops short runs to its end and leaves the goal false.
  pddl::Plan short_plan(planned.executed.begin(), planned.executed.begin() + 1);
  const SolveResult partial = execute(domain, p, short_plan);
  EXPECT_FALSE(partial.success);
  EXPECT_NE(partial.reason.find("goal atom"), std::string::npos) << partial.reason;
}

TEST(Solver, HanoiRuleIsEnforced) {
  // Moving onto any clear object, ignoring sizes: the rule stops the solve.
  const pddl::Domain d = pddl::parse_domain(R"(
(define (domain hanoi-no-size) (:requirements :strips :typing)
  (:types item place - object disc - item)
  (:predicates (on ?x - item ?y - object) (clear ?x - object))
  (:action move :parameters (?d - disc ?from - object ?to - object)
    :precondition (and (on ?d ?from) (clear ?d) (clear ?to))
    :effect (and (on ?d ?to) (clear ?from) (not (on ?d ?from)) (not (clear ?to))))))");
  int broken = 0;
  for (int seed = 0; seed < 5; ++seed) {
    const SolveResult r = solve(d, tasks::generate("hanoi", 3, static_cast<std::uint64_t>(seed)));
    if (!r.success && r.reason.find("rule") != std::string::npos)
      ++broken;
  }
  EXPECT_GT(broken, 0);
}

TEST(Solver, ReplansAreCountedAndBounded) {
  const pddl::Domain d = pddl::parse_domain(kStackingWithoutClear);
  for (int seed = 0; seed < 5; ++seed) {
    const TampProblem p = tasks::generate("stacking", 5, static_cast<std::uint64_t>(seed));
    SolveOptions o;
    o.replans = 3;
    const SolveResult r = solve(d, p, o);
    EXPECT_LE(r.replans, 3);
    EXPECT_EQ(r.planner_calls, r.replans + 1);
  }
}

// A solver uses the vocabulary it is given: its signature to check domains, its classifiers to
// abstract scenes and check the goal, its skills to execute.
TEST(Solver, ASolverUsesItsVocabulary) {
  const TampProblem p = tasks::generate("stacking", 3, 0);
  const pddl::Domain& oracle = tasks::oracle_domain("stacking");
  const SolveResult standard = TampSolver(Vocabulary::standard()).solve(oracle, p);
  ASSERT_TRUE(standard.success) << standard.reason;
  ASSERT_NE(std::find_if(standard.plan.begin(), standard.plan.end(),
                         [](const std::string& s) { return s.starts_with("(stack "); }),
            standard.plan.end());

  // Without the action: the oracle domain is not over this vocabulary.
  VocabularyDefinition without_stack = standard_definition();
  std::erase_if(without_stack.actions,
                [](const ActionDefinition& a) { return a.declaration.name == "stack"; });
  const Vocabulary no_stack(std::move(without_stack));
  try {
    (void)TampSolver(no_stack).solve(oracle, p);
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "domain 'stacking': action 'stack' is not in the vocabulary");
  }

  // With the action's skill replaced: the plan is the same, its first stack fails as that skill
  // says.
  VocabularyDefinition refusing = standard_definition();
  for (ActionDefinition& a : refusing.actions) {
    if (a.declaration.name == "stack") {
      a.skill = [](const world::Scene& scene, std::span<const std::string>, motion::SkillContext&) {
        motion::SkillResult r;
        r.failure = motion::Failure::NoPath;
        r.reason = "this stack is switched off";
        r.scene = scene;
        return r;
      };
    }
  }
  const Vocabulary stubborn(std::move(refusing));
  const SolveResult refused = TampSolver(stubborn).solve(oracle, p);
  EXPECT_FALSE(refused.success);
  EXPECT_NE(refused.reason.find("(stack "), std::string::npos) << refused.reason;
  EXPECT_NE(refused.reason.find("this stack is switched off"), std::string::npos) << refused.reason;

  // With `on` never true: the same plan runs, but the goal is never reached.
  VocabularyDefinition never_on = standard_definition();
  for (PredicateDefinition& d : never_on.predicates) {
    if (d.signature.name == "on")
      d.classifier = [](const world::Scene&, std::span<const ObjectRef>, const Slack&) {
        return false;
      };
  }
  const Vocabulary blind(std::move(never_on));
  const SolveResult unseen = TampSolver(blind).solve(oracle, p);
  EXPECT_FALSE(unseen.success);
  EXPECT_EQ(unseen.plan, standard.plan);
  EXPECT_NE(unseen.reason.find("the goal atom (on "), std::string::npos) << unseen.reason;
  EXPECT_TRUE(goal_holds(Vocabulary::standard(), p, unseen.final_scene));
  EXPECT_FALSE(goal_holds(blind, p, unseen.final_scene));
}

}  // namespace
}  // namespace di::tamp

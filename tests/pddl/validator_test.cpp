#include "pddl/validator.h"

#include <gtest/gtest.h>

#include <string>

#include "pddl/parser.h"

namespace di::pddl {
namespace {

std::string data(const std::string& name) {
  return std::string(DI_SOURCE_DIR) + "/tests/data/pddl/" + name;
}

class BlocksValidation : public ::testing::Test {
 protected:
  Domain d = load_domain(data("blocks.pddl"));
  Problem p = load_problem(data("blocks-3.pddl"), d);
  Plan plan(const std::string& text) { return parse_plan(text, d, p); }
};

TEST_F(BlocksValidation, ValidPlanReachesTheGoal) {
  Plan pl = load_plan(data("blocks-3.plan"), d, p);
  ValidationResult r = validate(d, p, pl);
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.failed_step);
  EXPECT_TRUE(r.unmet_goals.empty());
  EXPECT_EQ(r.describe(d, p, pl), "valid: 6 steps reach the goal");
}

TEST_F(BlocksValidation, FailingPreconditionNamesTheStepAndTheAtom) {
  Plan pl = plan("(pick c a)\n(put c table)\n(put b c)\n");
  ValidationResult r = validate(d, p, pl);
  EXPECT_FALSE(r.valid);
  ASSERT_TRUE(r.failed_step);
  EXPECT_EQ(*r.failed_step, 2);
  ASSERT_TRUE(r.failed_precondition);
  EXPECT_EQ(to_string(d, p, *r.failed_precondition), "(holding b)");
  EXPECT_EQ(r.describe(d, p, pl), "step 3 (put b c): precondition (holding b) is false");
}

TEST_F(BlocksValidation, UnmetGoalsAreListed) {
  Plan pl = plan("(pick c a) (put c table) (pick a table)");
  ValidationResult r = validate(d, p, pl);
  EXPECT_FALSE(r.valid);
  EXPECT_FALSE(r.failed_step);
  ASSERT_EQ(r.unmet_goals.size(), 3u);
  EXPECT_EQ(r.describe(d, p, pl), "goal not reached: (on a b), (on b c), (not (holding a)) unmet");
}

TEST_F(BlocksValidation, EmptyPlanChecksTheGoalInTheInitialState) {
  ValidationResult r = validate(d, p, {});
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.unmet_goals.size(), 2u);  // (not (holding a)) holds initially
}

TEST_F(BlocksValidation, DeleteBeforeAdd) {
  // (put c table) deletes (clear table) through ?y and adds it back as a constant: it holds after.
  Problem q = parse_problem(
      "(define (problem q) (:domain blocks) (:objects a b c - block)"
      " (:init (on a table) (on b table) (on c a) (clear b) (clear c) (clear table) (empty))"
      " (:goal (and (clear table) (on c table))))",
      d);
  Plan pl = parse_plan("(pick c a) (put c table)", d, q);
  EXPECT_TRUE(validate(d, q, pl).valid);
}

TEST_F(BlocksValidation, EqualityPrecondition) {
  Problem q = parse_problem(
      "(define (problem q) (:domain blocks) (:objects a - block)"
      " (:init (on a table) (clear a) (empty)) (:goal (and)))",
      d);
  // (put a a) needs (clear a) after picking a: false anyway, so make it true by hand.
  q.init.push_back(GroundAtom{*d.find_predicate("holding"), {1}});
  Plan pl{PlanStep{*d.find_action("put"), {1, 1}}};
  ValidationResult r = validate(d, q, pl);
  ASSERT_TRUE(r.failed_precondition);
  EXPECT_EQ(r.describe(d, q, pl), "step 1 (put a a): precondition (not (= a a)) is false");
}

class RoomsValidation : public ::testing::Test {
 protected:
  Domain d = load_domain(data("rooms.pddl"));
  Problem p = load_problem(data("rooms-1.pddl"), d);
};

TEST_F(RoomsValidation, ValidPlan) {
  Plan pl = load_plan(data("rooms-1.plan"), d, p);
  EXPECT_EQ(validate(d, p, pl).describe(d, p, pl), "valid: 3 steps reach the goal");
}

TEST_F(RoomsValidation, NegativePreconditionFails) {
  Plan pl = parse_plan("(move r1 c1)", d, p);
  ValidationResult r = validate(d, p, pl);
  ASSERT_TRUE(r.failed_precondition);
  EXPECT_FALSE(r.failed_precondition->positive);
  EXPECT_EQ(r.describe(d, p, pl), "step 1 (move r1 c1): precondition (not (locked c1)) is false");
}

TEST_F(RoomsValidation, InequalityFails) {
  Plan pl = parse_plan("(move r1 r1)", d, p);
  EXPECT_EQ(validate(d, p, pl).describe(d, p, pl),
            "step 1 (move r1 r1): precondition (not (= r1 r1)) is false");
}

TEST_F(RoomsValidation, NegativeGoalUnmet) {
  Plan pl = parse_plan("(move r1 r2) (pick x1 r2)", d, p);
  ValidationResult r = validate(d, p, pl);
  EXPECT_EQ(r.describe(d, p, pl), "goal not reached: (at b1 r2), (not (carrying x1)) unmet");
}

TEST_F(RoomsValidation, TypeMismatchIsAFailedStep) {
  ObjectId r1 = *find_object(d, p, "r1");
  Plan pl{PlanStep{*d.find_action("pick"), {r1, r1}}};
  ValidationResult r = validate(d, p, pl);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 0);
  EXPECT_FALSE(r.failed_precondition);
  EXPECT_EQ(r.failure,
            "object 'r1' of type 'room' cannot bind parameter ?i of type (either ball box)");
  EXPECT_EQ(r.describe(d, p, pl),
            "step 1 (pick r1 r1): object 'r1' of type 'room' cannot bind parameter ?i of type "
            "(either ball box)");
}

TEST_F(RoomsValidation, MalformedStepsFailWithoutCrashing) {
  Plan wrong_count{PlanStep{*d.find_action("move"), {0}}};
  ValidationResult r = validate(d, p, wrong_count);
  EXPECT_EQ(r.failure, "action 'move' takes 2 arguments, got 1");
  Plan bad_ids{PlanStep{99, {}}, PlanStep{0, {-1, 100}}};
  r = validate(d, p, bad_ids);
  EXPECT_EQ(r.describe(d, p, bad_ids), "step 1 (#99): no action with id 99");
  Plan bad_object{PlanStep{*d.find_action("move"), {0, 100}}};
  EXPECT_EQ(validate(d, p, bad_object).describe(d, p, bad_object),
            "step 1 (move r1 #100): no object with id 100");
}

TEST(Validator, OneStepWording) {
  Domain d = parse_domain("(define (domain o) (:predicates (p)) (:action a :effect (p)))");
  Problem p = parse_problem("(define (problem o1) (:domain o) (:goal (p)))", d);
  Plan pl = parse_plan("(a)", d, p);
  EXPECT_EQ(validate(d, p, pl).describe(d, p, pl), "valid: 1 step reaches the goal");
}

}  // namespace
}  // namespace di::pddl

#include "pddl/parser.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "pddl/model.h"
#include "pddl/writer.h"

namespace di::pddl {
namespace {

std::string data(const std::string& name) {
  return std::string(DI_SOURCE_DIR) + "/tests/data/pddl/" + name;
}

TEST(Parser, TypedDomainWithConstantsEitherAndEquality) {
  Domain d = load_domain(data("rooms.pddl"));
  EXPECT_EQ(d.name, "rooms");
  EXPECT_EQ(d.requirements, (std::vector<std::string>{":strips", ":typing",
                                                      ":negative-preconditions", ":equality"}));
  // object, room, corridor, place, ball, box, item: listed types first, implicit parents after.
  ASSERT_EQ(d.types.size(), 7u);
  EXPECT_EQ(d.types[0], (Type{"object", -1}));
  TypeId room = *d.find_type("room"), place = *d.find_type("place"), item = *d.find_type("item");
  TypeId ball = *d.find_type("ball"), box = *d.find_type("box");
  EXPECT_EQ(d.types[static_cast<std::size_t>(room)].parent, place);
  EXPECT_EQ(d.types[static_cast<std::size_t>(place)].parent, kObjectType);
  EXPECT_EQ(d.types[static_cast<std::size_t>(box)].parent, item);
  EXPECT_TRUE(d.is_subtype(ball, item));
  EXPECT_FALSE(d.is_subtype(ball, place));

  const Predicate& locked = d.predicates[static_cast<std::size_t>(*d.find_predicate("locked"))];
  ASSERT_EQ(locked.parameters.size(), 1u);
  EXPECT_EQ(locked.parameters[0].types, (std::vector<TypeId>{room, *d.find_type("corridor")}));

  const Action& move = d.actions[static_cast<std::size_t>(*d.find_action("move"))];
  ASSERT_EQ(move.parameters.size(), 2u);
  EXPECT_EQ(move.parameters[0].types, std::vector<TypeId>{place});
  EXPECT_EQ(move.parameters[1].name, "?to");
  ASSERT_EQ(move.precondition.size(), 3u);
  EXPECT_EQ(move.precondition[1],
            (Literal{Atom{kEquality, {Term::parameter(0), Term::parameter(1)}}, false}));
  EXPECT_FALSE(move.precondition[2].positive);
  EXPECT_EQ(move.add_effects.size(), 1u);
  EXPECT_EQ(move.delete_effects.size(), 1u);

  const Action& pick = d.actions[static_cast<std::size_t>(*d.find_action("pick"))];
  EXPECT_EQ(pick.parameters[0].types, (std::vector<TypeId>{ball, box}));
}

TEST(Model, UnconstrainedParametersAreTheOnesNoPreconditionLiteralMentions) {
  const Domain d = parse_domain(R"((define (domain free)
    (:requirements :strips :negative-preconditions)
    (:predicates (clear ?x) (on ?x ?y) (hand-empty))
    (:action unstack :parameters (?x ?y)
      :precondition (and (clear ?x) (hand-empty))
      :effect (and (clear ?y) (not (clear ?x))))
    (:action pick :parameters (?x ?y ?z)
      :precondition (and (not (on ?z ?x)))
      :effect (hand-empty))
    (:action idle :parameters ()
      :precondition (hand-empty)
      :effect (not (hand-empty)))))",
                                "free.pddl");
  EXPECT_EQ(unconstrained_parameters(d.actions[0]), std::vector<int>{1});
  // A negative literal constrains its parameters too; effects do not.
  EXPECT_EQ(unconstrained_parameters(d.actions[1]), std::vector<int>{1});
  EXPECT_TRUE(unconstrained_parameters(d.actions[2]).empty());
}

TEST(Parser, ProblemObjectsInitGoal) {
  Domain d = load_domain(data("rooms.pddl"));
  Problem p = load_problem(data("rooms-1.pddl"), d);
  EXPECT_EQ(p.name, "rooms-1");
  EXPECT_EQ(p.domain_name, "rooms");
  ASSERT_EQ(p.objects.size(), 5u);
  EXPECT_EQ(p.objects[2], (Object{"c1", *d.find_type("corridor")}));
  ASSERT_EQ(p.init.size(), 4u);
  EXPECT_EQ(to_string(d, p, p.init[1]), "(at b1 r1)");
  ASSERT_EQ(p.goal.size(), 2u);
  EXPECT_EQ(to_string(d, p, p.goal[1]), "(not (carrying x1))");
}

TEST(Parser, ConstantsAreObjectsAndTermsInActions) {
  Domain d = load_domain(data("blocks.pddl"));
  ASSERT_EQ(d.constants.size(), 1u);
  EXPECT_EQ(d.constants[0].name, "table");
  const Action& put = d.actions[1];
  EXPECT_EQ(put.add_effects[3], (Atom{*d.find_predicate("clear"), {Term::constant(0)}}));
  Problem p = load_problem(data("blocks-3.pddl"), d);
  EXPECT_EQ(object_count(d, p), 4);
  EXPECT_EQ(find_object(d, p, "table"), 0);
  EXPECT_EQ(find_object(d, p, "a"), 1);
  EXPECT_EQ(p.init[0], (GroundAtom{*d.find_predicate("on"), {1, 0}}));
}

TEST(Parser, UntypedCaseInsensitiveCommentsAndOddWhitespace) {
  const char* text =
      ";; header comment\n"
      "(DEFINE\t(DOMAIN Mixed-Case) ; trailing comment\n"
      "  (:REQUIREMENTS :STRIPS)\n"
      "  (:predicates (ON ?X ?Y)(Clear ?x)) (:action Move\r\n"
      "   :parameters(?a ?b):precondition(AND(Clear ?A)(and (and) (clear ?B)))\n"
      "   :effect (and (On ?a ?b) (NOT (clear ?b)))))";
  Domain d = parse_domain(text);
  EXPECT_EQ(d.name, "mixed-case");
  EXPECT_EQ(d.types.size(), 1u);
  EXPECT_EQ(d.predicates[0].name, "on");
  EXPECT_EQ(d.predicates[0].parameters[0], (Parameter{"?x", {kObjectType}}));
  ASSERT_EQ(d.actions.size(), 1u);
  EXPECT_EQ(d.actions[0].name, "move");
  EXPECT_EQ(d.actions[0].precondition.size(), 2u);  // nested and flattened, empty and dropped
  EXPECT_EQ(d.actions[0].delete_effects.size(), 1u);
}

TEST(Parser, EmptyPreconditionsAndEffects) {
  Domain d = parse_domain(
      "(define (domain e) (:predicates (p))"
      " (:action a :parameters () :precondition () :effect (p))"
      " (:action b :precondition (and) :effect (and))"
      " (:action c))");
  ASSERT_EQ(d.actions.size(), 3u);
  EXPECT_TRUE(d.actions[0].precondition.empty());
  EXPECT_TRUE(d.actions[1].precondition.empty());
  EXPECT_TRUE(d.actions[1].add_effects.empty());
  EXPECT_TRUE(d.actions[2].parameters.empty());
}

TEST(Parser, TypesMayBeUsedBeforeDeclarationAndParentsAreImplicit) {
  Domain d = parse_domain(
      "(define (domain t) (:requirements :typing)"
      " (:types truck airplane - vehicle vehicle package - locatable city))");
  // Listed: truck airplane vehicle package city; implicit: locatable.
  ASSERT_EQ(d.types.size(), 7u);
  EXPECT_EQ(d.types[3].name, "vehicle");
  EXPECT_EQ(d.types[6].name, "locatable");
  EXPECT_EQ(d.types[1].parent, 3);
  EXPECT_EQ(d.types[3].parent, 6);
  EXPECT_EQ(d.types[5].parent, kObjectType);
  EXPECT_TRUE(d.is_subtype(1, 6));
}

TEST(Parser, ProblemMayRepeatADomainConstant) {
  Domain d = load_domain(data("blocks.pddl"));
  Problem p = parse_problem(
      "(define (problem p) (:domain blocks) (:objects a - block table - thing) (:init) (:goal ()))",
      d);
  ASSERT_EQ(p.objects.size(), 1u);
  EXPECT_EQ(find_object(d, p, "table"), 0);
}

TEST(Parser, ProblemRequirementsAreChecked) {
  Domain d = load_domain(data("blocks.pddl"));
  EXPECT_NO_THROW(parse_problem(
      "(define (problem p) (:domain blocks) (:requirements :strips :typing) (:goal (and)))", d));
  EXPECT_THROW(
      parse_problem("(define (problem p) (:domain blocks) (:requirements :fluents) (:goal (and)))",
                    d),
      InputError);
}

TEST(Parser, EqualityInGoalsAndPreconditionsWithConstants) {
  Domain d = parse_domain(
      "(define (domain q) (:constants k) (:predicates (p ?x))"
      " (:action a :parameters (?x) :precondition (and (not (= ?x k)) (= k k)) :effect (p ?x)))");
  EXPECT_EQ(d.actions[0].precondition[0].atom,
            (Atom{kEquality, {Term::parameter(0), Term::constant(0)}}));
  Problem p =
      parse_problem("(define (problem r) (:domain q) (:objects o) (:goal (not (= o k))))", d);
  EXPECT_EQ(p.goal[0], (GroundLiteral{GroundAtom{kEquality, {1, 0}}, false}));
}

TEST(Parser, PlansAllowSeveralStepsPerLineCommentsAndBlankLines) {
  Domain d = load_domain(data("blocks.pddl"));
  Problem p = load_problem(data("blocks-3.pddl"), d);
  Plan plan = load_plan(data("blocks-3.plan"), d, p);
  ASSERT_EQ(plan.size(), 6u);
  EXPECT_EQ(to_string(d, p, plan[3]), "(put b c)");
  EXPECT_EQ(parse_plan("\n; nothing\n\n", d, p).size(), 0u);
  EXPECT_EQ(parse_plan("(PICK C A) ; cost = 1\n", d, p)[0], (PlanStep{0, {3, 1}}));
}

// Fast Downward and VAL read '?' as the start of a variable token, so published IPC files write
// "(aircraft?a)"; so do we.
TEST(Parser, AQuestionMarkStartsAVariableTokenWithNoSpaceBeforeIt) {
  const Domain d = parse_domain(R"((define (domain zeno) (:requirements :strips :typing)
    (:types aircraft city)
    (:predicates (at?a - aircraft?c - city) (free?a))
    (:action fly :parameters (?a - aircraft?from?to - city)
      :precondition (and (at?a?from)(free?a))
      :effect (and (at?a?to) (not (at?a?from))))))",
                                "zeno.pddl");
  const Predicate& at = d.predicates[static_cast<std::size_t>(*d.find_predicate("at"))];
  ASSERT_EQ(at.parameters.size(), 2u);
  EXPECT_EQ(at.parameters[0].name, "?a");
  EXPECT_EQ(at.parameters[1].name, "?c");
  const Action& fly = d.actions[static_cast<std::size_t>(*d.find_action("fly"))];
  ASSERT_EQ(fly.parameters.size(), 3u);
  EXPECT_EQ(fly.parameters[2].name, "?to");
  EXPECT_EQ(fly.precondition.size(), 2u);
  EXPECT_EQ(parse_domain(write_domain(d), "written"), d);
  // "?" alone is no variable; "??x" is "?" then "?x".
  EXPECT_THROW(parse_domain("(define (domain d) (:predicates (p ?)))", "d"), InputError);
}

// Where each declaration was read, for checks made after parsing.
TEST(Parser, DomainSourceRecordsWhereEachDeclarationWasRead) {
  DomainSource source;
  const Domain d = parse_domain(
      "(define (domain d)\n (:types block)\n (:predicates (p ?x - block)\n  (q))\n"
      " (:action a :parameters () :precondition (q) :effect (not (q))))",
      "d.pddl", &source);
  ASSERT_EQ(source.types.size(), d.types.size());
  ASSERT_EQ(source.predicates.size(), 2u);
  EXPECT_EQ(source.predicates[1].to_string(), "d.pddl:4:4");
  EXPECT_EQ(source.types[1].to_string(), "d.pddl:2:10");
  EXPECT_EQ(source.types[0].line, 0);  // "object" is implicit
  ASSERT_EQ(source.actions.size(), 1u);
  EXPECT_EQ(source.actions[0].line, 5);
  EXPECT_EQ(source.domain.to_string(), "d.pddl:1:17");
}

TEST(Parser, FileErrorsAreInputErrors) {
  EXPECT_THROW(load_domain(data("no-such-file.pddl")), InputError);
}

TEST(Parser, HugeFlatInputIsFine) {
  std::string text = "(define (domain big) (:constants";
  for (int i = 0; i < 20000; ++i)
    text += " c" + std::to_string(i);
  text += ") (:predicates (p ?x)))";
  Domain d = parse_domain(text);
  EXPECT_EQ(d.constants.size(), 20000u);
  EXPECT_EQ(d.find_constant("c19999"), 19999);
}

TEST(Parser, DeeplyNestedGarbageIsRefusedNotACrash) {
  std::string deep = "(define (domain d) (:action a :effect " + std::string(200000, '(');
  EXPECT_THROW(parse_domain(deep), InputError);
  std::string deep_goal = "(define (problem p) (:domain blocks) (:goal " + std::string(200000, '(');
  Domain d = load_domain(data("blocks.pddl"));
  EXPECT_THROW(parse_problem(deep_goal, d), InputError);
}

// Not a timing assertion (machines vary): a sanity check that small files parse in microseconds.
TEST(Parser, SmallDomainParsesQuickly) {
  std::string dt = read_file(data("blocks.pddl"));
  std::string pt = read_file(data("blocks-3.pddl"));
  constexpr int kRounds = 2000;
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kRounds; ++i) {
    Domain d = parse_domain(dt);
    Problem p = parse_problem(pt, d);
    ASSERT_EQ(p.objects.size(), 3u);
  }
  double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() /
      kRounds;
  RecordProperty("parse_us", std::to_string(us));
  std::printf("domain + problem parse: %.1f us\n", us);
  EXPECT_LT(us, 5000.0);  // only catches pathologies, even under sanitizers
}

}  // namespace
}  // namespace di::pddl

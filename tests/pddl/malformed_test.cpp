// Malformed domains, problems and plans: each must raise an InputError whose message names the
// problem and whose location points at the offending token.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "pddl/parser.h"

namespace di::pddl {
namespace {

enum class Kind { kDomain, kProblem, kPlan };

struct Case {
  const char* name;
  Kind kind;
  const char* text;
  const char* fragment;
  int line;
  int column;
};

constexpr const char* kDomain =
    "(define (domain g)\n"
    " (:types room ball)\n"
    " (:predicates (at ?b - ball ?r - room) (robby ?r - room))\n"
    " (:action move :parameters (?from ?to - room)\n"
    "  :precondition (robby ?from) :effect (and (robby ?to) (not (robby ?from)))))\n";

constexpr const char* kProblem =
    "(define (problem p) (:domain g) (:objects r1 r2 - room b1 - ball)\n"
    " (:init (robby r1) (at b1 r1)) (:goal (robby r2)))\n";

// clang-format off
const Case kCases[] = {
    {"eof_in_predicates", Kind::kDomain,
     "(define (domain d)\n"
     "  (:predicates (on ?x ?y))\n"
     "",
     "unexpected end of file", 3, 1},
    {"missing_close_after_name", Kind::kDomain,
     "(define (domain d x)\n"
     ")",
     "expected ')'", 1, 19},
    {"not_define", Kind::kDomain,
     "(defin (domain d))",
     "expected 'define'", 1, 2},
    {"problem_given_as_domain", Kind::kDomain,
     "(define (problem p) (:domain d))",
     "expected 'domain'", 1, 10},
    {"unknown_predicate", Kind::kDomain,
     "(define (domain d)\n"
     "  (:predicates (on ?x ?y))\n"
     "  (:action a :parameters (?x)\n"
     "    :precondition (foo ?x)))",
     "unknown predicate 'foo'", 4, 20},
    {"wrong_arity", Kind::kDomain,
     "(define (domain d)\n"
     "  (:predicates (on ?x ?y))\n"
     "  (:action a :parameters (?x)\n"
     "    :effect (and (on ?x))))",
     "predicate 'on' takes 2 arguments, got 1", 4, 19},
    {"unknown_type", Kind::kDomain,
     "(define (domain d)\n"
     "  (:types block)\n"
     "  (:predicates (on ?x - blok))\n"
     ")",
     "unknown type 'blok'", 3, 25},
    {"duplicate_action", Kind::kDomain,
     "(define (domain d) (:predicates (p))\n"
     " (:action pick :effect (p))\n"
     " (:action pick :effect (p)))",
     "duplicate action 'pick'", 3, 11},
    {"undefined_parameter", Kind::kDomain,
     "(define (domain d) (:predicates (p ?x))\n"
     " (:action a :parameters (?x ?y)\n"
     "  :precondition (and (p ?x) (not (p ?z)))))",
     "undefined parameter '?z'", 3, 37},
    {"type_cycle", Kind::kDomain,
     "(define (domain d)\n"
     "  (:types a - b\n"
     "          b - a))",
     "type cycle", 2, 11},
    {"duplicate_predicate", Kind::kDomain,
     "(define (domain d) (:predicates (p) (q ?x) (p ?y)))",
     "duplicate predicate 'p'", 1, 45},
    {"duplicate_type", Kind::kDomain,
     "(define (domain d) (:types a b - object a))",
     "duplicate type 'a'", 1, 41},
    {"duplicate_constant", Kind::kDomain,
     "(define (domain d) (:constants k1 k2 k1))",
     "duplicate constant 'k1'", 1, 38},
    {"duplicate_parameter", Kind::kDomain,
     "(define (domain d) (:action a :parameters (?x - object ?x)))",
     "duplicate parameter '?x'", 1, 56},
    {"unsupported_requirement", Kind::kDomain,
     "(define (domain d)\n"
     " (:requirements :strips :conditional-effects))",
     "requirement ':conditional-effects' is not supported", 2, 25},
    {"action_costs_requirement", Kind::kDomain,
     "(define (domain d) (:requirements :typing :action-costs))",
     "requirement ':action-costs' is not supported", 1, 43},
    {"unknown_requirement", Kind::kDomain,
     "(define (domain d) (:requirements :foo))",
     "unknown requirement ':foo'", 1, 35},
    {"forall_precondition", Kind::kDomain,
     "(define (domain d) (:predicates (p ?x))\n"
     " (:action a :precondition (forall (?x) (p ?x))))",
     "'forall' (universal quantification) is not supported", 2, 28},
    {"exists_precondition", Kind::kDomain,
     "(define (domain d) (:predicates (p ?x))\n"
     " (:action a :precondition (and (exists (?x) (p ?x)))))",
     "'exists' (existential preconditions) is not supported", 2, 33},
    {"or_precondition", Kind::kDomain,
     "(define (domain d) (:predicates (p) (q))\n"
     " (:action a :precondition (or (p) (q))))",
     "'or' (disjunctive preconditions) is not supported", 2, 28},
    {"imply_precondition", Kind::kDomain,
     "(define (domain d) (:predicates (p) (q))\n"
     " (:action a :precondition (imply (p) (q))))",
     "'imply' (disjunctive preconditions) is not supported", 2, 28},
    {"when_effect", Kind::kDomain,
     "(define (domain d) (:predicates (p) (q))\n"
     " (:action a :effect (and (p) (when (p) (q)))))",
     "'when' (conditional effects) is not supported", 2, 31},
    {"increase_effect", Kind::kDomain,
     "(define (domain d) (:predicates (p))\n"
     " (:action a :effect (and (p)\n"
     "   (increase (total-cost) 1))))",
     "'increase' (action costs and numeric fluents) is not supported", 3, 5},
    {"functions_section", Kind::kDomain,
     "(define (domain d)\n"
     "  (:functions (total-cost)))",
     "':functions' (numeric fluents) is not supported", 2, 4},
    {"durative_action", Kind::kDomain,
     "(define (domain d)\n"
     "  (:durative-action a :duration (= ?duration 1)))",
     "':durative-action' (durative actions) is not supported", 2, 4},
    {"derived_predicate", Kind::kDomain,
     "(define (domain d) (:predicates (p))\n"
     "  (:derived (p) (p)))",
     "':derived' (derived predicates) is not supported", 2, 4},
    {"equality_effect", Kind::kDomain,
     "(define (domain d) (:action a :parameters (?x ?y) :effect (= ?x ?y)))",
     "equality cannot be an effect", 1, 60},
    {"equality_arity", Kind::kDomain,
     "(define (domain d) (:action a :parameters (?x ?y) :precondition (not (= ?x))))",
     "equality '=' takes 2 arguments, got 1", 1, 71},
    {"deep_nesting", Kind::kDomain,
     "(define (domain d) (:predicates (p)) (:action a :precondition (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and (and))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))))",
     "nesting deeper than 64 levels", 1, 388},
    {"bad_character", Kind::kDomain,
     "(define (domain d)\n"
     "\t(:predicates (p\x01)))",
     "unexpected character (code 1)", 2, 17},
    {"unknown_constant", Kind::kDomain,
     "(define (domain d) (:constants k) (:predicates (p ?x))\n"
     " (:action a :effect (p kk)))",
     "unknown constant 'kk'", 2, 24},
    {"text_after_end", Kind::kDomain,
     "(define (domain d))\n"
     "(extra)",
     "unexpected '(' after the end", 2, 1},
    {"either_object_type", Kind::kDomain,
     "(define (domain d) (:types a b) (:constants k - (either a b)))",
     "'either' is not allowed here", 1, 49},
    {"negated_conjunction", Kind::kDomain,
     "(define (domain d) (:predicates (p))\n"
     " (:action a :precondition (not (and (p)))))",
     "'not' may only negate an atom", 2, 33},
    {"unknown_section", Kind::kDomain,
     "(define (domain d) (:foo))",
     "unknown domain section ':foo'", 1, 21},
    {"reserved_predicate", Kind::kDomain,
     "(define (domain d) (:predicates (and ?x)))",
     "'and' is reserved", 1, 34},
    {"dash_without_type", Kind::kDomain,
     "(define (domain d) (:predicates (p ?x - )))",
     "expected a type name after '-'", 1, 41},
    {"unknown_action_keyword", Kind::kDomain,
     "(define (domain d) (:action a :vars (?x)))",
     "expected ':parameters', ':precondition', ':effect' or ')'", 1, 31},
    {"object_with_parent", Kind::kDomain,
     "(define (domain d) (:types a object - a))",
     "type 'object' cannot have a parent", 1, 30},
    {"durative_keyword_in_action", Kind::kDomain,
     "(define (domain d) (:action a :parameters () :duration (= ?duration 1)))",
     "':duration' (durative actions) is not supported", 1, 46},
    {"problem_unknown_object", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     "  (:objects r1 - room b1 - ball)\n"
     "  (:init (robby x)))",
     "unknown object 'x'", 3, 17},
    {"problem_duplicate_object", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     "  (:objects a b - ball a - room))",
     "duplicate object 'a'", 2, 24},
    {"problem_type_mismatch", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     "  (:objects a - ball r - room)\n"
     "  (:init (at a r) (robby a)))",
     "object 'a' of type 'ball' cannot bind parameter ?r of type 'room'", 3, 26},
    {"problem_goal_type_mismatch", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     "  (:objects a - ball r - room)\n"
     "  (:goal (and (at r r))))",
     "object 'r' of type 'room' cannot bind parameter ?b of type 'ball'", 3, 19},
    {"problem_domain_mismatch", Kind::kProblem,
     "(define (problem p)\n"
     "  (:domain gripper))",
     "problem is for domain 'gripper' but the domain is 'g'", 2, 12},
    {"problem_metric", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     "  (:metric minimize (total-cost)))",
     "':metric' (action costs) is not supported", 2, 4},
    {"problem_negative_init", Kind::kProblem,
     "(define (problem p) (:domain g) (:objects r - room)\n"
     "  (:init (not (robby r))))",
     "negative literals are not allowed in ':init'", 2, 11},
    {"problem_numeric_init", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     "  (:init (= (total-cost) 0)))",
     "'=' in ':init' (numeric fluents) is not supported", 2, 11},
    {"problem_unknown_type", Kind::kProblem,
     "(define (problem p) (:domain g) (:objects a - blok))",
     "unknown type 'blok'", 1, 47},
    {"problem_missing_domain", Kind::kProblem,
     "(define (problem p) (:objects a))",
     "missing '(:domain ...)'", 1, 21},
    {"problem_goal_unknown_predicate", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     "  (:goal (not (holding a))))",
     "unknown predicate 'holding'", 2, 16},
    {"problem_init_arity", Kind::kProblem,
     "(define (problem p) (:domain g) (:objects r - room)\n"
     "  (:init (robby r r)))",
     "predicate 'robby' takes 1 argument, got 2", 2, 11},
    {"problem_eof", Kind::kProblem,
     "(define (problem p) (:domain g) (:objects r - room)\n"
     "  (:init (robby r)\n"
     "",
     "unexpected end of file", 3, 1},
    {"problem_forall_goal", Kind::kProblem,
     "(define (problem p) (:domain g)\n"
     " (:goal (forall (?b - ball) (at ?b r))))",
     "'forall' (universal quantification) is not supported", 2, 10},
    {"plan_unknown_action", Kind::kPlan,
     "(move r1 r2)\n"
     "(fly r2 r1)\n"
     "",
     "unknown action 'fly'", 2, 2},
    {"plan_unknown_object", Kind::kPlan,
     "; comment\n"
     "(move r1 r9)\n"
     "",
     "unknown object 'r9'", 2, 10},
    {"plan_wrong_arity", Kind::kPlan,
     "(move r1 r2)\n"
     "\n"
     "(move r2)\n"
     "",
     "action 'move' takes 2 arguments, got 1", 3, 2},
    {"plan_wrong_type", Kind::kPlan,
     "(move r1 b1)",
     "object 'b1' of type 'ball' cannot bind parameter ?to of type 'room'", 1, 10},
    {"plan_missing_close", Kind::kPlan,
     "(move r1 r2\n"
     "(move r2 r1)",
     "expected an object name or ')'", 2, 1},
    {"plan_eof", Kind::kPlan,
     "(move r1 r2) (move",
     "unexpected end of file", 1, 19},
};
// clang-format on

class Malformed : public ::testing::TestWithParam<Case> {};

TEST_P(Malformed, RaisesLocatedInputError) {
  const Case& c = GetParam();
  const std::string file = "case.pddl";
  Domain domain = parse_domain(kDomain, "domain.pddl");
  Problem problem = parse_problem(kProblem, domain, "problem.pddl");
  try {
    switch (c.kind) {
      case Kind::kDomain:
        parse_domain(c.text, file);
        break;
      case Kind::kProblem:
        parse_problem(c.text, domain, file);
        break;
      case Kind::kPlan:
        parse_plan(c.text, domain, problem, file);
        break;
    }
    FAIL() << "no error for: " << c.text;
  } catch (const InputError& e) {
    EXPECT_NE(e.detail().find(c.fragment), std::string::npos)
        << "message: " << e.what() << "\nexpected fragment: " << c.fragment;
    EXPECT_EQ(e.where().file, file);
    EXPECT_EQ(e.where().line, c.line) << e.what();
    EXPECT_EQ(e.where().column, c.column) << e.what();
    // The full message starts with file:line:column, as compilers print it.
    EXPECT_EQ(std::string(e.what()).rfind(
                  file + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ", 0),
              0u)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Pddl, Malformed, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

TEST(MalformedCount, AtLeastTwentyFive) {
  EXPECT_GE(std::size(kCases), 25u);
}

// The same cases as files (tests/data/pddl/malformed, listed in cases.tsv), for command-line tests
// too: loaded from disk, the error names the file.
TEST(MalformedFiles, EveryListedFileRaisesItsLocatedError) {
  const std::string dir = std::string(DI_SOURCE_DIR) + "/tests/data/pddl/malformed/";
  Domain domain = load_domain(dir + "base-domain.pddl");
  Problem problem = load_problem(dir + "base-problem.pddl", domain);
  std::ifstream manifest(dir + "cases.tsv");
  ASSERT_TRUE(manifest) << "missing " << dir << "cases.tsv";
  std::string row;
  int checked = 0;
  while (std::getline(manifest, row)) {
    if (row.empty() || row[0] == '#')
      continue;
    std::vector<std::string> f;
    std::stringstream fields(row);
    for (std::string cell; std::getline(fields, cell, '\t');)
      f.push_back(cell);
    ASSERT_EQ(f.size(), 6u) << row;
    SCOPED_TRACE(f[0]);
    const std::string path = dir + f[2];
    try {
      if (f[1] == "domain") {
        load_domain(path);
      } else if (f[1] == "problem") {
        load_problem(path, domain);
      } else {
        load_plan(path, domain, problem);
      }
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, path);
      EXPECT_EQ(e.where().line, std::stoi(f[3])) << e.what();
      EXPECT_EQ(e.where().column, std::stoi(f[4])) << e.what();
      EXPECT_NE(e.detail().find(f[5]), std::string::npos) << e.what();
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(std::size(kCases)));
}

}  // namespace
}  // namespace di::pddl

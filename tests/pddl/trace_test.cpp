// AMLGym's state/action traces: what parses, and malformed traces, each refused with an InputError
// whose location points at the offending token. With ../shared, every trace of the shipped AMLGym
// domains parses against its problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "pddl/parser.h"

namespace di::pddl {
namespace {

constexpr const char* kDomain =
    "(define (domain bw)\n"
    " (:requirements :strips :typing)\n"
    " (:types block)\n"
    " (:constants table - block)\n"
    " (:predicates (on ?x - block ?y - block) (clear ?x - block) (handempty) (holding ?x - "
    "block))\n"
    " (:action pick_up :parameters (?x - block))\n"
    " (:action stack :parameters (?x - block ?y - block)))\n";

constexpr const char* kProblem =
    "(define (problem p) (:domain bw) (:objects b1 b2 - block)\n"
    " (:init (handempty) (clear b1) (clear b2)) (:goal (on b1 b2)))\n";

constexpr const char* kTrace =
    "(:trajectory\n"
    "\n"
    "(:state (clear b2) (handempty) (clear b1) (clear b1))\n"
    "\n"
    "(:action (pick_up b1))\n"
    "\n"
    "(:state (clear b2) (holding b1))\n"
    "\n"
    "(:action (STACK b1 b2))\n"
    "\n"
    "(:state (on b1 b2) (clear b1) (handempty) (on b2 table))\n"
    "\n"
    ")\n";

struct Fixture {
  Domain domain = parse_domain(kDomain, "bw.pddl");
  Problem problem = parse_problem(kProblem, domain, "p.pddl");
};

TEST(Trace, ParsesStatesAndActionsAlternately) {
  Fixture f;
  const Trace t = parse_trace(kTrace, f.domain, f.problem, "t");
  ASSERT_EQ(t.states.size(), 3u);
  ASSERT_EQ(t.actions.size(), 2u);
  // Sorted and duplicate-free: (clear b1) was listed twice.
  EXPECT_EQ(t.states[0].size(), 3u);
  EXPECT_TRUE(std::is_sorted(t.states[0].begin(), t.states[0].end()));
  const ObjectId b1 = *find_object(f.domain, f.problem, "b1");
  const ObjectId b2 = *find_object(f.domain, f.problem, "b2");
  EXPECT_EQ(t.actions[0], (PlanStep{*f.domain.find_action("pick_up"), {b1}}));
  EXPECT_EQ(t.actions[1], (PlanStep{*f.domain.find_action("stack"), {b1, b2}}));
  // A domain constant is an object of every state.
  const GroundAtom on_table{*f.domain.find_predicate("on"), {b2, *f.domain.find_constant("table")}};
  EXPECT_TRUE(std::binary_search(t.states[2].begin(), t.states[2].end(), on_table));
  EXPECT_EQ(to_string(f.domain, f.problem, t.actions[1]), "(stack b1 b2)");
}

TEST(Trace, OneStateAndEmptyStatesParse) {
  Fixture f;
  EXPECT_EQ(parse_trace("(:trajectory (:state))", f.domain, f.problem).states.size(), 1u);
  const Trace t = parse_trace("; a comment\n(:trajectory (:state) (:action (pick_up b2)) (:state))",
                              f.domain, f.problem);
  EXPECT_EQ(t.actions.size(), 1u);
  EXPECT_TRUE(t.states[1].empty());
}

struct Case {
  const char* name;
  const char* text;
  const char* fragment;
  int line;
  int column;
};

// clang-format off
const Case kCases[] = {
    {"not_a_trajectory", "(:plan (:state))", "expected ':trajectory'", 1, 2},
    {"starts_with_action", "(:trajectory\n (:action (pick_up b1)) (:state))",
     "must start with '(:state ...)'", 2, 3},
    {"two_states", "(:trajectory (:state)\n (:state))", "two states in a row", 2, 3},
    {"two_actions", "(:trajectory (:state) (:action (pick_up b1))\n (:action (pick_up b2)))",
     "two actions in a row", 2, 3},
    {"ends_with_action", "(:trajectory (:state) (:action (pick_up b1))\n)",
     "ends with an action", 2, 1},
    {"no_state", "(:trajectory)", "at least one '(:state ...)'", 1, 13},
    {"negative_literal", "(:trajectory (:state (not (clear b1))))",
     "negative literals in a state (partially observed traces) are not supported", 1, 23},
    {"numeric_value", "(:trajectory (:state (= (fuel) 3)))", "numeric fluents", 1, 23},
    {"unknown_section", "(:trajectory (:objects b1 - block) (:state))",
     "unknown trace section ':objects'", 1, 15},
    {"unknown_predicate", "(:trajectory (:state\n  (shiny b1)))", "unknown predicate 'shiny'", 2,
     4},
    {"unknown_object", "(:trajectory (:state (clear b9)))", "unknown object 'b9'", 1, 29},
    {"atom_arity", "(:trajectory (:state (on b1)))", "predicate 'on' takes 2 arguments, got 1", 1,
     23},
    {"unknown_action", "(:trajectory (:state) (:action (fly b1)) (:state))",
     "unknown action 'fly'", 1, 33},
    {"action_arity", "(:trajectory (:state) (:action (stack b1)) (:state))",
     "action 'stack' takes 2 arguments, got 1", 1, 33},
    {"action_not_wrapped", "(:trajectory (:state) (:action pick_up b1) (:state))", "expected '('",
     1, 32},
    {"variable_in_state", "(:trajectory (:state (clear ?x)))", "unexpected parameter '?x'", 1, 29},
    {"unclosed", "(:trajectory (:state (clear b1))", "unexpected end of file", 1, 33},
    {"trailing", "(:trajectory (:state)) (:state)", "after the end of the definition", 1, 24},
    {"bad_character", "(:trajectory (:state \x01))", "unexpected character (code 1)", 1, 22},
};
// clang-format on

class MalformedTrace : public ::testing::TestWithParam<Case> {};

TEST_P(MalformedTrace, RaisesLocatedInputError) {
  const Case& c = GetParam();
  Fixture f;
  try {
    parse_trace(c.text, f.domain, f.problem, "trace");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(c.fragment), std::string::npos) << e.what();
    EXPECT_EQ(e.where().file, "trace");
    EXPECT_EQ(e.where().line, c.line) << e.what();
    EXPECT_EQ(e.where().column, c.column) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Pddl, MalformedTrace, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

TEST(Trace, ObjectOfTheWrongTypeIsRefused) {
  const Domain d = parse_domain(
      "(define (domain g) (:types room ball) (:predicates (at ?b - ball ?r - room))"
      " (:action move :parameters (?from ?to - room)))",
      "g");
  const Problem p = parse_problem(
      "(define (problem p) (:domain g) (:objects r1 - room b1 - ball) (:init) "
      "(:goal (at b1 r1)))",
      d);
  EXPECT_THROW(parse_trace("(:trajectory (:state (at r1 b1)))", d, p), InputError);
  try {
    parse_trace("(:trajectory (:state) (:action (move r1 b1)) (:state))", d, p, "t");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("object 'b1' of type 'ball' cannot bind parameter ?to"),
              std::string::npos)
        << e.what();
  }
}

// Every trace of the shipped AMLGym domains (../shared/benchmarks/amlgym) parses against its
// problem, in every split.
TEST(Trace, EveryAmlgymTraceParses) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(DI_SHARED_DIR) / "benchmarks" / "amlgym";
  if (!fs::exists(root))
    GTEST_SKIP() << "shared AMLGym benchmark absent (" << root << ")";
  int traces = 0;
  for (const auto& domain_file : fs::directory_iterator(root / "domains")) {
    const std::string domain = domain_file.path().stem().string();
    const Domain d = load_domain(domain_file.path().string());
    for (const char* split : {"learning", "learning_hard", "applicability"}) {
      const fs::path dir = root / "trajectories" / split / domain;
      for (const auto& t : fs::directory_iterator(dir)) {
        std::string name = t.path().filename().string();
        name.replace(name.rfind("_traj"), std::string::npos, "_prob.pddl");
        const Problem p = load_problem((root / "problems" / split / domain / name).string(), d);
        const Trace trace = load_trace(t.path().string(), d, p);
        EXPECT_EQ(trace.states.size(), trace.actions.size() + 1);
        ++traces;
      }
    }
  }
  EXPECT_GE(traces, 5 * (10 + 2 + 100));
}

}  // namespace
}  // namespace di::pddl

// libFuzzer driver for the PDDL parser: any bytes given to parse_domain, parse_problem (against a
// fixed small domain) and parse_plan must either parse or raise di::InputError; never crash, hang
// or raise anything else. What parses must also survive a write/parse round trip unchanged.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "pddl/parser.h"
#include "pddl/validator.h"
#include "pddl/writer.h"

namespace {

constexpr const char* kDomain =
    "(define (domain fuzz)\n"
    "  (:requirements :strips :typing :negative-preconditions :equality)\n"
    "  (:types room ball - thing gripper)\n"
    "  (:constants left - gripper)\n"
    "  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper)\n"
    "               (carry ?o - (either ball thing) ?g - gripper))\n"
    "  (:action move :parameters (?from ?to - room)\n"
    "    :precondition (and (at-robby ?from) (not (= ?from ?to)))\n"
    "    :effect (and (at-robby ?to) (not (at-robby ?from))))\n"
    "  (:action pick :parameters (?b - ball ?r - room ?g - gripper)\n"
    "    :precondition (and (at ?b ?r) (at-robby ?r) (free ?g))\n"
    "    :effect (and (carry ?b ?g) (not (at ?b ?r)) (not (free ?g)))))\n";

constexpr const char* kProblem =
    "(define (problem fuzz-1) (:domain fuzz)\n"
    "  (:objects r1 r2 - room b1 b2 - ball right - gripper)\n"
    "  (:init (at-robby r1) (at b1 r1) (at b2 r2) (free left) (free right))\n"
    "  (:goal (and (carry b1 left) (not (at b2 r2)))))\n";

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "round trip failed: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di::pddl;
  static const Domain domain = parse_domain(kDomain, "fuzz-domain");
  static const Problem problem = parse_problem(kProblem, domain, "fuzz-problem");
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  try {
    Domain d = parse_domain(text, "input");
    if (!(parse_domain(write_domain(d), "written") == d))
      fail("domain");
  } catch (const di::InputError&) {
  }
  try {
    Problem p = parse_problem(text, domain, "input");
    if (!(parse_problem(write_problem(domain, p), domain, "written") == p))
      fail("problem");
    (void)validate(domain, p, {}).describe(domain, p, {});
  } catch (const di::InputError&) {
  }
  try {
    Plan plan = parse_plan(text, domain, problem, "input");
    if (!(parse_plan(write_plan(domain, problem, plan), domain, problem, "written") == plan)) {
      fail("plan");
    }
    (void)validate(domain, problem, plan).describe(domain, problem, plan);
  } catch (const di::InputError&) {
  }
  return 0;
}

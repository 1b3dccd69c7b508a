// libFuzzer driver for the trace parser (AMLGym's state/action traces): any bytes given to
// parse_trace, against a fixed small domain and problem, must either parse or raise
// di::InputError; never crash, hang or raise anything else. What parses must be a trace: one state
// more than actions, every state sorted and duplicate-free, every id in range.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "pddl/parser.h"

namespace {

constexpr const char* kDomain =
    "(define (domain fuzz)\n"
    "  (:requirements :strips :typing)\n"
    "  (:types block table - object)\n"
    "  (:constants floor - table)\n"
    "  (:predicates (on ?x - block ?y - object) (clear ?x - object) (handempty)\n"
    "               (holding ?x - block))\n"
    "  (:action pick_up :parameters (?x - block))\n"
    "  (:action stack :parameters (?x - block ?y - object)))\n";

constexpr const char* kProblem =
    "(define (problem fuzz-1) (:domain fuzz)\n"
    "  (:objects b1 b2 - block)\n"
    "  (:init (on b1 floor) (on b2 b1) (clear b2) (handempty))\n"
    "  (:goal (on b1 b2)))\n";

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "bad trace: %s\n", what);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di::pddl;
  static const Domain domain = parse_domain(kDomain, "fuzz-domain");
  static const Problem problem = parse_problem(kProblem, domain, "fuzz-problem");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Trace t = parse_trace(text, domain, problem, "input");
    if (t.states.size() != t.actions.size() + 1)
      fail("states and actions do not alternate");
    const int objects = object_count(domain, problem);
    for (const auto& state : t.states) {
      if (!std::is_sorted(state.begin(), state.end()) ||
          std::adjacent_find(state.begin(), state.end()) != state.end())
        fail("state not sorted and duplicate-free");
      for (const GroundAtom& a : state) {
        if (a.predicate < 0 || a.predicate >= static_cast<int>(domain.predicates.size()))
          fail("predicate id");
        for (const ObjectId o : a.args)
          if (o < 0 || o >= objects)
            fail("object id");
      }
    }
    for (const PlanStep& s : t.actions)
      if (s.action < 0 || s.action >= static_cast<int>(domain.actions.size()))
        fail("action id");
  } catch (const di::InputError&) {
  }
  return 0;
}

// Plan validation: applies a plan step by step (delete effects before add effects, as PDDL says)
// and reports the first step whose precondition fails, or the goal literals left unmet.
#pragma once

#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "pddl/model.h"

namespace di::pddl {

// The semantics every executor of plans shares (the validator, the symbolic tester, the
// benchmarks): a state is the set of its true ground atoms (closed world); equality holds between
// identical objects. The step-level functions assume a well-formed step (its action and argument
// ids exist).
using State = std::set<GroundAtom>;
GroundAtom ground(const Atom& atom, std::span<const ObjectId> args);
bool holds(const State& state, const GroundLiteral& literal);
// The first literal of the step's precondition that is false in `state`, or nothing.
std::optional<GroundLiteral> false_precondition(const Domain& domain, const State& state,
                                                const PlanStep& step);
// The step's effects: deletes before adds, as PDDL says, so an atom both deleted and added holds.
void apply(const Domain& domain, State& state, const PlanStep& step);

struct ValidationResult {
  bool valid = false;
  // When a step is not applicable: its index (0-based) and the precondition literal that is false.
  std::optional<int> failed_step;
  std::optional<GroundLiteral> failed_precondition;
  // When a step cannot even be applied (an argument does not fit its parameter's type, a wrong
  // argument count, an id out of range): why, e.g. "object 'r1' of type 'room' cannot bind ...".
  std::string failure;
  // When every step applies but the goal does not hold: the goal literals that are false.
  std::vector<GroundLiteral> unmet_goals;

  // One human-readable paragraph: "valid: 12 steps reach the goal", or which step fails and why
  // ("step 3 (stack a b): precondition (clear b) is false"; steps counted from 1 here), or
  // "goal not reached: (on a b), (not (clear c)) unmet".
  std::string describe(const Domain& domain, const Problem& problem, const Plan& plan) const;
};

ValidationResult validate(const Domain& domain, const Problem& problem, const Plan& plan);

}  // namespace di::pddl

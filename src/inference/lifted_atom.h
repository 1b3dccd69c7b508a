// Lifted atoms over an action's parameters, and precondition atoms (an action and one lifted atom
// of its precondition): the small values the domain builder, the precondition refinement and the
// precondition prior share.
#pragma once

#include <compare>
#include <span>
#include <string>
#include <vector>

#include "pddl/model.h"
#include "tamp/logical_state.h"
#include "tamp/signature.h"

namespace di::inference {

// A lifted atom over an action's parameters: predicate index into the Signature (or
// pddl::kEquality) and its terms, each a parameter index (>= 0; ?x<index + 1>) or a constant of
// the signature (constant_term).
struct LiftedAtom {
  int predicate = 0;
  std::vector<int> params;
  auto operator<=>(const LiftedAtom&) const = default;
  bool operator==(const LiftedAtom&) const = default;
};

// The term of a lifted atom that stands for the signature's constant `k`, and back.
constexpr int constant_term(pddl::ObjectId k) {
  return -1 - k;
}
constexpr bool is_constant_term(int term) {
  return term < 0;
}
constexpr pddl::ObjectId term_constant(int term) {
  return -1 - term;
}

// One atom of an action's precondition: signature action index and the lifted atom.
struct PreconditionAtom {
  int action = 0;
  LiftedAtom atom;
  auto operator<=>(const PreconditionAtom&) const = default;
  bool operator==(const PreconditionAtom&) const = default;
};

// "(on-table ?x2)".
std::string to_string(const tamp::Signature& signature, const LiftedAtom& atom);
// "unstack (on-table ?x2)".
std::string to_string(const tamp::Signature& signature, const PreconditionAtom& atom);
// The ground atom of `atom` for an instance whose parameters are bound to `args` (object names):
// (on-table ?x2) of (unstack b1 b0) is (on-table b0).
tamp::NamedAtom ground(const tamp::Signature& signature, const LiftedAtom& atom,
                       std::span<const std::string> args);

}  // namespace di::inference

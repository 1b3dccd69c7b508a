#include "inference/lifted_atom.h"

#include <fmt/format.h>

namespace di::inference {

namespace {

const std::string& constant_name(const tamp::Signature& signature, int term) {
  return signature.types.constants.at(static_cast<std::size_t>(term_constant(term))).name;
}

}  // namespace

std::string to_string(const tamp::Signature& signature, const LiftedAtom& atom) {
  std::string out =
      "(" + (atom.predicate == pddl::kEquality
                 ? std::string("=")
                 : signature.predicates.at(static_cast<std::size_t>(atom.predicate)).name);
  for (const int p : atom.params)
    out += is_constant_term(p) ? " " + constant_name(signature, p) : fmt::format(" ?x{}", p + 1);
  return out + ")";
}

std::string to_string(const tamp::Signature& signature, const PreconditionAtom& atom) {
  return signature.actions.at(static_cast<std::size_t>(atom.action)).name + " " +
         to_string(signature, atom.atom);
}

tamp::NamedAtom ground(const tamp::Signature& signature, const LiftedAtom& atom,
                       std::span<const std::string> args) {
  tamp::NamedAtom out;
  out.predicate = signature.predicates.at(static_cast<std::size_t>(atom.predicate)).name;
  for (const int p : atom.params)
    out.args.push_back(is_constant_term(p) ? constant_name(signature, p)
                                           : args[static_cast<std::size_t>(p)]);
  return out;
}

}  // namespace di::inference

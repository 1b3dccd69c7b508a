#include "inference/lifted_atom.h"

#include <fmt/format.h>

namespace di::inference {

std::string to_string(const tamp::Signature& signature, const LiftedAtom& atom) {
  std::string out = "(" + signature.predicates.at(static_cast<std::size_t>(atom.predicate)).name;
  for (const int p : atom.params)
    out += fmt::format(" ?x{}", p + 1);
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
    out.args.push_back(args[static_cast<std::size_t>(p)]);
  return out;
}

}  // namespace di::inference

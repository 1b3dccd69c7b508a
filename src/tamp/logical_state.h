// Logical states: what a scene looks like through the classifiers of P. States are closed-world:
// the set of true ground atoms over all predicates of P. Objects and atoms are referred to by
// name, so that states from different scenes (and from real pose tracks) compare directly. These
// value types live here, in the layer that computes them (Vocabulary::abstract) and reads them
// (tamp-problem@1 goals); the demo layer builds its logical trajectories from them.
#pragma once

#include <compare>
#include <set>
#include <string>
#include <vector>

namespace di::tamp {

struct NamedAtom {
  std::string predicate;
  std::vector<std::string> args;
  auto operator<=>(const NamedAtom&) const = default;
  bool operator==(const NamedAtom&) const = default;
};

using LogicalState = std::set<NamedAtom>;

struct ObjectDecl {
  std::string name;
  std::string type;  // a type of the vocabulary's hierarchy
  bool operator==(const ObjectDecl&) const = default;
};

}  // namespace di::tamp

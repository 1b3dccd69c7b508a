// Logical trajectories: what a demonstration looks like through the classifiers of P. Each action
// instance of the demonstration comes with its pre-image (the logical state at the last frame
// before the action starts, paper Definition IV.1) and its post-image (the logical state at the
// first frame after it ends, Definition IV.2). States are closed-world: the set of true ground
// atoms over all predicates of P. Objects and atoms are referred to by name, so that trajectories
// from different scenes (and from real pose tracks) compare directly.
#pragma once

#include <compare>
#include <set>
#include <string>
#include <vector>

namespace di::demo {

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

struct LogicalStep {
  std::string action;
  std::vector<std::string> args;  // object names
  LogicalState pre_image;
  LogicalState post_image;
  bool operator==(const LogicalStep&) const = default;
};

struct LogicalTrajectory {
  std::vector<ObjectDecl> objects;
  LogicalState initial;  // the first frame
  std::vector<LogicalStep> steps;
  LogicalState final;  // the last frame
  bool operator==(const LogicalTrajectory&) const = default;
};

}  // namespace di::demo

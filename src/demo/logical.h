// Logical trajectories: what a demonstration looks like through the classifiers of P. Each action
// instance of the demonstration comes with its pre-image (the logical state at the last frame
// before the action starts, paper Definition IV.1) and its post-image (the logical state at the
// first frame after it ends, Definition IV.2). The states are tamp::LogicalState
// (tamp/logical_state.h).
#pragma once

#include <string>
#include <vector>

#include "tamp/logical_state.h"

namespace di::demo {

// The state types are the tamp layer's; these names stay for the demo layer's users.
using tamp::LogicalState;
using tamp::NamedAtom;
using tamp::ObjectDecl;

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

// A TAMP problem: a continuous scene, its objects typed by the vocabulary's hierarchy, a goal as
// atoms over P, and the task's rules (a puzzle's rule is part of its task, like its goal).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tamp/logical_state.h"
#include "world/scene.h"

namespace di::tamp {

// A condition every scene along the execution must meet; returns why it is violated, or nothing.
struct TaskRule {
  std::string name;
  std::function<std::optional<std::string>(const world::Scene&)> violated;
};

struct TampProblem {
  std::string name;  // e.g. "stacking-n3-s0"
  std::string task;  // the task family, e.g. "stacking"
  world::Scene scene;
  // Each names a body or fixture of the scene, with its vocabulary type.
  std::vector<ObjectDecl> objects;
  std::vector<NamedAtom> goal;
  std::vector<TaskRule> rules;
};

}  // namespace di::tamp

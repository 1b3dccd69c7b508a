// Finds the operators applicable in a state without testing every operator: each operator is filed
// under one of its preconditions (the one shared by the fewest operators) and is tested only when
// that fact is true.
#pragma once

#include <vector>

#include "planner/heuristics.h"
#include "planner/task.h"

namespace di::planner {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task);
  void applicable(StateView state, std::vector<OperatorId>& out) const;
  bool is_applicable(StateView state, OperatorId op) const;

 private:
  const GroundTask& task_;
  std::vector<std::vector<OperatorId>> by_trigger_;
  std::vector<OperatorId> always_tested_;
};

}  // namespace di::planner

// Finds the operators applicable in a state without testing every operator: each operator is filed
// under one of its preconditions (the one shared by the fewest operators) and is tested only when
// that fact is true.
#pragma once

#include <vector>

#include "planner/packed_state.h"
#include "planner/task.h"

namespace di::planner {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task);
  // The applicable operators: those without preconditions first, then by trigger fact.
  void applicable(StateView state, std::vector<OperatorId>& out) const;
  std::size_t memory_bytes() const;

 private:
  const GroundTask& task_;
  IdVector<FactId, std::vector<OperatorId>> by_trigger_;
  std::vector<OperatorId> always_tested_;
};

}  // namespace di::planner

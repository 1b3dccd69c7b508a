#include "planner/successor_generator.h"

namespace di::planner {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) : task_(task) {
  const auto facts = task.facts.size();
  IdVector<FactId, int> uses(facts, 0);
  for (OperatorId o : task.operator_ids())
    for (FactId f : task.pre_true[o])
      ++uses[f];
  by_trigger_.resize(facts);
  for (OperatorId o : task.operator_ids()) {
    auto pre = task.pre_true[o];
    if (pre.empty()) {
      always_tested_.push_back(o);
      continue;
    }
    FactId trigger = pre[0];
    for (FactId f : pre)
      if (uses[f] < uses[trigger])
        trigger = f;
    by_trigger_[trigger].push_back(o);
  }
}

void SuccessorGenerator::applicable(StateView state, std::vector<OperatorId>& out) const {
  out.clear();
  for (OperatorId o : always_tested_)
    if (is_applicable(task_, state, o))
      out.push_back(o);
  for_each_true_fact(state, [&](FactId f) {
    for (OperatorId o : by_trigger_[f])
      if (is_applicable(task_, state, o))
        out.push_back(o);
  });
}

std::size_t SuccessorGenerator::memory_bytes() const {
  std::size_t bytes = capacity_bytes(by_trigger_) + capacity_bytes(always_tested_);
  for (const auto& ops : by_trigger_)
    bytes += capacity_bytes(ops);
  return bytes;
}

}  // namespace di::planner

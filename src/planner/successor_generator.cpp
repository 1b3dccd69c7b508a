#include "planner/successor_generator.h"

namespace di::planner {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) : task_(task) {
  const auto facts = static_cast<std::size_t>(task.fact_count());
  std::vector<int> uses(facts, 0);
  for (std::size_t o = 0; o < task.pre_true.size(); ++o)
    for (FactId f : task.pre_true[o])
      ++uses[static_cast<std::size_t>(f)];
  by_trigger_.resize(facts);
  for (std::size_t o = 0; o < task.pre_true.size(); ++o) {
    auto pre = task.pre_true[o];
    if (pre.empty()) {
      always_tested_.push_back(static_cast<OperatorId>(o));
      continue;
    }
    FactId trigger = pre[0];
    for (FactId f : pre)
      if (uses[static_cast<std::size_t>(f)] < uses[static_cast<std::size_t>(trigger)])
        trigger = f;
    by_trigger_[static_cast<std::size_t>(trigger)].push_back(static_cast<OperatorId>(o));
  }
}

bool SuccessorGenerator::is_applicable(StateView state, OperatorId op) const {
  for (FactId f : task_.pre_true[static_cast<std::size_t>(op)])
    if (!holds(state, f))
      return false;
  for (FactId f : task_.pre_false[static_cast<std::size_t>(op)])
    if (holds(state, f))
      return false;
  return true;
}

void SuccessorGenerator::applicable(StateView state, std::vector<OperatorId>& out) const {
  out.clear();
  for (OperatorId o : always_tested_)
    if (is_applicable(state, o))
      out.push_back(o);
  for (std::size_t w = 0; w < state.size(); ++w) {
    for (std::uint64_t bits = state[w]; bits != 0; bits &= bits - 1) {
      auto f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
      if (f >= by_trigger_.size())
        break;
      for (OperatorId o : by_trigger_[f])
        if (is_applicable(state, o))
          out.push_back(o);
    }
  }
}

}  // namespace di::planner

// The search space: every state a search has generated, interned once, with one node record each
// (how it was reached, its g and h, whether it is closed), and the plan that leads to a state.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "planner/packed_state.h"
#include "planner/state_registry.h"
#include "planner/task.h"

namespace di::planner {

struct SearchNode {
  StateId parent;      // none: the initial state
  OperatorId creator;  // the operator from the parent
  int g = 0;           // operators from the initial state on the best path found
  int h = 0;           // the evaluator's estimate; kInfinity: a dead end
  // The preferred operators recorded when it was evaluated: [begin, end) of the search's list.
  std::uint32_t preferred_begin = 0;
  std::uint32_t preferred_end = 0;
  bool closed = false;
};

class SearchSpace {
 public:
  explicit SearchSpace(const GroundTask& task)
      : task_(task), registry_(task.fact_count()), scratch_(task) {}

  // The initial state (inserted on the first call).
  StateId initial() {
    scratch_ = PackedState(task_);
    return insert(StateId::none(), OperatorId::none(), 0).first;
  }
  // The successor of `parent` by `op`, interned; a new state's node gets parent, operator and g.
  // Returns (id, new?).
  std::pair<StateId, bool> successor(StateId parent, OperatorId op) {
    scratch_.assign(registry_.get(parent));
    scratch_.apply(task_, op);
    return insert(parent, op, node(parent).g + 1);
  }

  SearchNode& node(StateId s) { return nodes_[s]; }
  const SearchNode& node(StateId s) const { return nodes_[s]; }
  StateView state(StateId s) const { return registry_.get(s); }
  bool is_goal(StateId s) const { return planner::is_goal(task_, registry_.get(s)); }
  std::size_t size() const { return registry_.size(); }

  // The operators from the initial state to `s`, by the nodes' parents.
  std::vector<OperatorId> plan_to(StateId s) const {
    std::vector<OperatorId> plan;
    for (; node(s).parent.valid(); s = node(s).parent)
      plan.push_back(node(s).creator);
    std::reverse(plan.begin(), plan.end());
    return plan;
  }

  std::size_t memory_bytes() const { return registry_.memory_bytes() + capacity_bytes(nodes_); }

 private:
  std::pair<StateId, bool> insert(StateId parent, OperatorId op, int g) {
    auto result = registry_.insert(scratch_.view());
    if (result.second) {
      SearchNode n;
      n.parent = parent;
      n.creator = op;
      n.g = g;
      nodes_.push_back(n);
    }
    return result;
  }

  const GroundTask& task_;
  StateRegistry registry_;
  IdVector<StateId, SearchNode> nodes_;
  PackedState scratch_;
};

}  // namespace di::planner

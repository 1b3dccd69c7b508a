// The grounded STRIPS task the searches work on: facts and operators as compact integer ids in flat
// arrays (Fast Downward style), derived from a PDDL domain and problem by relaxed reachability.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/strong_id.h"
#include "core/timer.h"
#include "pddl/model.h"

namespace di::planner {

using FactId = StrongId<struct FactTag>;
using OperatorId = StrongId<struct OperatorTag>;

// Bytes a vector holds, by its capacity: what the planner's memory limit counts.
template <class T>
std::size_t capacity_bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

template <class Id, class T>
std::size_t capacity_bytes(const IdVector<Id, T>& v) {
  return v.capacity_bytes();
}

// A list of items per key, stored back to back: list k is [begin[k], begin[k+1]).
template <class Key, class Item>
class FlatLists {
 public:
  FlatLists() : begin_{0} {}
  void add(std::span<const Item> items) {
    items_.insert(items_.end(), items.begin(), items.end());
    begin_.push_back(static_cast<int>(items_.size()));
  }
  std::span<const Item> operator[](Key k) const {
    auto b = static_cast<std::size_t>(begin_[k.index()]);
    return {items_.data() + b, static_cast<std::size_t>(begin_[k.index() + 1]) - b};
  }
  std::size_t size() const { return begin_.size() - 1; }
  std::size_t total() const { return items_.size(); }
  std::size_t memory_bytes() const { return capacity_bytes(items_) + capacity_bytes(begin_); }

 private:
  std::vector<Item> items_;
  std::vector<int> begin_;
};

struct GroundTask {
  // Fluent facts only: atoms that some operator may change. Static atoms were decided at grounding.
  IdVector<FactId, pddl::GroundAtom> facts;
  // Operators: the ground action each one is, and its preconditions and effects over fact ids.
  IdVector<OperatorId, pddl::PlanStep> operators;
  FlatLists<OperatorId, FactId> pre_true;   // facts that must hold
  FlatLists<OperatorId, FactId> pre_false;  // facts that must not hold (negative preconditions)
  FlatLists<OperatorId, FactId> add;
  FlatLists<OperatorId, FactId> del;  // never contains a fact of the same operator's add list
  std::vector<FactId> initial;        // facts true in the initial state
  std::vector<FactId> goal_true;
  std::vector<FactId> goal_false;
  // True when grounding already proved the goal unreachable (a goal atom that no operator can make
  // true, or a static goal atom that is false).
  bool goal_unreachable = false;

  int fact_count() const { return static_cast<int>(facts.size()); }
  int operator_count() const { return static_cast<int>(operators.size()); }
  IdRange<FactId> fact_ids() const { return facts.ids(); }
  IdRange<OperatorId> operator_ids() const { return operators.ids(); }
  // Bytes held, as the planner's memory limit counts them (capacities, plus each ground atom's and
  // action's own argument list).
  std::size_t memory_bytes() const;
};

// Thrown by ground() when a limit is hit during grounding.
struct GroundingTimeout {};
struct GroundingMemoryLimit {};

// Grounds the problem: every ground action whose positive preconditions are reachable in the delete
// relaxation, with static preconditions, equality and parameter types checked exactly. Assumes a
// domain and problem that passed the parser's checks. The deadline and the memory budget (bytes of
// the grounder's tables and the task built, 0: none) are checked throughout, every few thousand
// steps of work.
GroundTask ground(const pddl::Domain& domain, const pddl::Problem& problem,
                  const Deadline& deadline = Deadline::never(), std::size_t memory_bytes = 0);

// Bytes of one heap-allocated argument list of n ids, as memory_bytes() counts it (the allocator's
// header included).
inline std::size_t list_bytes(std::size_t n) {
  return n == 0 ? 0 : ((n * sizeof(int) + 15) / 16) * 16 + 16;
}

}  // namespace di::planner

// A search state as the set of its true facts, packed 64 to a word, and what the searches, the
// successor generator and the heuristics do with one: test a fact, visit the true facts, test an
// operator's preconditions, apply an operator.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "planner/task.h"

namespace di::planner {

using StateView = std::span<const std::uint64_t>;

// Words of a packed state over `fact_count` facts (at least one).
inline std::size_t packed_words(int fact_count) {
  return std::max<std::size_t>(1, (static_cast<std::size_t>(fact_count) + 63) / 64);
}

inline bool holds(StateView state, FactId f) {
  return (state[f.index() >> 6] >> (f.index() & 63)) & 1u;
}

// Calls visit(f) for every fact true in `state`, in increasing order.
template <class Visit>
void for_each_true_fact(StateView state, Visit&& visit) {
  for (std::size_t w = 0; w < state.size(); ++w)
    for (std::uint64_t bits = state[w]; bits != 0; bits &= bits - 1)
      visit(FactId(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
}

// Whether `op`'s preconditions, positive and negative, hold in `state`.
inline bool is_applicable(const GroundTask& task, StateView state, OperatorId op) {
  for (FactId f : task.pre_true[op])
    if (!holds(state, f))
      return false;
  for (FactId f : task.pre_false[op])
    if (holds(state, f))
      return false;
  return true;
}

// Whether the task's goal holds in `state`.
inline bool is_goal(const GroundTask& task, StateView state) {
  for (FactId f : task.goal_true)
    if (!holds(state, f))
      return false;
  for (FactId f : task.goal_false)
    if (holds(state, f))
      return false;
  return true;
}

// A state being built: the initial state, or a copy of another with an operator applied.
class PackedState {
 public:
  explicit PackedState(const GroundTask& task) : words_(packed_words(task.fact_count()), 0) {
    for (FactId f : task.initial)
      set(f);
  }
  void assign(StateView state) { std::copy(state.begin(), state.end(), words_.begin()); }
  // PDDL semantics: the deletes, then the adds (the grounding already removed a fact both added
  // and deleted from the delete list).
  void apply(const GroundTask& task, OperatorId op) {
    for (FactId f : task.del[op])
      clear(f);
    for (FactId f : task.add[op])
      set(f);
  }
  void set(FactId f) { words_[f.index() >> 6] |= std::uint64_t{1} << (f.index() & 63); }
  void clear(FactId f) { words_[f.index() >> 6] &= ~(std::uint64_t{1} << (f.index() & 63)); }
  StateView view() const { return words_; }

 private:
  std::vector<std::uint64_t> words_;
};

}  // namespace di::planner

// Delete-relaxation heuristics over a GroundTask: h_max (admissible), h_add, FF (relaxed plan
// extracted from h_add best supporters, with preferred operators), and LM-cut (admissible, usually
// much closer to the optimum than h_max). Negative preconditions are ignored, which keeps every one
// of them a relaxation (h_max and LM-cut stay admissible).
#pragma once

#include <cstdint>
#include <limits>
#include <queue>
#include <span>
#include <vector>

#include "core/timer.h"
#include "planner/task.h"

namespace di::planner {

inline constexpr int kInfinity = std::numeric_limits<int>::max();

// Thrown out of a heuristic evaluation (and caught by the search) when its WorkClock's deadline
// passes inside it: one LM-cut evaluation on a large task is hundreds of explorations.
struct SearchTimeout {};

// A state as the set of true facts, packed 64 to a word.
using StateView = std::span<const std::uint64_t>;
inline bool holds(StateView state, FactId f) {
  return (state[static_cast<std::size_t>(f) >> 6] >> (f & 63)) & 1u;
}

class RelaxedHeuristics {
 public:
  explicit RelaxedHeuristics(const GroundTask& task);
  // Charged with the work of every exploration inside an evaluation (not owned; null: none).
  void set_clock(WorkClock* clock) { clock_ = clock; }
  // Bytes of the tables (fixed at construction), for the memory limit.
  std::size_t memory_bytes() const { return memory_bytes_; }

  int h_max(StateView state);
  int h_add(StateView state);
  // FF: the size of a relaxed plan; fills `preferred` with its operators applicable in `state`.
  int h_ff(StateView state, std::vector<OperatorId>* preferred);
  int lm_cut(StateView state);

 private:
  enum class Combine { kMax, kSum };
  // Cheapest-first exploration of the relaxed task from `state`; returns the goal's cost.
  int explore(StateView state, Combine combine, bool stop_at_goal);
  bool applicable(StateView state, OperatorId op) const;

  const GroundTask& task_;
  std::vector<std::vector<OperatorId>> precondition_of_;
  std::vector<OperatorId> no_precondition_ops_;
  // Per exploration:
  std::vector<int> fact_cost_;
  std::vector<OperatorId> supporter_;
  std::vector<int> unsatisfied_;
  std::vector<int> op_cost_;
  using Entry = std::pair<int, FactId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
  // FF extraction:
  std::vector<char> fact_marked_;
  std::vector<char> op_marked_;
  std::vector<FactId> stack_;
  // LM-cut:
  std::vector<int> cut_cost_;  // remaining cost of each operator
  std::vector<int> lm_fact_cost_;
  std::vector<OperatorId> lm_supporter_;
  std::vector<char> goal_zone_;
  std::vector<char> reached_before_cut_;
  bool lm_mode_ = false;  // explore() uses cut_cost_ as operator costs
  WorkClock* clock_ = nullptr;
  std::size_t memory_bytes_ = 0;
};

}  // namespace di::planner

// Delete-relaxation heuristics over a GroundTask, one class each behind the Evaluator interface the
// searches combine them through: h_max (admissible), FF (a relaxed plan extracted from h_add's best
// supporters, with preferred operators) and LM-cut (admissible, usually much closer to the optimum
// than h_max). Negative preconditions are ignored, which keeps every one of them a relaxation
// (h_max and LM-cut stay admissible).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <span>
#include <vector>

#include "core/timer.h"
#include "planner/packed_state.h"
#include "planner/task.h"

namespace di::planner {

inline constexpr int kInfinity = std::numeric_limits<int>::max();

// Thrown out of a heuristic evaluation (and caught by the search) when its WorkClock's deadline
// passes inside it: one LM-cut evaluation on a large task is hundreds of explorations.
struct SearchTimeout {};

// A state's estimate, as the searches see it.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // The estimate of `state` (kInfinity: a dead end). When `preferred` is given, it is filled with
  // the state's preferred operators (applicable ones the estimate suggests), or cleared by an
  // evaluator that has none.
  virtual int evaluate(StateView state, std::vector<OperatorId>* preferred) = 0;
  // Bytes of the evaluator's tables, for the memory limit.
  virtual std::size_t memory_bytes() const = 0;
  // Charged with the work done inside an evaluation (not owned; null: none).
  void set_clock(WorkClock* clock) { clock_ = clock; }

 protected:
  WorkClock* clock_ = nullptr;
};

// Cheapest-first exploration of the delete relaxation from a state, the core of every heuristic
// here: each fact's cost and best supporter, each operator's number of unsatisfied preconditions.
class RelaxedExploration {
 public:
  enum class Combine { kMax, kSum };  // an operator's cost from its preconditions': h_max or h_add
  explicit RelaxedExploration(const GroundTask& task);

  // Explores from `state` with unit operator costs, or `operator_costs` when given; with
  // `stop_at_goal`, stops once every goal fact has its final cost. Returns the goal's cost.
  int explore(StateView state, Combine combine, bool stop_at_goal,
              const IdVector<OperatorId, int>* operator_costs = nullptr);

  int fact_cost(FactId f) const { return fact_cost_[f]; }
  OperatorId supporter(FactId f) const { return supporter_[f]; }
  bool reached(OperatorId o) const { return unsatisfied_[o] == 0; }
  std::span<const OperatorId> precondition_of(FactId f) const { return precondition_of_[f]; }
  std::span<const OperatorId> no_precondition_operators() const { return no_precondition_ops_; }
  std::size_t memory_bytes() const;

 private:
  const GroundTask& task_;
  IdVector<FactId, std::vector<OperatorId>> precondition_of_;
  std::vector<OperatorId> no_precondition_ops_;
  IdVector<FactId, int> fact_cost_;
  IdVector<FactId, OperatorId> supporter_;
  IdVector<OperatorId, int> unsatisfied_;
  IdVector<OperatorId, int> op_cost_;
  IdVector<FactId, char> goal_pending_;
  using Entry = std::pair<int, FactId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
};

// h_max: the costliest goal fact in the relaxation.
class MaxHeuristic final : public Evaluator {
 public:
  explicit MaxHeuristic(const GroundTask& task) : exploration_(task) {}
  int evaluate(StateView state, std::vector<OperatorId>* preferred) override;
  std::size_t memory_bytes() const override { return exploration_.memory_bytes(); }

 private:
  RelaxedExploration exploration_;
};

// FF: the size of a relaxed plan; its operators applicable in the state are the preferred ones.
class FFHeuristic final : public Evaluator {
 public:
  explicit FFHeuristic(const GroundTask& task);
  int evaluate(StateView state, std::vector<OperatorId>* preferred) override;
  std::size_t memory_bytes() const override;

 private:
  const GroundTask& task_;
  RelaxedExploration exploration_;
  IdVector<FactId, char> fact_marked_;
  IdVector<OperatorId, char> op_marked_;
  std::vector<FactId> stack_;
};

// LM-cut (Helmert & Domshlak 2009) with unit operator costs.
class LmCutHeuristic final : public Evaluator {
 public:
  explicit LmCutHeuristic(const GroundTask& task);
  int evaluate(StateView state, std::vector<OperatorId>* preferred) override;
  std::size_t memory_bytes() const override;

 private:
  const GroundTask& task_;
  RelaxedExploration exploration_;
  IdVector<OperatorId, int> cut_cost_;  // remaining cost of each operator
  IdVector<FactId, char> goal_zone_;
  IdVector<FactId, char> reached_before_cut_;
  IdVector<OperatorId, char> op_visited_;
  std::vector<FactId> frontier_;
};

}  // namespace di::planner

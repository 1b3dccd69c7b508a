#include "planner/heuristics.h"

#include <algorithm>

namespace di::planner {

RelaxedExploration::RelaxedExploration(const GroundTask& task) : task_(task) {
  const auto facts = task.facts.size();
  const auto ops = task.operators.size();
  precondition_of_.resize(facts);
  for (OperatorId o : task.operator_ids()) {
    auto pre = task.pre_true[o];
    if (pre.empty())
      no_precondition_ops_.push_back(o);
    for (FactId f : pre)
      precondition_of_[f].push_back(o);
  }
  fact_cost_.resize(facts);
  supporter_.resize(facts);
  goal_pending_.resize(facts);
  unsatisfied_.resize(ops);
  op_cost_.resize(ops);
}

std::size_t RelaxedExploration::memory_bytes() const {
  std::size_t bytes = capacity_bytes(precondition_of_) + capacity_bytes(no_precondition_ops_) +
                      capacity_bytes(fact_cost_) + capacity_bytes(supporter_) +
                      capacity_bytes(unsatisfied_) + capacity_bytes(op_cost_) +
                      capacity_bytes(goal_pending_);
  for (const auto& ops : precondition_of_)
    bytes += capacity_bytes(ops);
  return bytes;
}

int RelaxedExploration::explore(StateView state, Combine combine, bool stop_at_goal,
                                const IdVector<OperatorId, int>* operator_costs) {
  std::fill(fact_cost_.begin(), fact_cost_.end(), kInfinity);
  std::fill(supporter_.begin(), supporter_.end(), OperatorId::none());
  for (OperatorId o : task_.operator_ids()) {
    unsatisfied_[o] = static_cast<int>(task_.pre_true[o].size());
    op_cost_[o] = 0;
  }
  while (!queue_.empty())
    queue_.pop();
  auto op_base = [&](OperatorId o) { return operator_costs ? (*operator_costs)[o] : 1; };
  auto fire = [&](OperatorId o) {
    int cost = op_cost_[o] + op_base(o);
    for (FactId g : task_.add[o]) {
      if (cost < fact_cost_[g]) {
        fact_cost_[g] = cost;
        supporter_[g] = o;
        queue_.push({cost, g});
      }
    }
  };
  for_each_true_fact(state, [&](FactId f) {
    fact_cost_[f] = 0;
    queue_.push({0, f});
  });
  for (OperatorId o : no_precondition_ops_)
    fire(o);

  int goals_left = static_cast<int>(task_.goal_true.size());
  if (stop_at_goal) {
    std::fill(goal_pending_.begin(), goal_pending_.end(), 0);
    for (FactId g : task_.goal_true)
      goal_pending_[g] = 1;
  }
  while (!queue_.empty()) {
    auto [cost, f] = queue_.top();
    queue_.pop();
    if (cost > fact_cost_[f])
      continue;
    if (stop_at_goal && goal_pending_[f]) {
      goal_pending_[f] = 0;
      if (--goals_left == 0)
        break;
    }
    for (OperatorId o : precondition_of_[f]) {
      op_cost_[o] = combine == Combine::kMax ? std::max(op_cost_[o], cost) : op_cost_[o] + cost;
      if (--unsatisfied_[o] == 0)
        fire(o);
    }
  }
  int total = 0;
  for (FactId g : task_.goal_true) {
    int c = fact_cost_[g];
    if (c == kInfinity)
      return kInfinity;
    total = combine == Combine::kMax ? std::max(total, c) : total + c;
  }
  return total;
}

int MaxHeuristic::evaluate(StateView state, std::vector<OperatorId>* preferred) {
  if (preferred)
    preferred->clear();
  return exploration_.explore(state, RelaxedExploration::Combine::kMax, true);
}

FFHeuristic::FFHeuristic(const GroundTask& task)
    : task_(task),
      exploration_(task),
      fact_marked_(task.facts.size()),
      op_marked_(task.operators.size()) {}

std::size_t FFHeuristic::memory_bytes() const {
  return exploration_.memory_bytes() + capacity_bytes(fact_marked_) + capacity_bytes(op_marked_) +
         capacity_bytes(stack_);
}

int FFHeuristic::evaluate(StateView state, std::vector<OperatorId>* preferred) {
  if (preferred)
    preferred->clear();
  if (exploration_.explore(state, RelaxedExploration::Combine::kSum, true) == kInfinity)
    return kInfinity;
  std::fill(fact_marked_.begin(), fact_marked_.end(), 0);
  std::fill(op_marked_.begin(), op_marked_.end(), 0);
  stack_.clear();
  for (FactId g : task_.goal_true) {
    if (!fact_marked_[g]) {
      fact_marked_[g] = 1;
      stack_.push_back(g);
    }
  }
  int h = 0;
  while (!stack_.empty()) {
    FactId f = stack_.back();
    stack_.pop_back();
    OperatorId o = exploration_.supporter(f);
    if (exploration_.fact_cost(f) == 0 || !o.valid())
      continue;  // true in the state
    if (op_marked_[o])
      continue;
    op_marked_[o] = 1;
    ++h;
    bool all_true = true;
    for (FactId p : task_.pre_true[o]) {
      if (exploration_.fact_cost(p) != 0)
        all_true = false;
      if (!fact_marked_[p]) {
        fact_marked_[p] = 1;
        stack_.push_back(p);
      }
    }
    if (preferred && all_true && is_applicable(task_, state, o))
      preferred->push_back(o);
  }
  return h;
}

LmCutHeuristic::LmCutHeuristic(const GroundTask& task)
    : task_(task),
      exploration_(task),
      cut_cost_(task.operators.size()),
      goal_zone_(task.facts.size()),
      reached_before_cut_(task.facts.size()),
      op_visited_(task.operators.size()) {}

std::size_t LmCutHeuristic::memory_bytes() const {
  return exploration_.memory_bytes() + capacity_bytes(cut_cost_) + capacity_bytes(goal_zone_) +
         capacity_bytes(reached_before_cut_) + capacity_bytes(op_visited_) +
         capacity_bytes(frontier_);
}

int LmCutHeuristic::evaluate(StateView state, std::vector<OperatorId>* preferred) {
  // Unit operator costs. An artificial goal operator, with the goal facts as preconditions and
  // cost 0, ends every cut; operators without preconditions hang off an artificial initial fact,
  // which is never in the goal zone.
  if (preferred)
    preferred->clear();
  const auto ops = task_.operators.size();
  std::fill(cut_cost_.begin(), cut_cost_.end(), 1);
  int h = 0;
  while (true) {
    if (clock_ && clock_->charge(ops + task_.pre_true.total()))
      throw SearchTimeout{};
    int goal_cost =
        exploration_.explore(state, RelaxedExploration::Combine::kMax, false, &cut_cost_);
    if (goal_cost == kInfinity)
      return h == 0 ? kInfinity : h;
    if (goal_cost == 0)
      break;
    // Precondition choice function: the costliest precondition of each reachable operator.
    auto pcf = [&](OperatorId o) {
      FactId best;
      int best_cost = -1;
      for (FactId p : task_.pre_true[o]) {
        int c = exploration_.fact_cost(p);
        if (c > best_cost) {
          best_cost = c;
          best = p;
        }
      }
      return best;  // none: the artificial initial fact
    };
    // Goal zone: facts that reach the goal through zero-cost justification edges.
    std::fill(goal_zone_.begin(), goal_zone_.end(), 0);
    FactId goal_pcf;
    int goal_pcf_cost = -1;
    for (FactId g : task_.goal_true) {
      if (exploration_.fact_cost(g) > goal_pcf_cost) {
        goal_pcf_cost = exploration_.fact_cost(g);
        goal_pcf = g;
      }
    }
    goal_zone_[goal_pcf] = 1;
    bool grew = true;
    while (grew) {
      grew = false;
      for (OperatorId o : task_.operator_ids()) {
        if (cut_cost_[o] != 0 || !exploration_.reached(o))
          continue;
        FactId p = pcf(o);
        if (!p.valid() || goal_zone_[p])
          continue;
        for (FactId g : task_.add[o]) {
          if (goal_zone_[g]) {
            goal_zone_[p] = 1;
            grew = true;
            break;
          }
        }
      }
    }
    // Facts reachable from the state without entering the goal zone; the cut is every operator
    // leaving that region into the goal zone.
    std::fill(reached_before_cut_.begin(), reached_before_cut_.end(), 0);
    frontier_.clear();
    for_each_true_fact(state, [&](FactId f) {
      reached_before_cut_[f] = 1;
      frontier_.push_back(f);
    });
    std::vector<OperatorId> cut;
    std::fill(op_visited_.begin(), op_visited_.end(), 0);
    auto visit = [&](OperatorId o) {
      if (op_visited_[o])
        return;
      op_visited_[o] = 1;
      bool in_cut = false;
      for (FactId g : task_.add[o]) {
        if (goal_zone_[g]) {
          in_cut = true;
        } else if (!reached_before_cut_[g]) {
          reached_before_cut_[g] = 1;
          frontier_.push_back(g);
        }
      }
      if (in_cut)
        cut.push_back(o);
    };
    for (OperatorId o : exploration_.no_precondition_operators())
      visit(o);
    while (!frontier_.empty()) {
      FactId f = frontier_.back();
      frontier_.pop_back();
      for (OperatorId o : exploration_.precondition_of(f)) {
        if (!exploration_.reached(o) || pcf(o) != f)
          continue;
        visit(o);
      }
    }
    int m = kInfinity;
    for (OperatorId o : cut)
      m = std::min(m, cut_cost_[o]);
    if (cut.empty() || m == 0 || m == kInfinity)
      break;  // cannot happen for a valid exploration
    h += m;
    for (OperatorId o : cut)
      cut_cost_[o] -= m;
  }
  return h;
}

}  // namespace di::planner

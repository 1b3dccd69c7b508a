#include "planner/heuristics.h"

#include <algorithm>

namespace di::planner {

RelaxedHeuristics::RelaxedHeuristics(const GroundTask& task) : task_(task) {
  const auto facts = static_cast<std::size_t>(task.fact_count());
  const auto ops = static_cast<std::size_t>(task.operator_count());
  precondition_of_.resize(facts);
  for (std::size_t o = 0; o < ops; ++o) {
    auto pre = task.pre_true[o];
    if (pre.empty())
      no_precondition_ops_.push_back(static_cast<OperatorId>(o));
    for (FactId f : pre)
      precondition_of_[static_cast<std::size_t>(f)].push_back(static_cast<OperatorId>(o));
  }
  fact_cost_.resize(facts);
  supporter_.resize(facts);
  unsatisfied_.resize(ops);
  op_cost_.resize(ops);
  fact_marked_.resize(facts);
  op_marked_.resize(ops);
  cut_cost_.resize(ops);
  goal_zone_.resize(facts);
  reached_before_cut_.resize(facts);
  memory_bytes_ =
      (no_precondition_ops_.capacity() + supporter_.capacity() + unsatisfied_.capacity() +
       op_cost_.capacity() + cut_cost_.capacity() + fact_cost_.capacity()) *
          sizeof(int) +
      fact_marked_.capacity() + op_marked_.capacity() + goal_zone_.capacity() +
      reached_before_cut_.capacity() + precondition_of_.capacity() * sizeof(precondition_of_[0]);
  for (const auto& v : precondition_of_)
    memory_bytes_ += v.capacity() * sizeof(OperatorId);
}

bool RelaxedHeuristics::applicable(StateView state, OperatorId op) const {
  for (FactId f : task_.pre_true[static_cast<std::size_t>(op)])
    if (!holds(state, f))
      return false;
  for (FactId f : task_.pre_false[static_cast<std::size_t>(op)])
    if (holds(state, f))
      return false;
  return true;
}

int RelaxedHeuristics::explore(StateView state, Combine combine, bool stop_at_goal) {
  const bool use_cut_costs = !stop_at_goal && combine == Combine::kMax && lm_mode_;
  std::fill(fact_cost_.begin(), fact_cost_.end(), kInfinity);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  for (std::size_t o = 0; o < unsatisfied_.size(); ++o) {
    unsatisfied_[o] = static_cast<int>(task_.pre_true[o].size());
    op_cost_[o] = 0;
  }
  while (!queue_.empty())
    queue_.pop();
  auto op_base = [&](OperatorId o) {
    return use_cut_costs ? cut_cost_[static_cast<std::size_t>(o)] : 1;
  };
  auto fire = [&](OperatorId o) {
    int cost = op_cost_[static_cast<std::size_t>(o)] + op_base(o);
    for (FactId g : task_.add[static_cast<std::size_t>(o)]) {
      auto gi = static_cast<std::size_t>(g);
      if (cost < fact_cost_[gi]) {
        fact_cost_[gi] = cost;
        supporter_[gi] = o;
        queue_.push({cost, g});
      }
    }
  };
  const std::size_t words = state.size();
  for (std::size_t w = 0; w < words; ++w) {
    for (std::uint64_t bits = state[w]; bits != 0; bits &= bits - 1) {
      auto f = static_cast<FactId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
      fact_cost_[static_cast<std::size_t>(f)] = 0;
      queue_.push({0, f});
    }
  }
  for (OperatorId o : no_precondition_ops_)
    fire(o);

  int goals_left = static_cast<int>(task_.goal_true.size());
  if (stop_at_goal) {
    std::fill(fact_marked_.begin(), fact_marked_.end(), 0);
    for (FactId g : task_.goal_true)
      fact_marked_[static_cast<std::size_t>(g)] = 1;
  }
  while (!queue_.empty()) {
    auto [cost, f] = queue_.top();
    queue_.pop();
    auto fi = static_cast<std::size_t>(f);
    if (cost > fact_cost_[fi])
      continue;
    if (stop_at_goal && fact_marked_[fi]) {
      fact_marked_[fi] = 0;
      if (--goals_left == 0)
        break;
    }
    for (OperatorId o : precondition_of_[fi]) {
      auto oi = static_cast<std::size_t>(o);
      op_cost_[oi] = combine == Combine::kMax ? std::max(op_cost_[oi], cost) : op_cost_[oi] + cost;
      if (--unsatisfied_[oi] == 0)
        fire(o);
    }
  }
  int total = 0;
  for (FactId g : task_.goal_true) {
    int c = fact_cost_[static_cast<std::size_t>(g)];
    if (c == kInfinity)
      return kInfinity;
    total = combine == Combine::kMax ? std::max(total, c) : total + c;
  }
  return total;
}

int RelaxedHeuristics::h_max(StateView state) {
  return explore(state, Combine::kMax, true);
}

int RelaxedHeuristics::h_add(StateView state) {
  return explore(state, Combine::kSum, true);
}

int RelaxedHeuristics::h_ff(StateView state, std::vector<OperatorId>* preferred) {
  if (preferred)
    preferred->clear();
  if (explore(state, Combine::kSum, true) == kInfinity)
    return kInfinity;
  std::fill(fact_marked_.begin(), fact_marked_.end(), 0);
  std::fill(op_marked_.begin(), op_marked_.end(), 0);
  stack_.clear();
  for (FactId g : task_.goal_true) {
    if (!fact_marked_[static_cast<std::size_t>(g)]) {
      fact_marked_[static_cast<std::size_t>(g)] = 1;
      stack_.push_back(g);
    }
  }
  int h = 0;
  while (!stack_.empty()) {
    FactId f = stack_.back();
    stack_.pop_back();
    OperatorId o = supporter_[static_cast<std::size_t>(f)];
    if (fact_cost_[static_cast<std::size_t>(f)] == 0 || o < 0)
      continue;  // true in the state
    if (op_marked_[static_cast<std::size_t>(o)])
      continue;
    op_marked_[static_cast<std::size_t>(o)] = 1;
    ++h;
    bool all_true = true;
    for (FactId p : task_.pre_true[static_cast<std::size_t>(o)]) {
      if (fact_cost_[static_cast<std::size_t>(p)] != 0)
        all_true = false;
      if (!fact_marked_[static_cast<std::size_t>(p)]) {
        fact_marked_[static_cast<std::size_t>(p)] = 1;
        stack_.push_back(p);
      }
    }
    if (preferred && all_true && applicable(state, o))
      preferred->push_back(o);
  }
  return h;
}

int RelaxedHeuristics::lm_cut(StateView state) {
  // Helmert & Domshlak (2009) with unit action costs. An artificial goal operator, with the goal
  // facts as preconditions and cost 0, ends every cut; operators without preconditions hang off an
  // artificial initial fact, which is never in the goal zone.
  const auto ops = static_cast<std::size_t>(task_.operator_count());
  std::fill(cut_cost_.begin(), cut_cost_.end(), 1);
  lm_mode_ = true;
  int h = 0;
  std::vector<FactId>& frontier = stack_;
  while (true) {
    if (clock_ && clock_->charge(ops + task_.pre_true.total())) {
      lm_mode_ = false;
      throw SearchTimeout{};
    }
    int goal_cost = explore(state, Combine::kMax, false);
    if (goal_cost == kInfinity) {
      lm_mode_ = false;
      return h == 0 ? kInfinity : h;
    }
    if (goal_cost == 0)
      break;
    // Precondition choice function: the costliest precondition of each reachable operator.
    auto pcf = [&](std::size_t o) {
      FactId best = -1;
      int best_cost = -1;
      for (FactId p : task_.pre_true[o]) {
        int c = fact_cost_[static_cast<std::size_t>(p)];
        if (c > best_cost) {
          best_cost = c;
          best = p;
        }
      }
      return best;  // -1: the artificial initial fact
    };
    // Goal zone: facts that reach the goal through zero-cost justification edges.
    std::fill(goal_zone_.begin(), goal_zone_.end(), 0);
    FactId goal_pcf = -1;
    int goal_pcf_cost = -1;
    for (FactId g : task_.goal_true) {
      if (fact_cost_[static_cast<std::size_t>(g)] > goal_pcf_cost) {
        goal_pcf_cost = fact_cost_[static_cast<std::size_t>(g)];
        goal_pcf = g;
      }
    }
    goal_zone_[static_cast<std::size_t>(goal_pcf)] = 1;
    bool grew = true;
    while (grew) {
      grew = false;
      for (std::size_t o = 0; o < ops; ++o) {
        if (cut_cost_[o] != 0 || unsatisfied_[o] != 0)
          continue;
        FactId p = pcf(o);
        if (p < 0 || goal_zone_[static_cast<std::size_t>(p)])
          continue;
        for (FactId g : task_.add[o]) {
          if (goal_zone_[static_cast<std::size_t>(g)]) {
            goal_zone_[static_cast<std::size_t>(p)] = 1;
            grew = true;
            break;
          }
        }
      }
    }
    // Facts reachable from the state without entering the goal zone; the cut is every operator
    // leaving that region into the goal zone.
    std::fill(reached_before_cut_.begin(), reached_before_cut_.end(), 0);
    frontier.clear();
    const std::size_t words = state.size();
    for (std::size_t w = 0; w < words; ++w) {
      for (std::uint64_t bits = state[w]; bits != 0; bits &= bits - 1) {
        auto f = static_cast<FactId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
        reached_before_cut_[static_cast<std::size_t>(f)] = 1;
        frontier.push_back(f);
      }
    }
    std::vector<OperatorId> cut;
    std::fill(op_marked_.begin(), op_marked_.end(), 0);
    auto visit = [&](OperatorId o) {
      auto oi = static_cast<std::size_t>(o);
      if (op_marked_[oi])
        return;
      op_marked_[oi] = 1;
      bool in_cut = false;
      for (FactId g : task_.add[oi]) {
        auto gi = static_cast<std::size_t>(g);
        if (goal_zone_[gi]) {
          in_cut = true;
        } else if (!reached_before_cut_[gi]) {
          reached_before_cut_[gi] = 1;
          frontier.push_back(g);
        }
      }
      if (in_cut)
        cut.push_back(o);
    };
    for (OperatorId o : no_precondition_ops_)
      visit(o);
    while (!frontier.empty()) {
      FactId f = frontier.back();
      frontier.pop_back();
      for (OperatorId o : precondition_of_[static_cast<std::size_t>(f)]) {
        auto oi = static_cast<std::size_t>(o);
        if (unsatisfied_[oi] != 0 || pcf(oi) != f)
          continue;
        visit(o);
      }
    }
    int m = kInfinity;
    for (OperatorId o : cut)
      m = std::min(m, cut_cost_[static_cast<std::size_t>(o)]);
    if (cut.empty() || m == 0 || m == kInfinity)
      break;  // cannot happen for a valid exploration
    h += m;
    for (OperatorId o : cut)
      cut_cost_[static_cast<std::size_t>(o)] -= m;
  }
  lm_mode_ = false;
  return h;
}

}  // namespace di::planner

#include "planner/search.h"

#include <algorithm>
#include <deque>
#include <optional>
#include <queue>

#include "core/rng.h"
#include "planner/heuristics.h"
#include "planner/state_registry.h"
#include "planner/successor_generator.h"

namespace di::planner {

namespace {

// What every search keeps per state, and the work every search does the same way.
class SearchSpace {
 public:
  SearchSpace(const GroundTask& task, const SearchLimits& limits, Statistics& stats)
      : task_(task),
        limits_(limits),
        stats_(stats),
        clock_(limits.deadline),
        registry_(task.fact_count()),
        successors_(task),
        heuristics_(task) {
    buffer_.resize(registry_.words());
    if (limits.tie_breaking_seed)
      tie_breaking_.emplace(*limits.tie_breaking_seed);
    heuristics_.set_clock(&clock_);
    // What one heuristic evaluation costs: a pass over the operators and their preconditions.
    evaluation_work_ = static_cast<std::size_t>(task.operator_count() + task.fact_count()) +
                       task.pre_true.total() + 1;
  }
  ~SearchSpace() { stats_.states = static_cast<std::int64_t>(registry_.size()); }
  SearchSpace(const SearchSpace&) = delete;
  SearchSpace& operator=(const SearchSpace&) = delete;

  StateId initial() {
    std::fill(buffer_.begin(), buffer_.end(), 0);
    for (FactId f : task_.initial)
      set(buffer_, f);
    return insert(-1, -1).first;
  }

  // The successor of `parent` by `op`, interned. Returns (id, new?).
  StateId successor(StateId parent, OperatorId op, bool* is_new) {
    auto s = registry_.get(parent);
    std::copy(s.begin(), s.end(), buffer_.begin());
    for (FactId f : task_.del[static_cast<std::size_t>(op)])
      clear(buffer_, f);
    for (FactId f : task_.add[static_cast<std::size_t>(op)])
      set(buffer_, f);
    ++stats_.generated;
    auto [id, fresh] = insert(parent, op);
    *is_new = fresh;
    return id;
  }

  bool is_goal(StateId id) const {
    auto s = registry_.get(id);
    for (FactId f : task_.goal_true)
      if (!holds(s, f))
        return false;
    for (FactId f : task_.goal_false)
      if (holds(s, f))
        return false;
    return true;
  }

  std::vector<OperatorId> extract_plan(StateId goal) const {
    std::vector<OperatorId> plan;
    for (StateId s = goal; parent_[static_cast<std::size_t>(s)] >= 0;
         s = parent_[static_cast<std::size_t>(s)])
      plan.push_back(creator_[static_cast<std::size_t>(s)]);
    std::reverse(plan.begin(), plan.end());
    return plan;
  }

  void set_parent(StateId s, StateId parent, OperatorId op) {
    parent_[static_cast<std::size_t>(s)] = parent;
    creator_[static_cast<std::size_t>(s)] = op;
  }

  // A limit that has been hit, checked once per expansion (the deadline by the work done).
  std::optional<Status> limit_hit(std::size_t extra_bytes) {
    ++stats_.expanded;
    if (limits_.max_expansions >= 0 && stats_.expanded > limits_.max_expansions)
      return Status::kExpansionLimit;
    if (clock_.charge(1024))
      return Status::kTimeLimit;
    if (limits_.memory_bytes > 0 &&
        registry_.memory_bytes() + (parent_.capacity() + creator_.capacity()) * sizeof(StateId) +
                heuristics_.memory_bytes() + extra_bytes >
            limits_.memory_bytes)
      return Status::kMemoryLimit;
    return std::nullopt;
  }

  // Before each heuristic evaluation: true once the deadline has passed. On a large task one
  // evaluation is milliseconds, so the clock is read before each one; on a small task after a few
  // hundred.
  bool out_of_time_before_evaluation() { return clock_.charge(evaluation_work_); }

  StateView state(StateId id) const { return registry_.get(id); }
  // The operators applicable in `s`, in the order its successors are generated: the grounding's,
  // or a seeded random one (SearchLimits::tie_breaking_seed).
  void applicable(StateId s, std::vector<OperatorId>& out) {
    successors_.applicable(registry_.get(s), out);
    if (tie_breaking_)
      tie_breaking_->shuffle(std::span(out));
  }
  RelaxedHeuristics& heuristics() { return heuristics_; }
  Statistics& stats() { return stats_; }

 private:
  static void set(std::vector<std::uint64_t>& s, FactId f) {
    s[static_cast<std::size_t>(f) >> 6] |= std::uint64_t{1} << (f & 63);
  }
  static void clear(std::vector<std::uint64_t>& s, FactId f) {
    s[static_cast<std::size_t>(f) >> 6] &= ~(std::uint64_t{1} << (f & 63));
  }
  std::pair<StateId, bool> insert(StateId parent, OperatorId op) {
    auto result = registry_.insert(buffer_);
    if (result.second) {
      parent_.push_back(parent);
      creator_.push_back(op);
    }
    return result;
  }

  const GroundTask& task_;
  const SearchLimits& limits_;
  Statistics& stats_;
  WorkClock clock_;
  std::size_t evaluation_work_ = 1;
  StateRegistry registry_;
  SuccessorGenerator successors_;
  RelaxedHeuristics heuristics_;
  std::vector<std::uint64_t> buffer_;
  std::vector<StateId> parent_;
  std::vector<OperatorId> creator_;
  std::optional<Rng> tie_breaking_;
};

// Open list of states by integer key, first in first out within a key.
class BucketQueue {
 public:
  void push(int key, StateId s) {
    if (static_cast<std::size_t>(key) >= buckets_.size())
      buckets_.resize(static_cast<std::size_t>(key) + 1);
    buckets_[static_cast<std::size_t>(key)].push_back(s);
    lowest_ = std::min(lowest_, static_cast<std::size_t>(key));
    ++size_;
  }
  bool empty() const { return size_ == 0; }
  StateId pop() {
    while (buckets_[lowest_].empty())
      ++lowest_;
    StateId s = buckets_[lowest_].front();
    buckets_[lowest_].pop_front();
    --size_;
    return s;
  }
  std::size_t size() const { return size_; }

 private:
  std::vector<std::deque<StateId>> buckets_;
  std::size_t lowest_ = 0;
  std::size_t size_ = 0;
};

}  // namespace

namespace {

SearchResult gbfs(const GroundTask& task, const SearchLimits& limits, Statistics& stats) {
  SearchSpace space(task, limits, stats);
  StateId init = space.initial();
  if (space.is_goal(init))
    return {Status::kSolved, {}};
  std::vector<OperatorId> preferred;
  if (space.out_of_time_before_evaluation())
    return {Status::kTimeLimit, {}};
  int h0 = space.heuristics().h_ff(space.state(init), &preferred);
  ++stats.evaluated;
  if (h0 == kInfinity)
    return {Status::kUnsolvable, {}};

  // Per state: its preferred operators, stored when it was evaluated.
  std::vector<int> preferred_begin{0, static_cast<int>(preferred.size())};
  std::vector<OperatorId> preferred_ops(preferred.begin(), preferred.end());
  std::vector<char> closed(1, 0);
  std::vector<int> pref_slot(1, 0);  // index into preferred_begin for each state

  BucketQueue regular, boosted;
  regular.push(h0, init);
  boosted.push(h0, init);
  int best_h = h0;
  int regular_priority = 0, preferred_priority = 0;
  std::vector<OperatorId> applicable;
  std::vector<char> is_preferred(static_cast<std::size_t>(task.operator_count()), 0);

  while (!regular.empty() || !boosted.empty()) {
    bool take_preferred =
        !boosted.empty() && (regular.empty() || preferred_priority <= regular_priority);
    StateId s = take_preferred ? boosted.pop() : regular.pop();
    (take_preferred ? preferred_priority : regular_priority)++;
    if (closed[static_cast<std::size_t>(s)])
      continue;
    closed[static_cast<std::size_t>(s)] = 1;
    if (auto hit = space.limit_hit(preferred_ops.capacity() * 4 + closed.capacity() * 9 +
                                   (regular.size() + boosted.size()) * 8))
      return {*hit, {}};

    space.applicable(s, applicable);
    auto slot = static_cast<std::size_t>(pref_slot[static_cast<std::size_t>(s)]);
    for (int i = preferred_begin[slot]; i < preferred_begin[slot + 1]; ++i)
      is_preferred[static_cast<std::size_t>(preferred_ops[static_cast<std::size_t>(i)])] = 1;
    for (OperatorId op : applicable) {
      bool fresh = false;
      StateId t = space.successor(s, op, &fresh);
      if (!fresh)
        continue;
      closed.push_back(0);
      if (space.is_goal(t)) {
        for (OperatorId o : applicable)
          is_preferred[static_cast<std::size_t>(o)] = 0;
        return {Status::kSolved, space.extract_plan(t)};
      }
      if (space.out_of_time_before_evaluation())
        return {Status::kTimeLimit, {}};
      int h = space.heuristics().h_ff(space.state(t), &preferred);
      ++stats.evaluated;
      pref_slot.push_back(static_cast<int>(preferred_begin.size()) - 1);
      preferred_ops.insert(preferred_ops.end(), preferred.begin(), preferred.end());
      preferred_begin.push_back(static_cast<int>(preferred_ops.size()));
      if (h == kInfinity) {
        closed.back() = 1;  // a dead end: never expanded
        continue;
      }
      regular.push(h, t);
      if (is_preferred[static_cast<std::size_t>(op)])
        boosted.push(h, t);
      if (h < best_h) {
        best_h = h;
        preferred_priority -= 1000;
      }
    }
    for (OperatorId o : applicable)
      is_preferred[static_cast<std::size_t>(o)] = 0;
  }
  return {Status::kUnsolvable, {}};
}

SearchResult astar(const GroundTask& task, AdmissibleHeuristic heuristic,
                   const SearchLimits& limits, Statistics& stats) {
  SearchSpace space(task, limits, stats);
  auto evaluate = [&](StateId s) {
    if (space.out_of_time_before_evaluation())
      throw SearchTimeout{};
    ++stats.evaluated;
    return heuristic == AdmissibleHeuristic::kLmCut ? space.heuristics().lm_cut(space.state(s))
                                                    : space.heuristics().h_max(space.state(s));
  };
  StateId init = space.initial();
  std::vector<int> g{0};
  std::vector<int> h{evaluate(init)};
  std::vector<char> closed{0};
  if (h[0] == kInfinity)
    return {Status::kUnsolvable, {}};

  // (f, h, state): lowest f first, then lowest h; stale entries are skipped on pop.
  struct Entry {
    int f, h, g;
    StateId s;
    bool operator>(const Entry& o) const {
      return f != o.f ? f > o.f : h != o.h ? h > o.h : s > o.s;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.push({h[0], h[0], 0, init});
  std::vector<OperatorId> applicable;
  while (!open.empty()) {
    Entry e = open.top();
    open.pop();
    auto si = static_cast<std::size_t>(e.s);
    if (e.g != g[si] || closed[si])
      continue;
    if (space.is_goal(e.s))
      return {Status::kSolved, space.extract_plan(e.s)};
    closed[si] = 1;
    if (auto hit = space.limit_hit(open.size() * sizeof(Entry) + g.capacity() * 9))
      return {*hit, {}};
    space.applicable(e.s, applicable);
    for (OperatorId op : applicable) {
      bool fresh = false;
      StateId t = space.successor(e.s, op, &fresh);
      auto ti = static_cast<std::size_t>(t);
      int gt = e.g + 1;
      if (fresh) {
        g.push_back(gt);
        closed.push_back(0);
        h.push_back(evaluate(t));
      } else if (gt < g[ti]) {
        g[ti] = gt;
        closed[ti] = 0;  // re-open: a cheaper path was found
        space.set_parent(t, e.s, op);
      } else {
        continue;
      }
      if (h[ti] == kInfinity)
        continue;
      open.push({gt + h[ti], h[ti], gt, t});
    }
  }
  return {Status::kUnsolvable, {}};
}

}  // namespace

SearchResult greedy_best_first_search(const GroundTask& task, const SearchLimits& limits,
                                      Statistics& stats) {
  try {
    return gbfs(task, limits, stats);
  } catch (const SearchTimeout&) {
    return {Status::kTimeLimit, {}};
  }
}

SearchResult astar_search(const GroundTask& task, AdmissibleHeuristic heuristic,
                          const SearchLimits& limits, Statistics& stats) {
  try {
    return astar(task, heuristic, limits, stats);
  } catch (const SearchTimeout&) {
    return {Status::kTimeLimit, {}};
  }
}

}  // namespace di::planner

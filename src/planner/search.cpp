#include "planner/search.h"

#include <memory>
#include <optional>

#include "core/rng.h"
#include "planner/heuristics.h"
#include "planner/open_list.h"
#include "planner/search_space.h"
#include "planner/successor_generator.h"

namespace di::planner {

namespace {

// How an eager best-first search treats goals and states reached again.
struct EagerSearchConfig {
  // Return a goal as soon as it is generated (GBFS: plan length is not the aim), or only when it
  // is expanded (A*: then its path is a shortest one).
  bool goal_test_on_generation = false;
  // Re-open a state reached again by a cheaper path (A*).
  bool reopen_on_cheaper_path = false;
};

// Eager best-first search (Fast Downward's eager_search): every generated state is evaluated at
// once and inserted into the open list; the open list decides the order, the evaluator the
// estimates, the configuration goals and re-opening.
template <class OpenList>
class EagerSearch {
 public:
  EagerSearch(const GroundTask& task, const SearchLimits& limits, Statistics& stats,
              Evaluator& evaluator, EagerSearchConfig config)
      : task_(task),
        limits_(limits),
        stats_(stats),
        evaluator_(evaluator),
        config_(config),
        clock_(limits.deadline),
        space_(task),
        successors_(task),
        is_preferred_(task.operators.size(), 0) {
    if (limits.tie_breaking_seed)
      tie_breaking_.emplace(*limits.tie_breaking_seed);
    evaluator_.set_clock(&clock_);
    // What one evaluation costs: a pass over the operators and their preconditions.
    evaluation_work_ = static_cast<std::size_t>(task.operator_count() + task.fact_count()) +
                       task.pre_true.total() + 1;
  }
  ~EagerSearch() {
    evaluator_.set_clock(nullptr);
    stats_.states = static_cast<std::int64_t>(space_.size());
  }
  EagerSearch(const EagerSearch&) = delete;
  EagerSearch& operator=(const EagerSearch&) = delete;

  SearchResult run() {
    try {
      return search();
    } catch (const SearchTimeout&) {
      return {Status::kTimeLimit, {}};
    }
  }

 private:
  SearchResult search() {
    StateId init = space_.initial();
    if (config_.goal_test_on_generation && space_.is_goal(init))
      return {Status::kSolved, {}};
    evaluate(init);
    if (space_.node(init).h == kInfinity)
      return {Status::kUnsolvable, {}};
    open_.insert(init, space_.node(init), true);
    int best_h = space_.node(init).h;

    std::vector<OperatorId> applicable;
    while (!open_.empty()) {
      StateId s = open_.pop();
      if (space_.node(s).closed)
        continue;
      if (!config_.goal_test_on_generation && space_.is_goal(s))
        return {Status::kSolved, space_.plan_to(s)};
      space_.node(s).closed = true;
      ++stats_.expanded;
      if (auto hit = limit_hit())
        return {*hit, {}};

      successors_.applicable(space_.state(s), applicable);
      if (tie_breaking_)
        tie_breaking_->shuffle(std::span(applicable));
      mark_preferred(s, 1);
      for (OperatorId op : applicable) {
        auto [t, fresh] = space_.successor(s, op);
        ++stats_.generated;
        if (fresh) {
          if (config_.goal_test_on_generation && space_.is_goal(t)) {
            mark_preferred(s, 0);
            return {Status::kSolved, space_.plan_to(t)};
          }
          evaluate(t);
          if (space_.node(t).h == kInfinity) {
            space_.node(t).closed = true;  // a dead end: never expanded
            continue;
          }
        } else if (config_.reopen_on_cheaper_path && space_.node(s).g + 1 < space_.node(t).g) {
          SearchNode& node = space_.node(t);
          node.g = space_.node(s).g + 1;
          node.parent = s;
          node.creator = op;
          if (node.h == kInfinity)
            continue;
          node.closed = false;
        } else {
          continue;
        }
        open_.insert(t, space_.node(t), is_preferred_[op] != 0);
        if (space_.node(t).h < best_h) {
          best_h = space_.node(t).h;
          open_.on_progress();
        }
      }
      mark_preferred(s, 0);
    }
    return {Status::kUnsolvable, {}};
  }

  // Evaluates a state into its node (h, and its preferred operators appended to the list).
  void evaluate(StateId s) {
    if (clock_.charge(evaluation_work_))
      throw SearchTimeout{};
    ++stats_.evaluated;
    int h = evaluator_.evaluate(space_.state(s), &preferred_);
    SearchNode& node = space_.node(s);
    node.h = h;
    node.preferred_begin = static_cast<std::uint32_t>(preferred_ops_.size());
    preferred_ops_.insert(preferred_ops_.end(), preferred_.begin(), preferred_.end());
    node.preferred_end = static_cast<std::uint32_t>(preferred_ops_.size());
  }

  // Flags (1) or unflags (0) the preferred operators recorded for `s`.
  void mark_preferred(StateId s, char flag) {
    const SearchNode& node = space_.node(s);
    for (std::uint32_t i = node.preferred_begin; i < node.preferred_end; ++i)
      is_preferred_[preferred_ops_[i]] = flag;
  }

  // A limit that has been hit, checked once per expansion (the deadline by the work done).
  std::optional<Status> limit_hit() {
    if (limits_.max_expansions >= 0 && stats_.expanded > limits_.max_expansions)
      return Status::kExpansionLimit;
    if (clock_.charge(1024))
      return Status::kTimeLimit;
    if (limits_.memory_bytes > 0 && memory_bytes() > limits_.memory_bytes)
      return Status::kMemoryLimit;
    return std::nullopt;
  }

  std::size_t memory_bytes() const {
    return space_.memory_bytes() + open_.memory_bytes() + evaluator_.memory_bytes() +
           successors_.memory_bytes() + capacity_bytes(preferred_ops_) +
           capacity_bytes(is_preferred_);
  }

  const GroundTask& task_;
  const SearchLimits& limits_;
  Statistics& stats_;
  Evaluator& evaluator_;
  const EagerSearchConfig config_;
  WorkClock clock_;
  std::size_t evaluation_work_ = 1;
  SearchSpace space_;
  SuccessorGenerator successors_;
  OpenList open_;
  std::optional<Rng> tie_breaking_;
  std::vector<OperatorId> preferred_;        // of the evaluation in progress
  std::vector<OperatorId> preferred_ops_;    // of every evaluated state, by SearchNode ranges
  IdVector<OperatorId, char> is_preferred_;  // while a state is expanded
};

}  // namespace

SearchResult greedy_best_first_search(const GroundTask& task, const SearchLimits& limits,
                                      Statistics& stats) {
  FFHeuristic ff(task);
  return EagerSearch<PreferredAlternationOpenList>(task, limits, stats, ff,
                                                   {.goal_test_on_generation = true})
      .run();
}

SearchResult astar_search(const GroundTask& task, AdmissibleHeuristic heuristic,
                          const SearchLimits& limits, Statistics& stats) {
  std::unique_ptr<Evaluator> h;
  if (heuristic == AdmissibleHeuristic::kLmCut)
    h = std::make_unique<LmCutHeuristic>(task);
  else
    h = std::make_unique<MaxHeuristic>(task);
  return EagerSearch<AstarOpenList>(task, limits, stats, *h, {.reopen_on_cheaper_path = true})
      .run();
}

}  // namespace di::planner

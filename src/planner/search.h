// Search algorithms over a GroundTask. Each returns the status and, when solved, the operator
// sequence; both fill the shared statistics. The facade in planner.h picks one by Options. Both are
// one eager best-first search (search.cpp) put together from parts: a search space of interned
// states with a node record each (search_space.h), an open list (open_list.h) and an evaluator
// (heuristics.h).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/timer.h"
#include "planner/planner.h"
#include "planner/task.h"

namespace di::planner {

struct SearchLimits {
  Deadline deadline;
  std::size_t memory_bytes = 0;  // 0: unlimited
  std::int64_t max_expansions = -1;
  std::optional<std::uint64_t> tie_breaking_seed;  // Options::tie_breaking_seed
};

struct SearchResult {
  Status status = Status::kUnsolvable;
  std::vector<OperatorId> plan;
};

// Eager greedy best-first search on FF, with a second open list of states reached by preferred
// operators that is boosted whenever the heuristic improves (Fast Downward's configuration); a goal
// is returned as soon as it is generated.
SearchResult greedy_best_first_search(const GroundTask& task, const SearchLimits& limits,
                                      Statistics& stats);

// A* with h_max or LM-cut: optimal (shortest) plans, with re-opening of states on a cheaper path.
SearchResult astar_search(const GroundTask& task, AdmissibleHeuristic heuristic,
                          const SearchLimits& limits, Statistics& stats);

}  // namespace di::planner

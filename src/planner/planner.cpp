#include "planner/planner.h"

#include "core/enum_names.h"
#include "core/error.h"
#include "core/timer.h"
#include "planner/search.h"
#include "planner/task.h"

namespace di::planner {

Result solve(const pddl::Domain& domain, const pddl::Problem& problem, const Options& options) {
  Result result;
  const Deadline deadline = Deadline::after_seconds(options.limits.time_s);
  const std::size_t memory_bytes = options.limits.memory_mb * 1024 * 1024;
  Stopwatch clock;
  GroundTask task;
  try {
    task = ground(domain, problem, deadline, memory_bytes);
  } catch (const GroundingTimeout&) {
    result.status = Status::kTimeLimit;
  } catch (const GroundingMemoryLimit&) {
    result.status = Status::kMemoryLimit;
  } catch (const std::bad_alloc&) {
    result.status = Status::kMemoryLimit;
  }
  result.stats.grounding_s = clock.seconds();
  if (result.limit_hit())
    return result;
  result.stats.facts = task.fact_count();
  result.stats.operators = task.operator_count();
  if (task.goal_unreachable) {
    result.status = Status::kUnsolvable;
    return result;
  }

  clock.restart();
  // The search gets what the grounded task left of the memory budget.
  const std::size_t task_bytes = task.memory_bytes();
  if (memory_bytes > 0 && task_bytes >= memory_bytes) {
    result.status = Status::kMemoryLimit;
    return result;
  }
  SearchLimits limits{deadline, memory_bytes > 0 ? memory_bytes - task_bytes : 0,
                      options.limits.max_expansions, options.tie_breaking_seed};
  SearchResult found;
  try {
    found = options.search == SearchKind::kAstar
                ? astar_search(task, options.admissible, limits, result.stats)
                : greedy_best_first_search(task, limits, result.stats);
  } catch (const std::bad_alloc&) {
    found.status = Status::kMemoryLimit;
  }
  result.stats.search_s = clock.seconds();
  result.status = found.status;
  for (OperatorId op : found.plan)
    result.plan.push_back(task.operators[op]);
  return result;
}

namespace {

constexpr EnumName<Status> kStatusNames[] = {{Status::kSolved, "solved"},
                                             {Status::kUnsolvable, "unsolvable"},
                                             {Status::kTimeLimit, "time limit"},
                                             {Status::kMemoryLimit, "memory limit"},
                                             {Status::kExpansionLimit, "expansion limit"}};
constexpr EnumName<SearchKind> kSearchKindNames[] = {{SearchKind::kGbfsFF, "gbfs-ff"},
                                                     {SearchKind::kAstar, "astar"}};

}  // namespace

std::string to_string(Status status) {
  return std::string(enum_name<Status>(kStatusNames, status));
}

std::string to_string(SearchKind search) {
  return std::string(enum_name<SearchKind>(kSearchKindNames, search));
}

SearchKind parse_search_kind(const std::string& name) {
  return parse_enum<SearchKind>(kSearchKindNames, name, "search");
}

}  // namespace di::planner

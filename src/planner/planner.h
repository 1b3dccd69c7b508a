// The in-process task planner: planner::solve(domain, problem, options) grounds the problem and
// searches for a plan. It keeps no state between calls and costs nothing beyond the work itself, so
// the domain search can call it thousands of times.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "pddl/model.h"

namespace di::planner {

enum class SearchKind {
  kGbfsFF,  // greedy best-first search, FF heuristic, preferred operators (the default: fast)
  kAstar,   // A* with an admissible heuristic: shortest plans
};

enum class AdmissibleHeuristic { kLmCut, kHmax };

// Every limit is checked inside grounding and inside search, often enough that the call returns
// within 10 % + 50 ms of its time limit (bench planner --limits measures it).
struct Limits {
  double time_s = 30.0;  // wall time of the whole call: grounding and search
  // The planner's own data, counted as the capacity of its containers: the grounded task (reached
  // atoms, ground actions, operators and their fact lists) and the search (states, open lists,
  // per-state bookkeeping, heuristic tables). Checked during grounding and after every expansion;
  // the parsed PDDL and the rest of the process are not counted.
  std::size_t memory_mb = 4096;
  std::int64_t max_expansions = -1;  // -1: no limit
};

struct Options {
  SearchKind search = SearchKind::kGbfsFF;
  AdmissibleHeuristic admissible = AdmissibleHeuristic::kLmCut;  // used by A*
  Limits limits;
  // Off (nullopt, the default): the successors of an expanded state are generated in the
  // grounding's operator order, so ties between equally good states always break the same way.
  // A seed: they are generated in a seeded random order, a different one per expansion, so the
  // search returns one of the plans it could have returned under another tie-breaking. The TAMP
  // tester uses it to tell a domain that solves a problem from one that does so by the order of
  // its operators (inference/tamp_tester.h).
  std::optional<std::uint64_t> tie_breaking_seed;
};

enum class Status {
  kSolved,
  kUnsolvable,  // proven: the reachable state space holds no goal state
  kTimeLimit,
  kMemoryLimit,
  kExpansionLimit,
};

struct Statistics {
  int facts = 0;      // ground fluent facts
  int operators = 0;  // ground operators
  std::int64_t expanded = 0;
  std::int64_t evaluated = 0;  // heuristic evaluations
  std::int64_t generated = 0;
  std::int64_t states = 0;  // distinct states seen
  double grounding_s = 0;
  double search_s = 0;
};

struct Result {
  Status status = Status::kUnsolvable;
  pddl::Plan plan;
  Statistics stats;
  bool solved() const { return status == Status::kSolved; }
  // Stopped by a limit: the answer is unknown, not negative.
  bool limit_hit() const {
    return status == Status::kTimeLimit || status == Status::kMemoryLimit ||
           status == Status::kExpansionLimit;
  }
};

Result solve(const pddl::Domain& domain, const pddl::Problem& problem, const Options& options = {});

std::string to_string(Status status);
std::string to_string(SearchKind search);
// Parses "gbfs-ff" or "astar"; throws InputError otherwise.
SearchKind parse_search_kind(const std::string& name);

}  // namespace di::planner

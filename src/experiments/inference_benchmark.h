// The domain-search benchmark behind `domain-infer bench inference`: for each task, record
// demonstrations with its oracle domain, make informative scores around the oracle's elements (with
// noise), run the search methods with strict TAMP validation, and measure the motion-planner
// queries each needed and how well the domain found solves fresh problems of every object count.
// Algorithm 1 is also run from further demonstration seeds, and each domain it finds is tried on
// fresh problems of the task's largest size: one lucky set of demonstrations does not make a
// figure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"
#include "experiments/protocol.h"
#include "inference/domain_inference.h"
#include "inference/search.h"

namespace di::experiments {

struct InferenceBenchOptions {
  std::vector<std::string> tasks;  // empty: the basic tasks
  std::vector<inference::Method> methods{inference::Method::kOurs, inference::Method::kContraction};
  int demos = 1;  // demonstrations per task (3 objects, seeds 0, 1, ...)
  int demo_objects = 3;
  int validation = 3;          // |Q_v|
  int validation_objects = 3;  // of the first; each next one has one more object
  // Where each search's relevance scores come from (protocol.h): required, there is no default
  // (model_scores() as `bench inference` does, or oracle_scores() around the oracle domain).
  NamedScoresProvider scores;
  int fresh_per_count = 2;  // fresh problems per object count for the success rate
  // Algorithm 1 from `demo_seed_sets` sets of demonstrations (set j: seeds seed + 100 j, +1, …;
  // set 0 is the one of the rows), each domain tried on `fresh_at_max` fresh problems of the
  // task's largest size.
  int demo_seed_sets = 5;
  int fresh_at_max = 5;
  std::uint64_t seed = 0;  // of the demonstrations, Q_v, the fresh problems and each search
  // How each search runs (domain_inference.h): the tester's knobs (memoize: answer steps asked
  // again in an identical situation from a memo, counted as memoized queries; the paper's count is
  // without it), the refinement and the budget. search.method and search.seed are set per row,
  // from `methods` and `seed`.
  inference::InferenceOptions inference = [] {
    inference::InferenceOptions o;
    o.search.budget = {.max_tests = 400, .max_motion_queries = -1, .time_s = 300};
    return o;
  }();
};

struct InferenceBenchRow {
  std::string task;
  inference::Method method = inference::Method::kOurs;
  bool solved = false;
  int size = 0;
  std::string domain_set;
  std::int64_t motion_queries = 0;  // posed to the motion planner
  std::int64_t memoized_motion_queries = 0;
  std::int64_t planner_calls = 0;
  std::int64_t tests = 0;
  double time_s = 0;
  std::string failure;
  std::vector<std::string> dropped;  // precondition atoms the refinement left out (Algorithm 1)
  int fresh_solved = 0;  // fresh problems with min..max objects solved by the domain found
  int fresh_tried = 0;
  std::string fresh_failure;  // why the first unsolved fresh problem failed; empty if none
  // The oracle's elements, built from the same demonstrations: whether they solve Q_v with no
  // element to spare (then a minimal search result must be exactly them), and whether the domain
  // found is them.
  bool oracle_minimal = false;
  bool equals_oracle = false;
  // Algorithm 1 rows only: over the demonstration seed sets, the fresh problems of the task's
  // largest size solved, the domains found (distinct), and why the first unsolved one failed.
  int max_objects = 0;
  int fresh_max_solved = 0;
  int fresh_max_tried = 0;
  std::vector<std::string> seed_set_domains;
  std::string fresh_max_failure;
};

// Throws InputError when options.scores has no provider.
std::vector<InferenceBenchRow> run_inference_benchmark(const InferenceBenchOptions& options);
// {"rows": [...], "ratios": {"stacking": ours/contraction queries, ...}}; the ratios compare the
// paper's count (queries posed plus memoized).
Json to_json(const InferenceBenchOptions& options, const std::vector<InferenceBenchRow>& rows);

}  // namespace di::experiments

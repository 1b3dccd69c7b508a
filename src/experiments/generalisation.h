// The generalisation benchmark behind `domain-infer bench generalisation`: does a domain inferred
// from one demonstration and the default validation problems solve fresh, larger problems? For
// every task and every demonstration seed: record one demonstration with the oracle, take scores
// from the provider, infer a domain with Algorithm 1 and the TAMP tester exactly as `infer` does by
// default, then solve fresh problems at the task's largest size and at twice the demonstration's.
// Reported per task: the fresh success rate per size, the distinct domains found, the queries, and
// for each failure the first refused step. Seeds are parameters, so it can be run on seeds nobody
// tuned the method to.
//
// The sweep of issue 23: several demonstration sizes (`demo_objects`, e.g. 2–9), one run per size
// and seed, with fresh problems at the paper's largest size and, with `fresh_at_largest`, at the
// task's own largest one. The precondition refinement (inference/refinement.h) is on by default;
// each run says whether it produced the domain, and each task compares the queries of the runs it
// refined with those of the runs that needed no refinement.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"
#include "experiments/protocol.h"
#include "inference/domain_builder.h"
#include "inference/domain_inference.h"
#include "inference/search.h"

namespace di::experiments {

struct GeneralisationOptions {
  std::vector<std::string> tasks;  // empty: every basic and composed task
  std::vector<std::uint64_t> demo_seeds{0, 1, 2, 3, 4};
  // Sizes of the one demonstration per run (each clamped to the task's paper range; a size that
  // clamps onto another is run once). With one size, fresh problems are also solved at twice it.
  std::vector<int> demo_objects{3};
  // Also solve fresh problems at the task's own largest size (tasks::TaskInfo::max_objects).
  bool fresh_at_largest = false;
  int validation = 3;          // |Q_v|
  int validation_objects = 0;  // 0: infer's default for the demonstration's size
  std::uint64_t validation_seed = 1000;
  int fresh = 10;  // fresh problems per size and run
  std::uint64_t fresh_seed = 5000;
  // Where each search's relevance scores come from (protocol.h): required, there is no default
  // (model_scores() as `bench generalisation` does, or oracle_scores() around the oracle domain).
  NamedScoresProvider scores;
  // How each search runs, as `infer` does by default but for the memo and the budget
  // (domain_inference.h); search.method is Algorithm 1's whatever it says. The memo is exact, and
  // only what is posed changes: the queries reported are the paper's count either way.
  inference::InferenceOptions inference = [] {
    inference::InferenceOptions o;
    o.search.budget = {.max_tests = 400, .max_motion_queries = -1, .time_s = 300};
    o.tester.memoize = true;
    return o;
  }();
};

struct GeneralisationRun {
  std::uint64_t demo_seed = 0;
  int demo_objects = 0;
  bool solved = false;  // the search found a domain that solves Q_v
  std::string domain_set;
  std::string failure;              // the search's, when not solved
  std::int64_t motion_queries = 0;  // the paper's count: posed + memoized
  std::int64_t posed_motion_queries = 0;
  std::int64_t tests = 0;
  std::int64_t repeated_plans = 0;
  std::vector<inference::FreeParameter> free_parameters;
  // The precondition refinement: whether it produced the domain found, and the atoms it dropped.
  bool refined = false;
  std::vector<std::string> dropped;  // "stack (on-table ?x2)"
  int refinement_attempts = 0;
  std::int64_t refinement_planner_calls = 0;
  std::vector<std::string> blocking;  // when no domain was found: "unstack (on-table ?x2)"
  std::vector<FreshResult> fresh;  // one per size of GeneralisationRow::sizes; empty if not solved
};

struct GeneralisationRow {
  std::string task;
  std::string kind;  // basic, composed
  int validation_objects = 0;
  // The paper's largest size; the task's own largest (fresh_at_largest); twice the demonstration's
  // if smaller (one demonstration size).
  std::vector<int> sizes;
  int largest = -1;  // with fresh_at_largest: the index of the task's largest size in `sizes`
  std::vector<GeneralisationRun> runs;

  // Size `size` (an index into `sizes`) over all runs; a run whose search found no domain counts
  // its fresh problems as tried and unsolved.
  FreshResult fresh_total(std::size_t size) const;
  std::vector<std::string> distinct_domains() const;  // in order of first appearance
  std::int64_t motion_queries() const;                // summed over the runs
  int domains_found() const;                          // runs whose search solved Q_v
  int refined_runs() const;  // runs whose domain came from the precondition refinement
  // Mean queries of the refined runs over those of the runs solved without refinement (NaN when
  // either kind is missing).
  double refinement_query_ratio() const;
};

// Throws InputError when options.scores has no provider.
std::vector<GeneralisationRow> run_generalisation_benchmark(const GeneralisationOptions& options);

// {"scores_source", "demo_seeds", "demo_objects": [sizes], "validation", "tie_breakings",
//  "rebound_plans", "fresh", "refine": "prior"|"none",
//  "tasks": [{"task", "kind", "validation_objects", "fresh": [{"objects", "solved", "tried",
//  "rate"}], "distinct_domains": [...], "motion_queries", "runs_total", "domains_found",
//  "refined_runs", "refinement_query_ratio" (null when undefined), "runs": [{"demo_seed",
//  "demo_objects", "solved", "domain_set", "failure", "motion_queries", "posed_motion_queries",
//  "tests", "repeated_plans", "free_parameters": [...], "refined", "dropped", "blocking",
//  "refinement_attempts", "refinement_planner_calls", "fresh": [{"objects", "solved", "tried",
//  "failures": [{"problem", "reason"}]}]}]}], "totals": {"runs", "domains_found",
//  "fresh_paper_max": {"solved", "tried"}, "fresh_largest": {"solved", "tried"} or null}}
Json to_json(const GeneralisationOptions& options, const std::vector<GeneralisationRow>& rows);

}  // namespace di::experiments

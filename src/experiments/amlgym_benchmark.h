// `domain-infer bench amlgym`: the action-model-learning benchmark AMLGym
// (github.com/LamannaLeonardo/AMLGym, folder amlgym/benchmarks) with our trace path: per domain
// and learning split, learn the model from the split's traces (inference/traces.h), then measure it
// against the reference domain with every metric AMLGym's evaluator defines
// (action_model_metrics.h).
//
// The directory holds AMLGym's layout:
//   domains/D.pddl                                       the reference domain
//   trajectories/SPLIT/D/K_D_traj, problems/SPLIT/D/K_D_prob.pddl   SPLIT: learning, learning_hard
//   trajectories/applicability/D/K_D_traj, problems/applicability/D/K_D_prob.pddl
//   problems/solving/D/K_D_prob.pddl
// Files are taken in the order of their index K, as AMLGym does; the first 100 applicability traces
// are used (its MAX_TRACES_APPLICABILITY). The learner reads only the reference's types,
// constants, predicates and action parameters.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/json.h"
#include "experiments/action_model_metrics.h"

namespace di::experiments {

struct AmlgymOptions {
  std::string dir;
  std::vector<std::string> domains;  // empty: every domains/*.pddl, by name
  std::vector<std::string> splits{"learning", "learning_hard"};
  int max_applicability_traces = 100;
  double planner_time_s = 60;  // per solving problem, as AMLGym's MAX_PLANNING_SEC
  bool predictive = true;
  bool solving = true;
  std::string learned_dir;  // when set, each learned domain is written to DIR/D-SPLIT.pddl
  // Called before each domain and split starts ("blocksworld learning").
  std::function<void(const std::string&)> on_start;
};

struct AmlgymRow {
  std::string domain, split;
  // Why the row has no figures: an input refused ("file:line:column: ... is not supported").
  std::string error;
  int traces = 0, actions = 0;
  // Reading the traces and their problems, and building the model: wall time, and the process's
  // processor time (the same work, without the waits of a loaded machine).
  double learning_s = 0, learning_cpu_s = 0;
  double evaluation_s = 0;
  std::vector<std::string> unbuilt_actions;  // operators no trace shows
  std::string learned_domain;                // PDDL text
  SyntacticMetrics syntactic;
  PredictiveMetrics predictive;
  SolvingMetrics solving;
  // The targets of issue 27, per row: the effects of every operator the traces show are exact
  // (eff+ and eff- precision and recall 1), and the preconditions contain the reference's (pre+
  // and pre- recall 1 for those operators: the model is safe).
  bool effects_exact = false;
  bool safe = false;
};

// Rows in domain order, then split order. A domain whose files are refused gets rows with `error`
// set, and the others go on; a directory without AMLGym's layout is an InputError.
std::vector<AmlgymRow> run_amlgym_benchmark(const AmlgymOptions& options);

// {"format": "domain-infer/amlgym-results@1", "dir", "splits", "rows": [{"domain", "split",
// "error", "traces", "actions", "learning_s", "learning_cpu_s", "evaluation_s", "unbuilt_actions",
// "effects_exact", "safe", "syntactic", "predictive", "problem_solving", "learned_domain"}, …]}
Json to_json(const AmlgymOptions& options, const std::vector<AmlgymRow>& rows);

}  // namespace di::experiments

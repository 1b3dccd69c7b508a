// The metrics of the action-model-learning benchmark AMLGym (amlgym/evaluation/evaluator.py:
// syntactic_eval, predictive_eval, problem_solving), computed by our own code: how a learned domain
// compares with the reference domain the traces came from.
//
// Syntactic. Per operator of the reference (matched by name, '_' and '-' alike), the learned
// positive and negative preconditions and add and delete effects against the reference's, as sets
// of literals over the operator's parameter positions and the constants. Precision = tp / (tp +
// fp), 1 when nothing was learned; recall = tp / (tp + fn), 1 when the reference has nothing there.
// An operator the learned domain lacks counts as learned empty. "overall" pools the four parts of
// an operator. Every figure of the domain is the mean over the reference's operators.
//
// Predictive. On each applicability trace (a problem and a trace of the reference): from the
// trace's first state, the trace's actions are executed with the reference. In every state met
// (the first and each successor), every candidate ground action is checked for applicability with
// both domains: tp, fp, fn per operator. The candidates are AMLGym's: the ground actions of the
// reference reachable in the delete relaxation from the problem's own initial state, negative
// preconditions other than inequality ignored (tarski's LP grounding). For each action of the trace
// that the learned domain finds applicable, the literals its successor changes (atoms that become
// true, and atoms that become false) against the reference's: tp = changes both make, fp = changes
// the learned domain makes that the reference's successor does not have, fn = literals the learned
// domain leaves as they were that the reference changes. Per operator, precision is undefined
// (null) when tp + fp = fn = 0 and 1 when only tp + fp = 0; recall likewise with fp. avg_* is the
// mean over operators where it is defined (AMLGym's mean fails on undefined applicability values;
// it leaves undefined effect values out, as here); overall_* pools the counts of all operators.
//
// Solving. Each problem is solved with the learned domain by our planner; a plan found is validated
// with the reference domain by our validator: valid counts as solved, invalid as a false plan. A
// proof of unsolvability counts as unsolvable; a limit hit as timed out. Each ratio is over all the
// problems. (AMLGym plans with Fast Downward's lazy greedy search, FF and CEA, 60 s.)
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/json.h"
#include "pddl/model.h"
#include "planner/planner.h"

namespace di::experiments {

struct Counts {
  int tp = 0, fp = 0, fn = 0;
  Counts& operator+=(const Counts& o) {
    tp += o.tp;
    fp += o.fp;
    fn += o.fn;
    return *this;
  }
};

// The four parts of an operator, in this order everywhere.
enum class ModelPart { kPositivePrecondition, kNegativePrecondition, kAddEffect, kDeleteEffect };
inline constexpr std::array<const char*, 4> kModelPartNames = {"pre+", "pre-", "eff+", "eff-"};

struct OperatorSyntax {
  std::string name;
  bool learned = false;  // the learned domain has the operator
  std::array<Counts, 4> parts;
  std::array<double, 4> precision{}, recall{};
  double overall_precision = 1, overall_recall = 1;
};

struct SyntacticMetrics {
  std::vector<OperatorSyntax> operators;  // in the reference's order
  std::array<double, 4> precision{}, recall{};
  double overall_precision = 1, overall_recall = 1;
};

SyntacticMetrics syntactic_metrics(const pddl::Domain& learned, const pddl::Domain& reference);

// Precision and recall of a pool of counts, with AMLGym's conventions for empty pools.
struct PrecisionRecall {
  std::optional<double> precision, recall;
};
PrecisionRecall precision_recall(const Counts& counts);

struct OperatorPrediction {
  std::string name;
  Counts applicability, effects;
};

struct PredictionSummary {
  std::optional<double> avg_precision, avg_recall, overall_precision, overall_recall;
};

struct PredictiveMetrics {
  std::vector<OperatorPrediction> operators;  // in the reference's order
  PredictionSummary applicability, effects;
  int traces = 0, states = 0, candidates = 0;  // candidates: ground actions checked, summed
};

// A problem of the reference domain and a trace of it (parsed against the reference).
struct ApplicabilityCase {
  std::string name;
  pddl::Problem problem;
  pddl::Trace trace;
};

// Throws InputError when a trace's action is not applicable in the reference (the trace does not
// come from it), or when the learned domain cannot express the reference's states (a predicate,
// type or constant the reference uses and the learned domain lacks by name).
PredictiveMetrics predictive_metrics(const pddl::Domain& learned, const pddl::Domain& reference,
                                     std::span<const ApplicabilityCase> cases);

struct ProblemOutcome {
  std::string name;
  std::string status;  // "solved", "false plan", "unsolvable", "timed out"
  int plan_length = 0;
  std::string detail;  // why a false plan fails in the reference; the planner's status otherwise
};

struct SolvingMetrics {
  int problems = 0, solved = 0, false_plans = 0, unsolvable = 0, timed_out = 0;
  double solving_ratio = 0, false_plans_ratio = 0, unsolvable_ratio = 0, timed_out_ratio = 0;
  std::vector<ProblemOutcome> outcomes;
};

// `problem_texts[i]` is a problem file's text, read from `problem_names[i]` (for messages).
SolvingMetrics solving_metrics(const pddl::Domain& learned, const pddl::Domain& reference,
                               std::span<const std::string> problem_names,
                               std::span<const std::string> problem_texts,
                               const planner::Options& planner);

Json to_json(const SyntacticMetrics& m);
Json to_json(const PredictiveMetrics& m);
Json to_json(const SolvingMetrics& m);

}  // namespace di::experiments

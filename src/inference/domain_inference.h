// The pipeline's front door (the SimpleSetup of this project): demonstrations → DomainBuilder →
// TampTester → search (search.h), wired once. A caller gives the demonstrations, the validation
// problems Q_v, where the relevance scores come from (a callback: this layer never includes the
// learned estimators) and one options struct; run() returns the domain found with its accounting
// (tests, motion-planner queries, planner calls, the trace) and the scores it started from.
//
//   DomainInference inference(vocabulary, trajectories, validation, scores_provider, options);
//   const InferenceResult r = inference.run();
//
// `infer`, the Python module's infer, `bench inference`, `bench generalisation`, `bench tracks`
// and `evaluate` all go through it; their flag and option structs embed InferenceOptions.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/timer.h"
#include "demo/demonstration.h"
#include "inference/domain_builder.h"
#include "inference/scores.h"
#include "inference/search.h"
#include "inference/tamp_tester.h"
#include "tamp/problem.h"
#include "tamp/vocabulary.h"

namespace di::inference {

// Everything that decides how a domain is inferred, but for the inputs.
struct InferenceOptions {
  // The method, its seed, the budget, the precondition refinement, progress (search.h).
  SearchOptions search;
  // How a candidate domain is tested on Q_v: memo, tie-breakings, rebound and loosening plans,
  // the solve's own limits (tamp_tester.h).
  TampTesterOptions tester;
};

// The relevance scores of the demonstrations (as the builder sees them): a file's, a learned
// estimator's prediction, oracle-made ones in a benchmark.
using ScoresProvider =
    std::function<Scores(const std::vector<demo::LogicalTrajectory>& demonstrations)>;

struct InferenceResult {
  SearchResult search;           // the domain found and its accounting
  std::optional<Scores> scores;  // what the search started from; none without a provider
  // A finished search's domain that solves Q_v: not one a limit stopped (that domain may solve
  // Q_v without being minimal).
  bool answered() const { return search.solved && !search.budget_exhausted; }
};

class DomainInference {
 public:
  // `scores` may be empty for the blind baselines (kOurs then throws InputError from run()).
  // `source` names the demonstrations in the builder's messages. The vocabulary must outlive this.
  DomainInference(const tamp::Vocabulary& vocabulary,
                  std::vector<demo::LogicalTrajectory> demonstrations,
                  std::vector<tamp::TampProblem> validation, ScoresProvider scores,
                  InferenceOptions options = {}, std::string source = "");

  InferenceOptions& options() { return options_; }
  const InferenceOptions& options() const { return options_; }
  const DomainBuilder& builder() const { return builder_; }
  const std::vector<tamp::TampProblem>& validation() const { return validation_; }

  // The provider's scores, asked for once (here or by the first run()); nullptr without a
  // provider.
  const Scores* scores();

  // One search with a fresh tester (so runs are independent: no memo is shared between them).
  // The search's time budget is the smaller of options().search.budget.time_s and what is left
  // of `deadline` once the scores are known (the deadline covers the provider too).
  InferenceResult run(const Deadline& deadline = Deadline::never());

 private:
  const tamp::Vocabulary& vocabulary_;
  std::vector<tamp::TampProblem> validation_;
  DomainBuilder builder_;
  ScoresProvider provider_;
  std::optional<Scores> scores_;
  InferenceOptions options_;
};

// The logical trajectories of `demonstrations` under `vocabulary`, in order.
std::vector<demo::LogicalTrajectory> logical_trajectories(
    const tamp::Vocabulary& vocabulary, const std::vector<demo::Demonstration>& demonstrations);

}  // namespace di::inference

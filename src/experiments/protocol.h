// Pieces the evaluation protocols share: demonstrations recorded with a task's oracle domain, the
// source of relevance scores as a provider (so a benchmark does not decide where scores come from),
// and fresh problems solved with an inferred domain.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "demo/demonstration.h"
#include "inference/scores.h"
#include "pddl/model.h"

namespace di::experiments {

// A demonstration of `task` with `objects` objects (clamped to the task's range): the oracle
// domain's strict solve of generated problem `seed`, recorded; when a skill fails, the solve is
// tried again with the skills' sampling seeded 1, 2, … (5 tries in all). Throws InputError when
// the oracle cannot solve it.
demo::Demonstration record_oracle_demonstration(const std::string& task, int objects,
                                                std::uint64_t seed);

// The relevance scores a search of `task` starts from, given its demonstrations. The benchmarks
// take them from a provider and report its name: the oracle-derived one below today; a learned
// estimator (the learning layer) hands in its own.
using ScoresProvider = std::function<inference::Scores(
    const std::string& task, const std::vector<demo::Demonstration>& demos)>;

struct NamedScoresProvider {
  std::string name;  // reported as the benchmark's "scores_source"
  ScoresProvider provide;
};

// Informative scores made from the task's oracle domain: 0.85 for its elements, 0.15 for the
// rest, plus Gaussian noise of σ = `noise` seeded by `seed` and the demonstrations' content (so
// each demonstration gets its own noise, the same on every run). Named "oracle".
NamedScoresProvider oracle_scores(double noise, std::uint64_t seed);

// The learned relevance estimators' scores (learning/relevance_model.h), predicted from the
// demonstrations' logical trajectories, as `infer` does by default. The model file (empty: the
// shipped data/models/relevance.pt) is loaded once, here; throws InputError for a bad file. Named
// "model".
NamedScoresProvider model_scores(const std::string& model_path = "");

struct FreshFailure {
  std::string problem;
  std::string reason;  // the solver's: the first refused step ("step 3 (unstack b7 b0) failed: …")
};

struct FreshResult {
  int objects = 0;
  int solved = 0;
  int tried = 0;
  std::vector<FreshFailure> failures;
};

// `count` generated problems of `task` with `objects` objects (seeds first_seed, …), each solved
// once, strictly, with `domain` (a fresh solve, as a user of the domain would run it).
FreshResult solve_fresh(const pddl::Domain& domain, const std::string& task, int objects, int count,
                        std::uint64_t first_seed);

}  // namespace di::experiments

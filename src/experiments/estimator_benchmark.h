// The estimator benchmark behind `domain-infer bench estimator`: how often the trained relevance
// estimators' ω_top (the elements scored above 0.5) is exactly the oracle domain's element set on
// fresh problems of the nine basic tasks (2–9 objects, seeds outside the training set), precision
// and recall of ω_top on the three composed tasks the estimators never saw, the time to generate
// the training set and to train on it, and the time of one prediction.
//
// Each fresh problem is read the two ways a prediction is made: from the problem itself (its
// scene abstracted, and its goal atoms) and from a demonstration of it (the oracle's solve: its
// first frame, and the atoms its last frame added).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/json.h"
#include "learning/dataset.h"
#include "learning/relevance_model.h"

namespace di::experiments {

struct EstimatorBenchOptions {
  std::string model_path;          // empty: learning::default_model_path()
  std::vector<std::string> tasks;  // empty: all twelve
  int per_count = 5;               // fresh problems per task and object count
  // First generator seed of the fresh problems: far above the training set's (0 … a few hundred)
  // and the validation problems' (1000 …).
  std::uint64_t seed = 1'000'000;
  // Also generate the training set with these options and train on it (timed), and compare the
  // trained model's bytes with the model file's.
  bool retrain = true;
  learning::DatasetOptions dataset;
  learning::TrainOptions training;
};

struct EstimatorTaskRow {
  std::string task;
  std::string kind;  // "basic" or "composed"
  int problems = 0;
  double top_equals_oracle = 0;       // from the problem (scene and goal)
  double top_equals_oracle_demo = 0;  // from a demonstration of it
  double precision = 0;               // of ω_top against the oracle, mean over problems
  double recall = 0;
  // The element most often wrong, "+x" (in ω_top, not in the oracle) or "-x" (missed), and how
  // many problems it was wrong on; empty when none is.
  std::string worst_element;
  int worst_count = 0;
};

struct EstimatorBenchResult {
  std::vector<EstimatorTaskRow> rows;
  std::string model_path;
  double dataset_s = -1;  // -1: not measured (retrain off)
  double train_s = -1;
  bool retrained_equals_model = false;
  double predict_ms = 0;  // median of one prediction from a problem, model loaded
};

EstimatorBenchResult run_estimator_benchmark(const EstimatorBenchOptions& options);
// {"tasks": [{"task", "kind", "problems", "top_equals_oracle", "top_equals_oracle_demo",
//  "precision", "recall", "worst_element", "worst_count"}], "model", "dataset_s", "train_s",
//  "retrained_equals_model", "predict_ms"}
Json to_json(const EstimatorBenchResult& result);

}  // namespace di::experiments

// The metadata of a model file (relevance-model@1, docs/formats.md) and of a policy file
// (bc-policy@1): the vocabulary signature and
// feature layout the networks were trained for, the hyperparameters, the training seed and the
// training's figures. Written by RelevanceModel::metadata and checked by RelevanceModel::load
// through read_model_metadata; libtorch-free, so the fuzz build reads it too.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/json.h"
#include "learning/dataset.h"
#include "learning/hyperparameters.h"
#include "learning/policy_features.h"
#include "learning/scene_graph.h"
#include "tamp/signature.h"

namespace di::learning {

Json to_json(const Hyperparameters& h);
// Throws InputError "<where>: <name> must be ..." unless every hyperparameter is in the range
// training accepts.
void check_hyperparameters(const Hyperparameters& h, const std::string& where);

// Bytes that training `encoders` graph encoders of these hyperparameters (and their heads) takes,
// at least: each parameter as weight, gradient, Adam's two moments and the best epoch's copy, in
// float32. The GATConv layers dominate: the first maps node_features to heads × hidden channels,
// each further one heads × hidden to heads × hidden.
std::size_t training_memory_estimate(const Hyperparameters& h, int node_features, int edge_features,
                                     int encoders);
// Throws LimitError with the figures before training starts when that estimate exceeds the memory
// the process can still allocate (core/input_limits.h).
void check_training_memory(const Hyperparameters& h, int node_features, int edge_features,
                           int encoders, const std::string& what);

struct TrainingSummary {
  int train_problems = 0;
  int held_out_problems = 0;
  int epochs = 0;      // run
  int best_epoch = 0;  // whose weights were kept
  EpochReport best;    // its figures
  bool operator==(const TrainingSummary&) const = default;
};
Json to_json(const TrainingSummary& s);

struct ModelMetadata {
  Hyperparameters hyperparameters;
  std::uint64_t seed = 0;
  TrainingSummary summary;
  // The options of the dataset it was trained on (so its training problems are known: dataset.h
  // says which candidates they are); none in files written before they were recorded.
  std::optional<DatasetOptions> dataset;
  bool operator==(const ModelMetadata&) const = default;
};

// The vocabulary signature as model files record it (its types, predicates and actions).
Json signature_json(const tamp::Signature& signature);

Json model_metadata_json(const FeatureLayout& layout, const ModelMetadata& m);
// The metadata of a behaviour-cloning policy file (bc-policy@1, learning/bc_policy.h).
struct PolicyMetadata {
  std::string task;
  PolicyFeatures features = PolicyFeatures::kLogical;
  ModelMetadata training;
  bool operator==(const PolicyMetadata&) const = default;
};
Json policy_metadata_json(const tamp::Signature& signature, const PolicyMetadata& m);
// Checks the tag, that the signature and the layout of its feature kind are this program's, and
// every other field (InputError naming `source` and the field).
PolicyMetadata read_policy_metadata(const Json& meta, const tamp::Signature& signature,
                                    const std::string& source);

// Checks the tag, that the signature and the layout are this program's, and every other field
// (InputError naming `source` and the field).
ModelMetadata read_model_metadata(const Json& meta, const tamp::Signature& signature,
                                  const std::string& source);
// The fields every model file's meta has: "hyperparameters", "seed" and "training"; and
// "dataset" when it was recorded.
ModelMetadata read_training_fields(const Json& meta, const std::string& source);

}  // namespace di::learning

// Behaviour-cloning policies (issue 13, the paper's baselines of Section V-A): one per task and
// feature kind, trained on the state–action pairs of the oracle solves in a dataset (dataset@1:
// each problem's steps with the logical and the continuous state before each), run closed-loop
// through learning/policy_rollout.h.
//
// The network (learning/nn.h: PolicyNet) reads the graph of the current state (logical,
// continuous or hybrid features, learning/policy_features.h) and the logical graph of the goal,
// and gives a distribution over the actions of A and, per argument slot, over the objects.
//
// File format bc-policy@1 (docs/formats.md): a libtorch archive of float32 parameters and a
// "meta" record {"format": "domain-infer/bc-policy@1", "task", "features", "signature",
// "layout": {"node_features": [...], "edge_features": [...]}, "hyperparameters", "seed",
// "training"}. Loading refuses another vocabulary, another layout, and a policy of another task
// when one is asked for.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "learning/dataset.h"
#include "learning/hyperparameters.h"
#include "learning/model_metadata.h"
#include "learning/policy_features.h"
#include "learning/policy_rollout.h"
#include "tamp/signature.h"

namespace di::learning {

struct BcTrainOptions {
  std::string task;
  PolicyFeatures features = PolicyFeatures::kLogical;
  Hyperparameters hyperparameters = [] {
    Hyperparameters h;
    h.hidden = 16;
    h.heads = 2;
    h.epochs = 300;
    h.patience = 30;
    h.batch_size = 16;
    h.dropout = 0.0;
    return h;
  }();
  // Empty: train with `hyperparameters`. Else the hyperparameter search: each candidate is trained
  // on the same split (hyperparameters.held_out) and batch order, and the one whose best epoch has
  // the lowest held-out loss is kept (its hyperparameters go into the policy file).
  std::vector<Hyperparameters> candidates;
  std::uint64_t seed = 0;
  std::function<void(const EpochReport&)> on_epoch;
  std::function<void(const Hyperparameters&, const EpochReport& best)> on_candidate;
};

// The search of the shipped policies, the same for every task and feature kind: GATConv layers,
// channels per head and heads over {1, 16, 2}, {2, 16, 2}, {2, 32, 4}, {3, 16, 2}; the epochs by
// early stopping on the held-out loss.
std::vector<Hyperparameters> bc_search_grid(const Hyperparameters& base);

class BcPolicy final : public ActionPolicy {
 public:
  // Trains on the steps of the dataset's problems of options.task (InputError when it has fewer
  // than two such problems, or steps naming what the signature lacks).
  static BcPolicy train(const Dataset& dataset, const tamp::Signature& signature,
                        const BcTrainOptions& options);
  // Reads a policy file; with `task`, refuses a policy of another task. InputError (naming the
  // file) for a corrupt or truncated file, another vocabulary or layout.
  static BcPolicy load(const std::string& path, const tamp::Signature& signature,
                       std::string_view task = {});
  static BcPolicy from_bytes(std::string_view bytes, const tamp::Signature& signature,
                             const std::string& source, std::string_view task = {});
  void save(const std::string& path) const;  // atomic
  std::string to_bytes() const;

  BcPolicy(BcPolicy&&) noexcept;
  BcPolicy& operator=(BcPolicy&&) noexcept;
  ~BcPolicy() override;

  StepDistribution distribution(const PolicyInput& input) const override;

  const std::string& task() const;
  PolicyFeatures features() const;
  const Hyperparameters& hyperparameters() const;
  const TrainingSummary& summary() const;
  Json metadata() const;

  struct Impl;

 private:
  explicit BcPolicy(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace di::learning

// The relevance estimators of paper Section IV-A, trained (IV-B) and saved as one model file:
// a predicate estimator and an action estimator, each a RelevanceNet (learning/nn.h: GATConv
// layers over the scene graph of the initial state and over that of the goal, mean ‖ max readout
// of each, an MLP, a sigmoid per element). They see only the two graphs, never a task's name.
//
// Training (train_relevance_model): every dataset problem gives two samples with the same labels,
// its initial state with the task's goal atoms, and its initial state with the goal its oracle
// solve demonstrated (learning::demonstrated_goal: the atoms its final state added), because a
// prediction is made from a tamp-problem's goal or from a demonstration's first and last frames.
// Binary cross-entropy with a positive-class weight per element (neg/pos of the training split,
// at most 20: a task uses ~5 of the 30 elements), Adam, mini-batches in a seeded order, and a
// held-out split of the problems (never the test seeds) for early stopping on its loss; the best
// epoch's weights are kept. Deterministic: one libtorch thread, torch::manual_seed(seed), the
// dataset's fixed order, so the same dataset and seed give the same model file.
//
// Model file (relevance-model@1, libtorch serialization): the two networks' float32 parameters and
// a "meta" JSON string: format tag, the vocabulary signature (types, predicates and actions with
// parameter types), the feature layout's column names, the hyperparameters, the seed and the
// training summary. Loading refuses (InputError, exit 2 in the CLI) a file that libtorch cannot
// read (truncated, corrupt, not a model), another format, another vocabulary or layout, and
// parameters whose shapes do not match the hyperparameters.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/json.h"
#include "core/timer.h"
#include "demo/logical.h"
#include "inference/scores.h"
#include "learning/dataset.h"
#include "learning/hyperparameters.h"
#include "learning/model_metadata.h"
#include "learning/scene_graph.h"
#include "tamp/problem.h"
#include "tamp/signature.h"

namespace di::tamp {
class Vocabulary;
}

namespace di::learning {

struct TrainOptions;

class RelevanceModel {
 public:
  RelevanceModel(RelevanceModel&&) noexcept;
  RelevanceModel& operator=(RelevanceModel&&) noexcept;
  ~RelevanceModel();

  // A freshly initialised (untrained) model: torch::manual_seed(seed) before the weights.
  static RelevanceModel untrained(const tamp::Signature& signature, const Hyperparameters& h,
                                  std::uint64_t seed);
  static RelevanceModel load(const std::string& path, const tamp::Signature& signature);
  // The same from the bytes of a model file; `source` names them in errors.
  static RelevanceModel from_bytes(std::string_view bytes, const tamp::Signature& signature,
                                   const std::string& source);
  std::string to_bytes() const;
  void save(const std::string& path) const;  // atomic

  // Scores for one problem: its objects, its initial logical state over P and its goal atoms.
  inference::Scores predict(std::span<const demo::ObjectDecl> objects,
                            const demo::LogicalState& initial,
                            const demo::LogicalState& goal) const;
  // From a TAMP problem: the scene abstracted over all of P with `vocabulary`'s classifiers (that
  // of the model's signature), and the problem's goal.
  inference::Scores predict(const tamp::Vocabulary& vocabulary,
                            const tamp::TampProblem& problem) const;
  // From demonstrations: each one's first and last frame (initial state and demonstrated_goal),
  // the scores averaged over the demonstrations. Throws InputError when there is none.
  inference::Scores predict(std::span<const demo::LogicalTrajectory> demonstrations) const;
  // Many problems at once (one batched forward pass); entries as in the first overload.
  struct Query {
    std::span<const demo::ObjectDecl> objects;
    const demo::LogicalState* initial = nullptr;
    const demo::LogicalState* goal = nullptr;
  };
  std::vector<inference::Scores> predict_batch(std::span<const Query> queries) const;

  const FeatureLayout& layout() const;
  const Hyperparameters& hyperparameters() const;
  std::uint64_t seed() const;
  const TrainingSummary& summary() const;
  // The options of the dataset it was trained on; none for an untrained model and in files
  // written before they were recorded.
  const std::optional<DatasetOptions>& dataset_options() const;
  // The model file's "meta" object.
  Json metadata() const;

 private:
  struct Impl;
  explicit RelevanceModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  friend RelevanceModel train_relevance_model(const Dataset&, const tamp::Signature&,
                                              const TrainOptions&);
};

struct TrainOptions {
  Hyperparameters hyperparameters;
  std::uint64_t seed = 0;
  std::function<void(const EpochReport&)> on_epoch;  // progress, after every epoch
};

// Throws InputError when the dataset has fewer than 2 problems (nothing to hold out).
RelevanceModel train_relevance_model(const Dataset& dataset, const tamp::Signature& signature,
                                     const TrainOptions& options = {});

// models/relevance.pt of the data directory (core/data_dir.h: $DI_DATA_DIR, else the source tree's
// data/).
std::string default_model_path();

// The networks live in a module that takes about a second to load (learning/backend.h). A command
// that will need them starts the load early, on a thread of its own, and reads its inputs
// meanwhile; it then waits for the load within its time limit.
void start_loading_networks();
// False when `deadline` passed (or the command was interrupted) before the module was loaded.
bool wait_for_networks(const Deadline& deadline);
// True while a load started in the background is going on (the process must then end with _Exit:
// see learning/backend.h).
bool networks_loading();

}  // namespace di::learning

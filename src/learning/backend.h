// The libtorch side of the learning layer, behind an interface of plain data.
//
// libtorch is large: loading it and running its static initialisers costs about half a second
// of CPU per process, which every `domain-infer` command and every test program would pay, most of
// them never touching a network. So the networks live in a separate module,
// libdi_learning_torch.so (learning/torch_backend.cpp with learning/nn.*), that backend() loads
// with dlopen the first time a model is made, read or trained. Only standard types and the plain
// structs of learning/graph_batch.h and learning/hyperparameters.h cross the boundary; the module
// reports bad input (a file that is no model, parameters of the wrong shape) as
// std::invalid_argument, which the layer turns into InputError with the file's name.
//
// The module is found at $DI_LEARNING_BACKEND when set, else where the build put it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/timer.h"
#include "learning/graph_batch.h"
#include "learning/hyperparameters.h"

namespace di::learning::backend {

// The sizes of the two estimators (learning/nn.h: RelevanceNet).
struct RelevanceShape {
  int node_features = 0;
  int edge_features = 0;
  int predicates = 0;  // outputs of the predicate estimator
  int actions = 0;     // outputs of the action estimator
  Hyperparameters hyper;
};

// Samples for training: indices of an init and a goal graph in `graphs`, and a row of labels in
// the label arrays of their split (row-major, |P| and |A| columns).
struct TrainingSet {
  struct Sample {
    std::size_t init = 0;
    std::size_t goal = 0;
  };
  std::vector<SceneGraph> graphs;
  std::vector<Sample> train;
  std::vector<float> train_predicate_labels;
  std::vector<float> train_action_labels;
  std::vector<Sample> held_out;
  std::vector<float> held_out_predicate_labels;
  std::vector<float> held_out_action_labels;
};

struct TrainingOutcome {
  int epochs = 0;    // run
  EpochReport best;  // the epoch whose weights were kept
};

// Both estimators' networks.
class RelevanceNetworks {
 public:
  virtual ~RelevanceNetworks() = default;
  // Sigmoid scores of each (init, goal) pair: row g of `predicates` ([graphs × |P|]) and of
  // `actions`. Safe to call from several threads at once.
  virtual void predict(const GraphBatch& init, const GraphBatch& goal,
                       std::vector<float>& predicates, std::vector<float>& actions) const = 0;
  // Binary cross-entropy with per-element positive weights, Adam, mini-batches in an order drawn
  // from `seed`, early stopping on the held-out loss; keeps the best epoch's weights.
  virtual TrainingOutcome train(const TrainingSet& set, std::uint64_t seed,
                                const std::function<void(const EpochReport&)>& on_epoch) = 0;
  // A model file: the parameters and `meta`.
  virtual std::string save(const std::string& meta) const = 0;
};

// The sizes of a behaviour-cloning policy's network (learning/nn.h: PolicyNet).
struct PolicyShape {
  int state_node_features = 0;
  int state_edge_features = 0;
  int goal_node_features = 0;
  int goal_edge_features = 0;
  int actions = 0;  // |A|
  int slots = 0;    // argument slots: the vocabulary's largest arity
  Hyperparameters hyper;
};

// State–action pairs: a state graph and a goal graph of the same objects (indices into `graphs`),
// the action taken (into A) and, per slot, the node of each argument (-1 past the action's arity).
struct PolicyTrainingSet {
  struct Sample {
    std::size_t state = 0;
    std::size_t goal = 0;
    int action = 0;
    std::vector<int> arguments;  // `slots` entries
  };
  std::vector<SceneGraph> graphs;
  std::vector<Sample> train;
  std::vector<Sample> held_out;
};

class PolicyNetworks {
 public:
  virtual ~PolicyNetworks() = default;
  // For each (state, goal) pair g: row g of `actions` ([graphs × |A|], summing to 1), and for
  // each node n of the state batch row n of `arguments` ([nodes × slots]): slot k's probability of
  // n among its graph's nodes. Safe to call from several threads at once.
  virtual void predict(const GraphBatch& state, const GraphBatch& goal, std::vector<float>& actions,
                       std::vector<float>& arguments) const = 0;
  // Cross-entropy on the action and on each argument the action has, Adam, mini-batches in an
  // order drawn from `seed`, early stopping on the held-out loss; keeps the best epoch's weights.
  // EpochReport::held_out_accuracy is the share of held-out samples whose most probable action
  // is right, held_out_exact the share whose action and every argument are.
  virtual TrainingOutcome train(const PolicyTrainingSet& set, std::uint64_t seed,
                                const std::function<void(const EpochReport&)>& on_epoch) = 0;
  virtual std::string save(const std::string& meta) const = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;
  // Fresh networks, weights drawn after torch::manual_seed(seed).
  virtual std::unique_ptr<RelevanceNetworks> create(const RelevanceShape& shape,
                                                    std::uint64_t seed) const = 0;
  // The "meta" record of a model file. Throws std::invalid_argument when the bytes are not one.
  virtual std::string read_meta(std::string_view bytes) const = 0;
  // Networks of `shape` with the parameters of the model file. Throws std::invalid_argument
  // naming a parameter that is missing, of another shape or not finite.
  virtual std::unique_ptr<RelevanceNetworks> load(std::string_view bytes,
                                                  const RelevanceShape& shape) const = 0;
  // The same for behaviour-cloning policies.
  virtual std::unique_ptr<PolicyNetworks> create_policy(const PolicyShape& shape,
                                                        std::uint64_t seed) const = 0;
  virtual std::unique_ptr<PolicyNetworks> load_policy(std::string_view bytes,
                                                      const PolicyShape& shape) const = 0;
};

// Runs `body`; the backend's std::invalid_argument (bad bytes in a model file) becomes an
// InputError naming `source`.
template <typename F>
auto reading(const std::string& source, F&& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    throw InputError(SourceLocation{source, 0, 0}, e.what());
  }
}

// Runs a training; the backend's std::invalid_argument (a loss that is no number) becomes an
// InputError "<what>: <message>".
template <typename F>
auto training(const std::string& what, F&& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    throw InputError(what + ": " + e.what());
  }
}

// Loads the module on the first call (thread-safe). Throws std::runtime_error with dlopen's
// message when it cannot.
const Backend& get();
// Starts loading the module on a thread of its own (it takes about a second), so that a command
// can read its inputs meanwhile; get() then waits for it.
void preload();
// Waits for the module (starting the load if need be) until `deadline`; false when the deadline
// passed first (or the command was interrupted), the load going on in the background.
bool wait_until_loaded(const Deadline& deadline);
// Whether a load started by preload() is still going on: a process must not run its exit handlers
// then (they would wait for the dynamic loader's lock), so the CLI ends with _Exit instead.
bool loading();

}  // namespace di::learning::backend

// The module's one entry point.
extern "C" const di::learning::backend::Backend* di_learning_backend_v2();

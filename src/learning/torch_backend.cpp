// The learning layer's libtorch module (learning/backend.h): the relevance estimators' networks,
// their training loop and model archives.
#include <fmt/format.h>
#include <torch/nn/functional/loss.h>
#include <torch/optim/adam.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>
#include <torch/utils.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/rng.h"
#include "learning/backend.h"
#include "learning/nn.h"

namespace di::learning::backend {

namespace {

// The first line of a library's message (libtorch appends a backtrace).
std::string first_line(const std::exception& e) {
  const auto* c10 = dynamic_cast<const c10::Error*>(&e);
  const std::string what = c10 != nullptr ? c10->what_without_backtrace() : e.what();
  return what.substr(0, what.find('\n'));
}

// Runs a libtorch call at the module's boundary: libtorch's failure to allocate becomes
// std::bad_alloc (a memory limit to the user), its other errors keep only their first line (no
// C++ backtrace reaches a message).
template <typename F>
auto torch_call(F&& body) {
  try {
    return body();
  } catch (const c10::Error& e) {
    const std::string line = first_line(e);
    if (line.find("can't allocate memory") != std::string::npos ||
        line.find("not enough memory") != std::string::npos)
      throw std::bad_alloc();
    throw std::runtime_error(line);
  }
}

// The content hash of a model file: FNV-1a (64 bits) over its meta record and every parameter's
// name, shape and float bytes, in order. Written beside them and checked on load, so that a file
// damaged anywhere that still parses is refused rather than predicting differently.
std::string content_hash(const std::string& meta,
                         const std::vector<std::pair<std::string, torch::Tensor>>& parameters) {
  std::uint64_t h = 1469598103934665603ull;
  const auto add = [&](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i)
      h = (h ^ bytes[i]) * 1099511628211ull;
  };
  add(meta.data(), meta.size());
  for (const auto& [name, tensor] : parameters) {
    add(name.data(), name.size() + 1);
    const torch::Tensor t = tensor.detach().to(torch::kFloat32).contiguous();
    for (const int64_t d : t.sizes())
      add(&d, sizeof d);
    add(t.data_ptr<float>(), static_cast<std::size_t>(t.numel()) * sizeof(float));
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

nn::EncoderOptions encoder_options(const RelevanceShape& shape) {
  nn::EncoderOptions o;
  o.node_features = shape.node_features;
  o.edge_features = shape.edge_features;
  o.hidden = shape.hyper.hidden;
  o.heads = shape.hyper.heads;
  o.layers = shape.hyper.layers;
  o.dropout = shape.hyper.dropout;
  return o;
}

torch::Tensor matrix(const std::vector<float>& values, std::size_t rows, int cols) {
  return torch::from_blob(const_cast<float*>(values.data()),
                          {static_cast<int64_t>(rows), static_cast<int64_t>(cols)}, torch::kFloat32)
      .clone();
}

void copy_rows(const torch::Tensor& t, std::vector<float>& out) {
  const torch::Tensor c = t.contiguous();
  out.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

void load_archive(torch::serialize::InputArchive& archive, std::string_view bytes) {
  try {
    archive.load_from(bytes.data(), bytes.size());
  } catch (const std::exception& e) {  // c10::Error, and std::out_of_range from its readers
    throw std::invalid_argument("not a readable model file (truncated or corrupt?): " +
                                first_line(e));
  }
}

// A string record of the archive; nullopt when absent. Throws std::invalid_argument when
// unreadable.
std::optional<std::string> string_record(torch::serialize::InputArchive& archive,
                                         const std::string& key) {
  c10::IValue value;
  try {
    if (!archive.try_read(key, value))
      return std::nullopt;
  } catch (const std::exception& e) {
    throw std::invalid_argument("the \"" + key + "\" record cannot be read: " + first_line(e));
  }
  if (!value.isString())
    throw std::invalid_argument("the \"" + key + "\" record is not a string");
  return value.toStringRef();
}

// Copies each named parameter from the archive, checking that it is there, float, of the
// parameter's shape and finite, and that the file's content hash matches what was read.
void load_parameters(torch::serialize::InputArchive& archive,
                     const std::vector<std::pair<std::string, torch::Tensor>>& parameters) {
  torch::NoGradGuard no_grad;
  const std::optional<std::string> meta = string_record(archive, "meta");
  const std::optional<std::string> hash = string_record(archive, "content_hash");
  if (!meta)
    throw std::invalid_argument("not a domain-infer model file (no \"meta\" record)");
  if (!hash)
    throw std::invalid_argument(
        "the file carries no content hash (an older domain-infer wrote it): train it again");
  std::vector<std::pair<std::string, torch::Tensor>> read;
  for (const auto& [name, parameter] : parameters) {
    torch::Tensor stored;
    try {
      if (!archive.try_read(name, stored))
        throw std::invalid_argument("parameter '" + name + "' is missing");
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& e) {
      throw std::invalid_argument("parameter '" + name + "' cannot be read: " + first_line(e));
    }
    if (stored.scalar_type() != torch::kFloat32 || stored.sizes() != parameter.sizes())
      throw std::invalid_argument(fmt::format(
          "parameter '{}' has shape {} ({}), expected {} (float)", name,
          fmt::join(stored.sizes(), "×"), std::string(c10::toString(stored.scalar_type())),
          fmt::join(parameter.sizes(), "×")));
    // A damaged archive can give a tensor whose storage is shorter than its shape: nothing may
    // read it (libtorch does not check).
    const auto needed = (static_cast<std::size_t>(stored.storage_offset()) +
                         static_cast<std::size_t>(stored.numel())) *
                        sizeof(float);
    if (!stored.is_contiguous() || stored.storage().nbytes() < needed)
      throw std::invalid_argument("parameter '" + name +
                                  "' is stored in fewer bytes than its shape needs: the file is "
                                  "damaged");
    if (!torch::isfinite(stored).all().item<bool>())
      throw std::invalid_argument("parameter '" + name + "' holds a value that is not finite");
    read.emplace_back(name, stored);
  }
  if (content_hash(*meta, read) != *hash)
    throw std::invalid_argument(
        "the parameters do not match the file's content hash: the file is damaged");
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    torch::Tensor target = parameters[i].second;
    target.copy_(read[i].second);
  }
}

std::string save_archive(const std::string& meta,
                         const std::vector<std::pair<std::string, torch::Tensor>>& parameters) {
  torch::serialize::OutputArchive archive;
  archive.write("meta", c10::IValue(meta));
  archive.write("content_hash", c10::IValue(content_hash(meta, parameters)));
  for (const auto& [name, tensor] : parameters)
    archive.write(name, tensor.detach().to(torch::kFloat32).contiguous());
  std::ostringstream out;
  archive.save_to(out);
  return std::move(out).str();
}

// Early stopping on the held-out loss, keeping the best epoch's weights.
class BestEpoch {
 public:
  BestEpoch(const Hyperparameters& h) : h_(h) {
    outcome.best.held_out_loss = std::numeric_limits<double>::infinity();
  }
  // After each epoch: false once `patience` epochs passed without an improvement.
  bool keep_going(const EpochReport& report,
                  const std::vector<std::pair<std::string, torch::Tensor>>& parameters) {
    outcome.epochs = report.epoch;
    // A loss that is no number means the data overflowed the network (a position of 1e200): no
    // epoch can be kept, and going on would not change that.
    if (!std::isfinite(report.train_loss) || !std::isfinite(report.held_out_loss))
      throw std::invalid_argument(fmt::format(
          "training stopped at epoch {}: the loss is not a finite number (train {}, held-out {}); "
          "the training data holds values too large to learn from",
          report.epoch, report.train_loss, report.held_out_loss));
    if (report.held_out_loss < outcome.best.held_out_loss - h_.min_delta) {
      outcome.best = report;
      best_.clear();
      for (const auto& [name, t] : parameters)
        best_.push_back(t.detach().clone());
      since_best_ = 0;
      return true;
    }
    return ++since_best_ < h_.patience;
  }
  // The best epoch's weights back into the parameters.
  void restore(const std::vector<std::pair<std::string, torch::Tensor>>& parameters) const {
    torch::NoGradGuard no_grad;
    std::size_t i = 0;
    for (const auto& [name, t] : parameters) {
      torch::Tensor target = t;
      target.copy_(best_[i++]);
    }
  }
  TrainingOutcome outcome;

 private:
  const Hyperparameters& h_;
  std::vector<torch::Tensor> best_;
  int since_best_ = 0;
};

class TorchRelevanceNetworks final : public RelevanceNetworks {
 public:
  TorchRelevanceNetworks(const RelevanceShape& shape, std::uint64_t seed) : shape_(shape) {
    nn::use_one_thread();
    torch::manual_seed(seed);
    const nn::EncoderOptions e = encoder_options(shape);
    predicates_ = nn::RelevanceNet(e, shape.hyper.mlp_hidden, shape.predicates);
    actions_ = nn::RelevanceNet(e, shape.hyper.mlp_hidden, shape.actions);
    predicates_->eval();
    actions_->eval();
  }

  // The parameters of both networks by their names in the model file.
  std::vector<std::pair<std::string, torch::Tensor>> named_parameters() const {
    std::vector<std::pair<std::string, torch::Tensor>> out;
    for (const auto& p : predicates_->named_parameters())
      out.emplace_back("predicates." + p.key(), p.value());
    for (const auto& p : actions_->named_parameters())
      out.emplace_back("actions." + p.key(), p.value());
    return out;
  }

  // The networks stay in evaluation mode outside training, so concurrent predictions only read.
  void predict(const GraphBatch& init, const GraphBatch& goal, std::vector<float>& predicates,
               std::vector<float>& actions) const override {
    const c10::InferenceMode inference;
    const nn::BatchTensors i = nn::to_tensors(init);
    const nn::BatchTensors g = nn::to_tensors(goal);
    // forward() is not const in libtorch; in evaluation and inference mode it only reads.
    copy_rows(torch::sigmoid(predicates_.ptr()->forward(i, g)), predicates);
    copy_rows(torch::sigmoid(actions_.ptr()->forward(i, g)), actions);
  }

  TrainingOutcome train(const TrainingSet& set, std::uint64_t seed,
                        const std::function<void(const EpochReport&)>& on_epoch) override {
    return torch_call([&] { return train_unguarded(set, seed, on_epoch); });
  }

  std::string save(const std::string& meta) const override {
    return save_archive(meta, named_parameters());
  }

 private:
  TrainingOutcome train_unguarded(const TrainingSet& set, std::uint64_t seed,
                                  const std::function<void(const EpochReport&)>& on_epoch);
  RelevanceShape shape_;
  nn::RelevanceNet predicates_{nullptr};
  nn::RelevanceNet actions_{nullptr};
};

TrainingOutcome TorchRelevanceNetworks::train_unguarded(
    const TrainingSet& set, std::uint64_t seed,
    const std::function<void(const EpochReport&)>& on_epoch) {
  namespace F = torch::nn::functional;
  const Hyperparameters& h = shape_.hyper;
  std::vector<TrainingSet::Sample> order = set.train;
  const torch::Tensor train_p =
      matrix(set.train_predicate_labels, set.train.size(), shape_.predicates);
  const torch::Tensor train_a = matrix(set.train_action_labels, set.train.size(), shape_.actions);
  const torch::Tensor held_p =
      matrix(set.held_out_predicate_labels, set.held_out.size(), shape_.predicates);
  const torch::Tensor held_a =
      matrix(set.held_out_action_labels, set.held_out.size(), shape_.actions);

  // Positive-class weight per element: neg / pos over the training split, in [1, 20].
  auto pos_weight = [](const torch::Tensor& labels) {
    const torch::Tensor pos = labels.sum(0);
    const torch::Tensor neg = labels.size(0) - pos;
    return torch::where(pos > 0, neg / pos.clamp_min(1), torch::ones_like(pos)).clamp(1, 20);
  };
  const torch::Tensor weight_p = pos_weight(train_p);
  const torch::Tensor weight_a = pos_weight(train_a);
  auto loss_of = [&](const torch::Tensor& logits_p, const torch::Tensor& logits_a,
                     const torch::Tensor& labels_p, const torch::Tensor& labels_a) {
    return F::binary_cross_entropy_with_logits(
               logits_p, labels_p,
               F::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(weight_p)) +
           F::binary_cross_entropy_with_logits(
               logits_a, labels_a,
               F::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(weight_a));
  };
  // Graph batches of samples [begin, end) and the rows of their labels.
  auto tensors_of = [&](const std::vector<TrainingSet::Sample>& samples, std::size_t begin,
                        std::size_t end) {
    std::vector<const SceneGraph*> init;
    std::vector<const SceneGraph*> goal;
    for (std::size_t i = begin; i < end; ++i) {
      init.push_back(&set.graphs[samples[i].init]);
      goal.push_back(&set.graphs[samples[i].goal]);
    }
    return std::pair{nn::to_tensors(batch(init, shape_.node_features, shape_.edge_features)),
                     nn::to_tensors(batch(goal, shape_.node_features, shape_.edge_features))};
  };

  std::vector<torch::Tensor> parameters;
  for (const auto& [name, t] : named_parameters())
    parameters.push_back(t);
  torch::optim::Adam adam(parameters,
                          torch::optim::AdamOptions(h.learning_rate).weight_decay(h.weight_decay));
  const auto [held_init, held_goal] = tensors_of(set.held_out, 0, set.held_out.size());
  // Each training sample's row of labels, by its position in set.train (order is shuffled).
  std::vector<int64_t> row_of(set.train.size());
  Rng rng(seed);
  std::vector<std::size_t> positions(set.train.size());
  for (std::size_t i = 0; i < positions.size(); ++i)
    positions[i] = i;

  BestEpoch best(h);
  for (int epoch = 1; epoch <= h.epochs; ++epoch) {
    predicates_->train();
    actions_->train();
    std::shuffle(positions.begin(), positions.end(), rng.engine());
    for (std::size_t i = 0; i < positions.size(); ++i)
      order[i] = set.train[positions[i]];
    double total = 0;
    for (std::size_t begin = 0; begin < order.size();
         begin += static_cast<std::size_t>(h.batch_size)) {
      const std::size_t end =
          std::min(order.size(), begin + static_cast<std::size_t>(h.batch_size));
      const auto [init, goal] = tensors_of(order, begin, end);
      std::vector<int64_t> rows;
      for (std::size_t i = begin; i < end; ++i)
        rows.push_back(static_cast<int64_t>(positions[i]));
      const torch::Tensor r = torch::tensor(rows, torch::kInt64);
      adam.zero_grad();
      const torch::Tensor loss =
          loss_of(predicates_->forward(init, goal), actions_->forward(init, goal),
                  train_p.index_select(0, r), train_a.index_select(0, r));
      loss.backward();
      adam.step();
      total += loss.item<double>() * static_cast<double>(end - begin);
    }
    EpochReport report;
    report.epoch = epoch;
    report.train_loss = total / static_cast<double>(order.size());
    {
      torch::NoGradGuard no_grad;
      predicates_->eval();
      actions_->eval();
      const torch::Tensor lp = predicates_->forward(held_init, held_goal);
      const torch::Tensor la = actions_->forward(held_init, held_goal);
      report.held_out_loss = loss_of(lp, la, held_p, held_a).item<double>();
      const torch::Tensor right_p = (lp > 0).to(torch::kFloat32) == held_p;
      const torch::Tensor right_a = (la > 0).to(torch::kFloat32) == held_a;
      report.held_out_accuracy = torch::cat({right_p.flatten(), right_a.flatten()})
                                     .to(torch::kFloat64)
                                     .mean()
                                     .item<double>();
      report.held_out_exact =
          (right_p.all(1) & right_a.all(1)).to(torch::kFloat64).mean().item<double>();
    }
    if (on_epoch)
      on_epoch(report);
    if (!best.keep_going(report, named_parameters()))
      break;
  }
  best.restore(named_parameters());
  predicates_->eval();
  actions_->eval();
  return best.outcome;
}

nn::EncoderOptions policy_encoder(int node_features, int edge_features, const Hyperparameters& h) {
  nn::EncoderOptions o;
  o.node_features = node_features;
  o.edge_features = edge_features;
  o.hidden = h.hidden;
  o.heads = h.heads;
  o.layers = h.layers;
  o.dropout = h.dropout;
  return o;
}

class TorchPolicyNetworks final : public PolicyNetworks {
 public:
  TorchPolicyNetworks(const PolicyShape& shape, std::uint64_t seed) : shape_(shape) {
    nn::use_one_thread();
    torch::manual_seed(seed);
    net_ = nn::PolicyNet(
        policy_encoder(shape.state_node_features, shape.state_edge_features, shape.hyper),
        policy_encoder(shape.goal_node_features, shape.goal_edge_features, shape.hyper),
        shape.hyper.mlp_hidden, shape.actions, shape.slots);
    net_->eval();
  }

  std::vector<std::pair<std::string, torch::Tensor>> named_parameters() const {
    std::vector<std::pair<std::string, torch::Tensor>> out;
    for (const auto& p : net_->named_parameters())
      out.emplace_back("policy." + p.key(), p.value());
    return out;
  }

  void predict(const GraphBatch& state, const GraphBatch& goal, std::vector<float>& actions,
               std::vector<float>& arguments) const override {
    const c10::InferenceMode inference;
    const nn::BatchTensors s = nn::to_tensors(state);
    const nn::BatchTensors g = nn::to_tensors(goal);
    const nn::PolicyNetImpl::Output out = net_.ptr()->forward(s, g);
    copy_rows(torch::softmax(out.action_logits, 1), actions);
    const torch::Tensor probabilities = torch::softmax(padded(s, out.argument_logits), 1);
    copy_rows(probabilities.view({-1, shape_.slots}).index_select(0, s.readout_slot), arguments);
  }

  TrainingOutcome train(const PolicyTrainingSet& set, std::uint64_t seed,
                        const std::function<void(const EpochReport&)>& on_epoch) override {
    return torch_call([&] { return train_unguarded(set, seed, on_epoch); });
  }

  std::string save(const std::string& meta) const override {
    return save_archive(meta, named_parameters());
  }

 private:
  // Node logits [N, slots] into [graphs, max_nodes, slots], the padding far below any logit.
  torch::Tensor padded(const nn::BatchTensors& b, const torch::Tensor& node_logits) const {
    return torch::full({static_cast<int64_t>(b.graphs) * b.max_nodes, shape_.slots}, -1e9,
                       node_logits.options())
        .index_copy(0, b.readout_slot, node_logits)
        .view({b.graphs, b.max_nodes, shape_.slots});
  }

  struct Batch {
    nn::BatchTensors state, goal;
    torch::Tensor actions;    // [G] int64
    torch::Tensor arguments;  // [G, slots] int64, -1 where unused
  };
  Batch batch_of(const PolicyTrainingSet& set,
                 const std::vector<PolicyTrainingSet::Sample>& samples, std::size_t begin,
                 std::size_t end) const {
    std::vector<const SceneGraph*> state, goal;
    std::vector<int64_t> actions, arguments;
    for (std::size_t i = begin; i < end; ++i) {
      state.push_back(&set.graphs[samples[i].state]);
      goal.push_back(&set.graphs[samples[i].goal]);
      actions.push_back(samples[i].action);
      for (int a : samples[i].arguments)
        arguments.push_back(a);
    }
    Batch b;
    b.state = nn::to_tensors(batch(state, shape_.state_node_features, shape_.state_edge_features));
    b.goal = nn::to_tensors(batch(goal, shape_.goal_node_features, shape_.goal_edge_features));
    b.actions = torch::tensor(actions, torch::kInt64);
    b.arguments = torch::tensor(arguments, torch::kInt64)
                      .view({static_cast<int64_t>(end - begin), shape_.slots});
    return b;
  }

  struct Evaluation {
    torch::Tensor loss;
    torch::Tensor action_right;  // [G] bool
    torch::Tensor all_right;     // [G] bool
  };
  Evaluation evaluate(const Batch& b) {
    namespace F = torch::nn::functional;
    const nn::PolicyNetImpl::Output out = net_->forward(b.state, b.goal);
    const torch::Tensor action_loss = F::cross_entropy(out.action_logits, b.actions);
    const torch::Tensor log_p = torch::log_softmax(padded(b.state, out.argument_logits), 1);
    const torch::Tensor used = b.arguments >= 0;
    const torch::Tensor target = b.arguments.clamp_min(0);
    // log p of each slot's target node: [G, slots].
    const torch::Tensor chosen = log_p.gather(1, target.unsqueeze(1)).squeeze(1);
    const torch::Tensor argument_loss =
        -(chosen * used.to(chosen.scalar_type())).sum() / static_cast<double>(b.state.graphs);
    Evaluation e;
    e.loss = action_loss + argument_loss;
    e.action_right = out.action_logits.argmax(1) == b.actions;
    const torch::Tensor argument_right = (log_p.argmax(1) == target) | ~used;
    e.all_right = e.action_right & argument_right.all(1);
    return e;
  }

  TrainingOutcome train_unguarded(const PolicyTrainingSet& set, std::uint64_t seed,
                                  const std::function<void(const EpochReport&)>& on_epoch);
  PolicyShape shape_;
  nn::PolicyNet net_{nullptr};
};

TrainingOutcome TorchPolicyNetworks::train_unguarded(
    const PolicyTrainingSet& set, std::uint64_t seed,
    const std::function<void(const EpochReport&)>& on_epoch) {
  const Hyperparameters& h = shape_.hyper;
  std::vector<torch::Tensor> parameters;
  for (const auto& [name, t] : named_parameters())
    parameters.push_back(t);
  torch::optim::Adam adam(parameters,
                          torch::optim::AdamOptions(h.learning_rate).weight_decay(h.weight_decay));
  const Batch held = batch_of(set, set.held_out, 0, set.held_out.size());
  Rng rng(seed);
  std::vector<PolicyTrainingSet::Sample> order = set.train;
  BestEpoch best(h);
  for (int epoch = 1; epoch <= h.epochs; ++epoch) {
    net_->train();
    std::shuffle(order.begin(), order.end(), rng.engine());
    double total = 0;
    for (std::size_t begin = 0; begin < order.size();
         begin += static_cast<std::size_t>(h.batch_size)) {
      const std::size_t end =
          std::min(order.size(), begin + static_cast<std::size_t>(h.batch_size));
      adam.zero_grad();
      const torch::Tensor loss = evaluate(batch_of(set, order, begin, end)).loss;
      loss.backward();
      adam.step();
      total += loss.item<double>() * static_cast<double>(end - begin);
    }
    EpochReport report;
    report.epoch = epoch;
    report.train_loss = total / static_cast<double>(std::max<std::size_t>(1, order.size()));
    {
      torch::NoGradGuard no_grad;
      net_->eval();
      const Evaluation e = evaluate(held);
      report.held_out_loss = e.loss.item<double>();
      report.held_out_accuracy = e.action_right.to(torch::kFloat64).mean().item<double>();
      report.held_out_exact = e.all_right.to(torch::kFloat64).mean().item<double>();
    }
    if (on_epoch)
      on_epoch(report);
    if (!best.keep_going(report, named_parameters()))
      break;
  }
  best.restore(named_parameters());
  net_->eval();
  return best.outcome;
}

class TorchBackend final : public Backend {
 public:
  std::unique_ptr<RelevanceNetworks> create(const RelevanceShape& shape,
                                            std::uint64_t seed) const override {
    return torch_call([&] { return std::make_unique<TorchRelevanceNetworks>(shape, seed); });
  }

  std::string read_meta(std::string_view bytes) const override {
    nn::use_one_thread();
    torch::serialize::InputArchive archive;
    load_archive(archive, bytes);
    const std::optional<std::string> meta = string_record(archive, "meta");
    if (!meta)
      throw std::invalid_argument("not a domain-infer model file (no \"meta\" record)");
    return *meta;
  }

  std::unique_ptr<RelevanceNetworks> load(std::string_view bytes,
                                          const RelevanceShape& shape) const override {
    torch::serialize::InputArchive archive;
    load_archive(archive, bytes);
    auto networks = std::make_unique<TorchRelevanceNetworks>(shape, 0);
    load_parameters(archive, networks->named_parameters());
    return networks;
  }

  std::unique_ptr<PolicyNetworks> create_policy(const PolicyShape& shape,
                                                std::uint64_t seed) const override {
    return torch_call([&] { return std::make_unique<TorchPolicyNetworks>(shape, seed); });
  }

  std::unique_ptr<PolicyNetworks> load_policy(std::string_view bytes,
                                              const PolicyShape& shape) const override {
    torch::serialize::InputArchive archive;
    load_archive(archive, bytes);
    auto networks = std::make_unique<TorchPolicyNetworks>(shape, 0);
    load_parameters(archive, networks->named_parameters());
    return networks;
  }
};

}  // namespace

}  // namespace di::learning::backend

extern "C" __attribute__((visibility("default"))) const di::learning::backend::Backend*
di_learning_backend_v2() {
  static const di::learning::backend::TorchBackend backend;
  return &backend;
}

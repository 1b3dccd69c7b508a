#include "learning/relevance_model.h"

#include <fmt/format.h>
#include <torch/nn/functional/loss.h>
#include <torch/optim/adam.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>
#include <torch/utils.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "learning/nn.h"
#include "planner/benchmarks.h"
#include "tamp/vocabulary.h"

namespace di::learning {

namespace {

constexpr const char* kModelKind = "relevance-model";
constexpr int kModelVersion = 1;

Json signature_json(const tamp::Signature& signature) {
  auto elements = [](const std::vector<tamp::ElementSignature>& v) {
    Json out = Json::array();
    for (const auto& e : v)
      out.push_back({{"name", e.name}, {"parameters", e.parameter_types}});
    return out;
  };
  Json types = Json::array();
  for (const pddl::Type& t : signature.types.types)
    types.push_back(
        {{"name", t.name},
         {"parent", t.parent < 0
                        ? std::string()
                        : signature.types.types[static_cast<std::size_t>(t.parent)].name}});
  return {{"types", std::move(types)},
          {"predicates", elements(signature.predicates)},
          {"actions", elements(signature.actions)}};
}

// The first line of a library's message (libtorch appends a backtrace).
std::string first_line(const std::exception& e) {
  const auto* c10 = dynamic_cast<const c10::Error*>(&e);
  const std::string what = c10 != nullptr ? c10->what_without_backtrace() : e.what();
  return what.substr(0, what.find('\n'));
}

Json layout_json(const FeatureLayout& layout) {
  return {{"node_features", layout.node_feature_names()},
          {"edge_features", layout.edge_feature_names()}};
}

nn::EncoderOptions encoder_options(const FeatureLayout& layout, const Hyperparameters& h) {
  nn::EncoderOptions o;
  o.node_features = layout.node_features();
  o.edge_features = layout.edge_features();
  o.hidden = h.hidden;
  o.heads = h.heads;
  o.layers = h.layers;
  o.dropout = h.dropout;
  return o;
}

void check_hyperparameters(const Hyperparameters& h, const std::string& where) {
  auto positive = [&](int v, const char* name, int max) {
    if (v < 1 || v > max)
      throw InputError(fmt::format("{}: {} must be 1 to {}, not {}", where, name, max, v));
  };
  positive(h.layers, "layers", 8);
  positive(h.hidden, "hidden", 1024);
  positive(h.heads, "heads", 32);
  positive(h.mlp_hidden, "mlp_hidden", 4096);
  positive(h.epochs, "epochs", 100000);
  positive(h.patience, "patience", 100000);
  positive(h.batch_size, "batch_size", 100000);
  if (!(h.dropout >= 0 && h.dropout < 1))
    throw InputError(fmt::format("{}: dropout must be in [0, 1)", where));
  if (!(h.learning_rate > 0 && h.learning_rate < 10))
    throw InputError(fmt::format("{}: learning_rate must be in (0, 10)", where));
  if (!(h.min_delta >= 0 && h.min_delta < 1))
    throw InputError(fmt::format("{}: min_delta must be in [0, 1)", where));
  if (!(h.weight_decay >= 0 && h.weight_decay < 1))
    throw InputError(fmt::format("{}: weight_decay must be in [0, 1)", where));
  if (!(h.held_out > 0 && h.held_out < 1))
    throw InputError(fmt::format("{}: held_out must be in (0, 1)", where));
}

Hyperparameters hyperparameters_from(const Json& j, const std::string& where) {
  using field::member;
  Hyperparameters h;
  h.layers = field::integer(member(j, "layers", where), where + ".layers");
  h.hidden = field::integer(member(j, "hidden", where), where + ".hidden");
  h.heads = field::integer(member(j, "heads", where), where + ".heads");
  h.mlp_hidden = field::integer(member(j, "mlp_hidden", where), where + ".mlp_hidden");
  h.dropout = field::number(member(j, "dropout", where), where + ".dropout");
  h.epochs = field::integer(member(j, "epochs", where), where + ".epochs");
  h.patience = field::integer(member(j, "patience", where), where + ".patience");
  h.batch_size = field::integer(member(j, "batch_size", where), where + ".batch_size");
  h.learning_rate = field::number(member(j, "learning_rate", where), where + ".learning_rate");
  h.held_out = field::number(member(j, "held_out", where), where + ".held_out");
  h.min_delta = field::number(member(j, "min_delta", where), where + ".min_delta");
  h.weight_decay = field::number(member(j, "weight_decay", where), where + ".weight_decay");
  check_hyperparameters(h, where);
  return h;
}

EpochReport report_from(const Json& j, const std::string& where) {
  using field::member;
  EpochReport r;
  r.epoch = field::integer(member(j, "epoch", where), where + ".epoch");
  r.train_loss = field::number(member(j, "train_loss", where), where + ".train_loss");
  r.held_out_loss = field::number(member(j, "held_out_loss", where), where + ".held_out_loss");
  r.held_out_accuracy =
      field::number(member(j, "held_out_accuracy", where), where + ".held_out_accuracy");
  r.held_out_exact = field::number(member(j, "held_out_exact", where), where + ".held_out_exact");
  return r;
}

Json report_json(const EpochReport& r) {
  return {{"epoch", r.epoch},
          {"train_loss", r.train_loss},
          {"held_out_loss", r.held_out_loss},
          {"held_out_accuracy", r.held_out_accuracy},
          {"held_out_exact", r.held_out_exact}};
}

}  // namespace

Json to_json(const Hyperparameters& h) {
  return {{"layers", h.layers},
          {"hidden", h.hidden},
          {"heads", h.heads},
          {"mlp_hidden", h.mlp_hidden},
          {"dropout", h.dropout},
          {"epochs", h.epochs},
          {"patience", h.patience},
          {"batch_size", h.batch_size},
          {"learning_rate", h.learning_rate},
          {"held_out", h.held_out},
          {"min_delta", h.min_delta},
          {"weight_decay", h.weight_decay}};
}

Json to_json(const TrainingSummary& s) {
  return {{"train_problems", s.train_problems},
          {"held_out_problems", s.held_out_problems},
          {"epochs", s.epochs},
          {"best_epoch", s.best_epoch},
          {"best", report_json(s.best)}};
}

struct RelevanceModel::Impl {
  Impl(const tamp::Signature& signature, const Hyperparameters& h, std::uint64_t s)
      : layout(signature), hyper(h), seed(s) {
    nn::use_one_thread();
    torch::manual_seed(seed);
    const nn::EncoderOptions e = encoder_options(layout, hyper);
    predicates =
        nn::RelevanceNet(e, hyper.mlp_hidden, static_cast<int>(signature.predicates.size()));
    actions = nn::RelevanceNet(e, hyper.mlp_hidden, static_cast<int>(signature.actions.size()));
    predicates->eval();
    actions->eval();
  }

  // The parameters of both networks by their names in the model file.
  std::vector<std::pair<std::string, torch::Tensor>> named_parameters() const {
    std::vector<std::pair<std::string, torch::Tensor>> out;
    for (const auto& p : predicates->named_parameters())
      out.emplace_back("predicates." + p.key(), p.value());
    for (const auto& p : actions->named_parameters())
      out.emplace_back("actions." + p.key(), p.value());
    return out;
  }

  // Sigmoid scores [G, |P|] and [G, |A|] for a batch of (init, goal) graph pairs. The networks
  // stay in evaluation mode outside training, so concurrent predictions only read them.
  std::pair<torch::Tensor, torch::Tensor> scores(const nn::BatchTensors& init,
                                                 const nn::BatchTensors& goal) {
    const c10::InferenceMode inference;
    return {torch::sigmoid(predicates->forward(init, goal)),
            torch::sigmoid(actions->forward(init, goal))};
  }

  FeatureLayout layout;
  Hyperparameters hyper;
  std::uint64_t seed = 0;
  TrainingSummary summary;
  nn::RelevanceNet predicates{nullptr};
  nn::RelevanceNet actions{nullptr};
};

RelevanceModel::RelevanceModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RelevanceModel::RelevanceModel(RelevanceModel&&) noexcept = default;
RelevanceModel& RelevanceModel::operator=(RelevanceModel&&) noexcept = default;
RelevanceModel::~RelevanceModel() = default;

RelevanceModel RelevanceModel::untrained(const tamp::Signature& signature, const Hyperparameters& h,
                                         std::uint64_t seed) {
  check_hyperparameters(h, "hyperparameters");
  return RelevanceModel(std::make_unique<Impl>(signature, h, seed));
}

const FeatureLayout& RelevanceModel::layout() const {
  return impl_->layout;
}
const Hyperparameters& RelevanceModel::hyperparameters() const {
  return impl_->hyper;
}
std::uint64_t RelevanceModel::seed() const {
  return impl_->seed;
}
const TrainingSummary& RelevanceModel::summary() const {
  return impl_->summary;
}

Json RelevanceModel::metadata() const {
  return {{"format", format_tag(kModelKind, kModelVersion)},
          {"signature", signature_json(impl_->layout.signature())},
          {"layout", layout_json(impl_->layout)},
          {"hyperparameters", to_json(impl_->hyper)},
          {"seed", impl_->seed},
          {"training", to_json(impl_->summary)}};
}

std::string RelevanceModel::to_bytes() const {
  torch::serialize::OutputArchive archive;
  archive.write("meta", c10::IValue(metadata().dump()));
  for (const auto& [name, tensor] : impl_->named_parameters())
    archive.write(name, tensor.detach().to(torch::kFloat32).contiguous());
  std::ostringstream out;
  archive.save_to(out);
  return std::move(out).str();
}

void RelevanceModel::save(const std::string& path) const {
  write_file_atomically(path, to_bytes());
}

RelevanceModel RelevanceModel::load(const std::string& path, const tamp::Signature& signature) {
  return from_bytes(read_file(path), signature, path);
}

RelevanceModel RelevanceModel::from_bytes(std::string_view bytes, const tamp::Signature& signature,
                                          const std::string& source) {
  nn::use_one_thread();
  torch::serialize::InputArchive archive;
  std::string meta_text;
  try {
    archive.load_from(bytes.data(), bytes.size());
    c10::IValue meta;
    if (!archive.try_read("meta", meta) || !meta.isString())
      throw InputError(source + ": not a domain-infer model file (no \"meta\" record)");
    meta_text = meta.toStringRef();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // c10::Error, and std::out_of_range from its readers
    throw InputError(fmt::format("{}: not a readable model file (truncated or corrupt?): {}",
                                 source, first_line(e)));
  }
  const Json meta = parse_json(meta_text, source + ": meta");
  check_format(meta, kModelKind, kModelVersion, source + ": meta");
  const Json& sig = field::member(meta, "signature", source + ": meta");
  if (sig != signature_json(signature))
    throw InputError(fmt::format(
        "{}: the model was trained for another vocabulary (its predicates, actions or types "
        "differ from this program's); retrain it with `domain-infer train`",
        source));
  const FeatureLayout layout(signature);
  if (field::member(meta, "layout", source + ": meta") != layout_json(layout))
    throw InputError(
        fmt::format("{}: the model's feature layout differs from this program's", source));
  const Hyperparameters h = hyperparameters_from(
      field::member(meta, "hyperparameters", source + ": meta"), source + ": hyperparameters");
  const Json& seed = field::member(meta, "seed", source + ": meta");
  if (!seed.is_number_unsigned())
    field::fail(source + ": meta.seed", "expected a non-negative integer");
  auto impl = std::make_unique<Impl>(signature, h, seed.get<std::uint64_t>());
  const Json& training = field::member(meta, "training", source + ": meta");
  const std::string tw = source + ": meta.training";
  impl->summary.train_problems =
      field::integer(field::member(training, "train_problems", tw), tw + ".train_problems");
  impl->summary.held_out_problems =
      field::integer(field::member(training, "held_out_problems", tw), tw + ".held_out_problems");
  impl->summary.epochs = field::integer(field::member(training, "epochs", tw), tw + ".epochs");
  impl->summary.best_epoch =
      field::integer(field::member(training, "best_epoch", tw), tw + ".best_epoch");
  impl->summary.best = report_from(field::member(training, "best", tw), tw + ".best");

  torch::NoGradGuard no_grad;
  for (auto& [name, parameter] : impl->named_parameters()) {
    torch::Tensor stored;
    try {
      if (!archive.try_read(name, stored))
        throw InputError(fmt::format("{}: parameter '{}' is missing", source, name));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(
          fmt::format("{}: parameter '{}' cannot be read: {}", source, name, first_line(e)));
    }
    if (stored.scalar_type() != torch::kFloat32 || stored.sizes() != parameter.sizes())
      throw InputError(fmt::format("{}: parameter '{}' has shape {} ({}), expected {} (float)",
                                   source, name, fmt::join(stored.sizes(), "×"),
                                   std::string(c10::toString(stored.scalar_type())),
                                   fmt::join(parameter.sizes(), "×")));
    if (!torch::isfinite(stored).all().item<bool>())
      throw InputError(
          fmt::format("{}: parameter '{}' holds a value that is not finite", source, name));
    parameter.copy_(stored);
  }
  return RelevanceModel(std::move(impl));
}

namespace {

const demo::LogicalState& empty_state() {
  static const demo::LogicalState empty;
  return empty;
}

inference::Scores to_scores(const torch::Tensor& p, const torch::Tensor& a, int64_t row) {
  inference::Scores s;
  const torch::Tensor pr = p[row].to(torch::kFloat64).contiguous();
  const torch::Tensor ar = a[row].to(torch::kFloat64).contiguous();
  s.predicates.assign(pr.data_ptr<double>(), pr.data_ptr<double>() + pr.numel());
  s.actions.assign(ar.data_ptr<double>(), ar.data_ptr<double>() + ar.numel());
  return s;
}

}  // namespace

std::vector<inference::Scores> RelevanceModel::predict_batch(std::span<const Query> queries) const {
  if (queries.empty())
    return {};
  std::vector<SceneGraph> graphs;
  graphs.reserve(2 * queries.size());
  for (const Query& q : queries) {
    if (q.objects.empty())
      throw InputError("predict: a problem without objects has no scene graph");
    graphs.push_back(scene_graph(impl_->layout, q.objects, q.initial ? *q.initial : empty_state()));
    graphs.push_back(scene_graph(impl_->layout, q.objects, q.goal ? *q.goal : empty_state()));
  }
  std::vector<const SceneGraph*> init;
  std::vector<const SceneGraph*> goal;
  for (std::size_t i = 0; i < graphs.size(); i += 2) {
    init.push_back(&graphs[i]);
    goal.push_back(&graphs[i + 1]);
  }
  const auto [p, a] = impl_->scores(nn::to_tensors(batch(init, impl_->layout), impl_->layout),
                                    nn::to_tensors(batch(goal, impl_->layout), impl_->layout));
  std::vector<inference::Scores> out;
  for (std::size_t i = 0; i < queries.size(); ++i)
    out.push_back(to_scores(p, a, static_cast<int64_t>(i)));
  return out;
}

inference::Scores RelevanceModel::predict(std::span<const demo::ObjectDecl> objects,
                                          const demo::LogicalState& initial,
                                          const demo::LogicalState& goal) const {
  const Query q{objects, &initial, &goal};
  return predict_batch(std::span(&q, 1)).front();
}

inference::Scores RelevanceModel::predict(const tamp::TampProblem& problem) const {
  const demo::LogicalState initial =
      tamp::Vocabulary::standard().abstract(problem.scene, problem.objects);
  const demo::LogicalState goal(problem.goal.begin(), problem.goal.end());
  return predict(problem.objects, initial, goal);
}

inference::Scores RelevanceModel::predict(
    std::span<const demo::LogicalTrajectory> demonstrations) const {
  if (demonstrations.empty())
    throw InputError("predict: no demonstration given");
  std::vector<demo::LogicalState> goals;
  for (const demo::LogicalTrajectory& t : demonstrations)
    goals.push_back(demonstrated_goal(t));
  std::vector<Query> queries;
  for (std::size_t i = 0; i < demonstrations.size(); ++i)
    queries.push_back({demonstrations[i].objects, &demonstrations[i].initial, &goals[i]});
  const std::vector<inference::Scores> all = predict_batch(queries);
  inference::Scores mean = all.front();
  for (std::size_t i = 1; i < all.size(); ++i) {
    for (std::size_t k = 0; k < mean.predicates.size(); ++k)
      mean.predicates[k] += all[i].predicates[k];
    for (std::size_t k = 0; k < mean.actions.size(); ++k)
      mean.actions[k] += all[i].actions[k];
  }
  const double n = static_cast<double>(all.size());
  for (double& v : mean.predicates)
    v /= n;
  for (double& v : mean.actions)
    v /= n;
  return mean;
}

// --- training -------------------------------------------------------------------------------

namespace {

struct Sample {
  std::size_t init;  // index into the graph store
  std::size_t goal;
  std::size_t labels;  // row into the label tensors
};

struct Split {
  std::vector<Sample> samples;
  torch::Tensor predicate_labels;  // [samples, |P|]
  torch::Tensor action_labels;     // [samples, |A|]
};

}  // namespace

RelevanceModel train_relevance_model(const Dataset& dataset, const tamp::Signature& signature,
                                     const TrainOptions& options) {
  const Hyperparameters& h = options.hyperparameters;
  check_hyperparameters(h, "train");
  if (dataset.problems.size() < 2)
    throw InputError("train: the dataset needs at least 2 problems (some are held out)");
  auto impl = std::make_unique<RelevanceModel::Impl>(signature, h, options.seed);
  const FeatureLayout& layout = impl->layout;

  // The held-out problems: a seeded shuffle of the problem indices, the first ⌈held_out · n⌉ (at
  // least one, and at least one left to train on).
  std::vector<std::size_t> order(dataset.problems.size());
  std::iota(order.begin(), order.end(), 0);
  Rng rng(options.seed);
  std::shuffle(order.begin(), order.end(), rng.engine());
  const std::size_t n = order.size();
  const std::size_t held = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::ceil(h.held_out * static_cast<double>(n))), 1, n - 1);

  std::vector<SceneGraph> graphs;
  graphs.reserve(3 * n);
  Split train;
  Split held_out;
  std::vector<float> train_p, train_a, held_p, held_a;
  for (std::size_t rank = 0; rank < n; ++rank) {
    const DatasetProblem& p = dataset.problems[order[rank]];
    if (p.predicate_labels.size() != signature.predicates.size() ||
        p.action_labels.size() != signature.actions.size())
      throw InputError(fmt::format("train: problem {} has labels for another vocabulary", p.name));
    const std::size_t init = graphs.size();
    graphs.push_back(scene_graph(layout, p.objects, p.initial));
    graphs.push_back(scene_graph(layout, p.objects, std::span<const demo::NamedAtom>(p.goal)));
    demo::LogicalTrajectory view;
    view.initial = p.initial;
    view.final = p.final;
    graphs.push_back(scene_graph(layout, p.objects, demonstrated_goal(view)));
    Split& split = rank < held ? held_out : train;
    std::vector<float>& lp = rank < held ? held_p : train_p;
    std::vector<float>& la = rank < held ? held_a : train_a;
    for (std::size_t view_graph : {init + 1, init + 2}) {
      split.samples.push_back({init, view_graph, split.samples.size()});
      lp.insert(lp.end(), p.predicate_labels.begin(), p.predicate_labels.end());
      la.insert(la.end(), p.action_labels.begin(), p.action_labels.end());
    }
  }
  auto label_tensor = [](std::vector<float>& v, std::size_t rows, std::size_t cols) {
    return torch::from_blob(v.data(), {static_cast<int64_t>(rows), static_cast<int64_t>(cols)},
                            torch::kFloat32)
        .clone();
  };
  train.predicate_labels = label_tensor(train_p, train.samples.size(), signature.predicates.size());
  train.action_labels = label_tensor(train_a, train.samples.size(), signature.actions.size());
  held_out.predicate_labels =
      label_tensor(held_p, held_out.samples.size(), signature.predicates.size());
  held_out.action_labels = label_tensor(held_a, held_out.samples.size(), signature.actions.size());

  // Positive-class weight per element: neg / pos over the training split, in [1, 20].
  auto pos_weight = [](const torch::Tensor& labels) {
    const torch::Tensor pos = labels.sum(0);
    const torch::Tensor neg = labels.size(0) - pos;
    return torch::where(pos > 0, neg / pos.clamp_min(1), torch::ones_like(pos)).clamp(1, 20);
  };
  const torch::Tensor weight_p = pos_weight(train.predicate_labels);
  const torch::Tensor weight_a = pos_weight(train.action_labels);

  auto tensors_of = [&](const std::vector<Sample>& samples, std::size_t begin, std::size_t end) {
    std::vector<const SceneGraph*> init;
    std::vector<const SceneGraph*> goal;
    std::vector<int64_t> rows;
    for (std::size_t i = begin; i < end; ++i) {
      init.push_back(&graphs[samples[i].init]);
      goal.push_back(&graphs[samples[i].goal]);
      rows.push_back(static_cast<int64_t>(samples[i].labels));
    }
    return std::tuple{nn::to_tensors(batch(init, layout), layout),
                      nn::to_tensors(batch(goal, layout), layout),
                      torch::tensor(rows, torch::kInt64)};
  };
  namespace F = torch::nn::functional;
  auto loss_of = [&](const torch::Tensor& logits_p, const torch::Tensor& logits_a,
                     const torch::Tensor& labels_p, const torch::Tensor& labels_a) {
    return F::binary_cross_entropy_with_logits(
               logits_p, labels_p,
               F::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(weight_p)) +
           F::binary_cross_entropy_with_logits(
               logits_a, labels_a,
               F::BinaryCrossEntropyWithLogitsFuncOptions().pos_weight(weight_a));
  };

  std::vector<torch::Tensor> parameters;
  for (const auto& [name, t] : impl->named_parameters())
    parameters.push_back(t);
  torch::optim::Adam adam(parameters,
                          torch::optim::AdamOptions(h.learning_rate).weight_decay(h.weight_decay));
  const auto [held_init, held_goal, held_rows] =
      tensors_of(held_out.samples, 0, held_out.samples.size());

  std::vector<torch::Tensor> best_state;
  EpochReport best;
  best.held_out_loss = std::numeric_limits<double>::infinity();
  int since_best = 0;
  int epochs = 0;
  for (int epoch = 1; epoch <= h.epochs; ++epoch) {
    epochs = epoch;
    impl->predicates->train();
    impl->actions->train();
    std::shuffle(train.samples.begin(), train.samples.end(), rng.engine());
    double total = 0;
    for (std::size_t begin = 0; begin < train.samples.size();
         begin += static_cast<std::size_t>(h.batch_size)) {
      const std::size_t end =
          std::min(train.samples.size(), begin + static_cast<std::size_t>(h.batch_size));
      const auto [init, goal, rows] = tensors_of(train.samples, begin, end);
      adam.zero_grad();
      const torch::Tensor loss = loss_of(
          impl->predicates->forward(init, goal), impl->actions->forward(init, goal),
          train.predicate_labels.index_select(0, rows), train.action_labels.index_select(0, rows));
      loss.backward();
      adam.step();
      total += loss.item<double>() * static_cast<double>(end - begin);
    }
    EpochReport report;
    report.epoch = epoch;
    report.train_loss = total / static_cast<double>(train.samples.size());
    {
      torch::NoGradGuard no_grad;
      impl->predicates->eval();
      impl->actions->eval();
      const torch::Tensor lp = impl->predicates->forward(held_init, held_goal);
      const torch::Tensor la = impl->actions->forward(held_init, held_goal);
      const torch::Tensor yp = held_out.predicate_labels.index_select(0, held_rows);
      const torch::Tensor ya = held_out.action_labels.index_select(0, held_rows);
      report.held_out_loss = loss_of(lp, la, yp, ya).item<double>();
      const torch::Tensor right_p = (lp > 0).to(torch::kFloat32) == yp;
      const torch::Tensor right_a = (la > 0).to(torch::kFloat32) == ya;
      report.held_out_accuracy = torch::cat({right_p.flatten(), right_a.flatten()})
                                     .to(torch::kFloat64)
                                     .mean()
                                     .item<double>();
      report.held_out_exact =
          (right_p.all(1) & right_a.all(1)).to(torch::kFloat64).mean().item<double>();
    }
    if (options.on_epoch)
      options.on_epoch(report);
    if (report.held_out_loss < best.held_out_loss - h.min_delta) {
      best = report;
      best_state.clear();
      for (const auto& [name, t] : impl->named_parameters())
        best_state.push_back(t.detach().clone());
      since_best = 0;
    } else if (++since_best >= h.patience) {
      break;
    }
  }
  {
    torch::NoGradGuard no_grad;
    std::size_t i = 0;
    for (auto& [name, t] : impl->named_parameters())
      t.copy_(best_state[i++]);
  }
  impl->predicates->eval();
  impl->actions->eval();
  impl->summary.train_problems = static_cast<int>(n - held);
  impl->summary.held_out_problems = static_cast<int>(held);
  impl->summary.epochs = epochs;
  impl->summary.best_epoch = best.epoch;
  impl->summary.best = best;
  return RelevanceModel(std::move(impl));
}

std::string default_model_path() {
  return planner::data_dir() + "/models/relevance.pt";
}

}  // namespace di::learning

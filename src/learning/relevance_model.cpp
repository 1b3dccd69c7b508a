#include "learning/relevance_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "learning/backend.h"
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

Json layout_json(const FeatureLayout& layout) {
  return {{"node_features", layout.node_feature_names()},
          {"edge_features", layout.edge_feature_names()}};
}

backend::RelevanceShape shape_of(const FeatureLayout& layout, const Hyperparameters& h) {
  backend::RelevanceShape shape;
  shape.node_features = layout.node_features();
  shape.edge_features = layout.edge_features();
  shape.predicates = static_cast<int>(layout.signature().predicates.size());
  shape.actions = static_cast<int>(layout.signature().actions.size());
  shape.hyper = h;
  return shape;
}

// Runs `body`; the backend's std::invalid_argument (bad bytes) becomes an InputError naming
// `source`.
template <typename F>
auto reading(const std::string& source, F&& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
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
      : layout(signature), hyper(h), seed(s) {}

  FeatureLayout layout;
  Hyperparameters hyper;
  std::uint64_t seed = 0;
  TrainingSummary summary;
  std::unique_ptr<backend::RelevanceNetworks> networks;
};

RelevanceModel::RelevanceModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RelevanceModel::RelevanceModel(RelevanceModel&&) noexcept = default;
RelevanceModel& RelevanceModel::operator=(RelevanceModel&&) noexcept = default;
RelevanceModel::~RelevanceModel() = default;

RelevanceModel RelevanceModel::untrained(const tamp::Signature& signature, const Hyperparameters& h,
                                         std::uint64_t seed) {
  check_hyperparameters(h, "hyperparameters");
  auto impl = std::make_unique<Impl>(signature, h, seed);
  impl->networks = backend::get().create(shape_of(impl->layout, h), seed);
  return RelevanceModel(std::move(impl));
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
  return impl_->networks->save(metadata().dump());
}

void RelevanceModel::save(const std::string& path) const {
  write_file_atomically(path, to_bytes());
}

RelevanceModel RelevanceModel::load(const std::string& path, const tamp::Signature& signature) {
  return from_bytes(read_file(path), signature, path);
}

RelevanceModel RelevanceModel::from_bytes(std::string_view bytes, const tamp::Signature& signature,
                                          const std::string& source) {
  const backend::Backend& torch = backend::get();
  const std::string meta_text = reading(source, [&] { return torch.read_meta(bytes); });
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

  impl->networks =
      reading(source, [&] { return torch.load(bytes, shape_of(impl->layout, impl->hyper)); });
  return RelevanceModel(std::move(impl));
}

namespace {

const demo::LogicalState& empty_state() {
  static const demo::LogicalState empty;
  return empty;
}

inference::Scores row_of(const std::vector<float>& p, const std::vector<float>& a, std::size_t row,
                         std::size_t np, std::size_t na) {
  inference::Scores s;
  s.predicates.assign(p.begin() + static_cast<std::ptrdiff_t>(row * np),
                      p.begin() + static_cast<std::ptrdiff_t>((row + 1) * np));
  s.actions.assign(a.begin() + static_cast<std::ptrdiff_t>(row * na),
                   a.begin() + static_cast<std::ptrdiff_t>((row + 1) * na));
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
  std::vector<float> p;
  std::vector<float> a;
  impl_->networks->predict(batch(init, impl_->layout), batch(goal, impl_->layout), p, a);
  const std::size_t np = impl_->layout.signature().predicates.size();
  const std::size_t na = impl_->layout.signature().actions.size();
  std::vector<inference::Scores> out;
  for (std::size_t i = 0; i < queries.size(); ++i)
    out.push_back(row_of(p, a, i, np, na));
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

  // Each problem gives two samples with its labels: its initial state with its goal atoms, and
  // with the goal its oracle solve demonstrated.
  backend::TrainingSet set;
  set.graphs.reserve(3 * n);
  for (std::size_t rank = 0; rank < n; ++rank) {
    const DatasetProblem& p = dataset.problems[order[rank]];
    if (p.predicate_labels.size() != signature.predicates.size() ||
        p.action_labels.size() != signature.actions.size())
      throw InputError(fmt::format("train: problem {} has labels for another vocabulary", p.name));
    const std::size_t init = set.graphs.size();
    set.graphs.push_back(scene_graph(layout, p.objects, p.initial));
    set.graphs.push_back(scene_graph(layout, p.objects, std::span<const demo::NamedAtom>(p.goal)));
    demo::LogicalTrajectory view;
    view.initial = p.initial;
    view.final = p.final;
    set.graphs.push_back(scene_graph(layout, p.objects, demonstrated_goal(view)));
    const bool held_out = rank < held;
    auto& samples = held_out ? set.held_out : set.train;
    auto& lp = held_out ? set.held_out_predicate_labels : set.train_predicate_labels;
    auto& la = held_out ? set.held_out_action_labels : set.train_action_labels;
    for (std::size_t goal : {init + 1, init + 2}) {
      samples.push_back({init, goal});
      lp.insert(lp.end(), p.predicate_labels.begin(), p.predicate_labels.end());
      la.insert(la.end(), p.action_labels.begin(), p.action_labels.end());
    }
  }
  impl->networks = backend::get().create(shape_of(layout, h), options.seed);
  const backend::TrainingOutcome outcome =
      impl->networks->train(set, rng.engine()(), options.on_epoch);
  impl->summary.train_problems = static_cast<int>(n - held);
  impl->summary.held_out_problems = static_cast<int>(held);
  impl->summary.epochs = outcome.epochs;
  impl->summary.best_epoch = outcome.best.epoch;
  impl->summary.best = outcome.best;
  return RelevanceModel(std::move(impl));
}

std::string default_model_path() {
  return planner::data_dir() + "/models/relevance.pt";
}

}  // namespace di::learning

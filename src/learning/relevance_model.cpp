#include "learning/relevance_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "learning/backend.h"
#include "tamp/vocabulary.h"

namespace di::learning {

namespace {

backend::RelevanceShape shape_of(const FeatureLayout& layout, const Hyperparameters& h) {
  backend::RelevanceShape shape;
  shape.node_features = layout.node_features();
  shape.edge_features = layout.edge_features();
  shape.predicates = static_cast<int>(layout.signature().predicates.size());
  shape.actions = static_cast<int>(layout.signature().actions.size());
  shape.hyper = h;
  return shape;
}

}  // namespace

struct RelevanceModel::Impl {
  Impl(const tamp::Signature& signature, const Hyperparameters& h, std::uint64_t s)
      : layout(signature), hyper(h), seed(s) {}

  FeatureLayout layout;
  Hyperparameters hyper;
  std::uint64_t seed = 0;
  TrainingSummary summary;
  std::optional<DatasetOptions> dataset;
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
const std::optional<DatasetOptions>& RelevanceModel::dataset_options() const {
  return impl_->dataset;
}

Json RelevanceModel::metadata() const {
  return model_metadata_json(impl_->layout,
                             {impl_->hyper, impl_->seed, impl_->summary, impl_->dataset});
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
  const std::string meta_text = backend::reading(source, [&] { return torch.read_meta(bytes); });
  const ModelMetadata m =
      read_model_metadata(parse_json(meta_text, source + ": meta"), signature, source);
  auto impl = std::make_unique<Impl>(signature, m.hyperparameters, m.seed);
  impl->summary = m.summary;
  impl->dataset = m.dataset;
  impl->networks = backend::reading(
      source, [&] { return torch.load(bytes, shape_of(impl->layout, impl->hyper)); });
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

inference::Scores RelevanceModel::predict(const tamp::Vocabulary& vocabulary,
                                          const tamp::TampProblem& problem) const {
  const demo::LogicalState initial = vocabulary.abstract(problem.scene, problem.objects);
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

  Rng rng(options.seed);
  const ProblemSplit split = split_problems(dataset.problems.size(), h.held_out, rng);
  const std::vector<std::size_t>& order = split.order;
  const std::size_t n = order.size();
  const std::size_t held = split.held;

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
  check_training_memory(h, layout.node_features(), layout.edge_features(), 4, "train");
  impl->networks = backend::get().create(shape_of(layout, h), options.seed);
  const backend::TrainingOutcome outcome = backend::training(
      "train", [&] { return impl->networks->train(set, rng.engine()(), options.on_epoch); });
  impl->summary.train_problems = static_cast<int>(n - held);
  impl->summary.held_out_problems = static_cast<int>(held);
  impl->summary.epochs = outcome.epochs;
  impl->summary.best_epoch = outcome.best.epoch;
  impl->summary.best = outcome.best;
  impl->dataset = dataset.options;
  return RelevanceModel(std::move(impl));
}

void start_loading_networks() {
  backend::preload();
}

bool wait_for_networks(const Deadline& deadline) {
  return backend::wait_until_loaded(deadline);
}

bool networks_loading() {
  return backend::loading();
}

std::string default_model_path() {
  return data_path("models/relevance.pt");
}

}  // namespace di::learning

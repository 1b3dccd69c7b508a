#include "learning/bc_policy.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"
#include "learning/backend.h"

namespace di::learning {

struct BcPolicy::Impl {
  Impl(const tamp::Signature& signature, PolicyFeatures kind, std::string task_name,
       const Hyperparameters& h, std::uint64_t s)
      : logical(signature),
        layout(logical, kind),
        slots(argument_slots(signature)),
        task(std::move(task_name)),
        hyper(h),
        seed(s) {}

  backend::PolicyShape shape() const {
    backend::PolicyShape shape;
    shape.state_node_features = layout.node_features();
    shape.state_edge_features = layout.edge_features();
    shape.goal_node_features = logical.node_features();
    shape.goal_edge_features = logical.edge_features();
    shape.actions = static_cast<int>(logical.signature().actions.size());
    shape.slots = slots;
    shape.hyper = hyper;
    return shape;
  }

  FeatureLayout logical;
  PolicyLayout layout;
  int slots = 0;
  std::string task;
  Hyperparameters hyper;
  std::uint64_t seed = 0;
  TrainingSummary summary;
  std::unique_ptr<backend::PolicyNetworks> networks;
};

BcPolicy::BcPolicy(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BcPolicy::BcPolicy(BcPolicy&&) noexcept = default;
BcPolicy& BcPolicy::operator=(BcPolicy&&) noexcept = default;
BcPolicy::~BcPolicy() = default;

const std::string& BcPolicy::task() const {
  return impl_->task;
}
PolicyFeatures BcPolicy::features() const {
  return impl_->layout.kind();
}
const Hyperparameters& BcPolicy::hyperparameters() const {
  return impl_->hyper;
}
const TrainingSummary& BcPolicy::summary() const {
  return impl_->summary;
}

Json BcPolicy::metadata() const {
  return policy_metadata_json(
      impl_->logical.signature(),
      // Policies do not record their dataset's options yet (docs/formats.md).
      {impl_->task,
       impl_->layout.kind(),
       {impl_->hyper, impl_->seed, impl_->summary, std::nullopt}});
}

std::string BcPolicy::to_bytes() const {
  return impl_->networks->save(metadata().dump());
}

void BcPolicy::save(const std::string& path) const {
  write_file_atomically(path, to_bytes());
}

BcPolicy BcPolicy::load(const std::string& path, const tamp::Signature& signature,
                        std::string_view task) {
  return from_bytes(read_file(path), signature, path, task);
}

BcPolicy BcPolicy::from_bytes(std::string_view bytes, const tamp::Signature& signature,
                              const std::string& source, std::string_view task) {
  const backend::Backend& torch = backend::get();
  const PolicyMetadata m = read_policy_metadata(
      parse_json(backend::reading(source, [&] { return torch.read_meta(bytes); }),
                 source + ": meta"),
      signature, source);
  if (!task.empty() && m.task != task)
    throw InputError(SourceLocation{source, 0, 0},
                     fmt::format("a policy of task '{}', not of '{}'", m.task, task));
  auto impl = std::make_unique<Impl>(signature, m.features, m.task, m.training.hyperparameters,
                                     m.training.seed);
  impl->summary = m.training.summary;
  impl->networks =
      backend::reading(source, [&] { return torch.load_policy(bytes, impl->shape()); });
  return BcPolicy(std::move(impl));
}

namespace {

// The node of each argument, per slot (-1 past the action's arity).
std::vector<int> argument_nodes(const DatasetProblem& p, const DatasetStep& step, int slots) {
  std::vector<int> nodes(static_cast<std::size_t>(slots), -1);
  if (step.args.size() > nodes.size())
    throw InputError(
        fmt::format("bc train: problem {}: step ({} …) has more arguments than any "
                    "action of the vocabulary",
                    p.name, step.action));
  for (std::size_t k = 0; k < step.args.size(); ++k) {
    const auto it = std::find_if(p.objects.begin(), p.objects.end(),
                                 [&](const tamp::ObjectDecl& o) { return o.name == step.args[k]; });
    if (it == p.objects.end())
      throw InputError(fmt::format("bc train: problem {}: step ({} …) names an unknown object '{}'",
                                   p.name, step.action, step.args[k]));
    nodes[k] = static_cast<int>(it - p.objects.begin());
  }
  return nodes;
}

}  // namespace

BcPolicy BcPolicy::train(const Dataset& dataset, const tamp::Signature& signature,
                         const BcTrainOptions& options) {
  const Hyperparameters& h = options.hyperparameters;
  check_hyperparameters(h, "bc train");
  std::vector<const DatasetProblem*> problems;
  for (const DatasetProblem& p : dataset.problems)
    if (p.task == options.task && !p.steps.empty())
      problems.push_back(&p);
  if (problems.size() < 2)
    throw InputError(fmt::format(
        "bc train: the dataset has {} solved problem(s) of task '{}'; at least 2 are needed (some "
        "are held out)",
        problems.size(), options.task));
  auto impl = std::make_unique<Impl>(signature, options.features, options.task, h, options.seed);
  Hyperparameters best_hyper = h;
  Rng rng(options.seed);
  const ProblemSplit split = split_problems(problems.size(), h.held_out, rng);

  backend::PolicyTrainingSet set;
  for (std::size_t rank = 0; rank < split.order.size(); ++rank) {
    const DatasetProblem& p = *problems[split.order[rank]];
    const std::size_t goal = set.graphs.size();
    set.graphs.push_back(
        scene_graph(impl->logical, p.objects, std::span<const tamp::NamedAtom>(p.goal)));
    auto& samples = rank < split.held ? set.held_out : set.train;
    for (const DatasetStep& step : p.steps) {
      const auto action = signature.find_action(step.action);
      if (!action)
        throw InputError(fmt::format("bc train: problem {}: action '{}' is not in the vocabulary",
                                     p.name, step.action));
      const std::size_t state = set.graphs.size();
      set.graphs.push_back(policy_state_graph(impl->layout, p.objects, step.state, step.objects));
      samples.push_back({state, goal, *action, argument_nodes(p, step, impl->slots)});
    }
  }
  // One candidate, or the search: each trained on the same split and batch order, the one with the
  // lowest held-out loss kept.
  std::vector<Hyperparameters> candidates = options.candidates;
  if (candidates.empty())
    candidates.push_back(h);
  const std::uint64_t order_seed = rng.engine()();
  backend::TrainingOutcome outcome;
  outcome.best.held_out_loss = std::numeric_limits<double>::infinity();
  for (Hyperparameters candidate : candidates) {
    candidate.held_out = h.held_out;
    check_hyperparameters(candidate, "bc train");
    impl->hyper = candidate;
    check_training_memory(candidate, impl->layout.node_features(), impl->layout.edge_features(), 2,
                          "bc train");
    auto networks = backend::get().create_policy(impl->shape(), options.seed);
    const backend::TrainingOutcome trained = backend::training(
        "bc train", [&] { return networks->train(set, order_seed, options.on_epoch); });
    if (options.on_candidate)
      options.on_candidate(candidate, trained.best);
    if (!impl->networks || trained.best.held_out_loss < outcome.best.held_out_loss) {
      outcome = trained;
      impl->networks = std::move(networks);
      best_hyper = candidate;
    }
  }
  impl->hyper = best_hyper;
  impl->summary.train_problems = static_cast<int>(split.order.size() - split.held);
  impl->summary.held_out_problems = static_cast<int>(split.held);
  impl->summary.epochs = outcome.epochs;
  impl->summary.best_epoch = outcome.best.epoch;
  impl->summary.best = outcome.best;
  return BcPolicy(std::move(impl));
}

StepDistribution BcPolicy::distribution(const PolicyInput& input) const {
  std::vector<ObjectState> continuous;
  if (impl_->layout.kind() != PolicyFeatures::kLogical) {
    for (const tamp::ObjectDecl& o : input.objects)
      continuous.push_back(object_state(input.scene, o));
  }
  const SceneGraph state =
      policy_state_graph(impl_->layout, input.objects, input.state, continuous);
  const SceneGraph goal = scene_graph(impl_->logical, input.objects, input.goal);
  const SceneGraph* s = &state;
  const SceneGraph* g = &goal;
  std::vector<float> actions, arguments;
  impl_->networks->predict(
      batch(std::span(&s, 1), impl_->layout.node_features(), impl_->layout.edge_features()),
      batch(std::span(&g, 1), impl_->logical), actions, arguments);
  StepDistribution d;
  d.action.assign(actions.begin(), actions.end());
  const auto slots = static_cast<std::size_t>(impl_->slots);
  d.argument.assign(slots, std::vector<double>(input.objects.size(), 0.0));
  for (std::size_t o = 0; o < input.objects.size(); ++o)
    for (std::size_t k = 0; k < slots; ++k)
      d.argument[k][o] = arguments[o * slots + k];
  return d;
}

std::vector<Hyperparameters> bc_search_grid(const Hyperparameters& base) {
  std::vector<Hyperparameters> grid;
  for (auto [layers, hidden, heads] :
       {std::array{1, 16, 2}, std::array{2, 16, 2}, std::array{2, 32, 4}, std::array{3, 16, 2}}) {
    Hyperparameters h = base;
    h.layers = layers;
    h.hidden = hidden;
    h.heads = heads;
    grid.push_back(h);
  }
  return grid;
}

}  // namespace di::learning

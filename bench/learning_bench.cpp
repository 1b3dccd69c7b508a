// Micro-benchmarks of the learning layer: one GATConv layer over a training-sized batch of scene
// graphs in its two batched forms (concatenated graphs with an edge index, as PyTorch Geometric
// batches them, against padded dense graphs with an adjacency mask), forward alone and forward
// plus backward; one relevance prediction from a problem; and one behaviour-cloning decision.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "core/data_dir.h"
#include "core/rng.h"
#include "learning/bc_policy.h"
#include "learning/nn.h"
#include "learning/relevance_model.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace {

using namespace di::learning;

// `graphs` graphs of 2-10 nodes with ~30 % of the ordered pairs as edges, and the features sizes
// of the vocabulary's layout.
struct Batch {
  nn::BatchTensors sparse;
  torch::Tensor x, adjacency, edge_attr;  // dense
};

Batch make_batch(int graphs, int features, int edge_features) {
  di::Rng rng(5);
  torch::manual_seed(5);
  std::vector<int> sizes;
  for (int g = 0; g < graphs; ++g)
    sizes.push_back(static_cast<int>(rng.uniform_int(2, 10)));
  const int max = *std::max_element(sizes.begin(), sizes.end());
  Batch b;
  b.x = torch::zeros({graphs, max, features});
  b.adjacency = torch::zeros({graphs, max, max}, torch::kBool);
  b.edge_attr = torch::zeros({graphs, max, max, edge_features});
  std::vector<torch::Tensor> xs, attrs;
  std::vector<int64_t> src, dst, graph_of, slot;
  int offset = 0;
  for (int g = 0; g < graphs; ++g) {
    const int n = sizes[static_cast<std::size_t>(g)];
    const torch::Tensor x = (torch::rand({n, features}) < 0.2).to(torch::kFloat32);
    b.x[g].narrow(0, 0, n).copy_(x);
    xs.push_back(x);
    for (int i = 0; i < n; ++i) {
      graph_of.push_back(g);
      slot.push_back(static_cast<int64_t>(g) * max + i);
      for (int j = 0; j < n; ++j) {
        if (i == j || !rng.bernoulli(0.3))
          continue;
        const torch::Tensor e = (torch::rand({edge_features}) < 0.4).to(torch::kFloat32);
        src.push_back(offset + j);
        dst.push_back(offset + i);
        attrs.push_back(e.unsqueeze(0));
        b.adjacency[g][i][j] = true;
        b.edge_attr[g][i][j] = e;
      }
    }
    offset += n;
  }
  std::vector<int64_t> index(src);
  index.insert(index.end(), dst.begin(), dst.end());
  b.sparse.x = torch::cat(xs);
  std::tie(b.sparse.edge_index, b.sparse.edge_attr) = nn::with_self_loops(
      torch::tensor(index).view({2, static_cast<int64_t>(src.size())}), torch::cat(attrs), offset);
  b.sparse.graph_of_node = torch::tensor(graph_of);
  b.sparse.readout_slot = torch::tensor(slot);
  b.sparse.graphs = graphs;
  b.sparse.max_nodes = max;
  return b;
}

nn::GatConv make_conv(int features, int edge_features) {
  nn::GatConvOptions o;
  o.in_channels = features;
  o.out_channels = 32;
  o.heads = 4;
  o.edge_dim = edge_features;
  return nn::GatConv(o);
}

const FeatureLayout& layout() {
  static const FeatureLayout l(di::tamp::Vocabulary::standard().signature());
  return l;
}

template <bool kDense, bool kBackward>
void BM_GatConv(benchmark::State& state) {
  nn::use_one_thread();
  const int graphs = static_cast<int>(state.range(0));
  const Batch b = make_batch(graphs, layout().node_features(), layout().edge_features());
  nn::GatConv conv = make_conv(layout().node_features(), layout().edge_features());
  for (auto _ : state) {
    torch::Tensor out;
    if constexpr (kDense)
      out = conv->forward_dense(b.x, b.adjacency, b.edge_attr);
    else
      out = conv->propagate(b.sparse.x, b.sparse.edge_index, b.sparse.edge_attr);
    if constexpr (kBackward) {
      conv->zero_grad();
      out.sum().backward();
    }
    benchmark::DoNotOptimize(out.data_ptr());
  }
  state.SetItemsProcessed(state.iterations() * graphs);
}
BENCHMARK_TEMPLATE(BM_GatConv, false, false)->Name("GatConv/sparse/forward")->Arg(1)->Arg(32);
BENCHMARK_TEMPLATE(BM_GatConv, true, false)->Name("GatConv/dense/forward")->Arg(1)->Arg(32);
BENCHMARK_TEMPLATE(BM_GatConv, false, true)->Name("GatConv/sparse/backward")->Arg(32);
BENCHMARK_TEMPLATE(BM_GatConv, true, true)->Name("GatConv/dense/backward")->Arg(32);

// The dense form builds its self-loops inside the layer; the sparse one gets them from the batch
// (made once for all layers), as the estimators use it.

// One prediction from a TAMP problem (abstraction of its scene, two graphs, both estimators).
void BM_PredictProblem(benchmark::State& state) {
  const RelevanceModel model =
      RelevanceModel::untrained(di::tamp::Vocabulary::standard().signature(), {}, 0);
  const di::tamp::TampProblem problem =
      di::tasks::generate("cooking", static_cast<int>(state.range(0)), 3);
  for (auto _ : state)
    benchmark::DoNotOptimize(model.predict(di::tamp::Vocabulary::standard(), problem));
}
BENCHMARK(BM_PredictProblem)->Arg(3)->Arg(9)->Unit(benchmark::kMillisecond);

// One decision of a shipped behaviour-cloning policy in a rollout (issue 13): abstract the scene,
// the policy's distribution, the ranking of the type-fitting ground actions. Args: objects, and
// the feature kind (0 logical, 1 continuous, 2 hybrid).
void BM_BcPolicyStep(benchmark::State& state) {
  const auto& vocabulary = di::tamp::Vocabulary::standard();
  const auto kind = static_cast<PolicyFeatures>(state.range(1));
  const BcPolicy policy = BcPolicy::load(
      di::data_path("models/bc/stacking-" + to_string(kind) + ".pt"), vocabulary.signature());
  const di::tamp::TampProblem problem =
      di::tasks::generate("stacking", static_cast<int>(state.range(0)), 3);
  for (auto _ : state) {
    const di::tamp::LogicalState s = vocabulary.abstract(problem.scene, problem.objects);
    const StepDistribution d =
        policy.distribution({problem.scene, problem.objects, s, problem.goal});
    benchmark::DoNotOptimize(rank_ground_actions(vocabulary.signature(), problem.objects, d));
  }
  state.SetLabel(to_string(kind));
}
BENCHMARK(BM_BcPolicyStep)->ArgsProduct({{3, 9}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

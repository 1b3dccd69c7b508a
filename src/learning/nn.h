// The networks of the learning layer, in libtorch. INTERNAL to the layer's libtorch module
// (learning/backend.h) and its tests: this header includes libtorch, which costs ~30 s per
// translation unit, so no public header of the layer includes it and nothing outside the module
// includes this one.
//
// GatConv is GATConv as PyTorch Geometric defines it (torch_geometric.nn.conv.GATConv, with
// edge_dim, fill_value "mean", no residual): for each head k,
//   h = Θ_k x                                  (one linear map without bias, shared by source and
//                                               target)
//   logit(j → i) = LeakyReLU_0.2(a_src,k · h_j + a_dst,k · h_i + a_edge,k · (Θ_e,k e_ji))
//   α_ji = softmax of the logits over the edges entering i, self-loop included (the self-loop's
//          edge feature is the mean of i's incoming edge features, 0 without any)
//   α = dropout(α) in training
//   out_i = Σ_j α_ji h_j, heads concatenated (concat) or averaged, plus a bias.
// Weights are Glorot-uniform, the bias zero, as PyG initialises them.
//
// Two batched forms compute the same function: `forward` over concatenated graphs with an edge
// index (PyG's own form: gather, then index_add by target), and `forward_dense` over graphs padded
// to one size with an adjacency mask (masked softmax over a [B, H, N, N] tensor). bench/
// learning_bench.cpp measures both; the estimators use `forward` (the faster one here, see
// docs/results.md).
#pragma once

#include <torch/nn/module.h>
#include <torch/nn/modules/linear.h>
#include <torch/nn/pimpl.h>
#include <torch/types.h>

#include "learning/graph_batch.h"

namespace di::learning::nn {

struct GatConvOptions {
  int in_channels = 0;
  int out_channels = 0;
  int heads = 1;
  bool concat = true;
  double negative_slope = 0.2;
  double dropout = 0.0;
  int edge_dim = 0;  // 0: no edge features
  bool bias = true;
};

class GatConvImpl : public torch::nn::Module {
 public:
  explicit GatConvImpl(const GatConvOptions& options);

  // x: [N, in]; edge_index: [2, E] int64 (row 0 sources j, row 1 targets i); edge_attr: [E,
  // edge_dim] (an undefined tensor when edge_dim is 0). Self-loops in edge_index are removed and
  // one per node is added, as PyG does (with_self_loops), then the layer propagates.
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& edge_index,
                        const torch::Tensor& edge_attr = {});
  // The same on edges that already hold exactly one self-loop per node (with_self_loops): what a
  // stack of layers over one graph batch calls, so the loops are made once, not once per layer.
  torch::Tensor propagate(const torch::Tensor& x, const torch::Tensor& edge_index,
                          const torch::Tensor& edge_attr = {});
  // x: [B, N, in]; adjacency: [B, N, N] bool, adjacency[b][i][j] for an edge j → i (no diagonal
  // needed); edge_attr: [B, N, N, edge_dim] with edge_attr[b][i][j] the feature of j → i. Padding
  // nodes (rows and columns all false) attend only to themselves; their rows are to be ignored.
  torch::Tensor forward_dense(const torch::Tensor& x, const torch::Tensor& adjacency,
                              const torch::Tensor& edge_attr = {});

  const GatConvOptions& options() const { return options_; }

  torch::Tensor lin;       // [H·C, in]
  torch::Tensor att_src;   // [1, H, C]
  torch::Tensor att_dst;   // [1, H, C]
  torch::Tensor lin_edge;  // [H·C, edge_dim] (edge_dim > 0)
  torch::Tensor att_edge;  // [1, H, C] (edge_dim > 0)
  torch::Tensor bias;      // [H·C] or [C]

 private:
  GatConvOptions options_;
};
TORCH_MODULE(GatConv);

// PyG's remove_self_loops + add_self_loops(fill_value="mean") for `nodes` nodes: the edges
// without their self-loops, then one loop per node whose feature is the mean of the features of
// the edges entering that node (0 where none does). edge_attr may be undefined (no features).
std::pair<torch::Tensor, torch::Tensor> with_self_loops(const torch::Tensor& edge_index,
                                                        const torch::Tensor& edge_attr,
                                                        int64_t nodes);

// The tensors of a GraphBatch.
struct BatchTensors {
  torch::Tensor x;  // [N, node features] float
  // [2, E + N] int64 and [E + N, edge features] float: the edges with one self-loop per node
  // (with_self_loops), made once per batch for all layers.
  torch::Tensor edge_index;
  torch::Tensor edge_attr;
  torch::Tensor graph_of_node;  // [N] int64
  torch::Tensor readout_slot;   // [N] int64: graph · max_nodes + position in its graph
  int graphs = 0;
  int max_nodes = 0;
};
BatchTensors to_tensors(const GraphBatch& batch);

struct EncoderOptions {
  int node_features = 0;
  int edge_features = 0;
  int hidden = 32;
  int heads = 4;
  int layers = 2;
  double dropout = 0.0;  // on the attention coefficients
};

// Several GatConv layers (ELU between them; heads concatenated in all but the last, averaged in
// the last), then a permutation-invariant readout per graph: mean ‖ max of the node embeddings.
class GraphEncoderImpl : public torch::nn::Module {
 public:
  explicit GraphEncoderImpl(const EncoderOptions& options);
  torch::Tensor forward(const BatchTensors& batch);  // [graphs, 2 · hidden]
  // The last layer's node embeddings [N, hidden], and their readout [graphs, 2 · hidden].
  torch::Tensor node_embeddings(const BatchTensors& batch);
  torch::Tensor readout(const BatchTensors& batch, const torch::Tensor& node_embeddings);
  int output_size() const { return 2 * options_.hidden; }

 private:
  EncoderOptions options_;
  std::vector<GatConv> layers_;
};
TORCH_MODULE(GraphEncoder);

// One estimator of IV-A: encoders of the init and the goal graph, their readouts concatenated, an
// MLP, one logit per output (a predicate of P, or an action of A); sigmoid(logit) is the score.
class RelevanceNetImpl : public torch::nn::Module {
 public:
  RelevanceNetImpl(const EncoderOptions& encoder, int mlp_hidden, int outputs);
  torch::Tensor forward(const BatchTensors& init, const BatchTensors& goal);  // logits [G, out]

 private:
  GraphEncoder init_encoder_{nullptr};
  GraphEncoder goal_encoder_{nullptr};
  torch::nn::Linear hidden_{nullptr};
  torch::nn::Linear output_{nullptr};
};
TORCH_MODULE(RelevanceNet);

// A behaviour-cloning policy (issue 13): encoders of the current state's graph and of the goal's
// graph (the same objects, in the same order), each node's input features followed by the sums of
// the features of its incoming and of its outgoing edges (GATConv's edge features only weight the
// attention, so without them two blocks of the same type could not tell which is on which in the
// goal: their messages would be equal), then
//   - the action head: an MLP on the two readouts, one logit per action of A;
//   - the argument heads: an MLP on each node's two inputs, its two embeddings and its graph's two
//     readouts, one logit per argument slot; slot k's distribution is the softmax over one
//     graph's nodes.
class PolicyNetImpl : public torch::nn::Module {
 public:
  PolicyNetImpl(const EncoderOptions& state, const EncoderOptions& goal, int mlp_hidden,
                int actions, int slots);
  struct Output {
    torch::Tensor action_logits;    // [graphs, actions]
    torch::Tensor argument_logits;  // [nodes of the batch, slots]
  };
  Output forward(const BatchTensors& state, const BatchTensors& goal);

 private:
  GraphEncoder state_encoder_{nullptr};
  GraphEncoder goal_encoder_{nullptr};
  torch::nn::Linear action_hidden_{nullptr};
  torch::nn::Linear action_output_{nullptr};
  torch::nn::Linear argument_hidden_{nullptr};
  torch::nn::Linear argument_output_{nullptr};
};
TORCH_MODULE(PolicyNet);

// Intra-op threads of libtorch: one, set once per process. The graphs are small, and the callers
// parallelise over problems (oneTBB, MPI ranks) themselves; training is deterministic only so.
void use_one_thread();

}  // namespace di::learning::nn

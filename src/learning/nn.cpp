#include "learning/nn.h"

#include <ATen/Parallel.h>
#include <torch/nn/functional/activation.h>
#include <torch/nn/functional/dropout.h>
#include <torch/nn/init.h>

#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <mutex>

namespace di::learning::nn {

namespace F = torch::nn::functional;

namespace {

// PyG's glorot: uniform in ±sqrt(6 / (size(-2) + size(-1))).
torch::Tensor glorot(torch::Tensor t) {
  torch::NoGradGuard no_grad;
  const double a = std::sqrt(6.0 / static_cast<double>(t.size(-2) + t.size(-1)));
  return t.uniform_(-a, a);
}

}  // namespace

GatConvImpl::GatConvImpl(const GatConvOptions& options) : options_(options) {
  const int64_t h = options.heads;
  const int64_t c = options.out_channels;
  lin = register_parameter("lin", glorot(torch::empty({h * c, options.in_channels})));
  att_src = register_parameter("att_src", glorot(torch::empty({1, h, c})));
  att_dst = register_parameter("att_dst", glorot(torch::empty({1, h, c})));
  if (options.edge_dim > 0) {
    lin_edge = register_parameter("lin_edge", glorot(torch::empty({h * c, options.edge_dim})));
    att_edge = register_parameter("att_edge", glorot(torch::empty({1, h, c})));
  }
  if (options.bias)
    bias = register_parameter("bias", torch::zeros({options.concat ? h * c : c}));
}

std::pair<torch::Tensor, torch::Tensor> with_self_loops(const torch::Tensor& edge_index,
                                                        const torch::Tensor& edge_attr,
                                                        int64_t nodes) {
  torch::Tensor src = edge_index[0];
  torch::Tensor dst = edge_index[1];
  torch::Tensor attr = edge_attr;
  if (src.numel() > 0) {
    const torch::Tensor keep = src != dst;
    src = src.index({keep});
    dst = dst.index({keep});
    if (attr.defined())
      attr = attr.index({keep});
  }
  const torch::Tensor loop = torch::arange(nodes, src.options());
  if (attr.defined()) {
    // fill_value "mean": the mean of the features of the edges entering each node.
    const torch::Tensor sum =
        torch::zeros({nodes, attr.size(1)}, attr.options()).index_add(0, dst, attr);
    const torch::Tensor count = torch::zeros({nodes}, attr.options())
                                    .index_add(0, dst, torch::ones({dst.size(0)}, attr.options()));
    attr = torch::cat({attr, sum / count.clamp_min(1).unsqueeze(1)}, 0);
  }
  return {torch::stack({torch::cat({src, loop}), torch::cat({dst, loop})}), attr};
}

torch::Tensor GatConvImpl::forward(const torch::Tensor& x, const torch::Tensor& edge_index,
                                   const torch::Tensor& edge_attr) {
  const auto [looped, attr] =
      with_self_loops(edge_index, options_.edge_dim > 0 ? edge_attr : torch::Tensor(), x.size(0));
  return propagate(x, looped, attr);
}

torch::Tensor GatConvImpl::propagate(const torch::Tensor& x, const torch::Tensor& edge_index,
                                     const torch::Tensor& edge_attr) {
  const int64_t n = x.size(0);
  const int64_t heads = options_.heads;
  const int64_t c = options_.out_channels;
  const torch::Tensor h = torch::matmul(x, lin.t()).view({n, heads, c});
  const torch::Tensor a_src = (h * att_src).sum(-1);  // [N, H]
  const torch::Tensor a_dst = (h * att_dst).sum(-1);
  const torch::Tensor src = edge_index[0];
  const torch::Tensor dst = edge_index[1];
  const bool edges = options_.edge_dim > 0 && edge_attr.defined();
  const torch::Tensor& attr = edge_attr;

  torch::Tensor logit = a_src.index_select(0, src) + a_dst.index_select(0, dst);  // [E, H]
  if (edges) {
    const torch::Tensor e = torch::matmul(attr, lin_edge.t()).view({-1, heads, c});
    logit = logit + (e * att_edge).sum(-1);
  }
  logit = F::leaky_relu(logit, F::LeakyReLUFuncOptions().negative_slope(options_.negative_slope));

  // Softmax over the edges entering each target: subtract the per-target max (a constant per
  // group, so it changes nothing but the range), exponentiate, divide by the per-target sum.
  const torch::Tensor index = dst.unsqueeze(1).expand({-1, heads});
  const torch::Tensor max = torch::zeros({n, heads}, logit.options())
                                .scatter_reduce(0, index, logit.detach(), "amax", false);
  const torch::Tensor ex = torch::exp(logit - max.index_select(0, dst));
  const torch::Tensor sum = torch::zeros({n, heads}, logit.options()).index_add(0, dst, ex);
  torch::Tensor alpha = ex / (sum.index_select(0, dst) + 1e-16);
  alpha = F::dropout(alpha, F::DropoutFuncOptions().p(options_.dropout).training(is_training()));

  torch::Tensor out = torch::zeros({n, heads, c}, h.options())
                          .index_add(0, dst, h.index_select(0, src) * alpha.unsqueeze(-1));
  out = options_.concat ? out.reshape({n, heads * c}) : out.mean(1);
  if (bias.defined())
    out = out + bias;
  return out;
}

torch::Tensor GatConvImpl::forward_dense(const torch::Tensor& x, const torch::Tensor& adjacency,
                                         const torch::Tensor& edge_attr) {
  const int64_t b = x.size(0);
  const int64_t n = x.size(1);
  const int64_t heads = options_.heads;
  const int64_t c = options_.out_channels;
  const torch::Tensor h = torch::matmul(x, lin.t()).view({b, n, heads, c});
  const torch::Tensor a_src = (h * att_src).sum(-1);  // [B, N, H]
  const torch::Tensor a_dst = (h * att_dst).sum(-1);
  const torch::Tensor eye = torch::eye(n, adjacency.options()).unsqueeze(0);
  const torch::Tensor off_diagonal = adjacency & eye.logical_not();
  // logit[b, h, i, j] for j → i.
  torch::Tensor logit =
      a_dst.permute({0, 2, 1}).unsqueeze(-1) + a_src.permute({0, 2, 1}).unsqueeze(-2);
  if (options_.edge_dim > 0 && edge_attr.defined()) {
    const torch::Tensor mask = off_diagonal.unsqueeze(-1).to(edge_attr.scalar_type());
    const torch::Tensor attr = edge_attr * mask;
    const torch::Tensor loop =
        attr.sum(2) / mask.sum(2).clamp_min(1);  // [B, N, D]: mean over incoming edges
    const torch::Tensor with_loops =
        attr + eye.unsqueeze(-1).to(attr.scalar_type()) * loop.unsqueeze(2);
    const torch::Tensor e = torch::matmul(with_loops, lin_edge.t()).view({b, n, n, heads, c});
    logit = logit + (e * att_edge).sum(-1).permute({0, 3, 1, 2});
  }
  logit = F::leaky_relu(logit, F::LeakyReLUFuncOptions().negative_slope(options_.negative_slope));
  const torch::Tensor allowed = (off_diagonal | eye.to(torch::kBool)).unsqueeze(1);  // [B,1,N,N]
  logit = logit.masked_fill(allowed.logical_not(), -std::numeric_limits<double>::infinity());
  torch::Tensor alpha = torch::softmax(logit, -1);
  alpha = F::dropout(alpha, F::DropoutFuncOptions().p(options_.dropout).training(is_training()));
  // out[b, i, h, :] = Σ_j α[b, h, i, j] h[b, j, h, :]
  torch::Tensor out = torch::einsum("bhij,bjhc->bihc", {alpha, h});
  out = options_.concat ? out.reshape({b, n, heads * c}) : out.mean(2);
  if (bias.defined())
    out = out + bias;
  return out;
}

BatchTensors to_tensors(const GraphBatch& batch) {
  BatchTensors t;
  t.graphs = batch.graphs;
  const auto f32 = torch::TensorOptions().dtype(torch::kFloat32);
  const auto i64 = torch::TensorOptions().dtype(torch::kInt64);
  t.x = torch::from_blob(const_cast<float*>(batch.node_features.data()),
                         {batch.nodes, batch.node_feature_count}, f32)
            .clone();
  const auto e = static_cast<int64_t>(batch.sources.size());
  std::vector<int64_t> index;
  index.reserve(static_cast<std::size_t>(2 * e));
  index.insert(index.end(), batch.sources.begin(), batch.sources.end());
  index.insert(index.end(), batch.targets.begin(), batch.targets.end());
  std::tie(t.edge_index, t.edge_attr) =
      with_self_loops(torch::from_blob(index.data(), {2, e}, i64),
                      torch::from_blob(const_cast<float*>(batch.edge_features.data()),
                                       {e, batch.edge_feature_count}, f32),
                      batch.nodes);
  std::vector<int64_t> graph(batch.graph_of_node.begin(), batch.graph_of_node.end());
  t.graph_of_node = torch::from_blob(graph.data(), {batch.nodes}, i64).clone();
  for (int g = 0; g < batch.graphs; ++g)
    t.max_nodes = std::max(t.max_nodes, batch.offsets[static_cast<std::size_t>(g) + 1] -
                                            batch.offsets[static_cast<std::size_t>(g)]);
  std::vector<int64_t> slot(static_cast<std::size_t>(batch.nodes));
  for (int g = 0; g < batch.graphs; ++g)
    for (int v = batch.offsets[static_cast<std::size_t>(g)];
         v < batch.offsets[static_cast<std::size_t>(g) + 1]; ++v)
      slot[static_cast<std::size_t>(v)] =
          static_cast<int64_t>(g) * t.max_nodes + (v - batch.offsets[static_cast<std::size_t>(g)]);
  t.readout_slot = torch::from_blob(slot.data(), {batch.nodes}, i64).clone();
  return t;
}

GraphEncoderImpl::GraphEncoderImpl(const EncoderOptions& options) : options_(options) {
  int in = options.node_features;
  for (int k = 0; k < options.layers; ++k) {
    const bool last = k + 1 == options.layers;
    GatConvOptions o;
    o.in_channels = in;
    o.out_channels = options.hidden;
    o.heads = options.heads;
    o.concat = !last;
    o.dropout = options.dropout;
    o.edge_dim = options.edge_features;
    layers_.push_back(register_module("gat" + std::to_string(k), GatConv(o)));
    in = last ? options.hidden : options.hidden * options.heads;
  }
}

torch::Tensor GraphEncoderImpl::forward(const BatchTensors& batch) {
  return readout(batch, node_embeddings(batch));
}

torch::Tensor GraphEncoderImpl::node_embeddings(const BatchTensors& batch) {
  torch::Tensor h = batch.x;
  for (std::size_t k = 0; k < layers_.size(); ++k) {
    h = layers_[k]->propagate(h, batch.edge_index, batch.edge_attr);
    if (k + 1 < layers_.size())
      h = torch::elu(h);
  }
  return h;
}

torch::Tensor GraphEncoderImpl::readout(const BatchTensors& batch, const torch::Tensor& h) {
  const int64_t g = batch.graphs;
  const int64_t d = h.size(1);
  const torch::Tensor count =
      torch::zeros({g}, h.options())
          .index_add(0, batch.graph_of_node, torch::ones({h.size(0)}, h.options()))
          .clamp_min(1);
  const torch::Tensor mean =
      torch::zeros({g, d}, h.options()).index_add(0, batch.graph_of_node, h) / count.unsqueeze(1);
  // Max over each graph's nodes: scatter the rows into a padded [G, max_nodes, D] block of −∞.
  const torch::Tensor padded =
      torch::full({g * batch.max_nodes, d}, -std::numeric_limits<double>::infinity(), h.options())
          .index_copy(0, batch.readout_slot, h)
          .view({g, batch.max_nodes, d});
  const torch::Tensor max = std::get<0>(padded.max(1));
  return torch::cat({mean, max}, 1);
}

RelevanceNetImpl::RelevanceNetImpl(const EncoderOptions& encoder, int mlp_hidden, int outputs) {
  init_encoder_ = register_module("init_encoder", GraphEncoder(encoder));
  goal_encoder_ = register_module("goal_encoder", GraphEncoder(encoder));
  hidden_ = register_module(
      "hidden",
      torch::nn::Linear(init_encoder_->output_size() + goal_encoder_->output_size(), mlp_hidden));
  output_ = register_module("output", torch::nn::Linear(mlp_hidden, outputs));
}

torch::Tensor RelevanceNetImpl::forward(const BatchTensors& init, const BatchTensors& goal) {
  const torch::Tensor z =
      torch::cat({init_encoder_->forward(init), goal_encoder_->forward(goal)}, 1);
  return output_->forward(torch::relu(hidden_->forward(z)));
}

namespace {

// The encoder options for inputs with each node's incoming and outgoing edge sums appended.
EncoderOptions with_edge_sums(EncoderOptions o) {
  o.node_features += 2 * o.edge_features;
  return o;
}

// The batch with each node's features followed by the sums of the features of the edges entering
// it and of those leaving it (self-loops excluded).
BatchTensors with_edge_sums(const BatchTensors& b) {
  if (!b.edge_attr.defined() || b.edge_attr.size(1) == 0)
    return b;
  const int64_t n = b.x.size(0);
  const torch::Tensor not_loop = b.edge_index[0] != b.edge_index[1];
  const torch::Tensor sources = b.edge_index[0].masked_select(not_loop);
  const torch::Tensor targets = b.edge_index[1].masked_select(not_loop);
  const torch::Tensor features = b.edge_attr.index_select(0, not_loop.nonzero().squeeze(1));
  const torch::Tensor zero = torch::zeros({n, b.edge_attr.size(1)}, b.x.options());
  BatchTensors out = b;
  out.x = torch::cat(
      {b.x, zero.index_add(0, targets, features), zero.index_add(0, sources, features)}, 1);
  return out;
}

}  // namespace

PolicyNetImpl::PolicyNetImpl(const EncoderOptions& state, const EncoderOptions& goal,
                             int mlp_hidden, int actions, int slots) {
  state_encoder_ = register_module("state_encoder", GraphEncoder(with_edge_sums(state)));
  goal_encoder_ = register_module("goal_encoder", GraphEncoder(with_edge_sums(goal)));
  const int z = state_encoder_->output_size() + goal_encoder_->output_size();
  action_hidden_ = register_module("action_hidden", torch::nn::Linear(z, mlp_hidden));
  action_output_ = register_module("action_output", torch::nn::Linear(mlp_hidden, actions));
  // Each node's own inputs too: the encoders' attention averages a node with its neighbours, and
  // two blocks that differ only in which is on which would get nearly equal embeddings.
  const int own = with_edge_sums(state).node_features + with_edge_sums(goal).node_features;
  argument_hidden_ = register_module(
      "argument_hidden", torch::nn::Linear(own + state.hidden + goal.hidden + z, mlp_hidden));
  argument_output_ = register_module("argument_output", torch::nn::Linear(mlp_hidden, slots));
}

PolicyNetImpl::Output PolicyNetImpl::forward(const BatchTensors& state_batch,
                                             const BatchTensors& goal_batch) {
  const BatchTensors state = with_edge_sums(state_batch);
  const BatchTensors goal = with_edge_sums(goal_batch);
  const torch::Tensor hs = state_encoder_->node_embeddings(state);
  const torch::Tensor hg = goal_encoder_->node_embeddings(goal);
  const torch::Tensor z =
      torch::cat({state_encoder_->readout(state, hs), goal_encoder_->readout(goal, hg)}, 1);
  Output out;
  out.action_logits = action_output_->forward(torch::relu(action_hidden_->forward(z)));
  const torch::Tensor per_node =
      torch::cat({state.x, goal.x, hs, hg, z.index_select(0, state.graph_of_node)}, 1);
  out.argument_logits = argument_output_->forward(torch::relu(argument_hidden_->forward(per_node)));
  return out;
}

namespace {

// libtorch's warnings (e.g. that scatter_reduce is a beta API) go to the debug log, not stderr.
class DebugLogWarnings : public c10::WarningHandler {
 public:
  void process(const c10::SourceLocation& where, const std::string& message, bool) override {
    spdlog::debug("libtorch: {} ({}:{})", message, where.file, where.line);
  }
};

}  // namespace

void use_one_thread() {
  static std::once_flag once;
  std::call_once(once, [] {
    at::set_num_threads(1);
    // scatter_reduce warns once per process that it is a beta API. The handler is per thread, so
    // let the warning fire here, once, into the debug log, before any thread computes with it.
    static DebugLogWarnings warnings;
    const c10::Warning::WarningHandlerGuard guard(&warnings);
    const torch::Tensor index = torch::zeros({1, 1}, torch::kInt64);
    (void)torch::zeros({1, 1}).scatter_reduce(0, index, torch::ones({1, 1}), "amax", false);
  });
}

}  // namespace di::learning::nn

// GATConv against a hand-computed example, against finite differences (double precision), and the
// two batched forms against each other.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "learning/nn.h"

namespace di::learning::nn {
namespace {

void set(torch::Tensor& t, std::vector<double> values) {
  torch::NoGradGuard no_grad;
  t.copy_(torch::tensor(values, torch::kFloat64).view(t.sizes()));
}

// Two nodes, one edge 0 -> 1 with feature 1; one input and one output channel; two heads, the
// second with a negative destination attention so that its logit goes through LeakyReLU's slope.
TEST(GatConv, TwoNodeExampleByHand) {
  GatConvOptions o;
  o.in_channels = 1;
  o.out_channels = 1;
  o.heads = 2;
  o.edge_dim = 1;
  GatConv conv(o);
  conv->to(torch::kFloat64);
  set(conv->lin, {2, 2});
  set(conv->att_src, {1, 1});
  set(conv->att_dst, {1, -1});
  set(conv->lin_edge, {1, 1});
  set(conv->att_edge, {1, 1});
  set(conv->bias, {0.5, -0.5});
  const torch::Tensor x = torch::tensor({1.0, 2.0}, torch::kFloat64).view({2, 1});
  const torch::Tensor edge_index = torch::tensor({0, 1}, torch::kInt64).view({2, 1});
  const torch::Tensor edge_attr = torch::tensor({1.0}, torch::kFloat64).view({1, 1});
  const torch::Tensor out = conv->forward(x, edge_index, edge_attr);
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{2, 2}));
  // h = 2x = (2, 4) in both heads. Self-loops: node 0 has no incoming edge (loop feature 0),
  // node 1's loop feature is the mean of its incoming ones, 1.
  // Head 1: logits 0->1: 2 + 4 + 1 = 7, 1->1: 4 + 4 + 1 = 9; node 0 only attends to itself.
  const double a01 = 1.0 / (1.0 + std::exp(2.0));
  // Head 2: 0->1: LeakyReLU(2 - 4 + 1) = -0.2, 1->1: 4 - 4 + 1 = 1.
  const double b01 = std::exp(-0.2) / (std::exp(-0.2) + std::exp(1.0));
  EXPECT_NEAR(out[0][0].item<double>(), 2.0 + 0.5, 1e-12);
  EXPECT_NEAR(out[0][1].item<double>(), 2.0 - 0.5, 1e-12);
  EXPECT_NEAR(out[1][0].item<double>(), a01 * 2 + (1 - a01) * 4 + 0.5, 1e-12);
  EXPECT_NEAR(out[1][1].item<double>(), b01 * 2 + (1 - b01) * 4 - 0.5, 1e-12);

  // Averaged heads (the last layer's form): one bias, the mean of the heads.
  o.concat = false;
  GatConv mean(o);
  mean->to(torch::kFloat64);
  set(mean->lin, {2, 2});
  set(mean->att_src, {1, 1});
  set(mean->att_dst, {1, -1});
  set(mean->lin_edge, {1, 1});
  set(mean->att_edge, {1, 1});
  set(mean->bias, {0.25});
  const torch::Tensor m = mean->forward(x, edge_index, edge_attr);
  ASSERT_EQ(m.sizes(), (std::vector<int64_t>{2, 1}));
  EXPECT_NEAR(m[1][0].item<double>(),
              (a01 * 2 + (1 - a01) * 4 + b01 * 2 + (1 - b01) * 4) / 2 + 0.25, 1e-12);
}

TEST(GatConv, SelfLoopsInTheInputAreReplaced) {
  GatConvOptions o;
  o.in_channels = 3;
  o.out_channels = 2;
  o.heads = 2;
  o.edge_dim = 2;
  torch::manual_seed(3);
  GatConv conv(o);
  const torch::Tensor x = torch::randn({3, 3});
  const torch::Tensor plain = torch::tensor({0, 1, 1, 2}, torch::kInt64).view({2, 2});
  const torch::Tensor plain_attr = torch::rand({2, 2});
  const torch::Tensor looped = torch::tensor({0, 1, 1, 1, 2, 1}, torch::kInt64).view({2, 3});
  const torch::Tensor looped_attr = torch::cat({plain_attr, torch::rand({1, 2})});
  EXPECT_TRUE(
      torch::allclose(conv->forward(x, plain, plain_attr), conv->forward(x, looped, looped_attr)));
}

// Central differences of a scalar function of `t` (double), entry by entry.
torch::Tensor numeric_gradient(const std::function<double()>& f, torch::Tensor t) {
  torch::NoGradGuard no_grad;
  torch::Tensor g = torch::zeros_like(t);
  auto flat = t.view({-1});
  auto gf = g.view({-1});
  const double eps = 1e-6;
  for (int64_t i = 0; i < flat.numel(); ++i) {
    const double v = flat[i].item<double>();
    flat[i] = v + eps;
    const double up = f();
    flat[i] = v - eps;
    const double down = f();
    flat[i] = v;
    gf[i] = (up - down) / (2 * eps);
  }
  return g;
}

// Autograd's gradient of `loss` with respect to each tensor of `checked` equals the central
// differences of it.
void expect_gradients_match(const std::function<torch::Tensor()>& loss,
                            std::vector<torch::Tensor> checked) {
  for (torch::Tensor& t : checked)
    t.set_requires_grad(true);
  loss().backward();
  for (torch::Tensor& t : checked) {
    const torch::Tensor analytic = t.grad().clone();
    const torch::Tensor numeric = numeric_gradient([&] { return loss().item<double>(); }, t);
    EXPECT_TRUE(torch::allclose(analytic, numeric, 1e-5, 1e-7)) << "analytic\n"
                                                                << analytic << "\nnumeric\n"
                                                                << numeric;
  }
}

struct RandomGraph {
  torch::Tensor x, edge_index, edge_attr;
};

RandomGraph random_graph(int64_t nodes, int64_t features, int64_t edge_features) {
  RandomGraph g;
  g.x = torch::randn({nodes, features}, torch::kFloat64);
  std::vector<int64_t> src, dst;
  for (int64_t i = 0; i < nodes; ++i)
    for (int64_t j = 0; j < nodes; ++j)
      if (i != j && (i + 2 * j) % 3 != 0) {
        src.push_back(i);
        dst.push_back(j);
      }
  std::vector<int64_t> index(src);
  index.insert(index.end(), dst.begin(), dst.end());
  g.edge_index = torch::tensor(index, torch::kInt64).view({2, static_cast<int64_t>(src.size())});
  g.edge_attr = torch::rand({static_cast<int64_t>(src.size()), edge_features}, torch::kFloat64);
  return g;
}

TEST(GatConv, GradientsMatchFiniteDifferences) {
  torch::manual_seed(7);
  GatConvOptions o;
  o.in_channels = 3;
  o.out_channels = 2;
  o.heads = 3;
  o.edge_dim = 2;
  GatConv conv(o);
  conv->to(torch::kFloat64);
  RandomGraph g = random_graph(4, 3, 2);
  const torch::Tensor weights = torch::randn({4, 6}, torch::kFloat64);
  std::vector<torch::Tensor> checked = conv->parameters();
  checked.push_back(g.x);
  checked.push_back(g.edge_attr);
  expect_gradients_match(
      [&] { return (conv->forward(g.x, g.edge_index, g.edge_attr) * weights).sum(); }, checked);
}

TEST(GraphEncoder, GradientsMatchFiniteDifferencesThroughTheReadout) {
  torch::manual_seed(11);
  EncoderOptions o;
  o.node_features = 3;
  o.edge_features = 2;
  o.hidden = 3;
  o.heads = 2;
  o.layers = 2;
  GraphEncoder encoder(o);
  encoder->to(torch::kFloat64);
  // Two graphs of 3 and 2 nodes in one batch.
  RandomGraph a = random_graph(3, 3, 2);
  RandomGraph b = random_graph(2, 3, 2);
  BatchTensors t;
  t.x = torch::cat({a.x, b.x});
  std::tie(t.edge_index, t.edge_attr) = with_self_loops(
      torch::cat({a.edge_index, b.edge_index + 3}, 1), torch::cat({a.edge_attr, b.edge_attr}), 5);
  t.graph_of_node = torch::tensor({0, 0, 0, 1, 1}, torch::kInt64);
  t.readout_slot = torch::tensor({0, 1, 2, 3, 4}, torch::kInt64);
  t.graphs = 2;
  t.max_nodes = 3;
  const torch::Tensor weights = torch::randn({2, 6}, torch::kFloat64);
  std::vector<torch::Tensor> checked = encoder->parameters();
  checked.push_back(t.x);
  expect_gradients_match([&] { return (encoder->forward(t) * weights).sum(); }, checked);
}

TEST(GatConv, DenseAndSparseFormsAgree) {
  torch::manual_seed(5);
  GatConvOptions o;
  o.in_channels = 4;
  o.out_channels = 3;
  o.heads = 2;
  o.edge_dim = 2;
  GatConv conv(o);
  conv->to(torch::kFloat64);
  // Graphs of 4 and 2 nodes; the second is padded to 4 in the dense form.
  RandomGraph a = random_graph(4, 4, 2);
  RandomGraph b = random_graph(2, 4, 2);
  const torch::Tensor sparse =
      conv->forward(torch::cat({a.x, b.x}), torch::cat({a.edge_index, b.edge_index + 4}, 1),
                    torch::cat({a.edge_attr, b.edge_attr}));
  torch::Tensor x = torch::zeros({2, 4, 4}, torch::kFloat64);
  torch::Tensor adjacency = torch::zeros({2, 4, 4}, torch::kBool);
  torch::Tensor attr = torch::zeros({2, 4, 4, 2}, torch::kFloat64);
  x[0] = a.x;
  x[1].narrow(0, 0, 2).copy_(b.x);
  for (auto [g, graph] : {std::pair{0, &a}, std::pair{1, &b}}) {
    for (int64_t e = 0; e < graph->edge_index.size(1); ++e) {
      const int64_t j = graph->edge_index[0][e].item<int64_t>();
      const int64_t i = graph->edge_index[1][e].item<int64_t>();
      adjacency[g][i][j] = true;
      attr[g][i][j] = graph->edge_attr[e];
    }
  }
  const torch::Tensor dense = conv->forward_dense(x, adjacency, attr);
  EXPECT_TRUE(torch::allclose(dense[0], sparse.narrow(0, 0, 4), 1e-9, 1e-12));
  EXPECT_TRUE(torch::allclose(dense[1].narrow(0, 0, 2), sparse.narrow(0, 4, 2), 1e-9, 1e-12));
}

TEST(GatConv, DropoutActsOnlyInTraining) {
  torch::manual_seed(2);
  GatConvOptions o;
  o.in_channels = 3;
  o.out_channels = 4;
  o.heads = 2;
  o.edge_dim = 2;
  o.dropout = 0.5;
  GatConv conv(o);
  conv->to(torch::kFloat64);
  RandomGraph g = random_graph(5, 3, 2);
  conv->eval();
  const torch::Tensor a = conv->forward(g.x, g.edge_index, g.edge_attr);
  const torch::Tensor b = conv->forward(g.x, g.edge_index, g.edge_attr);
  EXPECT_TRUE(torch::equal(a, b));
  conv->train();
  const torch::Tensor c = conv->forward(g.x, g.edge_index, g.edge_attr);
  EXPECT_FALSE(torch::allclose(a, c));
}

}  // namespace
}  // namespace di::learning::nn
namespace di::learning::nn {
namespace {

// Two nodes alike in the state, told apart only by the goal's edge between them (which is on
// which): the argument heads must see the difference.
TEST(PolicyNet, ArgumentHeadsTellNodesApartByTheirOwnGoalEdges) {
  torch::manual_seed(3);
  EncoderOptions e;
  e.node_features = 3;
  e.edge_features = 2;
  e.hidden = 4;
  e.heads = 2;
  e.layers = 2;
  PolicyNet net(e, e, 8, 3, 2);
  GraphBatch state;
  state.graphs = 1;
  state.nodes = 2;
  state.node_feature_count = 3;
  state.edge_feature_count = 2;
  state.node_features = {1, 0, 0, 1, 0, 0};
  state.graph_of_node = {0, 0};
  state.offsets = {0, 2};
  GraphBatch goal = state;
  goal.sources = {0, 1};
  goal.targets = {1, 0};
  goal.edge_features = {0, 1, 1, 0};
  const auto out = net->forward(to_tensors(state), to_tensors(goal));
  ASSERT_EQ(out.action_logits.sizes(), (std::vector<int64_t>{1, 3}));
  ASSERT_EQ(out.argument_logits.sizes(), (std::vector<int64_t>{2, 2}));
  const double gap = (out.argument_logits[0] - out.argument_logits[1]).abs().max().item<double>();
  EXPECT_GT(gap, 1e-3);
}

}  // namespace
}  // namespace di::learning::nn

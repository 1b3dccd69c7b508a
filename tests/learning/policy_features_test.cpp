#include "learning/policy_features.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::learning {
namespace {

struct State {
  tamp::TampProblem problem;
  tamp::LogicalState logical;
  std::vector<ObjectState> continuous;
};

State stacking_state(int objects, std::uint64_t seed) {
  State s{tasks::generate("stacking", objects, seed), {}, {}};
  const auto& v = tamp::Vocabulary::standard();
  s.logical = v.abstract(s.problem.scene, s.problem.objects);
  for (const auto& o : s.problem.objects)
    s.continuous.push_back(object_state(s.problem.scene, o));
  return s;
}

const FeatureLayout& logical_layout() {
  static const FeatureLayout layout(tamp::Vocabulary::standard().signature());
  return layout;
}

TEST(PolicyFeatures, LayoutsNameEveryColumn) {
  const PolicyLayout logical(logical_layout(), PolicyFeatures::kLogical);
  const PolicyLayout continuous(logical_layout(), PolicyFeatures::kContinuous);
  const PolicyLayout hybrid(logical_layout(), PolicyFeatures::kHybrid);
  EXPECT_EQ(logical.node_feature_names(), logical_layout().node_feature_names());
  const int own = 3 + 4 + 3 + static_cast<int>(std::size(kContinuousProperties)) + 1;
  EXPECT_EQ(continuous.node_features(), own);
  EXPECT_EQ(continuous.edge_features(), 3);
  EXPECT_EQ(hybrid.node_features(), logical_layout().node_features() + own);
  EXPECT_EQ(hybrid.edge_features(), logical_layout().edge_features() + 3);
  EXPECT_EQ(parse_policy_features("hybrid"), PolicyFeatures::kHybrid);
  EXPECT_THROW(parse_policy_features("visual"), InputError);
}

TEST(PolicyFeatures, ContinuousGraphsConnectEveryPairWithTheRelativePosition) {
  const State s = stacking_state(3, 4);
  const PolicyLayout layout(logical_layout(), PolicyFeatures::kContinuous);
  const SceneGraph g = policy_state_graph(layout, s.problem.objects, s.logical, s.continuous);
  const int n = static_cast<int>(s.problem.objects.size());
  ASSERT_EQ(g.nodes, n);
  ASSERT_EQ(g.edges(), n * (n - 1));
  ASSERT_EQ(g.node_features.size(), static_cast<std::size_t>(n * layout.node_features()));
  ASSERT_EQ(g.edge_features.size(), static_cast<std::size_t>(g.edges() * 3));
  const auto width = static_cast<std::size_t>(layout.node_features());
  for (int e = 0; e < g.edges(); ++e) {
    if (e > 0) {
      EXPECT_LT(std::make_pair(g.sources[e - 1], g.targets[e - 1]),
                std::make_pair(g.sources[e], g.targets[e]));
    }
    const auto u = static_cast<std::size_t>(g.sources[e]);
    const auto v = static_cast<std::size_t>(g.targets[e]);
    EXPECT_NE(u, v);
    for (std::size_t k = 0; k < 3; ++k) {
      const float expected = g.node_features[v * width + k] - g.node_features[u * width + k];
      EXPECT_NEAR(g.edge_features[static_cast<std::size_t>(e) * 3 + k], expected, 1e-6);
    }
  }
  for (std::size_t i = 0; i < s.continuous.size(); ++i) {
    EXPECT_FLOAT_EQ(g.node_features[i * width + 0],
                    static_cast<float>(s.continuous[i].position[0]));
    EXPECT_EQ(g.node_features[i * width + width - 1], s.continuous[i].fixture ? 1.0f : 0.0f);
  }
}

TEST(PolicyFeatures, HybridGraphsKeepTheLogicalFeaturesAndEdgeBits) {
  const State s = stacking_state(4, 7);
  const PolicyLayout layout(logical_layout(), PolicyFeatures::kHybrid);
  const SceneGraph logical = scene_graph(logical_layout(), s.problem.objects, s.logical);
  const SceneGraph g = policy_state_graph(layout, s.problem.objects, s.logical, s.continuous);
  const auto width = static_cast<std::size_t>(layout.node_features());
  const auto lw = static_cast<std::size_t>(logical_layout().node_features());
  for (std::size_t i = 0; i < static_cast<std::size_t>(g.nodes); ++i)
    for (std::size_t k = 0; k < lw; ++k)
      EXPECT_EQ(g.node_features[i * width + k], logical.node_features[i * lw + k]);
  ASSERT_GT(logical.edges(), 0) << "a stacking scene has some binary atom";
  const auto ew = static_cast<std::size_t>(layout.edge_features());
  const auto lew = static_cast<std::size_t>(logical_layout().edge_features());
  for (int le = 0; le < logical.edges(); ++le) {
    int e = 0;
    while (g.sources[e] != logical.sources[le] || g.targets[e] != logical.targets[le])
      ++e;
    for (std::size_t k = 0; k < lew; ++k)
      EXPECT_EQ(g.edge_features[static_cast<std::size_t>(e) * ew + k],
                logical.edge_features[static_cast<std::size_t>(le) * lew + k]);
  }
}

TEST(PolicyFeatures, ContinuousStatesMustMatchTheObjects) {
  State s = stacking_state(3, 1);
  const PolicyLayout layout(logical_layout(), PolicyFeatures::kContinuous);
  std::swap(s.continuous[0], s.continuous[1]);
  EXPECT_THROW(policy_state_graph(layout, s.problem.objects, s.logical, s.continuous), InputError);
  s.continuous.pop_back();
  EXPECT_THROW(policy_state_graph(layout, s.problem.objects, s.logical, s.continuous), InputError);
}

}  // namespace
}  // namespace di::learning

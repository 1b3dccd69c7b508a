#include "learning/scene_graph.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.h"
#include "tamp/vocabulary.h"
#include "tests/learning/learning_support.h"

namespace di::learning {
namespace {

using testing::standard;

using tamp::NamedAtom;

int column(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return static_cast<int>(it - names.begin());
}

float feature(const SceneGraph& g, const FeatureLayout& layout, int node, const std::string& name) {
  return g.node_features[static_cast<std::size_t>(node * layout.node_features() +
                                                  column(layout.node_feature_names(), name))];
}

TEST(FeatureLayout, ComesFromTheSignatureInItsOrder) {
  const FeatureLayout layout(standard());
  const tamp::Signature& sig = standard();
  // Every type, every unary and nullary predicate as a node column; every predicate of arity >= 2
  // as an edge column.
  int unary = 0, nullary = 0, edges = 0;
  for (const auto& p : sig.predicates) {
    unary += p.parameter_types.size() == 1;
    nullary += p.parameter_types.empty();
    edges += p.parameter_types.size() >= 2;
  }
  EXPECT_EQ(layout.node_features(), static_cast<int>(sig.types.types.size()) + unary + nullary);
  EXPECT_EQ(layout.edge_features(), 2 * edges);  // each edge predicate and its inverse
  EXPECT_EQ(layout.node_feature_names().front(), "type:object");
  EXPECT_EQ(layout.edge_feature_names().front(), "edge:on");
  EXPECT_EQ(layout.node_column(*sig.find_predicate("hand-empty")),
            column(layout.node_feature_names(), "global:hand-empty"));
  EXPECT_EQ(layout.edge_column(*sig.find_predicate("clear")), -1);
  EXPECT_EQ(layout.inverse_column(*sig.find_predicate("on")),
            column(layout.edge_feature_names(), "inverse:on"));
}

TEST(FeatureLayout, AnotherPredicateChangesOnlyTheLayout) {
  tamp::Signature sig = standard();
  const FeatureLayout before(sig);
  sig.predicates.push_back({"glued", {"item"}});
  sig.predicates.push_back({"between", {"item", "item", "item"}});
  const FeatureLayout after(sig);
  EXPECT_EQ(after.node_features(), before.node_features() + 1);
  EXPECT_EQ(after.edge_features(), before.edge_features() + 2);
  EXPECT_NE(after.node_feature_names(), before.node_feature_names());
}

TEST(SceneGraph, HandBuiltState) {
  const FeatureLayout layout(standard());
  const std::vector<tamp::ObjectDecl> objects{{"b0", "block"}, {"b1", "block"}, {"sink", "sink"}};
  const tamp::LogicalState state{NamedAtom{"on", {"b1", "b0"}}, NamedAtom{"smaller", {"b1", "b0"}},
                                 NamedAtom{"clear", {"b1"}},    NamedAtom{"on-table", {"b0"}},
                                 NamedAtom{"hand-empty", {}},   NamedAtom{"in", {"b0", "sink"}},
                                 NamedAtom{"clear", {"sink"}}};
  const SceneGraph g = scene_graph(layout, objects, state);
  ASSERT_EQ(g.nodes, 3);
  ASSERT_EQ(g.node_features.size(), static_cast<std::size_t>(3 * layout.node_features()));
  // Types, one-hot.
  EXPECT_EQ(feature(g, layout, 0, "type:block"), 1.0f);
  EXPECT_EQ(feature(g, layout, 0, "type:sink"), 0.0f);
  EXPECT_EQ(feature(g, layout, 0, "type:item"), 0.0f);  // the declared type only
  EXPECT_EQ(feature(g, layout, 2, "type:sink"), 1.0f);
  // Unary atoms on their node only.
  EXPECT_EQ(feature(g, layout, 1, "unary:clear"), 1.0f);
  EXPECT_EQ(feature(g, layout, 0, "unary:clear"), 0.0f);
  EXPECT_EQ(feature(g, layout, 2, "unary:clear"), 1.0f);
  EXPECT_EQ(feature(g, layout, 0, "unary:on-table"), 1.0f);
  EXPECT_EQ(feature(g, layout, 1, "unary:on-table"), 0.0f);
  // The nullary atom on every node.
  for (int v = 0; v < 3; ++v)
    EXPECT_EQ(feature(g, layout, v, "global:hand-empty"), 1.0f);
  // Edges: b1 -> b0 with both "on" and "smaller" (one edge, two ones), b0 -> sink with "in", and
  // the inverse of each.
  ASSERT_EQ(g.edges(), 4);
  EXPECT_EQ(g.sources, (std::vector<int>{0, 0, 1, 2}));
  EXPECT_EQ(g.targets, (std::vector<int>{1, 2, 0, 0}));
  const int ef = layout.edge_features();
  auto edge = [&](int e, const std::string& name) {
    return g.edge_features[static_cast<std::size_t>(e * ef +
                                                    column(layout.edge_feature_names(), name))];
  };
  EXPECT_EQ(edge(0, "inverse:on"), 1.0f);
  EXPECT_EQ(edge(0, "inverse:smaller"), 1.0f);
  EXPECT_EQ(edge(0, "edge:on"), 0.0f);
  EXPECT_EQ(edge(1, "edge:in"), 1.0f);
  EXPECT_EQ(edge(1, "edge:on"), 0.0f);
  EXPECT_EQ(edge(2, "edge:on"), 1.0f);
  EXPECT_EQ(edge(2, "edge:smaller"), 1.0f);
  EXPECT_EQ(edge(2, "edge:in"), 0.0f);
  EXPECT_EQ(edge(3, "inverse:in"), 1.0f);
  EXPECT_EQ(std::count(g.edge_features.begin(), g.edge_features.end(), 1.0f), 6);
}

TEST(SceneGraph, AtomsOfArityThreeArePairwiseEdgesSharingTheirFeature) {
  tamp::Signature sig = standard();
  sig.predicates.push_back({"between", {"item", "item", "item"}});
  const FeatureLayout layout(sig);
  const std::vector<tamp::ObjectDecl> objects{{"a", "block"}, {"b", "block"}, {"c", "block"}};
  const tamp::LogicalState state{NamedAtom{"between", {"b", "a", "c"}}};
  const SceneGraph g = scene_graph(layout, objects, state);
  // b->a, b->c, a->c (argument order) and their inverses, sorted by (source, target).
  EXPECT_EQ(g.sources, (std::vector<int>{0, 0, 1, 1, 2, 2}));
  EXPECT_EQ(g.targets, (std::vector<int>{1, 2, 0, 2, 0, 1}));
  const int forward = column(layout.edge_feature_names(), "edge:between");
  const int inverse = column(layout.edge_feature_names(), "inverse:between");
  const std::vector<int> expected{inverse, forward, forward, forward, inverse, inverse};
  for (int e = 0; e < 6; ++e) {
    for (int c = 0; c < layout.edge_features(); ++c)
      EXPECT_EQ(g.edge_features[static_cast<std::size_t>(e * layout.edge_features() + c)],
                c == expected[static_cast<std::size_t>(e)] ? 1.0f : 0.0f);
  }
}

TEST(SceneGraph, BadAtomsAreInputErrors) {
  const FeatureLayout layout(standard());
  const std::vector<tamp::ObjectDecl> objects{{"b0", "block"}};
  EXPECT_THROW(scene_graph(layout, objects, tamp::LogicalState{NamedAtom{"under", {"b0"}}}),
               InputError);
  EXPECT_THROW(scene_graph(layout, objects, tamp::LogicalState{NamedAtom{"clear", {"b9"}}}),
               InputError);
  EXPECT_THROW(scene_graph(layout, objects, tamp::LogicalState{NamedAtom{"clear", {}}}),
               InputError);
  const std::vector<tamp::ObjectDecl> untyped{{"x", "gizmo"}};
  EXPECT_THROW(scene_graph(layout, untyped, tamp::LogicalState{}), InputError);
}

TEST(SceneGraph, DemonstratedGoalIsWhatTheLastFrameAdded) {
  demo::LogicalTrajectory t;
  t.initial = {NamedAtom{"clear", {"b0"}}, NamedAtom{"clear", {"b1"}}, NamedAtom{"hand-empty", {}}};
  t.final = {NamedAtom{"clear", {"b1"}}, NamedAtom{"on", {"b1", "b0"}},
             NamedAtom{"hand-empty", {}}};
  EXPECT_EQ(demonstrated_goal(t), (tamp::LogicalState{NamedAtom{"on", {"b1", "b0"}}}));
}

TEST(GraphBatch, ConcatenatesAndRenumbers) {
  const FeatureLayout layout(standard());
  const std::vector<tamp::ObjectDecl> two{{"b0", "block"}, {"b1", "block"}};
  const SceneGraph a = scene_graph(layout, two, tamp::LogicalState{NamedAtom{"on", {"b1", "b0"}}});
  const std::vector<tamp::ObjectDecl> three{{"b0", "block"}, {"b1", "block"}, {"b2", "block"}};
  const SceneGraph b =
      scene_graph(layout, three, tamp::LogicalState{NamedAtom{"on", {"b0", "b2"}}});
  const std::vector<const SceneGraph*> graphs{&a, &b};
  const GraphBatch batched = batch(graphs, layout);
  EXPECT_EQ(batched.graphs, 2);
  EXPECT_EQ(batched.nodes, 5);
  EXPECT_EQ(batched.offsets, (std::vector<int>{0, 2, 5}));
  EXPECT_EQ(batched.graph_of_node, (std::vector<int>{0, 0, 1, 1, 1}));
  EXPECT_EQ(batched.sources, (std::vector<int>{0, 1, 2, 4}));
  EXPECT_EQ(batched.targets, (std::vector<int>{1, 0, 4, 2}));
  EXPECT_EQ(batched.node_features.size(), static_cast<std::size_t>(5 * layout.node_features()));
}

}  // namespace
}  // namespace di::learning

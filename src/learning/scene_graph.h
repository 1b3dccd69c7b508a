// Scene graphs of logical states (paper Section IV-A, Fig. 3): the input of the relevance
// estimators and of the behaviour-cloning policies.
//
// One node per object of the problem. A node's features are, in this order:
//   - its type, one-hot over every type of the signature's hierarchy (Signature::types order);
//   - one 0/1 bit per unary predicate of P (signature order): the atom p(node) is in the state;
//   - one 0/1 bit per nullary predicate of P (e.g. hand-empty), the same on every node: a fact
//     about the whole scene is seen by every node, so attention and readout can use it.
// A directed edge u → v for every ordered pair with some true atom among the "edge predicates":
// the binary predicates of P and those of arity ≥ 3. Its feature has one 0/1 bit per edge
// predicate (signature order); several true predicates between one pair share one edge. An atom
// of arity ≥ 3, p(a1 … ak), sets p's bit on the pairwise edges ai → aj for every i < j (argument
// order). Atoms naming an object outside the graph, or a predicate outside P, are refused.
//
// The layout is derived from the Signature alone, never written per task: adding a predicate to
// the vocabulary changes the layout and nothing else, and a model file records the layout's names
// so that it can refuse another vocabulary.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "demo/logical.h"
#include "tamp/signature.h"

namespace di::learning {

class FeatureLayout {
 public:
  explicit FeatureLayout(const tamp::Signature& signature);

  int node_features() const { return static_cast<int>(node_names_.size()); }
  int edge_features() const { return static_cast<int>(edge_names_.size()); }
  // Human-readable name of every feature column: "type:block", "unary:clear", "global:hand-empty",
  // "edge:on". Two layouts are the same iff these lists are.
  const std::vector<std::string>& node_feature_names() const { return node_names_; }
  const std::vector<std::string>& edge_feature_names() const { return edge_names_; }

  const tamp::Signature& signature() const { return signature_; }

  // Column of a type, of a unary or nullary predicate among the node features, and of an edge
  // predicate among the edge features; -1 when the predicate is not of that kind.
  int type_column(int type) const { return type; }
  int node_column(int predicate) const { return node_column_[static_cast<std::size_t>(predicate)]; }
  int edge_column(int predicate) const { return edge_column_[static_cast<std::size_t>(predicate)]; }

 private:
  tamp::Signature signature_;
  std::vector<std::string> node_names_;
  std::vector<std::string> edge_names_;
  std::vector<int> node_column_;  // per predicate
  std::vector<int> edge_column_;  // per predicate
};

struct SceneGraph {
  int nodes = 0;
  std::vector<float> node_features;  // nodes × layout.node_features(), row-major
  // Edges as PyTorch Geometric's edge_index: sources[e] → targets[e] (message from source to
  // target), no duplicates, no self-loops, sorted by (source, target).
  std::vector<int> sources;
  std::vector<int> targets;
  std::vector<float> edge_features;  // edges × layout.edge_features(), row-major

  int edges() const { return static_cast<int>(sources.size()); }
  bool operator==(const SceneGraph&) const = default;
};

// The graph of `state` (any set of true atoms: a full logical state, or only a goal's atoms) over
// `objects`, in the order given. Throws InputError naming the atom when a predicate is not in P,
// its arity is wrong, or an argument is not one of `objects`, and when an object's type is not in
// the hierarchy.
SceneGraph scene_graph(const FeatureLayout& layout, std::span<const demo::ObjectDecl> objects,
                       const demo::LogicalState& state);
SceneGraph scene_graph(const FeatureLayout& layout, std::span<const demo::ObjectDecl> objects,
                       std::span<const demo::NamedAtom> atoms);

// The goal a demonstration shows: the atoms true in its last frame that were false in its first.
// A demonstration carries no goal atoms; what it changed is the closest logical reading of what it
// was for (the estimators are trained on this view as well as on the problems' own goals).
demo::LogicalState demonstrated_goal(const demo::LogicalTrajectory& trajectory);

// Many graphs as one, the way PyTorch Geometric batches them: nodes concatenated (graph g's nodes
// at offsets[g] … offsets[g + 1] − 1), edges renumbered, `graph_of_node` naming each node's graph.
struct GraphBatch {
  int graphs = 0;
  int nodes = 0;
  std::vector<float> node_features;
  std::vector<int> sources;
  std::vector<int> targets;
  std::vector<float> edge_features;
  std::vector<int> graph_of_node;
  std::vector<int> offsets;  // graphs + 1 entries
};

GraphBatch batch(std::span<const SceneGraph* const> graphs, const FeatureLayout& layout);

}  // namespace di::learning

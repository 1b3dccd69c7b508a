// Scene graphs of logical states (paper Section IV-A, Fig. 3): the input of the relevance
// estimators and of the behaviour-cloning policies.
//
// One node per object of the problem. A node's features are, in this order:
//   - its type, one-hot over every type of the signature's hierarchy (Signature::types order);
//   - one 0/1 bit per unary predicate of P (signature order): the atom p(node) is in the state;
//   - one 0/1 bit per nullary predicate of P (e.g. hand-empty), the same on every node: a fact
//     about the whole scene is seen by every node, so attention and readout can use it.
// Edges come from the "edge predicates": the binary predicates of P and those of arity ≥ 3. A
// true atom p(u, v) sets p's bit on the directed edge u → v and p's inverse bit on v → u, so an
// edge's feature has two 0/1 bits per edge predicate (first every "p", then every "inverse p", in
// signature order) and several true predicates between one pair share one edge. An atom of arity
// ≥ 3, p(a1 … ak), does the same for every pair ai, aj with i < j (argument order). Atoms naming
// an object outside the graph, or a predicate outside P, are refused.
//
// Why both directions: with p(u, v) only as u → v, a place that many items are in (a bin with nine
// blocks in the goal) gathers nine messages and its own self-loop's share of the attention drops
// with their number, so the graph's readout drifts with the object count. Trained on 2–4 objects,
// estimators without the inverse edges read a 9-block table-cleaning goal as stacking (1 of 40
// fresh problems, for every training seed tried); with them, 0 of 720 (bench estimator, 2026-12).
// Messages then also reach the items from their places, as in relational GNNs (R-GCN's inverse
// relations).
//
// The layout is derived from the Signature alone, never written per task: adding a predicate to
// the vocabulary changes the layout and nothing else, and a model file records the layout's names
// so that it can refuse another vocabulary.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "demo/logical.h"
#include "learning/graph_batch.h"
#include "tamp/signature.h"

namespace di::learning {

class FeatureLayout {
 public:
  explicit FeatureLayout(const tamp::Signature& signature);

  int node_features() const { return static_cast<int>(node_names_.size()); }
  int edge_features() const { return static_cast<int>(edge_names_.size()); }
  // Human-readable name of every feature column: "type:block", "unary:clear", "global:hand-empty",
  // "edge:on", "inverse:on". Two layouts are the same iff these lists are.
  const std::vector<std::string>& node_feature_names() const { return node_names_; }
  const std::vector<std::string>& edge_feature_names() const { return edge_names_; }

  const tamp::Signature& signature() const { return signature_; }

  // Column of a type, of a unary or nullary predicate among the node features, and of an edge
  // predicate (and of its inverse) among the edge features; -1 when the predicate is not of that
  // kind.
  int type_column(int type) const { return type; }
  int node_column(int predicate) const { return node_column_[static_cast<std::size_t>(predicate)]; }
  int edge_column(int predicate) const { return edge_column_[static_cast<std::size_t>(predicate)]; }
  int inverse_column(int predicate) const {
    return inverse_column_[static_cast<std::size_t>(predicate)];
  }

 private:
  tamp::Signature signature_;
  std::vector<std::string> node_names_;
  std::vector<std::string> edge_names_;
  std::vector<int> node_column_;     // per predicate
  std::vector<int> edge_column_;     // per predicate
  std::vector<int> inverse_column_;  // per predicate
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

// batch() with the layout's feature counts.
GraphBatch batch(std::span<const SceneGraph* const> graphs, const FeatureLayout& layout);

}  // namespace di::learning

// Scene-graph data as plain arrays, and batches of them: what crosses from the learning layer to
// its libtorch backend (learning/backend.h). Only the standard library, so that both sides use it.
#pragma once

#include <span>
#include <vector>

namespace di::learning {

struct SceneGraph {
  int nodes = 0;
  std::vector<float> node_features;  // nodes × node feature count, row-major
  // Edges as PyTorch Geometric's edge_index: sources[e] → targets[e] (message from source to
  // target), no duplicates, no self-loops, sorted by (source, target).
  std::vector<int> sources;
  std::vector<int> targets;
  std::vector<float> edge_features;  // edges × edge feature count, row-major

  int edges() const { return static_cast<int>(sources.size()); }
  bool operator==(const SceneGraph&) const = default;
};

// Many graphs as one, the way PyTorch Geometric batches them: nodes concatenated (graph g's nodes
// at offsets[g] … offsets[g + 1] − 1), edges renumbered, `graph_of_node` naming each node's graph.
struct GraphBatch {
  int graphs = 0;
  int nodes = 0;
  int node_feature_count = 0;
  int edge_feature_count = 0;
  std::vector<float> node_features;
  std::vector<int> sources;
  std::vector<int> targets;
  std::vector<float> edge_features;
  std::vector<int> graph_of_node;
  std::vector<int> offsets;  // graphs + 1 entries
};

// Throws std::invalid_argument when a graph's arrays do not have the given feature counts.
GraphBatch batch(std::span<const SceneGraph* const> graphs, int node_features, int edge_features);

}  // namespace di::learning

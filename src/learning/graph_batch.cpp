#include "learning/graph_batch.h"

#include <stdexcept>

namespace di::learning {

GraphBatch batch(std::span<const SceneGraph* const> graphs, int node_features, int edge_features) {
  GraphBatch b;
  b.graphs = static_cast<int>(graphs.size());
  b.node_feature_count = node_features;
  b.edge_feature_count = edge_features;
  b.offsets.push_back(0);
  const auto nf = static_cast<std::size_t>(node_features);
  const auto ef = static_cast<std::size_t>(edge_features);
  for (int gi = 0; gi < b.graphs; ++gi) {
    const SceneGraph& g = *graphs[static_cast<std::size_t>(gi)];
    if (g.node_features.size() != static_cast<std::size_t>(g.nodes) * nf ||
        g.edge_features.size() != g.sources.size() * ef || g.sources.size() != g.targets.size())
      throw std::invalid_argument("scene graph batch: a graph has another feature layout");
    const int offset = b.nodes;
    b.node_features.insert(b.node_features.end(), g.node_features.begin(), g.node_features.end());
    for (int e = 0; e < g.edges(); ++e) {
      b.sources.push_back(g.sources[static_cast<std::size_t>(e)] + offset);
      b.targets.push_back(g.targets[static_cast<std::size_t>(e)] + offset);
    }
    b.edge_features.insert(b.edge_features.end(), g.edge_features.begin(), g.edge_features.end());
    b.graph_of_node.insert(b.graph_of_node.end(), static_cast<std::size_t>(g.nodes), gi);
    b.nodes += g.nodes;
    b.offsets.push_back(b.nodes);
  }
  return b;
}

}  // namespace di::learning

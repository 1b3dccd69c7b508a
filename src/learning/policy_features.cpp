#include "learning/policy_features.h"

#include <fmt/format.h>

#include <map>
#include <utility>

#include "core/enum_names.h"
#include "core/error.h"

namespace di::learning {

namespace {

constexpr EnumName<PolicyFeatures> kFeaturesNames[] = {{PolicyFeatures::kLogical, "logical"},
                                                       {PolicyFeatures::kContinuous, "continuous"},
                                                       {PolicyFeatures::kHybrid, "hybrid"}};

}  // namespace

std::string to_string(PolicyFeatures kind) {
  return std::string(enum_name<PolicyFeatures>(kFeaturesNames, kind));
}

PolicyFeatures parse_policy_features(std::string_view name) {
  return parse_enum<PolicyFeatures>(kFeaturesNames, name, "features");
}

PolicyLayout::PolicyLayout(const FeatureLayout& logical, PolicyFeatures kind)
    : logical_(logical), kind_(kind) {
  if (kind != PolicyFeatures::kContinuous) {
    node_names_ = logical.node_feature_names();
    edge_names_ = logical.edge_feature_names();
  }
  if (kind == PolicyFeatures::kLogical)
    return;
  for (const char* axis : {"x", "y", "z"})
    node_names_.push_back(fmt::format("position:{}", axis));
  for (const char* axis : {"w", "x", "y", "z"})
    node_names_.push_back(fmt::format("orientation:{}", axis));
  for (const char* axis : {"x", "y", "z"})
    node_names_.push_back(fmt::format("size:{}", axis));
  for (std::string_view property : kContinuousProperties)
    node_names_.push_back(fmt::format("property:{}", property));
  node_names_.push_back("fixture");
  for (const char* axis : {"x", "y", "z"})
    edge_names_.push_back(fmt::format("relative:{}", axis));
}

SceneGraph policy_state_graph(const PolicyLayout& layout, std::span<const tamp::ObjectDecl> objects,
                              const tamp::LogicalState& state,
                              std::span<const ObjectState> continuous) {
  if (layout.kind() == PolicyFeatures::kLogical)
    return scene_graph(layout.logical(), objects, state);
  if (continuous.size() != objects.size())
    throw InputError(
        fmt::format("{} continuous states for {} objects", continuous.size(), objects.size()));
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (continuous[i].name != objects[i].name)
      throw InputError(fmt::format("continuous state {} is of '{}', not of object '{}'", i,
                                   continuous[i].name, objects[i].name));
  }
  const bool hybrid = layout.kind() == PolicyFeatures::kHybrid;
  const SceneGraph logical = hybrid ? scene_graph(layout.logical(), objects, state) : SceneGraph{};
  const auto logical_nodes =
      hybrid ? static_cast<std::size_t>(layout.logical().node_features()) : 0;
  const auto logical_edges =
      hybrid ? static_cast<std::size_t>(layout.logical().edge_features()) : 0;

  SceneGraph g;
  g.nodes = static_cast<int>(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const ObjectState& o = continuous[i];
    g.node_features.insert(
        g.node_features.end(),
        logical.node_features.begin() + static_cast<std::ptrdiff_t>(i * logical_nodes),
        logical.node_features.begin() + static_cast<std::ptrdiff_t>((i + 1) * logical_nodes));
    for (double v : o.position)
      g.node_features.push_back(static_cast<float>(v));
    for (double v : o.orientation)
      g.node_features.push_back(static_cast<float>(v));
    for (double v : o.size)
      g.node_features.push_back(static_cast<float>(v));
    for (std::string_view property : kContinuousProperties) {
      const auto it = o.properties.find(std::string(property));
      g.node_features.push_back(it == o.properties.end() ? 0.0f : static_cast<float>(it->second));
    }
    g.node_features.push_back(o.fixture ? 1.0f : 0.0f);
  }
  std::map<std::pair<int, int>, std::size_t> logical_edge;
  for (std::size_t e = 0; e < logical.sources.size(); ++e)
    logical_edge[{logical.sources[e], logical.targets[e]}] = e;
  for (int u = 0; u < g.nodes; ++u) {
    for (int v = 0; v < g.nodes; ++v) {
      if (u == v)
        continue;
      g.sources.push_back(u);
      g.targets.push_back(v);
      if (hybrid) {
        const auto it = logical_edge.find({u, v});
        for (std::size_t k = 0; k < logical_edges; ++k)
          g.edge_features.push_back(it == logical_edge.end()
                                        ? 0.0f
                                        : logical.edge_features[it->second * logical_edges + k]);
      }
      const auto& pu = continuous[static_cast<std::size_t>(u)].position;
      const auto& pv = continuous[static_cast<std::size_t>(v)].position;
      for (std::size_t k = 0; k < 3; ++k)
        g.edge_features.push_back(static_cast<float>(pv[k] - pu[k]));
    }
  }
  return g;
}

}  // namespace di::learning

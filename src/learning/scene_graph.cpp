#include "learning/scene_graph.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <unordered_map>
#include <utility>

#include "core/error.h"

namespace di::learning {

FeatureLayout::FeatureLayout(const tamp::Signature& signature) : signature_(signature) {
  for (const pddl::Type& t : signature_.types.types)
    node_names_.push_back("type:" + t.name);
  const std::size_t n = signature_.predicates.size();
  node_column_.assign(n, -1);
  edge_column_.assign(n, -1);
  inverse_column_.assign(n, -1);
  for (std::size_t p = 0; p < n; ++p) {
    if (signature_.predicates[p].parameter_types.size() == 1) {
      node_column_[p] = static_cast<int>(node_names_.size());
      node_names_.push_back("unary:" + signature_.predicates[p].name);
    }
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (signature_.predicates[p].parameter_types.empty()) {
      node_column_[p] = static_cast<int>(node_names_.size());
      node_names_.push_back("global:" + signature_.predicates[p].name);
    }
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (signature_.predicates[p].parameter_types.size() >= 2) {
      edge_column_[p] = static_cast<int>(edge_names_.size());
      edge_names_.push_back("edge:" + signature_.predicates[p].name);
    }
  }
  for (std::size_t p = 0; p < n; ++p) {
    if (edge_column_[p] >= 0) {
      inverse_column_[p] = static_cast<int>(edge_names_.size());
      edge_names_.push_back("inverse:" + signature_.predicates[p].name);
    }
  }
}

namespace {

std::string atom_text(const demo::NamedAtom& atom) {
  return atom.args.empty() ? fmt::format("({})", atom.predicate)
                           : fmt::format("({} {})", atom.predicate, fmt::join(atom.args, " "));
}

template <typename Atoms>
SceneGraph build(const FeatureLayout& layout, std::span<const demo::ObjectDecl> objects,
                 const Atoms& atoms) {
  const tamp::Signature& sig = layout.signature();
  const int features = layout.node_features();
  const int edge_features = layout.edge_features();
  SceneGraph g;
  g.nodes = static_cast<int>(objects.size());
  g.node_features.assign(static_cast<std::size_t>(g.nodes * features), 0.0f);
  std::unordered_map<std::string, int> node_of;
  for (int i = 0; i < g.nodes; ++i) {
    const demo::ObjectDecl& o = objects[static_cast<std::size_t>(i)];
    const auto type = sig.types.find_type(o.type);
    if (!type)
      throw InputError(
          fmt::format("scene graph: object '{}' has type '{}', which is not in the "
                      "vocabulary's hierarchy",
                      o.name, o.type));
    if (!node_of.emplace(o.name, i).second)
      throw InputError(fmt::format("scene graph: object '{}' is declared twice", o.name));
    g.node_features[static_cast<std::size_t>(i * features + layout.type_column(*type))] = 1.0f;
  }
  auto node = [&](const std::string& name, const demo::NamedAtom& atom) {
    const auto it = node_of.find(name);
    if (it == node_of.end())
      throw InputError(
          fmt::format("scene graph: atom {} names '{}', which is not an object of "
                      "the problem",
                      atom_text(atom), name));
    return it->second;
  };
  std::map<std::pair<int, int>, std::vector<float>> edges;  // ordered: sorted edge lists
  auto set_edge = [&](int u, int v, int column) {
    if (u == v)
      return;  // self-relations carry no pairwise information; GATConv adds its own loops
    auto [it, fresh] = edges.try_emplace({u, v});
    if (fresh)
      it->second.assign(static_cast<std::size_t>(edge_features), 0.0f);
    it->second[static_cast<std::size_t>(column)] = 1.0f;
  };
  bool any_global = false;
  std::vector<int> global_columns;
  for (const demo::NamedAtom& atom : atoms) {
    const auto p = sig.find_predicate(atom.predicate);
    if (!p)
      throw InputError(
          fmt::format("scene graph: atom {}: '{}' is not a predicate of the vocabulary",
                      atom_text(atom), atom.predicate));
    const std::size_t arity = sig.predicates[static_cast<std::size_t>(*p)].parameter_types.size();
    if (atom.args.size() != arity)
      throw InputError(fmt::format("scene graph: atom {}: '{}' takes {} arguments, not {}",
                                   atom_text(atom), atom.predicate, arity, atom.args.size()));
    if (arity == 0) {
      any_global = true;
      global_columns.push_back(layout.node_column(*p));
    } else if (arity == 1) {
      const int u = node(atom.args[0], atom);
      g.node_features[static_cast<std::size_t>(u * features + layout.node_column(*p))] = 1.0f;
    } else {
      std::vector<int> nodes;
      for (const std::string& a : atom.args)
        nodes.push_back(node(a, atom));
      for (std::size_t i = 0; i < nodes.size(); ++i)
        for (std::size_t j = i + 1; j < nodes.size(); ++j) {
          set_edge(nodes[i], nodes[j], layout.edge_column(*p));
          set_edge(nodes[j], nodes[i], layout.inverse_column(*p));
        }
    }
  }
  if (any_global) {
    for (int i = 0; i < g.nodes; ++i)
      for (int c : global_columns)
        g.node_features[static_cast<std::size_t>(i * features + c)] = 1.0f;
  }
  for (const auto& [uv, feature] : edges) {
    g.sources.push_back(uv.first);
    g.targets.push_back(uv.second);
    g.edge_features.insert(g.edge_features.end(), feature.begin(), feature.end());
  }
  return g;
}

}  // namespace

SceneGraph scene_graph(const FeatureLayout& layout, std::span<const demo::ObjectDecl> objects,
                       const demo::LogicalState& state) {
  return build(layout, objects, state);
}

SceneGraph scene_graph(const FeatureLayout& layout, std::span<const demo::ObjectDecl> objects,
                       std::span<const demo::NamedAtom> atoms) {
  return build(layout, objects, atoms);
}

demo::LogicalState demonstrated_goal(const demo::LogicalTrajectory& trajectory) {
  demo::LogicalState goal;
  std::set_difference(trajectory.final.begin(), trajectory.final.end(), trajectory.initial.begin(),
                      trajectory.initial.end(), std::inserter(goal, goal.end()));
  return goal;
}

GraphBatch batch(std::span<const SceneGraph* const> graphs, const FeatureLayout& layout) {
  return batch(graphs, layout.node_features(), layout.edge_features());
}

}  // namespace di::learning

// The state graphs of the behaviour-cloning policies (issue 13), of three kinds:
//   - logical: the estimators' scene graph of the logical state (learning/scene_graph.h);
//   - continuous: per object only its continuous state: position (3), orientation quaternion
//     w, x, y, z (4), full size (3), each property of kContinuousProperties (0 when the object has
//     none), and 1 for a fixture; an edge in each direction between every two objects, its feature
//     the relative position of the target from the source (3);
//   - hybrid: the logical node features followed by the continuous ones; an edge in each direction
//     between every two objects, its feature the logical edge bits (0 where no binary atom holds)
//     followed by the relative position.
// The goal always enters as its logical graph. Layouts, like the estimators', come from the
// Signature alone, and name every column so that a policy file can refuse another layout.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "learning/dataset.h"
#include "learning/graph_batch.h"
#include "learning/scene_graph.h"

namespace di::learning {

// The continuous properties of scene objects the continuous features read, in column order: those
// the vocabulary's classifiers threshold (tamp/vocabulary.h).
inline constexpr std::string_view kContinuousProperties[] = {
    "dirt", "doneness", "label", "mass", "paint", "temperature", "wetness"};

enum class PolicyFeatures { kLogical, kContinuous, kHybrid };
std::string to_string(PolicyFeatures kind);
// "logical", "continuous" or "hybrid"; throws InputError otherwise.
PolicyFeatures parse_policy_features(std::string_view name);

class PolicyLayout {
 public:
  PolicyLayout(const FeatureLayout& logical, PolicyFeatures kind);
  PolicyFeatures kind() const { return kind_; }
  const FeatureLayout& logical() const { return logical_; }
  int node_features() const { return static_cast<int>(node_names_.size()); }
  int edge_features() const { return static_cast<int>(edge_names_.size()); }
  const std::vector<std::string>& node_feature_names() const { return node_names_; }
  const std::vector<std::string>& edge_feature_names() const { return edge_names_; }

 private:
  FeatureLayout logical_;
  PolicyFeatures kind_;
  std::vector<std::string> node_names_;
  std::vector<std::string> edge_names_;
};

// The graph of one state: `objects` (the problem's, in order), the logical `state` over P, and
// `continuous` (one ObjectState per object, same order; unused by the logical kind). Throws
// InputError when `continuous` does not match `objects` by name, or as scene_graph() does.
SceneGraph policy_state_graph(const PolicyLayout& layout, std::span<const tamp::ObjectDecl> objects,
                              const tamp::LogicalState& state,
                              std::span<const ObjectState> continuous);

}  // namespace di::learning

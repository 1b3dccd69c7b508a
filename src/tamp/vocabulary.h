// The vocabulary every task draws from: the full predicate set P, each predicate with a classifier
// over the continuous scene, and the full action set A, each action with a skill built on the
// robot-world skills. Scene objects (bodies and fixtures) are named by their scene names and typed
// by the one type hierarchy of Signature::types:
//
//   object > item  > block, food, disc, pen        (movable bodies)
//   object > place > zone, sink, stove, bin, plate, peg   (fixtures)
//
// Classifiers read only the scene (poses, properties, the gripper and what it holds), so that a
// frame of a real pose track, turned into a scene, abstracts the same way as a simulated one.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "motion/skills.h"
#include "tamp/logical_state.h"
#include "tamp/signature.h"
#include "tamp/slack.h"
#include "world/scene.h"

namespace di::tamp {

// Thresholds of the property classifiers (properties absent from a body count as 0).
inline constexpr double kCleanDirt = 0.1;        // clean: dirt below
inline constexpr double kCookedDoneness = 0.9;   // cooked: doneness at least
inline constexpr double kHotTemperature = 45.0;  // hot: temperature above (degrees C)
inline constexpr double kWetWetness = 0.5;
inline constexpr double kPaintedPaint = 0.5;
inline constexpr double kLabeledLabel = 0.5;
inline constexpr double kHeavyMass = 0.3;        // kg
inline constexpr double kRestTolerance = 0.006;  // metres between a bottom and its support
inline constexpr double kNearDistance = 0.12;    // centre distance in the table plane

// A scene object a predicate or action argument refers to.
struct ObjectRef {
  bool fixture = false;
  int index = -1;  // into Scene::bodies or Scene::fixtures
};

// A ground atom of P over scene objects: the predicate (into Signature::predicates), its resolved
// arguments and its name.
struct GroundAtom {
  int predicate = 0;
  std::vector<ObjectRef> args;
  NamedAtom atom;
};

using Classifier =
    std::function<bool(const world::Scene&, std::span<const ObjectRef>, const Slack&)>;

// A predicate of P with its classifier.
struct PredicateDefinition {
  ElementSignature signature;  // name and parameter types (of VocabularyDefinition::types)
  Classifier classifier;
};

// An action of A with its skill. The skill takes the action's arguments (object names) and runs
// as given: the standard skills begin with the checks their declaration makes (arity, a body for
// each item-typed argument, the hand requirement), another skill makes its own.
struct ActionDefinition {
  ActionDeclaration declaration;
  motion::SkillFunction skill;
};

// What a vocabulary is made of: the type hierarchy (a domain holding only types, as
// Signature::types), the predicates with their classifiers and the actions with their skills, in
// signature order.
struct VocabularyDefinition {
  pddl::Domain types;
  std::vector<PredicateDefinition> predicates;
  std::vector<ActionDefinition> actions;
};

// The definition of the shipped vocabulary: standard_signature()'s types and P with their
// classifiers, standard_actions() with their skills. Start here to build a variant (an action
// left out, a classifier replaced).
VocabularyDefinition standard_definition();

class Vocabulary {
 public:
  // Checks the definition: every predicate and action has a name not used twice in its set,
  // parameter types of the hierarchy, and a classifier (a predicate) or a skill (an action);
  // throws std::invalid_argument naming the first element that does not.
  explicit Vocabulary(VocabularyDefinition definition);

  // The shipped vocabulary, Vocabulary(standard_definition()) built once (thread-safe to read).
  // For composition roots (the CLI, the experiments, tests); library code takes a vocabulary.
  static const Vocabulary& standard();

  const Signature& signature() const { return signature_; }
  // Skills by action name; each takes its action's arguments (object names).
  const motion::SkillLibrary& skills() const { return skills_; }

  // The classifier of predicate `predicate` (into signature().predicates) on resolved arguments.
  // The caller vouches for their kinds (ground_atoms gives only well-typed tuples); a fixture
  // where the predicate reads a body would be read as a body's index.
  bool holds(int predicate, const world::Scene& scene, std::span<const ObjectRef> args,
             const Slack& slack = {}) const;

  // True when an object of vocabulary type `type` may bind to a parameter of type `parameter`.
  bool is_a(std::string_view type, std::string_view parameter) const;

  // All true ground atoms over P (or over the predicates named in `only`) for the given objects,
  // each classifier evaluated with `slack`. Objects absent from the scene are skipped.
  LogicalState abstract(const world::Scene& scene, std::span<const ObjectDecl> objects,
                        std::span<const std::string> only = {}, const Slack& slack = {}) const;
  // Every ground atom abstract() evaluates for these objects in this scene (one per argument
  // tuple of the parameters' types), for callers that evaluate them many times (holds above) in
  // scenes with the same bodies and fixtures.
  std::vector<GroundAtom> ground_atoms(const world::Scene& scene,
                                       std::span<const ObjectDecl> objects,
                                       std::span<const std::string> only = {}) const;
  // One atom's truth; false when the name is not in P, the arity is wrong, an argument is not in
  // the scene, or an argument is of the wrong kind (a fixture where the predicate reads a body, or
  // the reverse).
  bool holds(const world::Scene& scene, const NamedAtom& atom) const;

 private:
  // Calls `visit` with each ground atom's predicate, resolved arguments and declarations.
  void for_each_ground(const world::Scene& scene, std::span<const ObjectDecl> objects,
                       std::span<const std::string> only,
                       const std::function<void(int, std::span<const ObjectRef>,
                                                std::span<const ObjectDecl* const>)>& visit) const;
  Signature signature_;
  std::vector<Classifier> classifiers_;
  motion::SkillLibrary skills_;
};

// Resolves a name to a body (first) or fixture of the scene.
std::optional<ObjectRef> resolve(const world::Scene& scene, std::string_view name);

// Geometric relations the classifiers and skills share.
bool on_table(const world::Scene& s, int body, const Slack& slack = {});
bool rests_on_fixture(const world::Scene& s, int body, int fixture, const Slack& slack = {});
bool inside_fixture(const world::Scene& s, int body, int fixture, const Slack& slack = {});

}  // namespace di::tamp

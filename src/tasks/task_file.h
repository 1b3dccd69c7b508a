// Task files (task@1): a task defined in JSON instead of C++ (docs/formats.md, "Task file"). The
// definition names its fixtures, the kinds of objects (shape, size and property ranges, how many,
// how they start: scattered on the table, in towers, inside a fixture), the goal templates (an
// atom per object of a kind, a tower in order, a property-to-atom mapping), the range of the
// --objects count, and optionally the task's reference domain and rules. The loader reads only
// JSON and the vocabulary's signature (no robot, no geometry), so it is fuzzed like the other
// loaders; what needs the world (does a layout hold N objects, can the gripper grasp a kind) is
// checked when the task is resolved and generated (tasks.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "world/scene.h"

namespace di::tasks {

// A number drawn uniformly from [lo, hi] (no draw when lo == hi).
struct ValueRange {
  double lo = 0.0;
  double hi = 0.0;
  bool constant() const { return lo == hi; }
};

// A property of the objects of a kind: a range, or one of a list of values (drawn at random, or
// "balanced": the values in turn over the kind's objects, shuffled).
struct PropertySpec {
  std::string name;
  ValueRange range;
  std::vector<double> values;  // non-empty: a choice among these instead of the range
  bool balanced = false;
};

// Object counts a fixture or a keep-away circle is present at (the task's whole range by
// default).
struct CountRange {
  int min = 0;
  int max = 1000;
  bool contains(int n) const { return n >= min && n <= max; }
};

struct FixtureSpec {
  std::string name;
  world::Fixture::Kind kind = world::Fixture::Kind::Zone;
  std::string type;  // a kind of place
  double x = 0.0, y = 0.0, yaw = 0.0;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  CountRange objects;
};

struct KeepAwaySpec {
  double x = 0.0, y = 0.0, distance = 0.0;
  CountRange objects;
};

struct Arrangement {
  enum class Kind { kScattered, kTowers, kInside };
  Kind kind = Kind::kScattered;
  // Scattered: the region of free spots (the layout's for the object count when absent) and the
  // clearance from a neighbour's centre beyond the body's radius.
  std::optional<ValueRange> radius;
  std::optional<double> bearing;
  std::optional<double> clearance;
  int height = 1;       // towers of at most this many
  std::string fixture;  // inside this fixture
};

struct ObjectKindSpec {
  std::string name;
  std::string type;    // a kind of item
  std::string prefix;  // object names: prefix + index
  world::Body::Kind shape = world::Body::Kind::Box;
  // Box: full extents (a cube when `cube`: one draw for all three); cylinder and disc: radius in
  // size.x, height in size.z.
  bool cube = false;
  ValueRange size_x, size_y, size_z;
  std::vector<PropertySpec> properties;  // by name, alphabetically (the order they are drawn in)
  // The task's --objects count (split at random among all such kinds), or a count of its own
  // drawn from [extra.min, extra.max] on top of it.
  bool counted = true;
  CountRange extra;
  Arrangement arrangement;
  // The one object's name when the kind has always exactly one and no prefix (the pen of
  // labeling): its own name.
  std::optional<std::string> single_name() const;
};

// An atom over P with "?" for the object a template is applied to.
using AtomTemplate = std::vector<std::string>;  // predicate, then arguments

struct GoalTemplate {
  enum class Kind { kEach, kTower, kByProperty };
  Kind kind = Kind::kEach;
  std::string of;                    // the object kind
  AtomTemplate atom;                 // kEach
  std::optional<AtomTemplate> base;  // kTower: the bottom object's atom; then (on o_i o_{i-1})
  std::string property;              // kByProperty: each value's atom
  std::vector<std::pair<double, AtomTemplate>> cases;
};

struct TaskDefinition {
  std::string name;
  std::string kind = "composed";  // basic | composed
  std::string description;
  int min_objects = 2;
  int max_objects = 9;
  std::string limit_reason;
  // As written (relative to the file's folder) and resolved; empty when the task has none.
  std::string reference_domain;
  std::string reference_domain_path;
  std::vector<std::string> rules;
  std::vector<FixtureSpec> fixtures;
  std::vector<KeepAwaySpec> keep_away;
  std::vector<ObjectKindSpec> kinds;
  std::vector<GoalTemplate> goal;
  std::string source;  // the file it was read from
};

// The rules a task file may name (tasks.cpp attaches them to generated problems).
const std::vector<std::string>& known_rule_names();

// Checks the format tag and every field through the checked readers: names, counts and ranges,
// fixture and body kinds, types of the vocabulary's hierarchy (objects a kind of item, fixtures a
// kind of place), goal atoms over P with their arity and types, references between them (a
// template's kind, an inside arrangement's fixture, a case for every value). Throws InputError
// naming `source` and the field's path.
TaskDefinition task_definition_from_json(const Json& json, const std::string& source);
Json task_definition_to_json(const TaskDefinition& definition);
TaskDefinition load_task_file(const std::string& path);

}  // namespace di::tasks

// The training set of the relevance estimators and the behaviour-cloning policies (paper Section
// IV-B and V-D): sampled problems of known tasks, each kept only if its task's oracle domain solves
// it with the strict TAMP solver, labelled 1 for the elements of that oracle domain and 0 for the
// rest. Each problem also keeps the oracle's executed plan as state–action pairs (the logical
// state and the objects' continuous states before every step), for behaviour cloning.
//
// File format dataset@1 (docs/formats.md):
//   {"format": "domain-infer/dataset@1",
//    "vocabulary": {"predicates": ["on", …], "actions": ["pick", …]},
//    "options": {"tasks": [...], "per_task": 30, "min_objects": 2, "max_objects": 4, "seed": 0},
//    "problems": [{"name", "task", "seed", "objects": [{"name", "type"}], "initial": ["(on b1 b0)",
//      …], "goal": [...], "final": [...], "labels": {"predicates": {"on": 1, …}, "actions": {…}},
//      "steps": [{"action", "args", "state": [...], "gripper", "objects": [{"name", "fixture",
//      "position": [x, y, z], "orientation": [w, x, y, z], "size": [x, y, z], "properties":
//      {…}}]}]}]}
// Loading checks every field (InputError naming the file and field), and that the vocabulary's
// names are exactly the current signature's (a dataset made for another vocabulary is refused).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/rng.h"
#include "demo/logical.h"
#include "tamp/signature.h"

namespace di::tamp {
class Vocabulary;
}
namespace di::world {
struct Scene;
}

namespace di::learning {

// The continuous state of one object (a body or a fixture) of a scene.
struct ObjectState {
  std::string name;
  bool fixture = false;
  std::array<double, 3> position{};
  std::array<double, 4> orientation{1, 0, 0, 0};  // quaternion w, x, y, z
  std::array<double, 3> size{};                   // full extents
  std::map<std::string, double> properties;
  bool operator==(const ObjectState&) const = default;
};

// The continuous state of a body or fixture of `scene`, by name. Throws InputError when the scene
// has no object of that name.
ObjectState object_state(const world::Scene& scene, const tamp::ObjectDecl& decl);

// The problems of a training run in a seeded order, the first `held` of them held out for early
// stopping: ⌈held_out · n⌉, at least one, and at least one left to train on (n ≥ 2).
struct ProblemSplit {
  std::vector<std::size_t> order;
  std::size_t held = 0;
};
ProblemSplit split_problems(std::size_t n, double held_out, Rng& rng);

// One state–action pair of an oracle solve: the state when the step was triggered.
struct DatasetStep {
  std::string action;
  std::vector<std::string> args;
  demo::LogicalState state;
  double gripper = 0;                // opening of the fingers, metres
  std::vector<ObjectState> objects;  // in DatasetProblem::objects order
  bool operator==(const DatasetStep&) const = default;
};

struct DatasetProblem {
  std::string name;  // e.g. "stacking-n3-s7"
  std::string task;
  std::uint64_t seed = 0;  // the generator's
  std::vector<demo::ObjectDecl> objects;
  demo::LogicalState initial;           // over all of P
  std::vector<demo::NamedAtom> goal;    // the task's goal atoms
  demo::LogicalState final;             // over all of P, after the oracle's plan
  std::vector<float> predicate_labels;  // per Signature::predicates: 1 in the oracle domain
  std::vector<float> action_labels;     // per Signature::actions
  std::vector<DatasetStep> steps;
  bool operator==(const DatasetProblem&) const = default;
};

struct DatasetOptions {
  std::vector<std::string> tasks;  // empty: the basic tasks
  int per_task = 30;
  int min_objects = 2;
  int max_objects = 4;
  std::uint64_t seed = 0;  // problem i of a task is tried with generator seeds seed + i, … (below)
  double time_limit = 30;  // seconds per oracle solve
  int threads = 0;         // 0: all cores (oneTBB); the result does not depend on it
  bool operator==(const DatasetOptions&) const = default;
};

// The options as dataset files and model files record them ("options", "dataset"): every field
// but threads, on which the dataset does not depend.
Json to_json(const DatasetOptions& o);
// Reads them back (InputError naming the field, as JsonField does).
DatasetOptions dataset_options_from(const JsonField& o);

struct Dataset {
  DatasetOptions options;
  std::vector<DatasetProblem> problems;  // tasks in order, each task's problems by seed
  bool operator==(const Dataset&) const = default;
};

// Candidate k of a task (k = 0, 1, …) has min_objects + k mod (max − min + 1) objects and generator
// seed options.seed + k; the first per_task candidates the oracle solves are kept, so the same
// options give the same dataset (byte for byte once written) on any number of threads. Composed
// tasks are refused (the estimators must never see them). `progress(done, total)` is called from
// the calling thread. The oracle solves and the logical states use `vocabulary`'s classifiers and
// skills, the labels its signature.
// What a generation did, for its report: the longest oracle solve (one cut by the time limit
// included) and how many were cut.
struct DatasetStats {
  double longest_solve_s = 0;
  int limited_solves = 0;
};
Dataset generate_dataset(const tamp::Vocabulary& vocabulary, const DatasetOptions& options,
                         const std::function<void(int, int)>& progress = {},
                         DatasetStats* stats = nullptr);

Json dataset_to_json(const Dataset& dataset, const tamp::Signature& signature);
// Every check of a dataset@1 document but one: that each problem's task is a task of this program
// (which needs the tasks layer). dataset_from_json adds that check; this part builds on its own
// (learning/dataset_io.cpp, also in the fuzz build).
Dataset parse_dataset(const Json& json, const tamp::Signature& signature,
                      const std::string& source);
Dataset dataset_from_json(const Json& json, const tamp::Signature& signature,
                          const std::string& source);
Dataset load_dataset(const std::string& path, const tamp::Signature& signature);
void save_dataset(const Dataset& dataset, const tamp::Signature& signature,
                  const std::string& path);

}  // namespace di::learning

// The plausibility prior of the precondition refinement (search.h): how plausible a lifted atom is
// as a precondition of an action. It is counted on the training tasks only (the nine basic tasks'
// training problems, as the relevance estimators are trained; learning/precondition_prior.h): for
// every training problem, its demonstration's intersected precondition of each action is taken as
// the domain builder takes it, and each atom of it that the action does not delete (each atom the
// refinement could drop) is one observation, "needed" when that task's oracle domain has it in the
// action's precondition. The test task's oracle domain never enters.
//
// The plausibility of an atom k of predicate p, with s = strength:
//   q    = (needed + 1) / (seen + 2)                   over all observations
//   q_p  = (needed_p + s·q) / (seen_p + s)             over the observations of p
//   u_k  = (needed_k + s·q_p) / (seen_k + s)           over the observations of k
// so an atom never observed (an action no training task has) falls back to its predicate's rate,
// and a predicate never observed to the overall rate. An empty prior scores every atom 0.5.
//
// File format precondition-prior@1 (docs/formats.md):
//   {"format": "domain-infer/precondition-prior@1",
//    "vocabulary": {"predicates": ["on", …], "actions": ["pick", …]},
//    "training": {"tasks": ["stacking", …], "problems": 270, "per_task": 30, "objects": [2, 4],
//                 "seed": 0},
//    "strength": 2,
//    "atoms": [{"action": "unstack", "predicate": "on-table", "parameters": [2], "seen": 12,
//               "needed": 0}, …]}
// Parameters are 1-based (?x2 is 2). Loading is strict: the vocabulary must be exactly the
// signature's names in order, every atom's action and predicate known, its parameters as many as
// the predicate's arity and each within the action's, 0 ≤ needed ≤ seen, no atom twice; any other
// file is an InputError naming the file and the field.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/json.h"
#include "inference/lifted_atom.h"
#include "tamp/signature.h"

namespace di::inference {

struct PriorCount {
  std::int64_t seen = 0;
  std::int64_t needed = 0;
  bool operator==(const PriorCount&) const = default;
};

// Where the counts came from (written to the file, read back; informative).
struct PriorTraining {
  std::vector<std::string> tasks;
  std::int64_t problems = 0;
  std::int64_t per_task = 0;
  int min_objects = 0;
  int max_objects = 0;
  std::uint64_t seed = 0;
  bool operator==(const PriorTraining&) const = default;
};

class PreconditionPrior {
 public:
  static constexpr double kDefaultStrength = 2.0;

  // One observation of `atom` as a refinement candidate; `needed`: the oracle requires it.
  void observe(const PreconditionAtom& atom, bool needed);
  // Sets the atom's counts (0 ≤ needed ≤ seen, seen ≥ 1: the loader checks it).
  void set_count(const PreconditionAtom& atom, PriorCount count);
  // u_k above, in (0, 1).
  double plausibility(const PreconditionAtom& atom) const;

  const std::map<PreconditionAtom, PriorCount>& counts() const { return counts_; }
  double strength() const { return strength_; }
  void set_strength(double strength) { strength_ = strength; }
  PriorTraining training;

  bool operator==(const PreconditionPrior&) const = default;

 private:
  std::map<PreconditionAtom, PriorCount> counts_;
  double strength_ = kDefaultStrength;
};

PreconditionPrior parse_precondition_prior(const Json& json, const tamp::Signature& signature,
                                           const std::string& source);
PreconditionPrior load_precondition_prior(const std::string& path,
                                          const tamp::Signature& signature);
Json precondition_prior_to_json(const PreconditionPrior& prior, const tamp::Signature& signature);
// data/models/precondition-prior.json of the data directory (core/data_dir.h).
std::string default_precondition_prior_path();

}  // namespace di::inference

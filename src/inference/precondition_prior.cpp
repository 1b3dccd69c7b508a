#include "inference/precondition_prior.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/files.h"

namespace di::inference {

namespace {

constexpr std::int64_t kMaxCount = 1'000'000'000;
constexpr double kMaxStrength = 1000;

struct Totals {
  double seen = 0;
  double needed = 0;
};

int index_of(const JsonField& field, const std::vector<tamp::ElementSignature>& elements,
             const char* kind) {
  const std::string name = field.name();
  const auto it = std::find_if(elements.begin(), elements.end(),
                               [&](const tamp::ElementSignature& e) { return e.name == name; });
  if (it == elements.end())
    field.fail(fmt::format("'{}' is not {} of the vocabulary", name, kind));
  return static_cast<int>(it - elements.begin());
}

}  // namespace

void PreconditionPrior::observe(const PreconditionAtom& atom, bool needed) {
  PriorCount& c = counts_[atom];
  ++c.seen;
  c.needed += needed ? 1 : 0;
}

void PreconditionPrior::set_count(const PreconditionAtom& atom, PriorCount count) {
  counts_[atom] = count;
}

double PreconditionPrior::plausibility(const PreconditionAtom& atom) const {
  Totals all, of_predicate;
  for (const auto& [key, c] : counts_) {
    all.seen += static_cast<double>(c.seen);
    all.needed += static_cast<double>(c.needed);
    if (key.atom.predicate == atom.atom.predicate) {
      of_predicate.seen += static_cast<double>(c.seen);
      of_predicate.needed += static_cast<double>(c.needed);
    }
  }
  const double s = strength_;
  const double q = (all.needed + 1) / (all.seen + 2);
  const double q_p = (of_predicate.needed + s * q) / (of_predicate.seen + s);
  const auto it = counts_.find(atom);
  const double seen = it == counts_.end() ? 0.0 : static_cast<double>(it->second.seen);
  const double needed = it == counts_.end() ? 0.0 : static_cast<double>(it->second.needed);
  return (needed + s * q_p) / (seen + s);
}

PreconditionPrior parse_precondition_prior(const Json& json, const tamp::Signature& signature,
                                           const std::string& source) {
  const JsonField root(json, source);
  root.check_format("precondition-prior", 1);
  tamp::check_names_json(root["vocabulary"], signature);

  PreconditionPrior prior;
  const JsonField training = root["training"];
  for (const JsonField& t : training["tasks"].elements())
    prior.training.tasks.push_back(t.name());
  prior.training.problems = training["problems"].integer(0, kMaxCount);
  prior.training.per_task = training["per_task"].integer(0, kMaxCount);
  const std::vector<JsonField> objects = training["objects"].elements(2, 2);
  prior.training.min_objects = static_cast<int>(objects[0].integer(0, 1000));
  prior.training.max_objects =
      static_cast<int>(objects[1].integer(prior.training.min_objects, 1000));
  prior.training.seed = training["seed"].unsigned_integer();

  const JsonField strength = root["strength"];
  const double s = strength.number_in(0.0, kMaxStrength);
  if (!(s > 0))
    strength.fail("expected a number > 0");
  prior.set_strength(s);

  for (const JsonField& entry : root["atoms"].elements()) {
    PreconditionAtom atom;
    atom.action = index_of(entry["action"], signature.actions, "an action");
    atom.atom.predicate = index_of(entry["predicate"], signature.predicates, "a predicate");
    const auto& action = signature.actions[static_cast<std::size_t>(atom.action)];
    const auto arity =
        signature.predicates[static_cast<std::size_t>(atom.atom.predicate)].parameter_types.size();
    const JsonField parameters = entry["parameters"];
    const std::vector<JsonField> params = parameters.elements();
    if (params.size() != arity)
      parameters.fail(fmt::format("'{}' takes {} argument(s), not {}", entry["predicate"].name(),
                                  arity, params.size()));
    for (const JsonField& p : params) {
      const auto k = p.integer(1, static_cast<std::int64_t>(action.parameter_types.size()));
      atom.atom.params.push_back(static_cast<int>(k) - 1);
    }
    const std::int64_t seen = entry["seen"].integer(1, kMaxCount);
    const std::int64_t needed = entry["needed"].integer(0, seen);
    if (prior.counts().count(atom))
      entry.fail(fmt::format("{} is listed twice", to_string(signature, atom)));
    prior.set_count(atom, {seen, needed});
  }
  return prior;
}

PreconditionPrior load_precondition_prior(const std::string& path,
                                          const tamp::Signature& signature) {
  return parse_precondition_prior(read_json_file(path), signature, path);
}

Json precondition_prior_to_json(const PreconditionPrior& prior, const tamp::Signature& signature) {
  Json atoms = Json::array();
  for (const auto& [atom, c] : prior.counts()) {
    Json params = Json::array();
    for (const int p : atom.atom.params)
      params.push_back(p + 1);
    atoms.push_back(
        {{"action", signature.actions.at(static_cast<std::size_t>(atom.action)).name},
         {"predicate", signature.predicates.at(static_cast<std::size_t>(atom.atom.predicate)).name},
         {"parameters", std::move(params)},
         {"seen", c.seen},
         {"needed", c.needed}});
  }
  const PriorTraining& t = prior.training;
  return {{"format", format_tag("precondition-prior", 1)},
          {"vocabulary", tamp::names_json(signature)},
          {"training",
           {{"tasks", t.tasks},
            {"problems", t.problems},
            {"per_task", t.per_task},
            {"objects", {t.min_objects, t.max_objects}},
            {"seed", t.seed}}},
          {"strength", prior.strength()},
          {"atoms", std::move(atoms)}};
}

std::string default_precondition_prior_path() {
  return data_path("models/precondition-prior.json");
}

}  // namespace di::inference

// dataset@1 as JSON: the writer and the checked reader (learning/dataset.h), apart from the
// generation so that the reader builds without the tasks, the solver and oneTBB (the fuzz build).
#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "learning/dataset.h"
#include "tamp/problem_io.h"
#include "world/scene_io.h"

namespace di::learning {

namespace {

Json atoms_json(const auto& atoms) {
  Json out = Json::array();
  for (const demo::NamedAtom& a : atoms)
    out.push_back(tamp::atom_to_text(a));
  return out;
}

Json labels_json(const std::vector<tamp::ElementSignature>& elements,
                 const std::vector<float>& values) {
  Json out = Json::object();
  for (std::size_t i = 0; i < elements.size(); ++i)
    out[elements[i].name] = static_cast<int>(values[i]);
  return out;
}

template <std::size_t N>
Json array_json(const std::array<double, N>& a) {
  return Json(std::vector<double>(a.begin(), a.end()));
}

std::vector<demo::NamedAtom> atoms_from(const JsonField& j) {
  std::vector<demo::NamedAtom> out;
  for (const JsonField& a : j.elements())
    out.push_back(tamp::atom_from_text(a.text(), a.where()));
  return out;
}

demo::LogicalState state_from(const JsonField& j) {
  const std::vector<demo::NamedAtom> atoms = atoms_from(j);
  return demo::LogicalState(atoms.begin(), atoms.end());
}

std::vector<float> labels_from(const JsonField& j,
                               const std::vector<tamp::ElementSignature>& elements) {
  std::vector<float> out;
  for (const tamp::ElementSignature& e : elements)
    out.push_back(static_cast<float>(j[e.name.c_str()].integer(0, 1)));
  for (const auto& [key, value] : j.members()) {
    const std::string& name = key;  // a structured binding cannot be captured (clang < 16)
    const bool known = std::any_of(elements.begin(), elements.end(),
                                   [&](const tamp::ElementSignature& e) { return e.name == name; });
    if (!known)
      value.fail(fmt::format("'{}' is not an element of the vocabulary", name));
  }
  return out;
}

// N numbers within [lo, hi] (the scene readers' ranges, world/scene_io.h).
template <std::size_t N>
std::array<double, N> fixed_array(const JsonField& j, double lo, double hi) {
  std::array<double, N> out{};
  const std::vector<JsonField> values = j.elements(N, N);
  for (std::size_t i = 0; i < N; ++i)
    out[i] = values[i].number_in(lo, hi);
  return out;
}

ObjectState object_state_from(const JsonField& j, const std::string& expected_name) {
  ObjectState os;
  os.name = j["name"].text();
  if (os.name != expected_name)
    j["name"].fail(fmt::format("expected '{}' (the objects' order)", expected_name));
  os.fixture = j["fixture"].boolean();
  os.position = fixed_array<3>(j["position"], -world::kMaxCoordinate, world::kMaxCoordinate);
  // A unit quaternion's components, with room for rounding.
  os.orientation = fixed_array<4>(j["orientation"], -1.0 - 1e-6, 1.0 + 1e-6);
  os.size = fixed_array<3>(j["size"], 0.0, world::kMaxExtent);
  for (const auto& [name, value] : j["properties"].members())
    os.properties.emplace(name,
                          value.number_in(-world::kMaxPropertyValue, world::kMaxPropertyValue));
  return os;
}

}  // namespace

Json to_json(const DatasetOptions& o) {
  return {{"tasks", o.tasks},
          {"per_task", o.per_task},
          {"min_objects", o.min_objects},
          {"max_objects", o.max_objects},
          {"seed", o.seed},
          {"time_limit", o.time_limit}};
}

DatasetOptions dataset_options_from(const JsonField& o) {
  DatasetOptions d;
  for (const JsonField& task : o["tasks"].elements())
    d.tasks.push_back(task.text());
  d.per_task = o["per_task"].integer<int>();
  d.min_objects = o["min_objects"].integer<int>();
  d.max_objects = o["max_objects"].integer<int>();
  d.seed = o["seed"].unsigned_integer();
  d.time_limit = o["time_limit"].number();
  return d;
}

Json dataset_to_json(const Dataset& dataset, const tamp::Signature& signature) {
  Json vocabulary = tamp::names_json(signature);
  const DatasetOptions& o = dataset.options;
  Json problems = Json::array();
  for (const DatasetProblem& p : dataset.problems) {
    Json objects = Json::array();
    for (const demo::ObjectDecl& d : p.objects)
      objects.push_back({{"name", d.name}, {"type", d.type}});
    Json steps = Json::array();
    for (const DatasetStep& s : p.steps) {
      Json states = Json::array();
      for (const ObjectState& os : s.objects) {
        states.push_back({{"name", os.name},
                          {"fixture", os.fixture},
                          {"position", array_json(os.position)},
                          {"orientation", array_json(os.orientation)},
                          {"size", array_json(os.size)},
                          {"properties", os.properties}});
      }
      steps.push_back({{"action", s.action},
                       {"args", s.args},
                       {"state", atoms_json(s.state)},
                       {"gripper", s.gripper},
                       {"objects", std::move(states)}});
    }
    problems.push_back({{"name", p.name},
                        {"task", p.task},
                        {"seed", p.seed},
                        {"objects", std::move(objects)},
                        {"initial", atoms_json(p.initial)},
                        {"goal", atoms_json(p.goal)},
                        {"final", atoms_json(p.final)},
                        {"labels",
                         {{"predicates", labels_json(signature.predicates, p.predicate_labels)},
                          {"actions", labels_json(signature.actions, p.action_labels)}}},
                        {"steps", std::move(steps)}});
  }
  return {{"format", format_tag("dataset", 1)},
          {"vocabulary", std::move(vocabulary)},
          {"options", to_json(o)},
          {"problems", std::move(problems)}};
}

Dataset parse_dataset(const Json& json, const tamp::Signature& signature,
                      const std::string& source) {
  const JsonField root(json, source);
  root.check_format("dataset", 1);
  tamp::check_names_json(root["vocabulary"], signature);
  Dataset d;
  d.options = dataset_options_from(root["options"]);
  for (const JsonField& j : root["problems"].elements()) {
    DatasetProblem p;
    p.name = j["name"].text();
    p.task = j["task"].text();
    p.seed = j["seed"].unsigned_integer();
    for (const JsonField& o : j["objects"].elements()) {
      demo::ObjectDecl decl{o["name"].text(), o["type"].text()};
      if (!signature.types.find_type(decl.type))
        o["type"].fail(fmt::format("'{}' is not a type of the vocabulary", decl.type));
      if (std::any_of(p.objects.begin(), p.objects.end(),
                      [&](const demo::ObjectDecl& other) { return other.name == decl.name; }))
        o["name"].fail(fmt::format("'{}' is declared twice", decl.name));
      p.objects.push_back(std::move(decl));
    }
    p.initial = state_from(j["initial"]);
    p.goal = atoms_from(j["goal"]);
    p.final = state_from(j["final"]);
    const JsonField labels = j["labels"];
    p.predicate_labels = labels_from(labels["predicates"], signature.predicates);
    p.action_labels = labels_from(labels["actions"], signature.actions);
    for (const JsonField& sj : j["steps"].elements()) {
      DatasetStep s;
      s.action = sj["action"].text();
      if (!signature.find_action(s.action))
        sj["action"].fail(fmt::format("'{}' is not an action of the vocabulary", s.action));
      for (const JsonField& arg : sj["args"].elements())
        s.args.push_back(arg.text());
      s.state = state_from(sj["state"]);
      s.gripper = sj["gripper"].number_in(0.0, world::kMaxExtent);
      const std::vector<JsonField> states = sj["objects"].elements();
      if (states.size() != p.objects.size())
        sj["objects"].fail(
            fmt::format("expected the state of each of the {} objects", p.objects.size()));
      for (std::size_t o = 0; o < states.size(); ++o)
        s.objects.push_back(object_state_from(states[o], p.objects[o].name));
      p.steps.push_back(std::move(s));
    }
    // Every atom must be over declared objects and predicates of P with their arity.
    auto check_atoms = [&](const auto& atoms, const JsonField& where) {
      for (const demo::NamedAtom& a : atoms) {
        const auto pi = signature.find_predicate(a.predicate);
        if (!pi)
          where.fail(fmt::format("{}: '{}' is not a predicate of the vocabulary",
                                 tamp::atom_to_text(a), a.predicate));
        if (signature.predicates[static_cast<std::size_t>(*pi)].parameter_types.size() !=
            a.args.size())
          where.fail(fmt::format("{}: wrong number of arguments", tamp::atom_to_text(a)));
        for (const std::string& arg : a.args)
          if (std::none_of(p.objects.begin(), p.objects.end(),
                           [&](const demo::ObjectDecl& o) { return o.name == arg; }))
            where.fail(fmt::format("{}: '{}' is not an object of the problem",
                                   tamp::atom_to_text(a), arg));
      }
    };
    check_atoms(p.initial, j["initial"]);
    check_atoms(p.goal, j["goal"]);
    check_atoms(p.final, j["final"]);
    const std::vector<JsonField> steps = j["steps"].elements();
    for (std::size_t k = 0; k < p.steps.size(); ++k)
      check_atoms(p.steps[k].state, steps[k]["state"]);
    d.problems.push_back(std::move(p));
  }
  return d;
}

}  // namespace di::learning

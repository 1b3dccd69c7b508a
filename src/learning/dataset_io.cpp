// dataset@1 as JSON: the writer and the checked reader (learning/dataset.h), apart from the
// generation so that the reader builds without the tasks, the solver and oneTBB (the fuzz build).
#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "learning/dataset.h"
#include "tamp/problem_io.h"

namespace di::learning {

namespace {

using field::fail;
using field::member;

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

const Json& array_member(const Json& j, const char* key, const std::string& where) {
  const Json& a = member(j, key, where);
  if (!a.is_array())
    fail(fmt::format("{}.{}", where, key), "expected an array");
  return a;
}

std::uint64_t unsigned_integer(const Json& j, const std::string& where) {
  if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
    fail(where, "expected a non-negative integer");
  return j.get<std::uint64_t>();
}

std::vector<demo::NamedAtom> atoms_from(const Json& j, const char* key, const std::string& where) {
  std::vector<demo::NamedAtom> out;
  const Json& a = array_member(j, key, where);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string w = fmt::format("{}.{}[{}]", where, key, i);
    out.push_back(tamp::atom_from_text(field::text(a[i], w), w));
  }
  return out;
}

demo::LogicalState state_from(const Json& j, const char* key, const std::string& where) {
  const std::vector<demo::NamedAtom> atoms = atoms_from(j, key, where);
  return demo::LogicalState(atoms.begin(), atoms.end());
}

std::vector<float> labels_from(const Json& j, const std::vector<tamp::ElementSignature>& elements,
                               const std::string& where) {
  if (!j.is_object())
    fail(where, "expected an object of 0/1 labels");
  std::vector<float> out;
  for (const tamp::ElementSignature& e : elements) {
    const std::string w = where + "." + e.name;
    const Json& v = member(j, e.name.c_str(), where);
    if (!v.is_number_integer() || (v.get<std::int64_t>() != 0 && v.get<std::int64_t>() != 1))
      fail(w, "expected 0 or 1");
    out.push_back(static_cast<float>(v.get<std::int64_t>()));
  }
  if (j.size() != elements.size()) {
    for (const auto& item : j.items()) {
      const std::string& name = item.key();  // not a structured binding: clang 14 cannot capture it
      const bool known =
          std::any_of(elements.begin(), elements.end(),
                      [&](const tamp::ElementSignature& e) { return e.name == name; });
      if (!known)
        fail(where, fmt::format("'{}' is not an element of the vocabulary", name));
    }
  }
  return out;
}

template <std::size_t N>
std::array<double, N> fixed_array(const Json& j, const char* key, const std::string& where) {
  const Json& a = array_member(j, key, where);
  if (a.size() != N)
    fail(fmt::format("{}.{}", where, key), fmt::format("expected {} numbers", N));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i)
    out[i] = field::number(a[i], fmt::format("{}.{}[{}]", where, key, i));
  return out;
}

}  // namespace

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
          {"options",
           {{"tasks", o.tasks},
            {"per_task", o.per_task},
            {"min_objects", o.min_objects},
            {"max_objects", o.max_objects},
            {"seed", o.seed},
            {"time_limit", o.time_limit}}},
          {"problems", std::move(problems)}};
}

Dataset parse_dataset(const Json& json, const tamp::Signature& signature,
                      const std::string& source) {
  check_format(json, "dataset", 1, source);
  tamp::check_names_json(member(json, "vocabulary", source), signature, source + ": vocabulary");
  Dataset d;
  {
    const std::string w = source + ": options";
    const Json& o = member(json, "options", source);
    const Json& tasks = array_member(o, "tasks", w);
    for (std::size_t i = 0; i < tasks.size(); ++i)
      d.options.tasks.push_back(field::text(tasks[i], fmt::format("{}.tasks[{}]", w, i)));
    d.options.per_task = field::integer(member(o, "per_task", w), w + ".per_task");
    d.options.min_objects = field::integer(member(o, "min_objects", w), w + ".min_objects");
    d.options.max_objects = field::integer(member(o, "max_objects", w), w + ".max_objects");
    d.options.seed = unsigned_integer(member(o, "seed", w), w + ".seed");
    d.options.time_limit = field::number(member(o, "time_limit", w), w + ".time_limit");
  }
  const Json& problems = array_member(json, "problems", source);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const Json& j = problems[i];
    const std::string w = fmt::format("{}: problems[{}]", source, i);
    DatasetProblem p;
    p.name = field::text(member(j, "name", w), w + ".name");
    p.task = field::text(member(j, "task", w), w + ".task");
    p.seed = unsigned_integer(member(j, "seed", w), w + ".seed");
    const Json& objects = array_member(j, "objects", w);
    for (std::size_t k = 0; k < objects.size(); ++k) {
      const std::string ow = fmt::format("{}.objects[{}]", w, k);
      demo::ObjectDecl decl{field::text(member(objects[k], "name", ow), ow + ".name"),
                            field::text(member(objects[k], "type", ow), ow + ".type")};
      if (!signature.types.find_type(decl.type))
        fail(ow + ".type", fmt::format("'{}' is not a type of the vocabulary", decl.type));
      if (std::any_of(p.objects.begin(), p.objects.end(),
                      [&](const demo::ObjectDecl& o) { return o.name == decl.name; }))
        fail(ow + ".name", fmt::format("'{}' is declared twice", decl.name));
      p.objects.push_back(std::move(decl));
    }
    p.initial = state_from(j, "initial", w);
    p.goal = atoms_from(j, "goal", w);
    p.final = state_from(j, "final", w);
    const Json& l = member(j, "labels", w);
    p.predicate_labels = labels_from(member(l, "predicates", w + ".labels"), signature.predicates,
                                     w + ".labels.predicates");
    p.action_labels =
        labels_from(member(l, "actions", w + ".labels"), signature.actions, w + ".labels.actions");
    const Json& steps = array_member(j, "steps", w);
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const std::string sw = fmt::format("{}.steps[{}]", w, k);
      const Json& sj = steps[k];
      DatasetStep s;
      s.action = field::text(member(sj, "action", sw), sw + ".action");
      if (!signature.find_action(s.action))
        fail(sw + ".action", fmt::format("'{}' is not an action of the vocabulary", s.action));
      const Json& args = array_member(sj, "args", sw);
      for (std::size_t a = 0; a < args.size(); ++a)
        s.args.push_back(field::text(args[a], fmt::format("{}.args[{}]", sw, a)));
      s.state = state_from(sj, "state", sw);
      s.gripper = field::number(member(sj, "gripper", sw), sw + ".gripper");
      const Json& states = array_member(sj, "objects", sw);
      if (states.size() != p.objects.size())
        fail(sw + ".objects",
             fmt::format("expected the state of each of the {} objects", p.objects.size()));
      for (std::size_t o = 0; o < states.size(); ++o) {
        const std::string ow = fmt::format("{}.objects[{}]", sw, o);
        const Json& oj = states[o];
        ObjectState os;
        os.name = field::text(member(oj, "name", ow), ow + ".name");
        if (os.name != p.objects[o].name)
          fail(ow + ".name", fmt::format("expected '{}' (the objects' order)", p.objects[o].name));
        const Json& fixture = member(oj, "fixture", ow);
        if (!fixture.is_boolean())
          fail(ow + ".fixture", "expected true or false");
        os.fixture = fixture.get<bool>();
        os.position = fixed_array<3>(oj, "position", ow);
        os.orientation = fixed_array<4>(oj, "orientation", ow);
        os.size = fixed_array<3>(oj, "size", ow);
        const Json& props = member(oj, "properties", ow);
        if (!props.is_object())
          fail(ow + ".properties", "expected an object of numbers");
        for (const auto& [name, value] : props.items())
          os.properties.emplace(name,
                                field::number(value, fmt::format("{}.properties.{}", ow, name)));
        s.objects.push_back(std::move(os));
      }
      p.steps.push_back(std::move(s));
    }
    // Every atom must be over declared objects and predicates of P with their arity.
    auto check_atoms = [&](const auto& atoms, const std::string& where) {
      for (const demo::NamedAtom& a : atoms) {
        const auto pi = signature.find_predicate(a.predicate);
        if (!pi)
          fail(where, fmt::format("{}: '{}' is not a predicate of the vocabulary",
                                  tamp::atom_to_text(a), a.predicate));
        if (signature.predicates[static_cast<std::size_t>(*pi)].parameter_types.size() !=
            a.args.size())
          fail(where, fmt::format("{}: wrong number of arguments", tamp::atom_to_text(a)));
        for (const std::string& arg : a.args)
          if (std::none_of(p.objects.begin(), p.objects.end(),
                           [&](const demo::ObjectDecl& o) { return o.name == arg; }))
            fail(where, fmt::format("{}: '{}' is not an object of the problem",
                                    tamp::atom_to_text(a), arg));
      }
    };
    check_atoms(p.initial, w + ".initial");
    check_atoms(p.goal, w + ".goal");
    check_atoms(p.final, w + ".final");
    for (std::size_t k = 0; k < p.steps.size(); ++k)
      check_atoms(p.steps[k].state, fmt::format("{}.steps[{}].state", w, k));
    d.problems.push_back(std::move(p));
  }
  return d;
}

}  // namespace di::learning

#include "tamp/problem_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <span>

#include "core/error.h"
#include "tamp/vocabulary.h"
#include "world/scene_io.h"

namespace di::tamp {

namespace {

constexpr const char* kKind = "tamp-problem";
constexpr int kVersion = 1;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// A name that an atom's text can carry: not empty, no white space, no parentheses.
bool is_plain_name(std::string_view s) {
  return !s.empty() && std::none_of(s.begin(), s.end(),
                                    [](char c) { return is_space(c) || c == '(' || c == ')'; });
}

std::string plain_name(const Json& j, const std::string& where) {
  const std::string s = field::text(j, where);
  if (!is_plain_name(s)) {
    field::fail(where,
                fmt::format("'{}' is not a name (non-empty, no white space or parentheses)", s));
  }
  return s;
}

const Json& array_member(const Json& j, const char* key, const std::string& source) {
  const Json& a = field::member(j, key, source);
  if (!a.is_array())
    field::fail(fmt::format("{}: {}", source, key), "expected an array");
  return a;
}

std::vector<demo::ObjectDecl> objects_from_json(const Json& objects, const world::Scene& scene,
                                                const std::string& source) {
  const Vocabulary& v = Vocabulary::standard();
  std::vector<demo::ObjectDecl> out;
  std::set<std::string> names;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string w = fmt::format("{}: objects[{}]", source, i);
    demo::ObjectDecl o;
    o.name = plain_name(field::member(objects[i], "name", w), w + ".name");
    o.type = field::text(field::member(objects[i], "type", w), w + ".type");
    if (!names.insert(o.name).second)
      field::fail(w + ".name", fmt::format("object '{}' declared twice", o.name));
    if (!v.signature().types.find_type(o.type))
      field::fail(w + ".type", fmt::format("'{}' is not a type of the vocabulary", o.type));
    // The classifiers and skills read items as bodies and places as fixtures.
    if (scene.find_body(o.name) >= 0) {
      if (!v.is_a(o.type, "item")) {
        field::fail(w + ".type", fmt::format("'{}' is a body of the scene, so its type must be a "
                                             "kind of item, not '{}'",
                                             o.name, o.type));
      }
    } else if (scene.find_fixture(o.name) >= 0) {
      if (!v.is_a(o.type, "place")) {
        field::fail(w + ".type", fmt::format("'{}' is a fixture of the scene, so its type must be "
                                             "a kind of place, not '{}'",
                                             o.name, o.type));
      }
    } else {
      field::fail(w + ".name", fmt::format("'{}' names no body or fixture of the scene", o.name));
    }
    out.push_back(std::move(o));
  }
  return out;
}

demo::NamedAtom goal_atom_from_json(const Json& j, std::span<const demo::ObjectDecl> objects,
                                    const std::string& where) {
  const Signature& sig = Vocabulary::standard().signature();
  demo::NamedAtom atom = atom_from_text(field::text(j, where), where);
  const auto p = sig.find_predicate(atom.predicate);
  if (!p)
    field::fail(where,
                fmt::format("unknown predicate '{}' (not in the vocabulary)", atom.predicate));
  const std::vector<std::string>& types =
      sig.predicates[static_cast<std::size_t>(*p)].parameter_types;
  if (atom.args.size() != types.size()) {
    field::fail(where, fmt::format("'{}' takes {} argument(s), got {}", atom.predicate,
                                   types.size(), atom.args.size()));
  }
  for (std::size_t k = 0; k < atom.args.size(); ++k) {
    const std::string& name = atom.args[k];
    const auto it = std::find_if(objects.begin(), objects.end(),
                                 [&](const demo::ObjectDecl& o) { return o.name == name; });
    if (it == objects.end())
      field::fail(where, fmt::format("unknown object '{}' (not in objects)", name));
    if (!Vocabulary::standard().is_a(it->type, types[k])) {
      field::fail(where, fmt::format("argument {} of '{}' must be of type {}, and '{}' is a {}",
                                     k + 1, atom.predicate, types[k], name, it->type));
    }
  }
  return atom;
}

}  // namespace

std::string atom_to_text(const demo::NamedAtom& atom) {
  std::string s = "(" + atom.predicate;
  for (const std::string& a : atom.args)
    s += " " + a;
  return s + ")";
}

demo::NamedAtom atom_from_text(std::string_view text, const std::string& where) {
  const auto bad = [&] {
    field::fail(where, fmt::format("'{}' is not an atom like \"(on b1 b0)\"", text));
  };
  while (!text.empty() && is_space(text.front()))
    text.remove_prefix(1);
  while (!text.empty() && is_space(text.back()))
    text.remove_suffix(1);
  if (text.size() < 2 || text.front() != '(' || text.back() != ')')
    bad();
  text = text.substr(1, text.size() - 2);
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    if (is_space(text[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !is_space(text[j]))
      ++j;
    words.emplace_back(text.substr(i, j - i));
    i = j;
  }
  if (words.empty() || !std::all_of(words.begin(), words.end(), is_plain_name))
    bad();
  return {words.front(), std::vector<std::string>(words.begin() + 1, words.end())};
}

Json problem_to_json(const TampProblem& problem) {
  Json objects = Json::array();
  for (const demo::ObjectDecl& o : problem.objects)
    objects.push_back({{"name", o.name}, {"type", o.type}});
  Json goal = Json::array();
  for (const demo::NamedAtom& a : problem.goal)
    goal.push_back(atom_to_text(a));
  Json j = {{"format", format_tag(kKind, kVersion)}, {"name", problem.name}};
  if (!problem.task.empty())
    j["task"] = problem.task;
  j["objects"] = objects;
  j["goal"] = goal;
  j["scene"] = world::scene_to_json(problem.scene);
  return j;
}

TampProblem problem_from_json(const Json& json, const std::string& source) {
  check_format(json, kKind, kVersion, source);
  TampProblem p;
  p.name = field::text(field::member(json, "name", source), source + ": name");
  if (p.name.empty())
    field::fail(source + ": name", "expected a non-empty string");
  if (json.contains("task")) {
    p.task = field::text(json["task"], source + ": task");
    if (p.task.empty())
      field::fail(source + ": task", "expected a task name (or no \"task\" field at all)");
  }
  p.scene = world::scene_from_json(field::member(json, "scene", source), source + ": scene");
  const Json& objects = array_member(json, "objects", source);
  p.objects = objects_from_json(objects, p.scene, source);
  const Json& goal = array_member(json, "goal", source);
  for (std::size_t i = 0; i < goal.size(); ++i)
    p.goal.push_back(
        goal_atom_from_json(goal[i], p.objects, fmt::format("{}: goal[{}]", source, i)));
  return p;
}

TampProblem load_problem_file(const std::string& path) {
  return problem_from_json(read_json_file(path), path);
}

void save_problem_file(const TampProblem& problem, const std::string& path) {
  write_json_file(path, problem_to_json(problem));
}

}  // namespace di::tamp

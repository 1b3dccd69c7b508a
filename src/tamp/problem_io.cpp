#include "tamp/problem_io.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <span>

#include "core/error.h"
#include "tamp/arguments.h"
#include "tamp/signature.h"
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

std::vector<ObjectDecl> objects_from_json(const JsonField& objects, const world::Scene& scene) {
  const Signature& sig = standard_signature();
  std::vector<ObjectDecl> out;
  NameScope names("object");
  for (const JsonField& oj : objects.elements()) {
    ObjectDecl o;
    const JsonField name = oj["name"], type = oj["type"];
    o.name = name.declared_name(names);
    o.type = type.text();
    if (!sig.types.find_type(o.type))
      type.fail(fmt::format("'{}' is not a type of the vocabulary", o.type));
    // The classifiers and skills read items as bodies and places as fixtures.
    if (scene.find_body(o.name) >= 0) {
      if (!sig.is_a(o.type, "item")) {
        type.fail(
            fmt::format("'{}' is a body of the scene, so its type must be a kind of item, "
                        "not '{}'",
                        o.name, o.type));
      }
    } else if (scene.find_fixture(o.name) >= 0) {
      if (!sig.is_a(o.type, "place")) {
        type.fail(
            fmt::format("'{}' is a fixture of the scene, so its type must be a kind of "
                        "place, not '{}'",
                        o.name, o.type));
      }
    } else {
      name.fail(fmt::format("'{}' names no body or fixture of the scene", o.name));
    }
    out.push_back(std::move(o));
  }
  return out;
}

NamedAtom goal_atom_from_json(const JsonField& j, std::span<const ObjectDecl> objects) {
  const Signature& sig = standard_signature();
  NamedAtom atom = atom_from_text(j.text(), j.where());
  const auto p = sig.find_predicate(atom.predicate);
  if (!p)
    j.fail(fmt::format("unknown predicate '{}' (not in the vocabulary)", atom.predicate));
  std::vector<ArgumentInfo> args;
  for (const std::string& name : atom.args) {
    const auto it = std::find_if(objects.begin(), objects.end(),
                                 [&](const ObjectDecl& o) { return o.name == name; });
    if (it == objects.end())
      args.push_back({.name = name, .type = std::nullopt, .fixture = std::nullopt, .known = false});
    else
      args.push_back({.name = name, .type = it->type, .fixture = std::nullopt, .known = true});
  }
  if (const auto e = argument_error(sig, sig.predicates[static_cast<std::size_t>(*p)], args)) {
    const bool unknown = e->argument && !args[*e->argument].known;
    j.fail(unknown ? e->message + " (not in objects)" : e->message);
  }
  return atom;
}

}  // namespace

std::string atom_to_text(const NamedAtom& atom) {
  std::string s = "(" + atom.predicate;
  for (const std::string& a : atom.args)
    s += " " + a;
  return s + ")";
}

NamedAtom atom_from_text(std::string_view text, const std::string& where) {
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
  for (const ObjectDecl& o : problem.objects)
    objects.push_back({{"name", o.name}, {"type", o.type}});
  Json goal = Json::array();
  for (const NamedAtom& a : problem.goal)
    goal.push_back(atom_to_text(a));
  Json j = {{"format", format_tag(kKind, kVersion)}, {"name", problem.name}};
  if (!problem.task.empty())
    j["task"] = problem.task;
  j["objects"] = objects;
  j["goal"] = goal;
  j["scene"] = world::scene_to_json(problem.scene);
  return j;
}

TampProblem problem_from_json(const JsonField& json) {
  json.check_format(kKind, kVersion);
  TampProblem p;
  p.name = json["name"].pddl_name("problem name");
  if (const auto task = json.optional("task"))
    p.task = task->pddl_name("task name");
  p.scene = world::scene_from_json(json["scene"]);
  p.objects = objects_from_json(json["objects"], p.scene);
  for (const JsonField& g : json["goal"].elements())
    p.goal.push_back(goal_atom_from_json(g, p.objects));
  return p;
}

TampProblem problem_from_json(const Json& json, const std::string& source) {
  return problem_from_json(JsonField(json, source));
}

TampProblem load_problem_file(const std::string& path) {
  return problem_from_json(read_json_file(path), path);
}

void save_problem_file(const TampProblem& problem, const std::string& path) {
  // What is written is what load_problem_file will read: checked with the same reader first.
  write_json_file_checked(path, problem_to_json(problem), "problem",
                          [&](const Json& j) { (void)problem_from_json(j, path); });
}

}  // namespace di::tamp

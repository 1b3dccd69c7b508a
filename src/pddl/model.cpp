#include "pddl/model.h"

#include <cassert>

namespace di::pddl {

namespace {

template <typename T>
std::optional<int> find_by_name(const std::vector<T>& items, std::string_view name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name)
      return static_cast<int>(i);
  }
  return std::nullopt;
}

}  // namespace

std::optional<TypeId> Domain::find_type(std::string_view name) const {
  return find_by_name(types, name);
}
std::optional<PredicateId> Domain::find_predicate(std::string_view name) const {
  return find_by_name(predicates, name);
}
std::optional<ActionId> Domain::find_action(std::string_view name) const {
  return find_by_name(actions, name);
}
std::optional<ObjectId> Domain::find_constant(std::string_view name) const {
  return find_by_name(constants, name);
}

bool Domain::is_subtype(TypeId type, TypeId ancestor) const {
  // Bounded by the number of types so that a (rejected elsewhere) cycle cannot loop forever.
  for (std::size_t steps = 0; type >= 0 && steps <= types.size(); ++steps) {
    if (type == ancestor)
      return true;
    type = types[static_cast<std::size_t>(type)].parent;
  }
  return false;
}

bool Domain::fits(TypeId type, const std::vector<TypeId>& allowed) const {
  for (TypeId a : allowed) {
    if (is_subtype(type, a))
      return true;
  }
  return false;
}

std::vector<int> unconstrained_parameters(const Action& action) {
  std::vector<char> mentioned(action.parameters.size(), 0);
  for (const Literal& l : action.precondition)
    for (const Term& t : l.atom.args)
      if (t.is_parameter())
        mentioned[static_cast<std::size_t>(t.index)] = 1;
  std::vector<int> out;
  for (std::size_t k = 0; k < mentioned.size(); ++k)
    if (!mentioned[k])
      out.push_back(static_cast<int>(k));
  return out;
}

int object_count(const Domain& domain, const Problem& problem) {
  return static_cast<int>(domain.constants.size() + problem.objects.size());
}

const Object& object_at(const Domain& domain, const Problem& problem, ObjectId id) {
  assert(id >= 0 && id < object_count(domain, problem));
  auto n = static_cast<ObjectId>(domain.constants.size());
  return id < n ? domain.constants[static_cast<std::size_t>(id)]
                : problem.objects[static_cast<std::size_t>(id - n)];
}

std::optional<ObjectId> find_object(const Domain& domain, const Problem& problem,
                                    std::string_view name) {
  if (auto c = domain.find_constant(name))
    return c;
  if (auto o = find_by_name(problem.objects, name))
    return *o + static_cast<ObjectId>(domain.constants.size());
  return std::nullopt;
}

namespace {

std::string call(const std::string& head, const Domain& domain, const Problem& problem,
                 const std::vector<ObjectId>& args) {
  std::string s = "(" + head;
  for (ObjectId a : args) {
    s += ' ';
    s += object_at(domain, problem, a).name;
  }
  s += ')';
  return s;
}

}  // namespace

std::string to_string(const Domain& domain, const Problem& problem, const GroundAtom& atom) {
  const std::string& head = atom.predicate == kEquality
                                ? std::string("=")
                                : domain.predicates[static_cast<std::size_t>(atom.predicate)].name;
  return call(head, domain, problem, atom.args);
}

std::string to_string(const Domain& domain, const Problem& problem, const GroundLiteral& literal) {
  std::string atom = to_string(domain, problem, literal.atom);
  return literal.positive ? atom : "(not " + atom + ")";
}

std::string to_string(const Domain& domain, const Problem& problem, const PlanStep& step) {
  return call(domain.actions[static_cast<std::size_t>(step.action)].name, domain, problem,
              step.args);
}

}  // namespace di::pddl

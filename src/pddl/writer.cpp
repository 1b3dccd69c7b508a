#include "pddl/writer.h"

#include <cstddef>

namespace di::pddl {

namespace {

const std::string& type_name(const Domain& domain, TypeId t) {
  return domain.types[static_cast<std::size_t>(t)].name;
}

void append_types(std::string& out, const Domain& domain, const std::vector<TypeId>& types) {
  if (types.size() == 1) {
    out += type_name(domain, types[0]);
    return;
  }
  out += "(either";
  for (TypeId t : types) {
    out += ' ';
    out += type_name(domain, t);
  }
  out += ')';
}

// A typed list "a b - t c - u d": consecutive items of one type share a "- type"; only a trailing
// group of plain objects may omit it (an untyped item before a dash would take that dash's type).
template <typename Item, typename NameOf, typename TypesOf>
void append_typed_list(std::string& out, const Domain& domain, const std::vector<Item>& items,
                       NameOf name_of, TypesOf types_of) {
  std::size_t i = 0;
  while (i < items.size()) {
    std::size_t j = i;
    while (j < items.size() && types_of(items[j]) == types_of(items[i]))
      ++j;
    for (std::size_t k = i; k < j; ++k) {
      if (k > 0)
        out += ' ';
      out += name_of(items[k]);
    }
    const std::vector<TypeId> types = types_of(items[i]);
    bool plain = types.size() == 1 && types[0] == kObjectType;
    if (!(plain && j == items.size())) {
      out += " - ";
      append_types(out, domain, types);
    }
    i = j;
  }
}

void append_parameters(std::string& out, const Domain& domain,
                       const std::vector<Parameter>& params) {
  append_typed_list(
      out, domain, params, [](const Parameter& p) -> const std::string& { return p.name; },
      [](const Parameter& p) { return p.types; });
}

void append_atom(std::string& out, const Domain& domain, const Action& action, const Atom& atom) {
  out += '(';
  out += atom.predicate == kEquality
             ? std::string("=")
             : domain.predicates[static_cast<std::size_t>(atom.predicate)].name;
  for (const Term& t : atom.args) {
    out += ' ';
    out += t.is_parameter() ? action.parameters[static_cast<std::size_t>(t.index)].name
                            : domain.constants[static_cast<std::size_t>(t.index)].name;
  }
  out += ')';
}

}  // namespace

std::string to_string(const Domain& domain, const Action& action, const Atom& atom) {
  std::string out;
  append_atom(out, domain, action, atom);
  return out;
}

std::string write_domain(const Domain& domain) {
  std::string out;
  out.reserve(1024);
  out += "(define (domain " + domain.name + ")\n";
  if (!domain.requirements.empty()) {
    out += "  (:requirements";
    for (const std::string& r : domain.requirements)
      out += " " + r;
    out += ")\n";
  }
  if (domain.types.size() > 1) {
    std::vector<Type> declared(domain.types.begin() + 1, domain.types.end());
    out += "  (:types ";
    append_typed_list(
        out, domain, declared, [](const Type& t) -> const std::string& { return t.name; },
        [](const Type& t) { return std::vector<TypeId>{t.parent < 0 ? kObjectType : t.parent}; });
    out += ")\n";
  }
  if (!domain.constants.empty()) {
    out += "  (:constants ";
    append_typed_list(
        out, domain, domain.constants, [](const Object& o) -> const std::string& { return o.name; },
        [](const Object& o) { return std::vector<TypeId>{o.type}; });
    out += ")\n";
  }
  out += "  (:predicates";
  for (const Predicate& p : domain.predicates) {
    out += "\n    (" + p.name;
    if (!p.parameters.empty())
      out += ' ';
    append_parameters(out, domain, p.parameters);
    out += ')';
  }
  out += ")\n";
  for (const Action& a : domain.actions) {
    out += "  (:action " + a.name + "\n    :parameters (";
    append_parameters(out, domain, a.parameters);
    out += ")\n    :precondition (and";
    for (const Literal& l : a.precondition) {
      out += ' ';
      if (!l.positive)
        out += "(not ";
      append_atom(out, domain, a, l.atom);
      if (!l.positive)
        out += ')';
    }
    out += ")\n    :effect (and";
    for (const Atom& atom : a.add_effects) {
      out += ' ';
      append_atom(out, domain, a, atom);
    }
    for (const Atom& atom : a.delete_effects) {
      out += " (not ";
      append_atom(out, domain, a, atom);
      out += ')';
    }
    out += "))\n";
  }
  out += ")\n";
  return out;
}

std::string write_problem(const Domain& domain, const Problem& problem) {
  std::string out;
  out.reserve(1024);
  out += "(define (problem " + problem.name + ")\n";
  out += "  (:domain " + (problem.domain_name.empty() ? domain.name : problem.domain_name) + ")\n";
  if (!problem.objects.empty()) {
    out += "  (:objects ";
    append_typed_list(
        out, domain, problem.objects, [](const Object& o) -> const std::string& { return o.name; },
        [](const Object& o) { return std::vector<TypeId>{o.type}; });
    out += ")\n";
  }
  out += "  (:init";
  for (const GroundAtom& atom : problem.init) {
    out += "\n    ";
    out += to_string(domain, problem, atom);
  }
  out += ")\n  (:goal (and";
  for (const GroundLiteral& literal : problem.goal) {
    out += "\n    ";
    out += to_string(domain, problem, literal);
  }
  out += "))\n)\n";
  return out;
}

std::string write_plan(const Domain& domain, const Problem& problem, const Plan& plan) {
  std::string out;
  for (const PlanStep& step : plan) {
    out += to_string(domain, problem, step);
    out += '\n';
  }
  return out;
}

}  // namespace di::pddl

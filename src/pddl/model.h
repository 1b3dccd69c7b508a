// The PDDL model: STRIPS with typing (hierarchies, either), negative preconditions, equality and
// constants. Symbolic data are small value types that refer to each other by integer ids, never by
// pointers, so that domains and problems copy, compare and cross layer boundaries freely.
//
// Names are stored lower-case (PDDL is case-insensitive). Ids:
//   TypeId       index into Domain::types; 0 is always the root type "object".
//   PredicateId  index into Domain::predicates; kEquality stands for "=".
//   ObjectId     index into the problem's object space: the domain's constants first, then the
//                problem's objects (see object_count / object_at).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace di::pddl {

using TypeId = int;
using PredicateId = int;
using ObjectId = int;
using ActionId = int;

inline constexpr TypeId kObjectType = 0;
inline constexpr PredicateId kEquality = -1;

struct Type {
  std::string name;
  TypeId parent = -1;  // -1 only for "object"
  bool operator==(const Type&) const = default;
};

// A typed variable of a predicate or action. More than one type means (either t1 t2 ...).
struct Parameter {
  std::string name;  // with the leading '?'
  std::vector<TypeId> types;
  bool operator==(const Parameter&) const = default;
};

struct Predicate {
  std::string name;
  std::vector<Parameter> parameters;
  int arity() const { return static_cast<int>(parameters.size()); }
  bool operator==(const Predicate&) const = default;
};

// An argument of a lifted atom: one of the action's parameters, or a domain constant.
struct Term {
  enum class Kind : std::uint8_t { kParameter, kConstant };
  Kind kind = Kind::kParameter;
  int index = 0;  // parameter index, or the constant's ObjectId

  static Term parameter(int i) { return Term{Kind::kParameter, i}; }
  static Term constant(ObjectId o) { return Term{Kind::kConstant, o}; }
  bool is_parameter() const { return kind == Kind::kParameter; }
  bool operator==(const Term&) const = default;
};

struct Atom {
  PredicateId predicate = 0;  // or kEquality
  std::vector<Term> args;
  bool operator==(const Atom&) const = default;
};

struct Literal {
  Atom atom;
  bool positive = true;
  bool operator==(const Literal&) const = default;
};

struct Action {
  std::string name;
  std::vector<Parameter> parameters;
  std::vector<Literal> precondition;  // a conjunction
  std::vector<Atom> add_effects;
  std::vector<Atom> delete_effects;
  bool operator==(const Action&) const = default;
};

// The parameters (indices, ascending) that no precondition literal of `action` mentions: the action
// applies whatever object of the parameter's type fills them.
std::vector<int> unconstrained_parameters(const Action& action);

struct Object {
  std::string name;
  TypeId type = kObjectType;
  bool operator==(const Object&) const = default;
};

struct Domain {
  std::string name;
  std::vector<std::string> requirements;  // as declared, e.g. ":strips", ":typing"
  std::vector<Type> types{Type{"object", -1}};
  std::vector<Object> constants;
  std::vector<Predicate> predicates;
  std::vector<Action> actions;

  std::optional<TypeId> find_type(std::string_view name) const;
  std::optional<PredicateId> find_predicate(std::string_view name) const;
  std::optional<ActionId> find_action(std::string_view name) const;
  std::optional<ObjectId> find_constant(std::string_view name) const;
  // True if `type` is `ancestor` or (transitively) declared below it.
  bool is_subtype(TypeId type, TypeId ancestor) const;
  // True if an object of type `type` may bind to a parameter with these (either) types.
  bool fits(TypeId type, const std::vector<TypeId>& allowed) const;

  bool operator==(const Domain&) const = default;
};

struct GroundAtom {
  PredicateId predicate = 0;  // or kEquality
  std::vector<ObjectId> args;
  bool operator==(const GroundAtom&) const = default;
  auto operator<=>(const GroundAtom&) const = default;
};

struct GroundLiteral {
  GroundAtom atom;
  bool positive = true;
  bool operator==(const GroundLiteral&) const = default;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::vector<Object> objects;  // ObjectIds start after the domain's constants
  std::vector<GroundAtom> init;
  std::vector<GroundLiteral> goal;  // a conjunction

  bool operator==(const Problem&) const = default;
};

// One step of a plan: a ground action.
struct PlanStep {
  ActionId action = 0;
  std::vector<ObjectId> args;
  bool operator==(const PlanStep&) const = default;
  auto operator<=>(const PlanStep&) const = default;
};
using Plan = std::vector<PlanStep>;

// An observed execution, as the action-model-learning benchmark AMLGym records it: states[0],
// actions[0], states[1], ..., states[n]. Every state is the set of true atoms (closed world),
// sorted and duplicate-free; action i leads from states[i] to states[i + 1].
struct Trace {
  std::vector<std::vector<GroundAtom>> states;  // actions.size() + 1 of them
  Plan actions;
  bool operator==(const Trace&) const = default;
};

// The object space of a problem: domain constants followed by problem objects.
int object_count(const Domain& domain, const Problem& problem);
const Object& object_at(const Domain& domain, const Problem& problem, ObjectId id);
std::optional<ObjectId> find_object(const Domain& domain, const Problem& problem,
                                    std::string_view name);

// Human-readable forms, e.g. "(on a b)", "(not (clear a))", "(stack a b)".
std::string to_string(const Domain& domain, const Problem& problem, const GroundAtom& atom);
std::string to_string(const Domain& domain, const Problem& problem, const GroundLiteral& literal);
std::string to_string(const Domain& domain, const Problem& problem, const PlanStep& step);

}  // namespace di::pddl

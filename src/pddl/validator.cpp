#include "pddl/validator.h"

#include <fmt/format.h>

namespace di::pddl {

namespace {

std::string type_names(const Domain& domain, const std::vector<TypeId>& types) {
  if (types.size() == 1) {
    return fmt::format("'{}'", domain.types[static_cast<std::size_t>(types[0])].name);
  }
  std::string s = "(either";
  for (TypeId t : types)
    s += " " + domain.types[static_cast<std::size_t>(t)].name;
  return s + ")";
}

// Why a step cannot be applied at all, or "" when its action and arguments are well-formed.
std::string malformed(const Domain& domain, const Problem& problem, const PlanStep& step) {
  if (step.action < 0 || step.action >= static_cast<int>(domain.actions.size())) {
    return fmt::format("no action with id {}", step.action);
  }
  const Action& action = domain.actions[static_cast<std::size_t>(step.action)];
  if (step.args.size() != action.parameters.size()) {
    return fmt::format("action '{}' takes {} arguments, got {}", action.name,
                       action.parameters.size(), step.args.size());
  }
  const int n = object_count(domain, problem);
  for (std::size_t i = 0; i < step.args.size(); ++i) {
    ObjectId id = step.args[i];
    if (id < 0 || id >= n)
      return fmt::format("no object with id {}", id);
    const Object& o = object_at(domain, problem, id);
    const Parameter& p = action.parameters[i];
    if (!domain.fits(o.type, p.types)) {
      return fmt::format("object '{}' of type '{}' cannot bind parameter {} of type {}", o.name,
                         domain.types[static_cast<std::size_t>(o.type)].name, p.name,
                         type_names(domain, p.types));
    }
  }
  return "";
}

// A step as text even when it is malformed (describe must never fail).
std::string step_text(const Domain& domain, const Problem& problem, const PlanStep& step) {
  const int n = object_count(domain, problem);
  std::string s = "(";
  if (step.action >= 0 && step.action < static_cast<int>(domain.actions.size())) {
    s += domain.actions[static_cast<std::size_t>(step.action)].name;
  } else {
    s += fmt::format("#{}", step.action);
  }
  for (ObjectId id : step.args) {
    s += ' ';
    s += id >= 0 && id < n ? object_at(domain, problem, id).name : fmt::format("#{}", id);
  }
  return s + ")";
}

}  // namespace

GroundAtom ground(const Atom& atom, std::span<const ObjectId> args) {
  GroundAtom g{atom.predicate, {}};
  g.args.reserve(atom.args.size());
  for (const Term& t : atom.args) {
    g.args.push_back(t.is_parameter() ? args[static_cast<std::size_t>(t.index)] : t.index);
  }
  return g;
}

bool holds(const State& state, const GroundLiteral& literal) {
  bool truth = literal.atom.predicate == kEquality
                   ? literal.atom.args.size() == 2 && literal.atom.args[0] == literal.atom.args[1]
                   : state.count(literal.atom) > 0;
  return truth == literal.positive;
}

std::optional<GroundLiteral> false_precondition(const Domain& domain, const State& state,
                                                const PlanStep& step) {
  const Action& action = domain.actions[static_cast<std::size_t>(step.action)];
  for (const Literal& l : action.precondition) {
    GroundLiteral g{ground(l.atom, step.args), l.positive};
    if (!holds(state, g))
      return g;
  }
  return std::nullopt;
}

void apply(const Domain& domain, State& state, const PlanStep& step) {
  const Action& action = domain.actions[static_cast<std::size_t>(step.action)];
  std::vector<GroundAtom> adds;
  adds.reserve(action.add_effects.size());
  for (const Atom& a : action.add_effects)
    adds.push_back(ground(a, step.args));
  for (const Atom& a : action.delete_effects)
    state.erase(ground(a, step.args));
  for (GroundAtom& a : adds)
    state.insert(std::move(a));
}

ValidationResult validate(const Domain& domain, const Problem& problem, const Plan& plan) {
  ValidationResult result;
  State state(problem.init.begin(), problem.init.end());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& step = plan[i];
    if (std::string why = malformed(domain, problem, step); !why.empty()) {
      result.failed_step = static_cast<int>(i);
      result.failure = std::move(why);
      return result;
    }
    if (auto g = false_precondition(domain, state, step)) {
      result.failed_step = static_cast<int>(i);
      result.failed_precondition = std::move(*g);
      return result;
    }
    apply(domain, state, step);
  }
  for (const GroundLiteral& g : problem.goal) {
    if (!holds(state, g))
      result.unmet_goals.push_back(g);
  }
  result.valid = result.unmet_goals.empty();
  return result;
}

std::string ValidationResult::describe(const Domain& domain, const Problem& problem,
                                       const Plan& plan) const {
  if (valid) {
    return fmt::format("valid: {} step{} reach{} the goal", plan.size(),
                       plan.size() == 1 ? "" : "s", plan.size() == 1 ? "es" : "");
  }
  if (failed_step) {
    auto i = static_cast<std::size_t>(*failed_step);
    std::string step = i < plan.size() ? step_text(domain, problem, plan[i]) : "(?)";
    std::string prefix = fmt::format("step {} {}: ", i + 1, step);
    if (failed_precondition) {
      return prefix + fmt::format("precondition {} is false",
                                  to_string(domain, problem, *failed_precondition));
    }
    return prefix + (failure.empty() ? "cannot be applied" : failure);
  }
  std::string s = "goal not reached: ";
  for (std::size_t i = 0; i < unmet_goals.size(); ++i) {
    if (i > 0)
      s += ", ";
    s += to_string(domain, problem, unmet_goals[i]);
  }
  return s + " unmet";
}

}  // namespace di::pddl

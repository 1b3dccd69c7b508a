#include "inference/domain_builder.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"
#include "tamp/arguments.h"
#include "tamp/execution.h"

namespace di::inference {

namespace {

using tamp::LogicalState;
using tamp::NamedAtom;

std::string atom_text(const NamedAtom& atom) {
  std::string out = "(" + atom.predicate;
  for (const std::string& a : atom.args)
    out += " " + a;
  return out + ")";
}

pddl::TypeId type_id(const tamp::Signature& signature, const std::string& name,
                     const std::string& what) {
  auto t = signature.types.find_type(name);
  if (!t)
    throw InputError(
        fmt::format("{}: unknown type '{}' (not in the vocabulary's hierarchy)", what, name));
  return *t;
}

std::vector<pddl::Parameter> parameters_of(const tamp::Signature& signature,
                                           const tamp::ElementSignature& element) {
  std::vector<pddl::Parameter> params;
  for (std::size_t i = 0; i < element.parameter_types.size(); ++i)
    params.push_back(pddl::Parameter{
        fmt::format("?x{}", i + 1),
        {type_id(signature, element.parameter_types[i], "'" + element.name + "'")}});
  return params;
}

std::vector<LiftedAtom> intersect(const std::vector<LiftedAtom>& a,
                                  const std::vector<LiftedAtom>& b) {
  std::vector<LiftedAtom> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

std::vector<LiftedAtom> difference(const std::vector<LiftedAtom>& a,
                                   const std::vector<LiftedAtom>& b) {
  std::vector<LiftedAtom> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// Checks a trajectory against the signature; every error names where it is.
class TrajectoryChecker {
 public:
  TrajectoryChecker(const tamp::Signature& signature, const demo::LogicalTrajectory& trajectory,
                    std::string where)
      : signature_(signature), where_(std::move(where)) {
    for (const pddl::Object& c : signature.types.constants)
      objects_.emplace(c.name, c.type);
    for (const tamp::ObjectDecl& o : trajectory.objects) {
      pddl::TypeId t = type_id(signature, o.type, where_ + ": object '" + o.name + "'");
      if (!objects_.emplace(o.name, t).second)
        fail(fmt::format("object '{}' is declared twice", o.name));
    }
    check_state(trajectory.initial, "initial state");
    check_state(trajectory.final, "final state");
    for (std::size_t s = 0; s < trajectory.steps.size(); ++s) {
      const demo::LogicalStep& step = trajectory.steps[s];
      std::string at = fmt::format("step {} ({}", s + 1, step.action);
      for (const std::string& a : step.args)
        at += " " + a;
      at += ")";
      auto a = signature.find_action(step.action);
      if (!a)
        fail(fmt::format("{}: unknown action '{}'", at, step.action));
      const auto& sig = signature.actions[static_cast<std::size_t>(*a)];
      check_args(step.args, sig, at);
      check_state(step.pre_image, at + " pre-image");
      check_state(step.post_image, at + " post-image");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + ": " + what); }

  void check_args(const std::vector<std::string>& args, const tamp::ElementSignature& sig,
                  const std::string& at) const {
    std::vector<tamp::ArgumentInfo> infos;
    for (const std::string& name : args) {
      const auto o = objects_.find(name);
      if (o == objects_.end()) {
        infos.push_back(
            {.name = name, .type = std::nullopt, .fixture = std::nullopt, .known = false});
      } else {
        infos.push_back({.name = name,
                         .type = signature_.types.types[static_cast<std::size_t>(o->second)].name,
                         .fixture = std::nullopt,
                         .known = true});
      }
    }
    if (const auto e = tamp::argument_error(signature_, sig, infos))
      fail(fmt::format("{}: {}", at, e->message));
  }

  void check_state(const LogicalState& state, const std::string& what) const {
    for (const NamedAtom& atom : state) {
      auto p = signature_.find_predicate(atom.predicate);
      if (!p)
        fail(fmt::format("{}: atom {} uses unknown predicate '{}'", what, atom_text(atom),
                         atom.predicate));
      check_args(atom.args, signature_.predicates[static_cast<std::size_t>(*p)],
                 what + ": atom " + atom_text(atom));
    }
  }

  const tamp::Signature& signature_;
  std::string where_;
  std::map<std::string, pddl::TypeId> objects_;
};

pddl::Atom to_pddl(const LiftedAtom& atom, const std::vector<int>& predicate_ids) {
  pddl::Atom out;
  out.predicate = atom.predicate == pddl::kEquality
                      ? pddl::kEquality
                      : predicate_ids[static_cast<std::size_t>(atom.predicate)];
  for (int p : atom.params)
    out.args.push_back(is_constant_term(p) ? pddl::Term::constant(term_constant(p))
                                           : pddl::Term::parameter(p));
  return out;
}

// Calls f(terms) for every choice of one term per position (`choices` non-empty at each).
template <class F>
void for_each_choice(const std::vector<std::vector<int>>& choices, const F& f) {
  std::vector<std::size_t> pick(choices.size(), 0);
  std::vector<int> terms(choices.size());
  for (;;) {
    for (std::size_t j = 0; j < choices.size(); ++j)
      terms[j] = choices[j][pick[j]];
    f(terms);
    std::size_t j = 0;
    while (j < choices.size() && ++pick[j] == choices[j].size())
      pick[j++] = 0;
    if (j == choices.size())
      return;
  }
}

// Every lifted atom over an action's parameters and the signature's constants whose terms' types
// fit the predicate's parameters, without a parameter twice in one atom: the candidates of negative
// preconditions.
std::vector<LiftedAtom> typed_atoms(const tamp::Signature& signature,
                                    const tamp::ElementSignature& action) {
  const pddl::Domain& types = signature.types;
  std::vector<std::pair<int, pddl::TypeId>> terms;  // (term, its type)
  for (std::size_t i = 0; i < action.parameter_types.size(); ++i)
    terms.emplace_back(static_cast<int>(i), *types.find_type(action.parameter_types[i]));
  for (std::size_t k = 0; k < types.constants.size(); ++k)
    terms.emplace_back(constant_term(static_cast<pddl::ObjectId>(k)), types.constants[k].type);
  std::vector<LiftedAtom> out;
  for (std::size_t p = 0; p < signature.predicates.size(); ++p) {
    std::vector<std::vector<int>> choices;
    for (const std::string& type : signature.predicates[p].parameter_types) {
      const pddl::TypeId want = *types.find_type(type);
      std::vector<int> fitting;
      for (const auto& [term, t] : terms)
        if (types.is_subtype(t, want))
          fitting.push_back(term);
      choices.push_back(std::move(fitting));
    }
    if (std::any_of(choices.begin(), choices.end(), [](const auto& c) { return c.empty(); }))
      continue;
    for_each_choice(choices, [&](const std::vector<int>& terms) {
      std::vector<int> used;
      for (int t : terms)
        if (!is_constant_term(t))
          used.push_back(t);
      std::sort(used.begin(), used.end());
      if (std::adjacent_find(used.begin(), used.end()) == used.end())
        out.push_back(LiftedAtom{static_cast<int>(p), terms});
    });
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::string to_string(const FreeParameter& free) {
  std::string out = fmt::format("{} ?x{}", free.action, free.parameter + 1);
  if (free.bound_in_demonstrations.empty())
    return out + " (never bound in the demonstrations)";
  return out + fmt::format(" (bound in the demonstrations by {})",
                           fmt::join(free.bound_in_demonstrations, " "));
}

std::string to_string(const tamp::NamedAtom& atom) {
  return atom_text(atom);
}

std::vector<LiftedAtom> lift(const tamp::Signature& signature, const tamp::LogicalState& image,
                             std::span<const std::string> args) {
  std::set<LiftedAtom> out;
  for (const NamedAtom& atom : image) {
    auto p = signature.find_predicate(atom.predicate);
    if (!p)
      continue;
    // Every parameter position each argument can be read as; an atom with an argument outside
    // the instance is dropped.
    std::vector<std::vector<int>> choices;
    bool relevant = true;
    for (const std::string& a : atom.args) {
      std::vector<int> positions;
      for (std::size_t i = 0; i < args.size(); ++i)
        if (args[i] == a)
          positions.push_back(static_cast<int>(i));
      if (const auto k = signature.types.find_constant(a))
        positions.push_back(constant_term(*k));
      if (positions.empty()) {
        relevant = false;
        break;
      }
      choices.push_back(std::move(positions));
    }
    if (!relevant)
      continue;
    for_each_choice(choices, [&](const std::vector<int>& terms) {
      out.insert(LiftedAtom{*p, terms});
    });
  }
  return {out.begin(), out.end()};
}

DomainBuilder::DomainBuilder(tamp::Signature signature,
                             std::vector<demo::LogicalTrajectory> trajectories,
                             BuildOptions options, const std::string& source)
    : signature_(std::move(signature)),
      trajectories_(std::move(trajectories)),
      options_(std::move(options)),
      models_(signature_.actions.size()) {
  for (const auto& e : signature_.predicates)
    parameters_of(signature_, e);  // checks the type names
  for (const auto& e : signature_.actions)
    parameters_of(signature_, e);
  for (std::size_t t = 0; t < trajectories_.size(); ++t) {
    std::string where =
        trajectories_.size() == 1 ? source : fmt::format("{} (trajectory {})", source, t + 1);
    TrajectoryChecker(signature_, trajectories_[t], where);
  }
  for (const demo::LogicalTrajectory& trajectory : trajectories_) {
    for (const demo::LogicalStep& step : trajectory.steps) {
      auto a = static_cast<std::size_t>(*signature_.find_action(step.action));
      ActionModel& m = models_[a];
      auto pre = lift(signature_, step.pre_image, step.args);
      auto post = lift(signature_, step.post_image, step.args);
      if (m.instances == 0) {
        m.pre = std::move(pre);
        m.post = std::move(post);
      } else {
        m.pre = intersect(m.pre, pre);
        m.post = intersect(m.post, post);
      }
      ++m.instances;
    }
  }
  learn_beyond_intersections();
}

void DomainBuilder::learn_beyond_intersections() {
  const std::size_t n = signature_.actions.size();
  // Per action: the readings of every atom an instance saw go from true to false, and every
  // lifted atom some post-image holds.
  std::vector<std::vector<std::vector<LiftedAtom>>> changes(n);
  std::vector<std::set<LiftedAtom>> post_union(n);
  std::vector<std::optional<std::vector<LiftedAtom>>> negative(n);
  // (i, j) -> {always equal, never equal}, for the parameter pairs of compatible types.
  std::vector<std::map<std::pair<int, int>, std::pair<bool, bool>>> pairs(n);
  if (options_.equality) {
    for (std::size_t a = 0; a < n; ++a) {
      const auto& types = signature_.actions[a].parameter_types;
      for (std::size_t i = 0; i < types.size(); ++i)
        for (std::size_t j = i + 1; j < types.size(); ++j)
          if (signature_.is_a(types[i], types[j]) || signature_.is_a(types[j], types[i]))
            pairs[a][{static_cast<int>(i), static_cast<int>(j)}] = {true, true};
    }
  }
  for (const demo::LogicalTrajectory& trajectory : trajectories_) {
    for (const demo::LogicalStep& step : trajectory.steps) {
      const auto a = static_cast<std::size_t>(*signature_.find_action(step.action));
      for (const NamedAtom& atom : step.pre_image) {
        if (step.post_image.count(atom) > 0)
          continue;
        auto readings = lift(signature_, LogicalState{atom}, step.args);
        if (!readings.empty())
          changes[a].push_back(std::move(readings));
      }
      for (LiftedAtom& l : lift(signature_, step.post_image, step.args))
        post_union[a].insert(std::move(l));
      if (options_.negative_preconditions) {
        if (!negative[a])
          negative[a] = typed_atoms(signature_, signature_.actions[a]);
        std::erase_if(*negative[a], [&](const LiftedAtom& l) {
          return step.pre_image.count(ground(signature_, l, step.args)) > 0;
        });
      }
      for (auto& [ij, flags] : pairs[a]) {
        const bool same = step.args[static_cast<std::size_t>(ij.first)] ==
                          step.args[static_cast<std::size_t>(ij.second)];
        flags.first = flags.first && same;
        flags.second = flags.second && !same;
      }
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    ActionModel& m = models_[a];
    // A reading can be a delete only if no post-image holds it. A change is explained by the
    // precondition's deletes, else by its one reading left; the changes no such reading explains
    // keep all of theirs.
    for (auto& readings : changes[a])
      std::erase_if(readings, [&](const LiftedAtom& l) { return post_union[a].count(l) > 0; });
    const std::vector<LiftedAtom> necessary = difference(m.pre, m.post);
    if (!options_.observed_deletes)
      changes[a].clear();
    std::set<LiftedAtom> deletes(necessary.begin(), necessary.end());
    for (const auto& readings : changes[a])
      if (readings.size() == 1)
        deletes.insert(readings.front());
    std::set<LiftedAtom> ambiguous;
    for (const auto& readings : changes[a])
      if (std::none_of(readings.begin(), readings.end(),
                       [&](const LiftedAtom& l) { return deletes.count(l) > 0; }))
        ambiguous.insert(readings.begin(), readings.end());
    deletes.insert(ambiguous.begin(), ambiguous.end());
    m.deletes.assign(deletes.begin(), deletes.end());
    if (m.instances > 0 && negative[a])
      m.negative = std::move(*negative[a]);
    if (m.instances == 0)
      continue;
    for (const auto& [ij, flags] : pairs[a]) {
      if (flags.first)
        m.equal.push_back(LiftedAtom{pddl::kEquality, {ij.first, ij.second}});
      if (flags.second)
        m.distinct.push_back(LiftedAtom{pddl::kEquality, {ij.first, ij.second}});
    }
  }
}

int DomainBuilder::instance_count(int action) const {
  return models_.at(static_cast<std::size_t>(action)).instances;
}

const std::vector<LiftedAtom>& DomainBuilder::precondition(int action) const {
  return models_.at(static_cast<std::size_t>(action)).pre;
}

const std::vector<LiftedAtom>& DomainBuilder::post_image(int action) const {
  return models_.at(static_cast<std::size_t>(action)).post;
}

const std::vector<LiftedAtom>& DomainBuilder::delete_effects(int action) const {
  return models_.at(static_cast<std::size_t>(action)).deletes;
}

const std::vector<LiftedAtom>& DomainBuilder::negative_precondition(int action) const {
  return models_.at(static_cast<std::size_t>(action)).negative;
}

bool DomainBuilder::adds(int action, int predicate) const {
  const ActionModel& m = models_.at(static_cast<std::size_t>(action));
  for (const LiftedAtom& atom : difference(m.post, m.pre))
    if (atom.predicate == predicate)
      return true;
  return false;
}

bool DomainBuilder::deletes(const PreconditionAtom& atom) const {
  const ActionModel& m = models_.at(static_cast<std::size_t>(atom.action));
  return std::binary_search(m.pre.begin(), m.pre.end(), atom.atom) &&
         !std::binary_search(m.post.begin(), m.post.end(), atom.atom);
}

std::vector<DemonstratedStep> DomainBuilder::provenance(const PreconditionAtom& atom) const {
  const std::string& name = signature_.actions.at(static_cast<std::size_t>(atom.action)).name;
  std::vector<DemonstratedStep> out;
  for (std::size_t t = 0; t < trajectories_.size(); ++t) {
    const std::vector<demo::LogicalStep>& steps = trajectories_[t].steps;
    for (std::size_t s = 0; s < steps.size(); ++s) {
      if (steps[s].action != name)
        continue;
      out.push_back({static_cast<int>(t), static_cast<int>(s),
                     tamp::step_text(steps[s].action, steps[s].args),
                     atom_text(ground(signature_, atom.atom, steps[s].args))});
    }
  }
  return out;
}

BuiltDomain DomainBuilder::build(const DomainSet& set,
                                 std::span<const PreconditionAtom> dropped) const {
  BuiltDomain out;
  pddl::Domain& d = out.domain;
  d.name = options_.domain_name;
  d.requirements = {":strips", ":typing"};
  d.types = signature_.types.types;
  d.constants = signature_.types.constants;
  std::vector<int> predicate_ids(signature_.predicates.size(), -1);
  for (int p : set.predicates()) {
    const auto& sig = signature_.predicates.at(static_cast<std::size_t>(p));
    predicate_ids[static_cast<std::size_t>(p)] = static_cast<int>(d.predicates.size());
    d.predicates.push_back(pddl::Predicate{sig.name, parameters_of(signature_, sig)});
  }
  auto restrict_to_set = [&](const std::vector<LiftedAtom>& atoms) {
    std::vector<LiftedAtom> kept;
    for (const LiftedAtom& a : atoms)
      if (set.contains_predicate(a.predicate))
        kept.push_back(a);
    return kept;
  };
  for (int a : set.actions()) {
    const auto& sig = signature_.actions.at(static_cast<std::size_t>(a));
    const ActionModel& m = models_[static_cast<std::size_t>(a)];
    if (m.instances == 0) {
      out.unbuilt_actions.push_back(sig.name);
      continue;
    }
    pddl::Action action;
    action.name = sig.name;
    action.parameters = parameters_of(signature_, sig);
    auto pre = restrict_to_set(m.pre);
    auto post = restrict_to_set(m.post);
    for (const LiftedAtom& l : pre) {
      const bool left_out =
          std::find(dropped.begin(), dropped.end(), PreconditionAtom{a, l}) != dropped.end();
      if (!left_out)
        action.precondition.push_back(pddl::Literal{to_pddl(l, predicate_ids), true});
    }
    for (const LiftedAtom& l : m.equal)
      action.precondition.push_back(pddl::Literal{to_pddl(l, predicate_ids), true});
    for (const LiftedAtom& l : restrict_to_set(m.negative))
      action.precondition.push_back(pddl::Literal{to_pddl(l, predicate_ids), false});
    for (const LiftedAtom& l : m.distinct)
      action.precondition.push_back(pddl::Literal{to_pddl(l, predicate_ids), false});
    for (const LiftedAtom& l : difference(post, pre))
      action.add_effects.push_back(to_pddl(l, predicate_ids));
    for (const LiftedAtom& l : restrict_to_set(m.deletes))
      action.delete_effects.push_back(to_pddl(l, predicate_ids));
    for (const int k : pddl::unconstrained_parameters(action)) {
      FreeParameter free{sig.name, k, {}};
      for (const LiftedAtom& l : m.pre)
        if (std::find(l.params.begin(), l.params.end(), k) != l.params.end())
          free.bound_in_demonstrations.push_back(to_string(signature_, l));
      out.free_parameters.push_back(std::move(free));
    }
    d.actions.push_back(std::move(action));
  }
  auto uses = [&](auto&& test) {
    return std::any_of(d.actions.begin(), d.actions.end(), [&](const pddl::Action& a) {
      return std::any_of(a.precondition.begin(), a.precondition.end(), test);
    });
  };
  if (uses([](const pddl::Literal& l) { return !l.positive; }))
    d.requirements.push_back(":negative-preconditions");
  if (uses([](const pddl::Literal& l) { return l.atom.predicate == pddl::kEquality; }))
    d.requirements.push_back(":equality");
  return out;
}

BuiltDomain build_domain(const tamp::Signature& signature, const DomainSet& set,
                         std::span<const demo::LogicalTrajectory> trajectories,
                         const BuildOptions& options) {
  DomainBuilder builder(signature, {trajectories.begin(), trajectories.end()}, options);
  return builder.build(set);
}

BuiltProblem build_problem(const pddl::Domain& domain, std::span<const tamp::ObjectDecl> objects,
                           const tamp::LogicalState& initial, std::span<const tamp::NamedAtom> goal,
                           const std::string& name) {
  BuiltProblem out;
  pddl::Problem& p = out.problem;
  p.name = name;
  p.domain_name = domain.name;
  std::map<std::string, pddl::ObjectId> ids;
  for (std::size_t k = 0; k < domain.constants.size(); ++k)
    ids.emplace(domain.constants[k].name, static_cast<pddl::ObjectId>(k));
  for (const tamp::ObjectDecl& o : objects) {
    auto t = domain.find_type(o.type);
    if (!t)
      throw InputError(
          fmt::format("problem '{}': object '{}' has unknown type '{}'", name, o.name, o.type));
    auto id = static_cast<pddl::ObjectId>(domain.constants.size() + p.objects.size());
    if (!ids.emplace(o.name, id).second)
      throw InputError(fmt::format("problem '{}': object '{}' is declared twice", name, o.name));
    p.objects.push_back(pddl::Object{o.name, *t});
  }
  // nullopt: the domain lacks the predicate.
  auto ground = [&](const NamedAtom& atom, const char* part) -> std::optional<pddl::GroundAtom> {
    auto pred = domain.find_predicate(atom.predicate);
    if (!pred)
      return std::nullopt;
    const pddl::Predicate& decl = domain.predicates[static_cast<std::size_t>(*pred)];
    if (static_cast<int>(atom.args.size()) != decl.arity())
      throw InputError(fmt::format("problem '{}': {} atom {}: '{}' takes {} arguments", name, part,
                                   atom_text(atom), decl.name, decl.arity()));
    pddl::GroundAtom g{*pred, {}};
    for (const std::string& a : atom.args) {
      auto it = ids.find(a);
      if (it == ids.end())
        throw InputError(fmt::format("problem '{}': {} atom {}: undeclared object '{}'", name, part,
                                     atom_text(atom), a));
      g.args.push_back(it->second);
    }
    return g;
  };
  std::set<pddl::GroundAtom> init;
  for (const NamedAtom& atom : initial)
    if (auto g = ground(atom, "initial"))
      init.insert(std::move(*g));
  p.init.assign(init.begin(), init.end());
  for (const NamedAtom& atom : goal) {
    if (auto g = ground(atom, "goal"))
      p.goal.push_back(pddl::GroundLiteral{std::move(*g), true});
    else
      out.unexpressed_goal.push_back(atom);
  }
  return out;
}

}  // namespace di::inference

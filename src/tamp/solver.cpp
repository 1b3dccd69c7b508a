#include "tamp/solver.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "core/error.h"
#include "core/rng.h"
#include "core/timer.h"
#include "tamp/vocabulary.h"

namespace di::tamp {

namespace {

// The domain with ground actions `blocked` made inapplicable in the initial state only: every
// action records that something has happened (di-moved); a blocked action splits into a copy for
// the first step, which also requires that its arguments are not blocked, and one for later steps.
pddl::Domain with_exclusions(const pddl::Domain& domain, const pddl::Plan& blocked,
                             std::vector<int>& original) {
  pddl::Domain d = domain;
  d.actions.clear();
  original.clear();
  const auto moved = static_cast<pddl::PredicateId>(d.predicates.size());
  d.predicates.push_back({"di-moved", {}});
  for (std::size_t i = 0; i < domain.actions.size(); ++i) {
    pddl::Action a = domain.actions[i];
    a.add_effects.push_back({moved, {}});
    const bool is_blocked = std::any_of(blocked.begin(), blocked.end(), [&](const auto& s) {
      return s.action == static_cast<int>(i);
    });
    if (!is_blocked) {
      d.actions.push_back(a);
      original.push_back(static_cast<int>(i));
      continue;
    }
    const auto block = static_cast<pddl::PredicateId>(d.predicates.size());
    d.predicates.push_back({"di-blocked-" + a.name, a.parameters});
    pddl::Action first = a;
    first.precondition.push_back({{moved, {}}, false});
    pddl::Atom b{block, {}};
    for (std::size_t k = 0; k < a.parameters.size(); ++k)
      b.args.push_back(pddl::Term::parameter(static_cast<int>(k)));
    first.precondition.push_back({b, false});
    pddl::Action later = a;
    later.name += "-later";
    later.precondition.push_back({{moved, {}}, true});
    d.actions.push_back(first);
    original.push_back(static_cast<int>(i));
    d.actions.push_back(later);
    original.push_back(static_cast<int>(i));
  }
  return d;
}

// The vocabulary type's chain of ancestors, nearest first.
std::vector<std::string> ancestors(const std::string& type) {
  const pddl::Domain& t = Vocabulary::standard().signature().types;
  std::vector<std::string> out;
  auto id = t.find_type(type);
  while (id && *id >= 0) {
    out.push_back(t.types[static_cast<std::size_t>(*id)].name);
    const int parent = t.types[static_cast<std::size_t>(*id)].parent;
    if (parent < 0)
      break;
    id = parent;
  }
  if (out.empty())
    out.push_back("object");
  return out;
}

std::string step_text(const std::string& action, const std::vector<std::string>& args) {
  std::string s = "(" + action;
  for (const auto& a : args)
    s += " " + a;
  return s + ")";
}

// One step's skill, from the memo when it has the answer.
motion::SkillResult run_step(const motion::SkillLibrary& skills, const std::string& action,
                             const world::Scene& scene, const std::vector<std::string>& args,
                             motion::SkillContext& context, Rng& rng, SkillMemo* memo,
                             SolveResult& result) {
  if (!memo) {
    motion::SkillResult r = skills.run(action, scene, args, context);
    result.motion_s += r.milliseconds / 1e3;
    return r;
  }
  const std::string key = SkillMemo::key(scene, action, args);
  if (const SkillMemo::Answer* answer = memo->find(key, rng)) {
    result.memoized_motion_queries += answer->result.queries;
    rng = answer->rng_after;
    return answer->result;
  }
  const Rng before = rng;
  motion::SkillResult r = skills.run(action, scene, args, context);
  result.motion_s += r.milliseconds / 1e3;
  memo->add(key, before, r, rng);
  return r;
}

planner::Options planner_options(const SolveOptions& options, double seconds) {
  planner::Options po;
  po.search = options.search;
  po.limits.time_s = std::max(0.01, seconds);
  po.tie_breaking_seed = options.planner_tie_breaking_seed;
  return po;
}

}  // namespace

void check_domain(const pddl::Domain& domain) {
  const Signature& sig = Vocabulary::standard().signature();
  for (const pddl::Type& t : domain.types) {
    if (!sig.types.find_type(t.name)) {
      throw InputError(
          fmt::format("domain '{}': type '{}' is not in the vocabulary", domain.name, t.name));
    }
  }
  if (!domain.constants.empty()) {
    throw InputError(
        fmt::format("domain '{}': constants are not supported by the TAMP solver", domain.name));
  }
  for (const pddl::Predicate& p : domain.predicates) {
    const auto i = sig.find_predicate(p.name);
    if (!i) {
      throw InputError(
          fmt::format("domain '{}': predicate '{}' is not in the vocabulary", domain.name, p.name));
    }
    const auto n = sig.predicates[static_cast<std::size_t>(*i)].parameter_types.size();
    if (static_cast<std::size_t>(p.arity()) != n) {
      throw InputError(
          fmt::format("domain '{}': predicate '{}' takes {} argument(s) in the "
                      "vocabulary, not {}",
                      domain.name, p.name, n, p.arity()));
    }
  }
  for (const pddl::Action& a : domain.actions) {
    const auto i = sig.find_action(a.name);
    if (!i) {
      throw InputError(
          fmt::format("domain '{}': action '{}' is not in the vocabulary", domain.name, a.name));
    }
    const auto n = sig.actions[static_cast<std::size_t>(*i)].parameter_types.size();
    if (a.parameters.size() != n) {
      throw InputError(
          fmt::format("domain '{}': action '{}' takes {} argument(s) in the vocabulary, not {}",
                      domain.name, a.name, n, a.parameters.size()));
    }
  }
}

bool build_planning_problem(const pddl::Domain& domain, const TampProblem& problem,
                            const world::Scene& scene, pddl::Problem& out, std::string& why) {
  const Vocabulary& v = Vocabulary::standard();
  out = {};
  out.name = problem.name;
  out.domain_name = domain.name;
  std::map<std::string, pddl::ObjectId, std::less<>> ids;
  for (const demo::ObjectDecl& o : problem.objects) {
    pddl::TypeId type = pddl::kObjectType;
    for (const std::string& a : ancestors(o.type)) {
      if (const auto t = domain.find_type(a)) {
        type = *t;
        break;
      }
    }
    ids[o.name] = static_cast<pddl::ObjectId>(out.objects.size());
    out.objects.push_back({o.name, type});
  }
  std::vector<std::string> names;
  for (const pddl::Predicate& p : domain.predicates)
    names.push_back(p.name);
  if (!names.empty()) {
    for (const demo::NamedAtom& atom : v.abstract(scene, problem.objects, names)) {
      const auto p = domain.find_predicate(atom.predicate);
      pddl::GroundAtom g{*p, {}};
      bool fits = true;
      for (std::size_t k = 0; k < atom.args.size(); ++k) {
        const pddl::ObjectId id = ids.at(atom.args[k]);
        fits = fits &&
               domain.fits(out.objects[static_cast<std::size_t>(id)].type,
                           domain.predicates[static_cast<std::size_t>(*p)].parameters[k].types);
        g.args.push_back(id);
      }
      if (fits)
        out.init.push_back(std::move(g));
    }
  }
  for (const demo::NamedAtom& atom : problem.goal) {
    const auto p = domain.find_predicate(atom.predicate);
    if (!p || domain.predicates[static_cast<std::size_t>(*p)].arity() !=
                  static_cast<int>(atom.args.size())) {
      why = fmt::format("the domain cannot express the goal: it has no predicate '{}'",
                        atom.predicate);
      return false;
    }
    pddl::GroundLiteral g{{*p, {}}, true};
    for (const std::string& a : atom.args) {
      const auto it = ids.find(a);
      if (it == ids.end()) {
        why = fmt::format("goal atom names an unknown object '{}'", a);
        return false;
      }
      g.atom.args.push_back(it->second);
    }
    out.goal.push_back(std::move(g));
  }
  return true;
}

bool goal_holds(const TampProblem& problem, const world::Scene& scene, std::string* unmet) {
  const Vocabulary& v = Vocabulary::standard();
  for (const demo::NamedAtom& atom : problem.goal) {
    if (!v.holds(scene, atom)) {
      if (unmet)
        *unmet = step_text(atom.predicate, atom.args);
      return false;
    }
  }
  return true;
}

TampSolver::TampSolver(world::Robot robot) : robot_(std::move(robot)) {}

SolveResult TampSolver::solve(const pddl::Domain& domain, const TampProblem& problem,
                              const SolveOptions& options) const {
  check_domain(domain);
  const Vocabulary& v = Vocabulary::standard();
  Stopwatch clock;
  const Deadline deadline = Deadline::after_seconds(options.time_limit);
  Rng rng(options.seed);
  motion::MotionPlanner motion_planner(options.motion);
  motion::SkillContext context(robot_, motion_planner, rng, options.skills);
  SolveResult result;
  world::Scene scene = problem.scene;
  auto finish = [&](bool success, std::string reason) {
    result.success = success;
    result.reason = std::move(reason);
    result.motion_queries = motion_planner.stats().queries;
    result.time_s = clock.seconds();
    result.final_scene = scene;
    return result;
  };
  for (const TaskRule& rule : problem.rules) {
    if (auto why = rule.violated(scene))
      return finish(false, "the initial scene breaks " + *why);
  }
  pddl::Plan blocked;
  while (true) {
    pddl::Problem task;
    std::string why;
    if (!build_planning_problem(domain, problem, scene, task, why))
      return finish(false, why);
    std::vector<int> original;
    const pddl::Domain used = blocked.empty() ? domain : with_exclusions(domain, blocked, original);
    planner::Result planned;
    if (options.first_plan && result.plan.empty() && result.replans == 0) {
      for (const pddl::PlanStep& step : *options.first_plan) {
        if (step.action < 0 || static_cast<std::size_t>(step.action) >= domain.actions.size() ||
            step.args.size() !=
                domain.actions[static_cast<std::size_t>(step.action)].parameters.size())
          throw InputError("the plan given to the TAMP solver does not fit the domain");
      }
      planned.status = planner::Status::kSolved;
      planned.plan = *options.first_plan;
    } else {
      ++result.planner_calls;
      Stopwatch planning;
      planned = planner::solve(used, task,
                               planner_options(options, options.time_limit - clock.seconds()));
      result.planning_s += planning.seconds();
    }
    if (!planned.solved()) {
      if (planned.status == planner::Status::kTimeLimit || deadline.expired()) {
        result.limit_hit = true;
        return finish(false, "time limit hit while planning");
      }
      return finish(false, fmt::format("the task planner found no plan ({})",
                                       planner::to_string(planned.status)));
    }
    bool replanned = false;
    for (std::size_t k = 0; k < planned.plan.size(); ++k) {
      if (deadline.expired()) {
        result.limit_hit = true;
        return finish(false, fmt::format("time limit hit after {} step(s)", result.plan.size()));
      }
      pddl::PlanStep step = planned.plan[k];
      if (!original.empty())
        step.action = original[static_cast<std::size_t>(step.action)];
      const pddl::Action& action = domain.actions[static_cast<std::size_t>(step.action)];
      std::vector<std::string> args;
      for (const pddl::ObjectId o : step.args)
        args.push_back(task.objects[static_cast<std::size_t>(o)].name);
      const motion::SkillResult r =
          run_step(v.skills(), action.name, scene, args, context, rng,
                   options.keep_trajectory ? nullptr : options.memo, result);
      if (!r.ok()) {
        if (result.replans < options.replans) {
          ++result.replans;
          if (k > 0)
            blocked.clear();
          blocked.push_back(step);
          replanned = true;
          break;
        }
        return finish(false, fmt::format("step {} {} failed: {}", result.plan.size() + 1,
                                         step_text(action.name, args), r.reason));
      }
      if (options.keep_trajectory) {
        result.steps.push_back({action.name, args, scene, r.trajectory});
      }
      result.plan.push_back(step_text(action.name, args));
      result.executed.push_back(step);
      scene = r.scene;
      if (k == 0)
        blocked.clear();
      for (const TaskRule& rule : problem.rules) {
        if (auto broken = rule.violated(scene)) {
          return finish(false, fmt::format("step {} {} breaks the rule: {}", result.plan.size(),
                                           result.plan.back(), *broken));
        }
      }
    }
    if (replanned)
      continue;
    std::string unmet;
    if (!goal_holds(problem, scene, &unmet)) {
      return finish(false,
                    fmt::format("the plan ran to its end but the goal atom {} is false", unmet));
    }
    return finish(true, "");
  }
}

std::optional<pddl::Problem> initial_planning_problem(const pddl::Domain& domain,
                                                      const TampProblem& problem) {
  check_domain(domain);
  pddl::Problem task;
  std::string why;
  if (!build_planning_problem(domain, problem, problem.scene, task, why))
    return std::nullopt;
  return task;
}

std::optional<pddl::Plan> initial_task_plan(const pddl::Domain& domain, const TampProblem& problem,
                                            const SolveOptions& options) {
  const std::optional<pddl::Problem> task = initial_planning_problem(domain, problem);
  if (!task)
    return std::nullopt;
  planner::Result planned =
      planner::solve(domain, *task, planner_options(options, options.time_limit));
  if (!planned.solved())
    return std::nullopt;
  return std::move(planned.plan);
}

SolveResult solve(const pddl::Domain& domain, const TampProblem& problem,
                  const SolveOptions& options) {
  static const TampSolver solver;
  return solver.solve(domain, problem, options);
}

}  // namespace di::tamp

#include "tamp/solver.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "core/error.h"
#include "core/rng.h"
#include "core/timer.h"
#include "tamp/execution.h"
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
std::vector<std::string> ancestors(const pddl::Domain& t, const std::string& type) {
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

planner::Options planner_options(const SolveOptions& options, double seconds) {
  planner::Options po;
  po.search = options.search;
  // What is left of the solve's own limit, and no more: an answer found past it would depend on
  // the machine's speed.
  po.limits.time_s = std::max(0.0, seconds);
  po.tie_breaking_seed = options.planner_tie_breaking_seed;
  return po;
}

}  // namespace

void check_domain(const Signature& sig, const pddl::Domain& domain,
                  const pddl::DomainSource* source) {
  // At the declaration when the parser recorded where it was, else naming the domain.
  const auto fail = [&](const std::vector<SourceLocation> pddl::DomainSource::*list,
                        std::size_t index, const std::string& what) {
    if (source && index < (source->*list).size() && (source->*list)[index].line > 0)
      throw InputError((source->*list)[index], what);
    throw InputError(fmt::format("domain '{}': {}", domain.name, what));
  };
  for (std::size_t i = 0; i < domain.types.size(); ++i) {
    const pddl::Type& t = domain.types[i];
    if (!sig.types.find_type(t.name))
      fail(&pddl::DomainSource::types, i,
           fmt::format("type '{}' is not in the vocabulary", t.name));
  }
  if (!domain.constants.empty()) {
    fail(&pddl::DomainSource::constants, 0,
         fmt::format("constant '{}': constants are not supported by the TAMP solver",
                     domain.constants[0].name));
  }
  for (std::size_t i = 0; i < domain.predicates.size(); ++i) {
    const pddl::Predicate& p = domain.predicates[i];
    const auto v = sig.find_predicate(p.name);
    if (!v) {
      fail(&pddl::DomainSource::predicates, i,
           fmt::format("predicate '{}' is not in the vocabulary", p.name));
    }
    const auto n = sig.predicates[static_cast<std::size_t>(*v)].parameter_types.size();
    if (static_cast<std::size_t>(p.arity()) != n) {
      fail(&pddl::DomainSource::predicates, i,
           fmt::format("predicate '{}' takes {} argument(s) in the vocabulary, not {}", p.name, n,
                       p.arity()));
    }
  }
  for (std::size_t i = 0; i < domain.actions.size(); ++i) {
    const pddl::Action& a = domain.actions[i];
    const auto v = sig.find_action(a.name);
    if (!v) {
      fail(&pddl::DomainSource::actions, i,
           fmt::format("action '{}' is not in the vocabulary", a.name));
    }
    const auto n = sig.actions[static_cast<std::size_t>(*v)].parameter_types.size();
    if (a.parameters.size() != n) {
      fail(&pddl::DomainSource::actions, i,
           fmt::format("action '{}' takes {} argument(s) in the vocabulary, not {}", a.name, n,
                       a.parameters.size()));
    }
  }
}

bool build_planning_problem(const Vocabulary& v, const pddl::Domain& domain,
                            const TampProblem& problem, const world::Scene& scene,
                            pddl::Problem& out, std::string& why) {
  out = {};
  out.name = problem.name;
  out.domain_name = domain.name;
  std::map<std::string, pddl::ObjectId, std::less<>> ids;
  for (const ObjectDecl& o : problem.objects) {
    pddl::TypeId type = pddl::kObjectType;
    for (const std::string& a : ancestors(v.signature().types, o.type)) {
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
    for (const NamedAtom& atom : v.abstract(scene, problem.objects, names)) {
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
  for (const NamedAtom& atom : problem.goal) {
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

bool goal_holds(const Vocabulary& v, const TampProblem& problem, const world::Scene& scene,
                std::string* unmet) {
  for (const NamedAtom& atom : problem.goal) {
    if (!v.holds(scene, atom)) {
      if (unmet)
        *unmet = step_text(atom.predicate, atom.args);
      return false;
    }
  }
  return true;
}

TampSolver::TampSolver(const Vocabulary& vocabulary, world::Robot robot)
    : vocabulary_(&vocabulary), robot_(std::move(robot)) {}

SolveResult TampSolver::solve(const pddl::Domain& domain, const TampProblem& problem,
                              const SolveOptions& options) const {
  check_domain(vocabulary_->signature(), domain);
  Execution run(*vocabulary_, robot_, problem, options);
  SolveResult& result = run.result();
  if (auto why = run.initial_rule_broken())
    return run.finish(false, *why);
  pddl::Plan blocked;
  while (true) {
    pddl::Problem task;
    std::string why;
    if (!build_planning_problem(*vocabulary_, domain, problem, run.scene(), task, why))
      return run.finish(false, why);
    std::vector<int> original;
    const pddl::Domain used = blocked.empty() ? domain : with_exclusions(domain, blocked, original);
    ++result.planner_calls;
    Stopwatch planning;
    const planner::Result planned =
        planner::solve(used, task, planner_options(options, run.deadline().seconds_left()));
    result.planning_s += planning.seconds();
    if (!planned.solved()) {
      if (planned.limit_hit() || run.deadline().expired()) {
        result.limit_hit = true;
        return run.finish(
            false, fmt::format("{} hit while planning", run.deadline().expired()
                                                            ? std::string("time limit")
                                                            : planner::to_string(planned.status)));
      }
      result.no_plan = planned.status == planner::Status::kUnsolvable;
      return run.finish(false, fmt::format("the task planner found no plan ({})",
                                           planner::to_string(planned.status)));
    }
    bool replanned = false;
    for (std::size_t k = 0; k < planned.plan.size(); ++k) {
      pddl::PlanStep step = planned.plan[k];
      if (!original.empty())
        step.action = original[static_cast<std::size_t>(step.action)];
      const Execution::StepResult r = run.step(domain, task.objects, step);
      if (r.outcome == Execution::Outcome::kSkillFailed && result.replans < options.replans) {
        ++result.replans;
        result.refused.reset();  // the solve goes on
        if (k > 0)
          blocked.clear();
        blocked.push_back(step);
        replanned = true;
        break;
      }
      // The physical world moved on from what the plan expected: plan again from where it is.
      if (r.outcome == Execution::Outcome::kPhysicsFailed && result.replans < options.replans) {
        ++result.replans;
        result.physical_failure.clear();
        blocked.clear();
        replanned = true;
        break;
      }
      if (r.outcome != Execution::Outcome::kDone)
        return run.finish(false, r.reason);
      if (k == 0)
        blocked.clear();
    }
    if (replanned)
      continue;
    return run.finish_at_goal();
  }
}

std::optional<pddl::Problem> initial_planning_problem(const Vocabulary& vocabulary,
                                                      const pddl::Domain& domain,
                                                      const TampProblem& problem) {
  check_domain(vocabulary.signature(), domain);
  pddl::Problem task;
  std::string why;
  if (!build_planning_problem(vocabulary, domain, problem, problem.scene, task, why))
    return std::nullopt;
  return task;
}

std::optional<planner::Result> plan_initial(const Vocabulary& vocabulary,
                                            const pddl::Domain& domain, const TampProblem& problem,
                                            const SolveOptions& options) {
  const std::optional<pddl::Problem> task = initial_planning_problem(vocabulary, domain, problem);
  if (!task)
    return std::nullopt;
  return planner::solve(
      domain, *task,
      planner_options(
          options, Deadline::earliest(Deadline::after_seconds(options.time_limit), options.deadline)
                       .seconds_left()));
}

std::optional<pddl::Plan> initial_task_plan(const Vocabulary& vocabulary,
                                            const pddl::Domain& domain, const TampProblem& problem,
                                            const SolveOptions& options) {
  std::optional<planner::Result> planned = plan_initial(vocabulary, domain, problem, options);
  if (!planned || !planned->solved())
    return std::nullopt;
  return std::move(planned->plan);
}

SolveResult TampSolver::execute(const pddl::Domain& domain, const TampProblem& problem,
                                const pddl::Plan& plan, const SolveOptions& options) const {
  check_domain(vocabulary_->signature(), domain);
  Execution run(*vocabulary_, robot_, problem, options);
  if (auto why = run.initial_rule_broken())
    return run.finish(false, *why);
  pddl::Problem task;
  std::string why;
  // Only for its objects.
  (void)build_planning_problem(*vocabulary_, domain, problem, run.scene(), task, why);
  for (const pddl::PlanStep& step : plan) {
    if (step.action < 0 || static_cast<std::size_t>(step.action) >= domain.actions.size())
      throw InputError("a plan step names no action of the domain");
    for (const pddl::ObjectId o : step.args) {
      if (o < 0 || static_cast<std::size_t>(o) >= task.objects.size())
        throw InputError("a plan step names no object of the problem");
    }
    const Execution::StepResult r = run.step(domain, task.objects, step);
    if (r.outcome != Execution::Outcome::kDone)
      return run.finish(false, r.reason);
  }
  return run.finish_at_goal();
}

namespace {

const TampSolver& panda_solver() {
  static const TampSolver solver(Vocabulary::standard());
  return solver;
}

}  // namespace

SolveResult solve(const pddl::Domain& domain, const TampProblem& problem,
                  const SolveOptions& options) {
  return panda_solver().solve(domain, problem, options);
}

SolveResult execute(const pddl::Domain& domain, const TampProblem& problem, const pddl::Plan& plan,
                    const SolveOptions& options) {
  return panda_solver().execute(domain, problem, plan, options);
}

}  // namespace di::tamp

#include "inference/symbolic_tester.h"

#include <algorithm>
#include <span>

#include <fmt/format.h>

#include "core/error.h"
#include "inference/domain_builder.h"
#include "pddl/validator.h"

namespace di::inference {

namespace {

using pddl::State;

// Why the step cannot be applied, or nullopt when it can.
std::optional<std::string> check_step(const pddl::Domain& domain, const pddl::Problem& problem,
                                      const State& state, const pddl::PlanStep& step) {
  const pddl::Action& action = domain.actions.at(static_cast<std::size_t>(step.action));
  if (step.args.size() != action.parameters.size())
    return fmt::format("'{}' takes {} arguments, got {}", action.name, action.parameters.size(),
                       step.args.size());
  for (std::size_t i = 0; i < step.args.size(); ++i) {
    const pddl::Object& o = pddl::object_at(domain, problem, step.args[i]);
    if (!domain.fits(o.type, action.parameters[i].types))
      return fmt::format("object '{}' cannot bind to {} of '{}'", o.name, action.parameters[i].name,
                         action.name);
  }
  if (const auto g = pddl::false_precondition(domain, state, step))
    return fmt::format("precondition {} is false", to_string(domain, problem, *g));
  return std::nullopt;
}

tamp::NamedAtom named(const pddl::Domain& domain, const pddl::Problem& problem,
                      const pddl::GroundAtom& atom) {
  tamp::NamedAtom out;
  out.predicate = domain.predicates.at(static_cast<std::size_t>(atom.predicate)).name;
  for (pddl::ObjectId o : atom.args)
    out.args.push_back(pddl::object_at(domain, problem, o).name);
  return out;
}

template <class Atoms>
tamp::LogicalState named(const pddl::Domain& domain, const pddl::Problem& problem,
                         const Atoms& atoms) {
  tamp::LogicalState out;
  for (const pddl::GroundAtom& a : atoms)
    out.insert(named(domain, problem, a));
  return out;
}

}  // namespace

tamp::Signature signature_of(const pddl::Domain& domain, const pddl::DomainSource* source) {
  tamp::Signature s;
  s.types.name = domain.name + "-types";
  s.types.requirements = {":strips", ":typing"};
  s.types.types = domain.types;
  s.types.constants = domain.constants;
  auto element = [&](const std::string& name, const std::vector<pddl::Parameter>& params,
                     const std::vector<SourceLocation>* where, std::size_t index) {
    tamp::ElementSignature e{name, {}};
    for (const pddl::Parameter& p : params) {
      if (p.types.size() != 1) {
        const std::string what = fmt::format(
            "'{}': parameter {} has an (either ...) type, which a vocabulary signature cannot "
            "express",
            name, p.name);
        if (where && index < where->size())
          throw InputError((*where)[index], what);
        throw InputError(what);
      }
      e.parameter_types.push_back(domain.types.at(static_cast<std::size_t>(p.types[0])).name);
    }
    return e;
  };
  for (std::size_t i = 0; i < domain.predicates.size(); ++i)
    s.predicates.push_back(element(domain.predicates[i].name, domain.predicates[i].parameters,
                                   source ? &source->predicates : nullptr, i));
  for (std::size_t i = 0; i < domain.actions.size(); ++i)
    s.actions.push_back(element(domain.actions[i].name, domain.actions[i].parameters,
                                source ? &source->actions : nullptr, i));
  return s;
}

LogicalProblem logical_problem_of(const pddl::Domain& domain, const pddl::Problem& problem) {
  LogicalProblem out;
  out.name = problem.name;
  for (const pddl::Object& o : problem.objects)
    out.objects.push_back(
        tamp::ObjectDecl{o.name, domain.types.at(static_cast<std::size_t>(o.type)).name});
  for (const pddl::GroundAtom& a : problem.init)
    out.initial.insert(named(domain, problem, a));
  for (const pddl::GroundLiteral& l : problem.goal) {
    if (!l.positive || l.atom.predicate == pddl::kEquality)
      throw InputError(fmt::format("problem '{}': goal literal {} is not a positive atom",
                                   problem.name, to_string(domain, problem, l)));
    out.goal.push_back(named(domain, problem, l.atom));
  }
  return out;
}

demo::LogicalTrajectory logical_trajectory(const pddl::Domain& domain, const pddl::Problem& problem,
                                           const pddl::Trace& trace) {
  demo::LogicalTrajectory out;
  for (const pddl::Object& o : problem.objects)
    out.objects.push_back(
        tamp::ObjectDecl{o.name, domain.types.at(static_cast<std::size_t>(o.type)).name});
  std::vector<tamp::LogicalState> states;
  for (const auto& s : trace.states)
    states.push_back(named(domain, problem, s));
  out.initial = states.front();
  out.final = states.back();
  for (std::size_t i = 0; i < trace.actions.size(); ++i) {
    const pddl::PlanStep& step = trace.actions[i];
    demo::LogicalStep ls;
    ls.action = domain.actions.at(static_cast<std::size_t>(step.action)).name;
    for (const pddl::ObjectId o : step.args)
      ls.args.push_back(pddl::object_at(domain, problem, o).name);
    ls.pre_image = states[i];
    ls.post_image = states[i + 1];
    out.steps.push_back(std::move(ls));
  }
  return out;
}

demo::LogicalTrajectory record_trajectory(const pddl::Domain& domain, const pddl::Problem& problem,
                                          const pddl::Plan& plan) {
  pddl::Trace trace;
  State state(problem.init.begin(), problem.init.end());
  trace.states.emplace_back(state.begin(), state.end());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const pddl::PlanStep& step = plan[i];
    if (auto why = check_step(domain, problem, state, step))
      throw InputError(fmt::format("record_trajectory: step {} {}: {}", i + 1,
                                   pddl::to_string(domain, problem, step), *why));
    pddl::apply(domain, state, step);
    trace.actions.push_back(step);
    trace.states.emplace_back(state.begin(), state.end());
  }
  return logical_trajectory(domain, problem, trace);
}

SymbolicTester::SymbolicTester(pddl::Domain reference, std::vector<LogicalProblem> problems,
                               SymbolicTesterOptions options)
    : reference_(std::move(reference)), problems_(std::move(problems)), options_(options) {
  for (const LogicalProblem& p : problems_) {
    for (const tamp::NamedAtom& a : p.initial)
      if (!reference_.find_predicate(a.predicate))
        throw InputError(
            fmt::format("validation problem '{}': initial atom {} uses predicate "
                        "'{}', which the reference domain lacks",
                        p.name, to_string(a), a.predicate));
    BuiltProblem built = build_problem(reference_, p.objects, p.initial, p.goal, p.name);
    if (!built.unexpressed_goal.empty())
      throw InputError(
          fmt::format("validation problem '{}': goal atom {} uses a predicate the "
                      "reference domain lacks",
                      p.name, to_string(built.unexpressed_goal.front())));
    reference_problems_.push_back(std::move(built.problem));
  }
}

std::string SymbolicTester::run(std::size_t index, const pddl::Domain& domain, TestOutcome& outcome,
                                Failure& failure) {
  const LogicalProblem& lp = problems_[index];
  BuiltProblem built = build_problem(domain, lp.objects, lp.initial, lp.goal, lp.name);
  if (!built.unexpressed_goal.empty())
    return fmt::format("goal atom {} uses a predicate outside the domain set",
                       to_string(built.unexpressed_goal.front()));
  ++outcome.planner_calls;
  planner::Result r = planner::solve(domain, built.problem, options_.planner);
  if (!r.solved()) {
    failure.no_plan = r.status == planner::Status::kUnsolvable;
    return "no task plan (" + planner::to_string(r.status) + ")";
  }

  const pddl::Problem& world = reference_problems_[index];
  State state(world.init.begin(), world.init.end());
  for (std::size_t i = 0; i < r.plan.size(); ++i) {
    const pddl::PlanStep& planned = r.plan[i];
    const pddl::Action& action = domain.actions.at(static_cast<std::size_t>(planned.action));
    pddl::PlanStep step;
    auto id = reference_.find_action(action.name);
    if (!id)
      return fmt::format("step {}: action '{}' has no skill in the world", i + 1, action.name);
    step.action = *id;
    for (pddl::ObjectId o : planned.args) {
      const std::string& name = pddl::object_at(domain, built.problem, o).name;
      step.args.push_back(*pddl::find_object(reference_, world, name));
    }
    if (options_.memoize_queries) {
      std::vector<int> key{step.action};
      key.insert(key.end(), step.args.begin(), step.args.end());
      if (memo_.emplace(std::vector<pddl::GroundAtom>(state.begin(), state.end()), key).second)
        ++outcome.motion_queries;
      else
        ++outcome.memoized_motion_queries;
    } else {
      ++outcome.motion_queries;
    }
    if (auto why = check_step(reference_, world, state, step)) {
      RefusedStep refused{
          static_cast<int>(index), action.name, {}, named(reference_, world, state)};
      for (const pddl::ObjectId o : step.args)
        refused.args.push_back(pddl::object_at(reference_, world, o).name);
      failure.refused = std::move(refused);
      return fmt::format("step {} {} fails in the world: {}", i + 1,
                         pddl::to_string(reference_, world, step), *why);
    }
    pddl::apply(reference_, state, step);
  }
  for (const pddl::GroundLiteral& g : world.goal)
    if (!pddl::holds(state, g))
      return fmt::format("plan of {} steps ends with goal {} false", r.plan.size(),
                         to_string(reference_, world, g));
  return {};
}

TestOutcome SymbolicTester::test(const DomainSet& /*set*/, const pddl::Domain& domain,
                                 const TestOptions& options) {
  TestOutcome outcome;
  for (std::size_t i = 0; i < problems_.size(); ++i) {
    if (options.deadline.expired()) {
      outcome.timed_out = true;
      break;
    }
    ++outcome.problems_tried;
    Failure details;
    std::string failure = run(i, domain, outcome, details);
    if (failure.empty()) {
      ++outcome.problems_solved;
      continue;
    }
    if (outcome.failure.empty()) {
      outcome.failure = fmt::format("problem '{}': {}", problems_[i].name, failure);
      outcome.failed_problem = static_cast<int>(i);
      outcome.no_plan = details.no_plan;
      outcome.refused = std::move(details.refused);
    }
    if (options.stop_at_first_failure)
      break;
  }
  outcome.solved = !outcome.timed_out && outcome.problems_solved == problem_count();
  return outcome;
}

Tester::Plannable SymbolicTester::plannable(const pddl::Domain& domain, int index) {
  const LogicalProblem& lp = problems_.at(static_cast<std::size_t>(index));
  BuiltProblem built = build_problem(domain, lp.objects, lp.initial, lp.goal, lp.name);
  if (!built.unexpressed_goal.empty())
    return Plannable::kNo;
  const planner::Result r = planner::solve(domain, built.problem, options_.planner);
  if (r.solved())
    return Plannable::kYes;
  return r.status == planner::Status::kUnsolvable ? Plannable::kNo : Plannable::kUnknown;
}

std::string SymbolicTester::problem_name(int index) const {
  return problems_.at(static_cast<std::size_t>(index)).name;
}

std::vector<std::string> SymbolicTester::goal_predicates() const {
  std::vector<tamp::NamedAtom> goals;
  for (const LogicalProblem& p : problems_)
    goals.insert(goals.end(), p.goal.begin(), p.goal.end());
  return predicate_names_of(goals);
}

}  // namespace di::inference

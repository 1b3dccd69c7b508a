#include "learning/prior_training.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "inference/domain_builder.h"
#include "tasks/tasks.h"

namespace di::learning {

namespace {

// Whether `oracle`'s action `name` has the positive precondition `atom` (over the signature's
// predicates and the action's parameters, which the oracle declares in the signature's order).
bool oracle_requires(const pddl::Domain& oracle, const tamp::Signature& signature,
                     const std::string& name, const inference::LiftedAtom& atom) {
  const auto a = oracle.find_action(name);
  if (!a)
    return false;
  const std::string& predicate =
      signature.predicates.at(static_cast<std::size_t>(atom.predicate)).name;
  for (const pddl::Literal& l : oracle.actions[static_cast<std::size_t>(*a)].precondition) {
    if (!l.positive || l.atom.predicate < 0 ||
        oracle.predicates[static_cast<std::size_t>(l.atom.predicate)].name != predicate ||
        l.atom.args.size() != atom.params.size())
      continue;
    bool same = true;
    for (std::size_t k = 0; k < atom.params.size() && same; ++k)
      same = l.atom.args[k].is_parameter() && l.atom.args[k].index == atom.params[k];
    if (same)
      return true;
  }
  return false;
}

}  // namespace

demo::LogicalTrajectory training_trajectory(const DatasetProblem& problem) {
  demo::LogicalTrajectory t;
  t.objects = problem.objects;
  t.initial = problem.initial;
  t.final = problem.final;
  for (std::size_t i = 0; i < problem.steps.size(); ++i) {
    const DatasetStep& s = problem.steps[i];
    t.steps.push_back({s.action, s.args, s.state,
                       i + 1 < problem.steps.size() ? problem.steps[i + 1].state : problem.final});
  }
  return t;
}

inference::PreconditionPrior count_precondition_prior(const Dataset& dataset,
                                                      const tamp::Signature& signature,
                                                      double strength) {
  inference::PreconditionPrior prior;
  prior.set_strength(strength);
  for (const DatasetProblem& problem : dataset.problems) {
    const tasks::TaskInfo& info = tasks::find_task(problem.task);
    if (info.kind != "basic")
      throw InputError(fmt::format(
          "problem {}: '{}' is a {} task; the precondition prior is learned from the basic tasks "
          "only (the composed ones are for testing)",
          problem.name, problem.task, info.kind));
    const pddl::Domain& oracle = tasks::oracle_domain(problem.task);
    const inference::DomainBuilder builder(signature, {training_trajectory(problem)}, {},
                                           "training problem " + problem.name);
    for (std::size_t a = 0; a < signature.actions.size(); ++a) {
      const int action = static_cast<int>(a);
      if (builder.instance_count(action) == 0)
        continue;
      for (const inference::LiftedAtom& atom : builder.precondition(action)) {
        if (builder.deletes({action, atom}))
          continue;
        prior.observe({action, atom},
                      oracle_requires(oracle, signature, signature.actions[a].name, atom));
      }
    }
  }
  const DatasetOptions& o = dataset.options;
  prior.training.tasks = o.tasks;
  prior.training.problems = static_cast<std::int64_t>(dataset.problems.size());
  prior.training.per_task = o.per_task;
  prior.training.min_objects = o.min_objects;
  prior.training.max_objects = o.max_objects;
  prior.training.seed = o.seed;
  return prior;
}

}  // namespace di::learning

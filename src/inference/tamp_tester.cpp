#include "inference/tamp_tester.h"

#include <algorithm>
#include <unordered_map>

#include <fmt/format.h>

#include "core/error.h"
#include "core/rng.h"
#include "pddl/validator.h"

namespace di::inference {

namespace {

void add_costs(const tamp::SolveResult& r, TestOutcome& outcome) {
  outcome.motion_queries += r.motion_queries;
  outcome.memoized_motion_queries += r.memoized_motion_queries;
  outcome.planner_calls += r.planner_calls;
}

bool contains(const std::vector<pddl::Plan>& plans, const pddl::Plan& plan) {
  return std::find(plans.begin(), plans.end(), plan) != plans.end();
}

// Whether `tighter` admits `plan` (of `domain`, for `problem`) from `problem`'s initial scene to
// its goal: the plan is carried over by action and object names.
bool admits(const tamp::Vocabulary& vocabulary, const pddl::Domain& tighter,
            const pddl::Domain& domain, const tamp::TampProblem& problem, const pddl::Problem& task,
            const pddl::Plan& plan) {
  const std::optional<pddl::Problem> tight_task =
      tamp::initial_planning_problem(vocabulary, tighter, problem);
  if (!tight_task)
    return false;
  std::unordered_map<std::string, pddl::ObjectId> objects;
  for (int o = 0; o < pddl::object_count(tighter, *tight_task); ++o)
    objects.emplace(pddl::object_at(tighter, *tight_task, o).name, o);
  pddl::Plan carried;
  for (const pddl::PlanStep& step : plan) {
    const std::optional<pddl::ActionId> action =
        tighter.find_action(domain.actions[static_cast<std::size_t>(step.action)].name);
    if (!action)
      return false;
    pddl::PlanStep out{*action, {}};
    for (const pddl::ObjectId o : step.args) {
      const auto it = objects.find(pddl::object_at(domain, task, o).name);
      if (it == objects.end())
        return false;
      out.args.push_back(it->second);
    }
    carried.push_back(std::move(out));
  }
  return pddl::validate(tighter, *tight_task, carried).valid;
}

}  // namespace

std::vector<pddl::Plan> rebound_plans(const pddl::Domain& domain, const pddl::Problem& problem,
                                      const pddl::Plan& plan) {
  std::vector<std::vector<int>> free(domain.actions.size());
  for (std::size_t a = 0; a < domain.actions.size(); ++a)
    free[a] = pddl::unconstrained_parameters(domain.actions[a]);
  std::vector<pddl::Plan> out;
  for (std::size_t s = 0; s < plan.size(); ++s) {
    const auto a = static_cast<std::size_t>(plan[s].action);
    for (const int k : free[a]) {
      const auto& allowed = domain.actions[a].parameters[static_cast<std::size_t>(k)].types;
      for (int o = 0; o < pddl::object_count(domain, problem); ++o) {
        if (o == plan[s].args[static_cast<std::size_t>(k)] ||
            !domain.fits(pddl::object_at(domain, problem, o).type, allowed))
          continue;
        pddl::Plan variant = plan;
        variant[s].args[static_cast<std::size_t>(k)] = o;
        if (pddl::validate(domain, problem, variant).valid)
          out.push_back(std::move(variant));
      }
    }
  }
  return out;
}

TampTester::TampTester(const tamp::Vocabulary& vocabulary, std::vector<tamp::TampProblem> problems,
                       TampTesterOptions options)
    : problems_(std::move(problems)),
      options_(std::move(options)),
      solver_(vocabulary),
      memo_(options_.memoize ? std::make_unique<tamp::SkillMemo>() : nullptr) {
  if (options_.tie_breakings < 1)
    throw InputError(
        fmt::format("tie-breakings must be at least 1, not {}", options_.tie_breakings));
  if (options_.rebound_plans < 0)
    throw InputError(
        fmt::format("rebound plans must be at least 0, not {}", options_.rebound_plans));
  options_.solve.replans = 0;
  options_.solve.keep_trajectory = false;
  options_.solve.memo = memo_.get();
  options_.solve.planner_tie_breaking_seed.reset();
}

TestOutcome TampTester::test(const DomainSet& /*set*/, const pddl::Domain& domain,
                             const TestOptions& options) {
  TestOutcome outcome;
  const std::size_t n = problems_.size();
  // Every solve stops at the search's deadline too, inside its planning and motion.
  tamp::SolveOptions strict = options_.solve;
  strict.deadline = options.deadline;
  // Per problem, the plans executed successfully so far in this test; the first is the planner's.
  std::vector<std::vector<pddl::Plan>> executed(n);
  bool stop = false;
  std::vector<char> failed(n, 0);
  // Executes `plan` on problem i (without one, solves it under `solve`), unless it was executed
  // already; a failure fails the problem.
  auto run = [&](std::size_t i, const std::optional<pddl::Plan>& plan,
                 const tamp::SolveOptions& solve, const std::string& how) {
    if (plan && contains(executed[i], *plan)) {
      ++outcome.repeated_plans;
      return;
    }
    tamp::SolveResult r = plan ? solver_.execute(domain, problems_[i], *plan, solve)
                               : solver_.solve(domain, problems_[i], solve);
    add_costs(r, outcome);
    if (r.success) {
      executed[i].push_back(std::move(r.executed));
      return;
    }
    if (options.deadline.expired()) {
      outcome.timed_out = stop = true;
      return;
    }
    failed[i] = 1;
    --outcome.problems_solved;
    if (outcome.failure.empty()) {
      outcome.failure = fmt::format("{} {}: {}", problems_[i].name, how, r.reason);
      note_failure(outcome, i, r);
    }
    stop = options.stop_at_first_failure;
  };
  auto time_is_up = [&] {
    if (options.deadline.expired())
      outcome.timed_out = stop = true;
    return stop;
  };

  // In a test against a tighter domain (TestOptions::loosened_from), right after problem i's first
  // plan: the first plan of a further order that the tighter domain rejects, if any.
  auto loosening_plan = [&](std::size_t i) {
    std::optional<pddl::Problem> task;
    for (int k = options_.tie_breakings; k < options_.loosening_orders; ++k) {
      if (time_is_up() || failed[i])
        return;
      tamp::SolveOptions tie_broken = strict;
      tie_broken.planner_tie_breaking_seed =
          options_.tie_breaking_seed + static_cast<std::uint64_t>(k - 1);
      ++outcome.planner_calls;
      const std::optional<pddl::Plan> plan =
          tamp::initial_task_plan(solver_.vocabulary(), domain, problems_[i], tie_broken);
      if (!plan)
        continue;  // the first plan ran: the problem has one, this order did not find it in time
      if (!task)
        task = tamp::initial_planning_problem(solver_.vocabulary(), domain, problems_[i]);
      if (admits(solver_.vocabulary(), *options.loosened_from, domain, problems_[i], *task, *plan))
        continue;
      run(i, plan, tie_broken,
          fmt::format("under tie-breaking {} (seed {}), a plan a domain with more preconditions "
                      "rejects",
                      k + 1, *tie_broken.planner_tie_breaking_seed));
      return;
    }
  };

  for (std::size_t i = 0; i < n; ++i) {
    if (options.deadline.expired()) {
      outcome.timed_out = true;
      break;
    }
    const tamp::TampProblem& problem = problems_[i];
    tamp::SolveResult r = solver_.solve(domain, problem, strict);
    ++outcome.problems_tried;
    add_costs(r, outcome);
    if (r.success) {
      ++outcome.problems_solved;
      executed[i].push_back(std::move(r.executed));
      if (options.loosened_from)
        loosening_plan(i);
      if (outcome.timed_out || (failed[i] && options.stop_at_first_failure))
        break;
      continue;
    }
    if (options.deadline.expired()) {  // the search's budget, not this problem, ended the solve
      outcome.timed_out = true;
      break;
    }
    outcome.limit_hit = outcome.limit_hit || r.limit_hit;
    if (outcome.failure.empty()) {
      outcome.failure = problem.name + ": " + r.reason;
      note_failure(outcome, i, r);
    }
    if (options.stop_at_first_failure)
      break;
  }

  // The further plans, only for a candidate that solved all of Q_v with the planner's first.
  stop = stop || outcome.timed_out || outcome.problems_solved < problem_count();

  for (int k = 1; k < options_.tie_breakings; ++k) {
    tamp::SolveOptions tie_broken = strict;
    tie_broken.planner_tie_breaking_seed =
        options_.tie_breaking_seed + static_cast<std::uint64_t>(k - 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (time_is_up())
        break;
      if (failed[i])
        continue;
      ++outcome.planner_calls;
      run(i, tamp::initial_task_plan(solver_.vocabulary(), domain, problems_[i], tie_broken),
          tie_broken,
          fmt::format("under tie-breaking {} of {} (seed {})", k + 1, options_.tie_breakings,
                      *tie_broken.planner_tie_breaking_seed));
    }
  }

  for (std::size_t i = 0; options_.rebound_plans > 0 && i < n; ++i) {
    if (time_is_up())
      break;
    if (failed[i])
      continue;
    const std::optional<pddl::Problem> task =
        tamp::initial_planning_problem(solver_.vocabulary(), domain, problems_[i]);
    std::vector<pddl::Plan> variants = rebound_plans(domain, *task, executed[i].front());
    Rng rng(options_.tie_breaking_seed + i);
    rng.shuffle(std::span(variants));
    int tried = 0;
    for (const pddl::Plan& variant : variants) {
      if (tried == options_.rebound_plans || failed[i] || time_is_up())
        break;
      if (contains(executed[i], variant))
        continue;
      ++tried;
      const auto changed = static_cast<std::size_t>(
          std::mismatch(variant.begin(), variant.end(), executed[i].front().begin()).first -
          variant.begin());
      run(i, variant, strict,
          fmt::format("with {} instead of {} (a plan the domain admits as well)",
                      pddl::to_string(domain, *task, variant[changed]),
                      pddl::to_string(domain, *task, executed[i].front()[changed])));
    }
  }
  outcome.solved = !outcome.timed_out && outcome.problems_solved == problem_count();
  return outcome;
}

void TampTester::note_failure(TestOutcome& outcome, std::size_t problem,
                              const tamp::SolveResult& r) const {
  outcome.failed_problem = static_cast<int>(problem);
  outcome.no_plan = r.no_plan;
  if (r.refused) {
    outcome.refused =
        RefusedStep{static_cast<int>(problem), r.refused->action, r.refused->args,
                    solver_.vocabulary().abstract(r.refused->before, problems_[problem].objects)};
  }
}

Tester::Plannable TampTester::plannable(const pddl::Domain& domain, int index) {
  const std::optional<planner::Result> r = tamp::plan_initial(
      solver_.vocabulary(), domain, problems_.at(static_cast<std::size_t>(index)), options_.solve);
  if (!r || r->status == planner::Status::kUnsolvable)
    return Plannable::kNo;
  return r->solved() ? Plannable::kYes : Plannable::kUnknown;
}

std::string TampTester::problem_name(int index) const {
  return problems_.at(static_cast<std::size_t>(index)).name;
}

std::vector<std::string> TampTester::goal_predicates() const {
  std::vector<tamp::NamedAtom> goals;
  for (const tamp::TampProblem& p : problems_)
    goals.insert(goals.end(), p.goal.begin(), p.goal.end());
  return predicate_names_of(goals);
}

}  // namespace di::inference

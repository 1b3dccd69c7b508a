#include "inference/tamp_tester.h"

namespace di::inference {

TampTester::TampTester(std::vector<tamp::TampProblem> problems, tamp::SolveOptions options,
                       bool memoize)
    : problems_(std::move(problems)),
      options_(std::move(options)),
      memo_(memoize ? std::make_unique<tamp::SkillMemo>() : nullptr) {
  options_.replans = 0;
  options_.keep_trajectory = false;
  options_.memo = memo_.get();
}

TestOutcome TampTester::test(const DomainSet& /*set*/, const pddl::Domain& domain,
                             const TestOptions& options) {
  TestOutcome outcome;
  for (const auto& problem : problems_) {
    if (options.deadline.expired()) {
      outcome.timed_out = true;
      break;
    }
    tamp::SolveResult r = solver_.solve(domain, problem, options_);
    ++outcome.problems_tried;
    outcome.motion_queries += r.motion_queries;
    outcome.memoized_motion_queries += r.memoized_motion_queries;
    outcome.planner_calls += r.planner_calls;
    if (r.success) {
      ++outcome.problems_solved;
      continue;
    }
    outcome.limit_hit = outcome.limit_hit || r.limit_hit;
    if (outcome.failure.empty())
      outcome.failure = problem.name + ": " + r.reason;
    if (options.stop_at_first_failure)
      break;
  }
  outcome.solved = !outcome.timed_out && outcome.problems_solved == problem_count();
  return outcome;
}

}  // namespace di::inference

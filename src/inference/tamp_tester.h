// plan(D, Q_v) with the full TAMP stack: each validation problem is solved strictly (no replans)
// with the candidate domain: task plan with D, refine every step with its skill and the motion
// planner, execute, and check the true goal under P's classifiers. A step the world refuses fails
// the problem, which is what exposes an incomplete domain. Motion-planner queries and planner calls
// are the solver's own counts. With `memoize`, a step asked again in exactly the same situation
// (scene, action, arguments, random state) is answered from a memo of the tester's earlier solves:
// the outcome is the same, its queries are counted as memoized instead of posed.
#pragma once

#include <memory>
#include <vector>

#include "inference/tester.h"
#include "tamp/problem.h"
#include "tamp/solver.h"

namespace di::inference {

class TampTester : public Tester {
 public:
  // `options.replans` is forced to 0: the test is strict.
  explicit TampTester(std::vector<tamp::TampProblem> problems, tamp::SolveOptions options = {},
                      bool memoize = false);

  int problem_count() const override { return static_cast<int>(problems_.size()); }
  TestOutcome test(const DomainSet& set, const pddl::Domain& domain,
                   const TestOptions& options = {}) override;

  const std::vector<tamp::TampProblem>& problems() const { return problems_; }

 private:
  std::vector<tamp::TampProblem> problems_;
  tamp::SolveOptions options_;
  tamp::TampSolver solver_;
  std::unique_ptr<tamp::SkillMemo> memo_;
};

}  // namespace di::inference

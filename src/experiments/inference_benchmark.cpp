#include "experiments/inference_benchmark.h"

#include <algorithm>
#include <map>

#include "core/error.h"
#include "demo/demonstration.h"
#include "inference/scores.h"
#include "inference/tamp_tester.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

using namespace di::inference;

namespace {

// Whether `set` solves Q_v and no single element of it can go.
bool minimal_for(const DomainBuilder& builder, const DomainSet& set,
                 const std::vector<tamp::TampProblem>& validation) {
  TampTester tester(validation, {}, true);
  auto solves = [&](const DomainSet& s) { return tester.test(s, builder.build(s).domain).solved; };
  if (!solves(set))
    return false;
  for (const Element e : set.elements()) {
    if (solves(set.without(e)))
      return false;
  }
  return true;
}

}  // namespace

std::vector<InferenceBenchRow> run_inference_benchmark(const InferenceBenchOptions& options) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  std::vector<std::string> task_names = options.tasks;
  if (task_names.empty()) {
    for (const auto& t : tasks::task_list())
      if (t.kind == "basic")
        task_names.push_back(t.name);
  }
  tamp::TampSolver solver;
  std::vector<InferenceBenchRow> rows;
  for (const auto& name : task_names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    const pddl::Domain& oracle = tasks::oracle_domain(info.name);
    std::vector<demo::LogicalTrajectory> trajectories;
    for (int d = 0; d < options.demos; ++d) {
      tamp::TampProblem p = tasks::generate(
          info.name, std::clamp(options.demo_objects, info.min_objects, info.max_objects),
          options.seed + static_cast<std::uint64_t>(d));
      tamp::SolveOptions keep;
      keep.keep_trajectory = true;
      tamp::SolveResult r = solver.solve(oracle, p, keep);
      if (!r.success)
        throw InputError(info.name + ": the oracle could not record a demonstration: " + r.reason);
      trajectories.push_back(
          demo::logical_trajectory(demo::record_demonstration(p, r, solver.robot())));
    }
    DomainBuilder builder(signature, std::move(trajectories), {}, info.name + " demonstrations");
    Scores scores = scores_around(signature, domain_set_of(signature, oracle), 0.85, 0.15,
                                  options.noise, options.seed);
    // Q_v grows in size (validation_objects, +1, +2, ...): a set of equally small problems lets
    // contraction drop elements that only larger problems need.
    std::vector<tamp::TampProblem> validation;
    for (int i = 0; i < options.validation; ++i) {
      int n = std::clamp(options.validation_objects + i, info.min_objects, info.max_objects);
      validation.push_back(
          tasks::generate(info.name, n, options.seed + 1000 + static_cast<std::uint64_t>(i)));
    }
    const DomainSet oracle_set = domain_set_of(signature, oracle);
    const bool oracle_minimal = minimal_for(builder, oracle_set, validation);
    for (Method method : options.methods) {
      TampTester tester(validation, {}, options.memoize);
      SearchOptions search_options;
      search_options.method = method;
      search_options.seed = options.seed;
      search_options.budget = options.budget;
      SearchResult result = search(builder, &scores, tester, search_options);
      InferenceBenchRow row;
      row.task = info.name;
      row.method = method;
      row.solved = result.solved;
      row.size = result.size;
      row.domain_set = to_string(signature, result.domain_set);
      row.motion_queries = result.motion_queries;
      row.memoized_motion_queries = result.memoized_motion_queries;
      row.planner_calls = result.planner_calls;
      row.tests = result.tests;
      row.time_s = result.time_s;
      row.failure = result.failure;
      row.oracle_minimal = oracle_minimal;
      row.equals_oracle = result.domain_set == oracle_set;
      if (result.solved) {
        for (int n = info.min_objects; n <= info.max_objects; ++n) {
          TampTester fresh(
              tasks::generate_many(info.name, n, options.fresh_per_count, options.seed + 5000));
          TestOptions all;
          all.stop_at_first_failure = false;
          TestOutcome o = fresh.test(result.domain_set, result.domain, all);
          row.fresh_solved += o.problems_solved;
          row.fresh_tried += o.problems_tried;
          if (row.fresh_failure.empty())
            row.fresh_failure = o.failure;
        }
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

Json to_json(const std::vector<InferenceBenchRow>& rows) {
  Json out = {{"rows", Json::array()}, {"ratios", Json::object()}};
  std::map<std::string, std::int64_t> ours, contraction;
  for (const auto& r : rows) {
    out["rows"].push_back({{"task", r.task},
                           {"method", to_string(r.method)},
                           {"solved", r.solved},
                           {"size", r.size},
                           {"domain_set", r.domain_set},
                           {"motion_queries", r.motion_queries},
                           {"memoized_motion_queries", r.memoized_motion_queries},
                           {"planner_calls", r.planner_calls},
                           {"tests", r.tests},
                           {"time_s", r.time_s},
                           {"failure", r.failure},
                           {"fresh_solved", r.fresh_solved},
                           {"fresh_tried", r.fresh_tried},
                           {"fresh_failure", r.fresh_failure},
                           {"oracle_minimal", r.oracle_minimal},
                           {"equals_oracle", r.equals_oracle}});
    // The paper's count: every query asked, memoized or not.
    const std::int64_t asked = r.motion_queries + r.memoized_motion_queries;
    if (r.method == Method::kOurs && r.solved)
      ours[r.task] = asked;
    if (r.method == Method::kContraction && r.solved)
      contraction[r.task] = asked;
  }
  for (const auto& [task, q] : ours) {
    auto c = contraction.find(task);
    if (c != contraction.end() && c->second > 0)
      out["ratios"][task] = static_cast<double>(q) / static_cast<double>(c->second);
  }
  return out;
}

}  // namespace di::experiments

#include "experiments/inference_benchmark.h"

#include <algorithm>
#include <map>

#include "core/error.h"
#include "demo/demonstration.h"
#include "experiments/protocol.h"
#include "inference/domain_inference.h"
#include "inference/scores.h"
#include "inference/tamp_tester.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

using namespace di::inference;

namespace {

// Whether `set` solves Q_v and no single element of it can go.
bool minimal_for(const DomainBuilder& builder, const DomainSet& set,
                 const std::vector<tamp::TampProblem>& validation, TampTesterOptions options) {
  options.memoize = true;
  TampTester tester(tamp::Vocabulary::standard(), validation, options);
  auto solves = [&](const DomainSet& s) { return tester.test(s, builder.build(s).domain).solved; };
  if (!solves(set))
    return false;
  for (const Element e : set.elements()) {
    if (solves(set.without(e)))
      return false;
  }
  return true;
}

// The demonstrations of one set: seeds first_seed, first_seed + 1, …
std::vector<demo::Demonstration> demonstrations(const tasks::TaskInfo& info,
                                                const InferenceBenchOptions& options,
                                                std::uint64_t first_seed) {
  std::vector<demo::Demonstration> demos;
  for (int d = 0; d < options.demos; ++d) {
    demos.push_back(record_oracle_demonstration(info.name, options.demo_objects,
                                                first_seed + static_cast<std::uint64_t>(d)));
  }
  return demos;
}

// The inference of one set of demonstrations, its scores from options.scores.
DomainInference inference_of(const tasks::TaskInfo& info, std::vector<demo::Demonstration> demos,
                             const std::vector<tamp::TampProblem>& validation,
                             const InferenceBenchOptions& options) {
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  std::vector<demo::LogicalTrajectory> trajectories = logical_trajectories(vocabulary, demos);
  inference::ScoresProvider scores = [&provider = options.scores, task = info.name,
                                      demos = std::move(demos)](const auto&) {
    return provider.provide(task, demos);
  };
  InferenceOptions inference = options.inference;
  inference.search.seed = options.seed;
  return DomainInference(vocabulary, std::move(trajectories), validation, std::move(scores),
                         std::move(inference), info.name + " demonstrations");
}

}  // namespace

std::vector<InferenceBenchRow> run_inference_benchmark(const InferenceBenchOptions& options) {
  if (!options.scores.provide)
    throw InputError("bench inference: no scores provider (model_scores() or oracle_scores())");
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  std::vector<std::string> task_names = options.tasks;
  if (task_names.empty()) {
    for (const auto& t : tasks::task_list())
      if (t.kind == "basic")
        task_names.push_back(t.name);
  }
  std::vector<InferenceBenchRow> rows;
  for (const auto& name : task_names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    const pddl::Domain& oracle = tasks::oracle_domain(info.name);
    // Q_v grows in size (validation_objects, +1, +2, ...): a set of equally small problems lets
    // contraction drop elements that only larger problems need.
    std::vector<tamp::TampProblem> validation;
    for (int i = 0; i < options.validation; ++i) {
      int n = std::clamp(options.validation_objects + i, info.min_objects, info.paper_max_objects);
      validation.push_back(
          tasks::generate(info.name, n, options.seed + 1000 + static_cast<std::uint64_t>(i)));
    }
    DomainInference inference =
        inference_of(info, demonstrations(info, options, options.seed), validation, options);
    // The scores before anything else, as every method's search starts from them.
    inference.scores();
    const DomainSet oracle_set = domain_set_of(signature, oracle);
    const bool oracle_minimal =
        minimal_for(inference.builder(), oracle_set, validation, options.inference.tester);
    for (Method method : options.methods) {
      inference.options().search.method = method;
      const SearchResult result = inference.run().search;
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
      for (const DroppedPrecondition& d : result.refinement.dropped)
        row.dropped.push_back(to_string(signature, d.atom));
      row.oracle_minimal = oracle_minimal;
      row.equals_oracle = result.domain_set == oracle_set;
      row.max_objects = info.paper_max_objects;
      if (result.solved) {
        for (int n = info.min_objects; n <= info.paper_max_objects; ++n) {
          const FreshResult f = solve_fresh(result.domain, info.name, n, options.fresh_per_count,
                                            options.seed + 5000);
          row.fresh_solved += f.solved;
          row.fresh_tried += f.tried;
          if (row.fresh_failure.empty() && !f.failures.empty())
            row.fresh_failure = f.failures.front().problem + ": " + f.failures.front().reason;
        }
      }
      if (method == Method::kOurs) {
        for (int j = 0; j < options.demo_seed_sets; ++j) {
          SearchResult other = result;
          if (j > 0) {
            DomainInference set = inference_of(
                info,
                demonstrations(info, options, options.seed + 100 * static_cast<std::uint64_t>(j)),
                validation, options);
            set.options().search.method = method;
            other = set.run().search;
          }
          row.fresh_max_tried += options.fresh_at_max;
          if (!other.solved) {
            if (row.fresh_max_failure.empty())
              row.fresh_max_failure = "the search found no domain: " + other.failure;
            continue;
          }
          const std::string found = to_string(signature, other.domain_set);
          if (std::find(row.seed_set_domains.begin(), row.seed_set_domains.end(), found) ==
              row.seed_set_domains.end())
            row.seed_set_domains.push_back(found);
          const FreshResult f = solve_fresh(other.domain, info.name, info.paper_max_objects,
                                            options.fresh_at_max, options.seed + 6000);
          row.fresh_max_solved += f.solved;
          if (row.fresh_max_failure.empty() && !f.failures.empty())
            row.fresh_max_failure = f.failures.front().problem + ": " + f.failures.front().reason;
        }
      }
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

Json to_json(const InferenceBenchOptions& options, const std::vector<InferenceBenchRow>& rows) {
  Json out = {
      {"scores_source", options.scores.name}, {"rows", Json::array()}, {"ratios", Json::object()}};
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
                           {"dropped_preconditions", r.dropped},
                           {"fresh_solved", r.fresh_solved},
                           {"fresh_tried", r.fresh_tried},
                           {"fresh_failure", r.fresh_failure},
                           {"max_objects", r.max_objects},
                           {"fresh_max_solved", r.fresh_max_solved},
                           {"fresh_max_tried", r.fresh_max_tried},
                           {"fresh_max_failure", r.fresh_max_failure},
                           {"seed_set_domains", r.seed_set_domains},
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

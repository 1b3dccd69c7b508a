#include "experiments/generalisation.h"

#include <algorithm>

#include "inference/tamp_tester.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

using namespace di::inference;

FreshResult GeneralisationRow::fresh_total(std::size_t size) const {
  FreshResult total;
  total.objects = sizes.at(size);
  for (const GeneralisationRun& r : runs) {
    total.solved += r.fresh.at(size).solved;
    total.tried += r.fresh.at(size).tried;
  }
  return total;
}

std::vector<std::string> GeneralisationRow::distinct_domains() const {
  std::vector<std::string> out;
  for (const GeneralisationRun& r : runs)
    if (r.solved && std::find(out.begin(), out.end(), r.domain_set) == out.end())
      out.push_back(r.domain_set);
  return out;
}

std::int64_t GeneralisationRow::motion_queries() const {
  std::int64_t n = 0;
  for (const GeneralisationRun& r : runs)
    n += r.motion_queries;
  return n;
}

std::vector<GeneralisationRow> run_generalisation_benchmark(const GeneralisationOptions& options) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  std::vector<std::string> task_names = options.tasks;
  if (task_names.empty()) {
    for (const auto& t : tasks::task_list())
      task_names.push_back(t.name);
  }
  std::vector<GeneralisationRow> rows;
  for (const std::string& name : task_names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    GeneralisationRow row;
    row.task = info.name;
    row.kind = info.kind;
    const int demo_objects =
        std::clamp(options.demo_objects, info.min_objects, info.paper_max_objects);
    row.validation_objects =
        options.validation_objects > 0
            ? std::clamp(options.validation_objects, info.min_objects, info.paper_max_objects)
            : tasks::default_validation_objects(info.name);
    row.sizes = {info.paper_max_objects};
    if (2 * demo_objects < info.paper_max_objects)
      row.sizes.push_back(std::max(info.min_objects, 2 * demo_objects));
    const std::vector<tamp::TampProblem> validation = tasks::generate_many(
        info.name, row.validation_objects, options.validation, options.validation_seed);
    for (const std::uint64_t seed : options.demo_seeds) {
      const std::vector<demo::Demonstration> demos{
          record_oracle_demonstration(info.name, demo_objects, seed)};
      DomainBuilder builder(signature,
                            {demo::logical_trajectory(tamp::Vocabulary::standard(), demos.front())},
                            {}, info.name + " demonstration");
      const Scores scores = options.scores.provide(info.name, demos);
      TampTester tester(tamp::Vocabulary::standard(), validation,
                        {.memoize = options.memoize,
                         .tie_breakings = options.tie_breakings,
                         .rebound_plans = options.rebound_plans});
      SearchOptions search_options;
      search_options.method = Method::kOurs;
      search_options.budget = options.budget;
      const SearchResult result = search(builder, &scores, tester, search_options);
      GeneralisationRun run;
      run.demo_seed = seed;
      run.solved = result.solved;
      run.domain_set = to_string(signature, result.domain_set);
      run.failure = result.failure;
      run.motion_queries = result.motion_queries + result.memoized_motion_queries;
      run.posed_motion_queries = result.motion_queries;
      run.tests = result.tests;
      run.repeated_plans = result.repeated_plans;
      run.free_parameters = result.free_parameters;
      for (std::size_t s = 0; s < row.sizes.size(); ++s) {
        if (result.solved) {
          run.fresh.push_back(solve_fresh(result.domain, info.name, row.sizes[s], options.fresh,
                                          options.fresh_seed));
        } else {
          FreshResult none;
          none.objects = row.sizes[s];
          none.tried = options.fresh;
          none.failures.push_back({"", "the search found no domain: " + result.failure});
          run.fresh.push_back(std::move(none));
        }
      }
      row.runs.push_back(std::move(run));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

Json to_json(const GeneralisationOptions& options, const std::vector<GeneralisationRow>& rows) {
  Json out = {{"scores_source", options.scores.name},
              {"demo_seeds", options.demo_seeds},
              {"demo_objects", options.demo_objects},
              {"validation", options.validation},
              {"validation_seed", options.validation_seed},
              {"tie_breakings", options.tie_breakings},
              {"rebound_plans", options.rebound_plans},
              {"memoize", options.memoize},
              {"fresh", options.fresh},
              {"fresh_seed", options.fresh_seed},
              {"tasks", Json::array()}};
  for (const GeneralisationRow& row : rows) {
    Json t = {{"task", row.task},
              {"kind", row.kind},
              {"validation_objects", row.validation_objects},
              {"fresh", Json::array()},
              {"distinct_domains", row.distinct_domains()},
              {"motion_queries", row.motion_queries()},
              {"runs", Json::array()}};
    for (std::size_t s = 0; s < row.sizes.size(); ++s) {
      const FreshResult f = row.fresh_total(s);
      t["fresh"].push_back({{"objects", f.objects},
                            {"solved", f.solved},
                            {"tried", f.tried},
                            {"rate", f.tried == 0 ? 0.0 : 1.0 * f.solved / f.tried}});
    }
    for (const GeneralisationRun& r : row.runs) {
      Json run = {{"demo_seed", r.demo_seed},
                  {"solved", r.solved},
                  {"domain_set", r.domain_set},
                  {"failure", r.failure},
                  {"motion_queries", r.motion_queries},
                  {"posed_motion_queries", r.posed_motion_queries},
                  {"tests", r.tests},
                  {"repeated_plans", r.repeated_plans},
                  {"free_parameters", Json::array()},
                  {"fresh", Json::array()}};
      for (const FreeParameter& f : r.free_parameters)
        run["free_parameters"].push_back(inference::to_string(f));
      for (const FreshResult& f : r.fresh) {
        Json failures = Json::array();
        for (const FreshFailure& x : f.failures)
          failures.push_back({{"problem", x.problem}, {"reason", x.reason}});
        run["fresh"].push_back({{"objects", f.objects},
                                {"solved", f.solved},
                                {"tried", f.tried},
                                {"failures", std::move(failures)}});
      }
      t["runs"].push_back(std::move(run));
    }
    out["tasks"].push_back(std::move(t));
  }
  return out;
}

}  // namespace di::experiments

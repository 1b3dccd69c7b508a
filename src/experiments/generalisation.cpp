#include "experiments/generalisation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "inference/domain_inference.h"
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

int GeneralisationRow::domains_found() const {
  return static_cast<int>(
      std::count_if(runs.begin(), runs.end(), [](const GeneralisationRun& r) { return r.solved; }));
}

int GeneralisationRow::refined_runs() const {
  return static_cast<int>(std::count_if(
      runs.begin(), runs.end(), [](const GeneralisationRun& r) { return r.solved && r.refined; }));
}

double GeneralisationRow::refinement_query_ratio() const {
  double refined = 0, plain = 0;
  int n_refined = 0, n_plain = 0;
  for (const GeneralisationRun& r : runs) {
    if (!r.solved)
      continue;
    (r.refined ? refined : plain) += static_cast<double>(r.motion_queries);
    ++(r.refined ? n_refined : n_plain);
  }
  if (n_refined == 0 || n_plain == 0 || plain == 0)
    return std::numeric_limits<double>::quiet_NaN();
  return (refined / n_refined) / (plain / n_plain);
}

std::vector<GeneralisationRow> run_generalisation_benchmark(const GeneralisationOptions& options) {
  if (!options.scores.provide)
    throw InputError(
        "bench generalisation: no scores provider (model_scores() or oracle_scores())");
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
    std::vector<int> demo_sizes;
    for (const int n : options.demo_objects) {
      const int clamped = std::clamp(n, info.min_objects, info.paper_max_objects);
      if (std::find(demo_sizes.begin(), demo_sizes.end(), clamped) == demo_sizes.end())
        demo_sizes.push_back(clamped);
    }
    row.validation_objects =
        options.validation_objects > 0
            ? std::clamp(options.validation_objects, info.min_objects, info.paper_max_objects)
            : tasks::default_validation_objects(info.name);
    row.sizes = {info.paper_max_objects};
    if (options.fresh_at_largest) {
      row.largest = 0;
      if (info.max_objects > info.paper_max_objects) {
        row.largest = 1;
        row.sizes.push_back(info.max_objects);
      }
    }
    if (demo_sizes.size() == 1 && 2 * demo_sizes[0] < info.paper_max_objects)
      row.sizes.push_back(std::max(info.min_objects, 2 * demo_sizes[0]));
    const std::vector<tamp::TampProblem> validation = tasks::generate_many(
        info.name, row.validation_objects, options.validation, options.validation_seed);
    for (const int demo_objects : demo_sizes)
      for (const std::uint64_t seed : options.demo_seeds) {
        std::vector<demo::Demonstration> demos{
            record_oracle_demonstration(info.name, demo_objects, seed)};
        std::vector<demo::LogicalTrajectory> trajectories =
            logical_trajectories(tamp::Vocabulary::standard(), demos);
        InferenceOptions inference_options = options.inference;
        inference_options.search.method = Method::kOurs;
        DomainInference inference(
            tamp::Vocabulary::standard(), std::move(trajectories), validation,
            [&, demos = std::move(demos)](const auto&) {
              return options.scores.provide(info.name, demos);
            },
            std::move(inference_options), info.name + " demonstration");
        const SearchResult result = inference.run().search;
        GeneralisationRun run;
        run.demo_seed = seed;
        run.demo_objects = demo_objects;
        run.refined = result.solved && !result.refinement.dropped.empty();
        for (const DroppedPrecondition& d : result.refinement.dropped)
          run.dropped.push_back(to_string(signature, d.atom));
        if (!result.solved)
          for (const BlockingPrecondition& b : result.refinement.blocking)
            run.blocking.push_back(to_string(signature, b.atom));
        run.refinement_attempts = result.refinement.attempts;
        run.refinement_planner_calls = result.refinement.planner_calls;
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
              {"fresh_at_largest", options.fresh_at_largest},
              {"refine", options.inference.search.refine.enabled ? "prior" : "none"},
              {"validation", options.validation},
              {"validation_seed", options.validation_seed},
              {"tie_breakings", options.inference.tester.tie_breakings},
              {"rebound_plans", options.inference.tester.rebound_plans},
              {"memoize", options.inference.tester.memoize},
              {"fresh", options.fresh},
              {"fresh_seed", options.fresh_seed},
              {"tasks", Json::array()}};
  int totals_runs = 0, totals_found = 0;
  FreshResult fresh_paper_max, fresh_largest;
  for (const GeneralisationRow& row : rows) {
    Json t = {{"task", row.task},
              {"kind", row.kind},
              {"validation_objects", row.validation_objects},
              {"fresh", Json::array()},
              {"distinct_domains", row.distinct_domains()},
              {"motion_queries", row.motion_queries()},
              {"runs_total", row.runs.size()},
              {"domains_found", row.domains_found()},
              {"refined_runs", row.refined_runs()},
              {"refinement_query_ratio", nullptr},
              {"runs", Json::array()}};
    if (const double ratio = row.refinement_query_ratio(); !std::isnan(ratio))
      t["refinement_query_ratio"] = ratio;
    totals_runs += static_cast<int>(row.runs.size());
    totals_found += row.domains_found();
    const auto add = [&](FreshResult& total, std::size_t s) {
      const FreshResult f = row.fresh_total(s);
      total.solved += f.solved;
      total.tried += f.tried;
    };
    add(fresh_paper_max, 0);
    if (row.largest >= 0)
      add(fresh_largest, static_cast<std::size_t>(row.largest));
    for (std::size_t s = 0; s < row.sizes.size(); ++s) {
      const FreshResult f = row.fresh_total(s);
      t["fresh"].push_back({{"objects", f.objects},
                            {"solved", f.solved},
                            {"tried", f.tried},
                            {"rate", f.tried == 0 ? 0.0 : 1.0 * f.solved / f.tried}});
    }
    for (const GeneralisationRun& r : row.runs) {
      Json run = {{"demo_seed", r.demo_seed},
                  {"demo_objects", r.demo_objects},
                  {"solved", r.solved},
                  {"domain_set", r.domain_set},
                  {"failure", r.failure},
                  {"motion_queries", r.motion_queries},
                  {"posed_motion_queries", r.posed_motion_queries},
                  {"tests", r.tests},
                  {"repeated_plans", r.repeated_plans},
                  {"free_parameters", Json::array()},
                  {"refined", r.refined},
                  {"dropped", r.dropped},
                  {"blocking", r.blocking},
                  {"refinement_attempts", r.refinement_attempts},
                  {"refinement_planner_calls", r.refinement_planner_calls},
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
  const auto tally = [](const FreshResult& f) {
    return Json{{"solved", f.solved}, {"tried", f.tried}};
  };
  out["totals"] = {{"runs", totals_runs},
                   {"domains_found", totals_found},
                   {"fresh_paper_max", tally(fresh_paper_max)},
                   {"fresh_largest", options.fresh_at_largest ? tally(fresh_largest) : Json()}};
  return out;
}

}  // namespace di::experiments

#include "experiments/estimator_benchmark.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <map>

#include "core/files.h"
#include "core/timer.h"
#include "inference/domain_set.h"
#include "inference/scores.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::experiments {

namespace {

struct Fresh {
  tamp::TampProblem problem;
  tamp::LogicalState initial;
  tamp::LogicalState goal;
  tamp::LogicalState demonstrated;  // what the oracle's solve added; empty if it failed
  bool solved = false;
};

}  // namespace

EstimatorBenchResult run_estimator_benchmark(const EstimatorBenchOptions& options) {
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  const tamp::Signature& signature = vocabulary.signature();
  EstimatorBenchResult result;
  result.model_path =
      options.model_path.empty() ? learning::default_model_path() : options.model_path;
  const learning::RelevanceModel model =
      learning::RelevanceModel::load(result.model_path, signature);
  if (options.retrain) {
    const Stopwatch generate;
    const learning::Dataset dataset = learning::generate_dataset(vocabulary, options.dataset);
    result.dataset_s = generate.seconds();
    const Stopwatch train;
    const learning::RelevanceModel trained =
        learning::train_relevance_model(dataset, signature, options.training);
    result.train_s = train.seconds();
    result.retrained_equals_model = trained.to_bytes() == read_file(result.model_path);
  }

  std::vector<std::string> names = options.tasks;
  if (names.empty())
    for (const tasks::TaskInfo& t : tasks::task_list())
      names.push_back(t.name);
  std::vector<double> predict_ms;
  tbb::enumerable_thread_specific<tamp::TampSolver> solvers(
      [&vocabulary] { return tamp::TampSolver(vocabulary); });
  for (const std::string& name : names) {
    const tasks::TaskInfo& info = tasks::find_task(name);
    const pddl::Domain& oracle_domain = tasks::oracle_domain(info.name);
    const inference::DomainSet oracle = inference::domain_set_of(signature, oracle_domain);
    const int lo = info.kind == "basic" ? info.min_objects : std::max(info.min_objects, 3);
    std::vector<Fresh> fresh;
    for (int n = lo; n <= info.paper_max_objects; ++n) {
      for (int k = 0; k < options.per_count; ++k) {
        Fresh f;
        f.problem =
            tasks::generate(info.name, n, options.seed + static_cast<std::uint64_t>(1000 * n + k));
        f.initial = vocabulary.abstract(f.problem.scene, f.problem.objects);
        f.goal = tamp::LogicalState(f.problem.goal.begin(), f.problem.goal.end());
        fresh.push_back(std::move(f));
      }
    }
    tbb::parallel_for(std::size_t{0}, fresh.size(), [&](std::size_t i) {
      Fresh& f = fresh[i];
      const tamp::SolveResult r = solvers.local().solve(oracle_domain, f.problem);
      f.solved = r.success;
      if (r.success) {
        demo::LogicalTrajectory t;
        t.initial = f.initial;
        t.final = vocabulary.abstract(r.final_scene, f.problem.objects);
        f.demonstrated = learning::demonstrated_goal(t);
      }
    });

    EstimatorTaskRow row;
    row.task = info.name;
    row.kind = info.kind;
    row.problems = static_cast<int>(fresh.size());
    std::map<std::string, int> wrong;
    int equal = 0;
    int equal_demo = 0;
    int demos = 0;
    double precision = 0;
    double recall = 0;
    for (const Fresh& f : fresh) {
      const Stopwatch clock;
      const inference::Scores scores = model.predict(vocabulary, f.problem);
      predict_ms.push_back(clock.milliseconds());
      const inference::DomainSet top = inference::top_domain_set(signature, scores);
      equal += top == oracle;
      int hits = 0;
      for (const inference::Element e : inference::all_elements(signature)) {
        const bool in_top = top.contains(e);
        const bool in_oracle = oracle.contains(e);
        hits += in_top && in_oracle;
        if (in_top != in_oracle)
          ++wrong[(in_top ? "+" : "-") + inference::element_name(signature, e)];
      }
      precision += top.empty() ? 0.0 : static_cast<double>(hits) / top.size();
      recall += static_cast<double>(hits) / oracle.size();
      if (f.solved) {
        ++demos;
        const inference::Scores from_demo =
            model.predict(f.problem.objects, f.initial, f.demonstrated);
        equal_demo += inference::top_domain_set(signature, from_demo) == oracle;
      }
    }
    const double n = std::max(1, row.problems);
    row.top_equals_oracle = equal / n;
    row.top_equals_oracle_demo = demos > 0 ? static_cast<double>(equal_demo) / demos : 0.0;
    row.precision = precision / n;
    row.recall = recall / n;
    for (const auto& [element, count] : wrong) {
      if (count > row.worst_count) {
        row.worst_count = count;
        row.worst_element = element;
      }
    }
    result.rows.push_back(std::move(row));
  }
  if (!predict_ms.empty()) {
    std::nth_element(predict_ms.begin(), predict_ms.begin() + predict_ms.size() / 2,
                     predict_ms.end());
    result.predict_ms = predict_ms[predict_ms.size() / 2];
  }
  return result;
}

Json to_json(const EstimatorBenchResult& result) {
  Json rows = Json::array();
  for (const EstimatorTaskRow& r : result.rows) {
    rows.push_back({{"task", r.task},
                    {"kind", r.kind},
                    {"problems", r.problems},
                    {"top_equals_oracle", r.top_equals_oracle},
                    {"top_equals_oracle_demo", r.top_equals_oracle_demo},
                    {"precision", r.precision},
                    {"recall", r.recall},
                    {"worst_element", r.worst_element},
                    {"worst_count", r.worst_count}});
  }
  auto measured = [](double v) { return v < 0 ? Json(nullptr) : Json(v); };
  return {{"tasks", std::move(rows)},
          {"model", result.model_path},
          {"dataset_s", measured(result.dataset_s)},
          {"train_s", measured(result.train_s)},
          {"retrained_equals_model", result.retrained_equals_model},
          {"predict_ms", result.predict_ms}};
}

}  // namespace di::experiments

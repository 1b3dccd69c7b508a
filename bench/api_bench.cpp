// The C++ side of the Python module's overhead benchmark (bench/python_overhead.py runs this and
// the module's calls in turn): the work domain_infer.plan and domain_infer.infer do, through the
// C++ API. build/api_micro_bench --benchmark_filter=Plan
// Processor time is the whole process's (the module's side: time.process_time), so a thread the
// work starts is counted on both sides.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/data_dir.h"
#include "core/files.h"
#include "demo/demonstration.h"
#include "inference/domain_inference.h"
#include "learning/relevance_model.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "planner/planner.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace {

// domain_infer.plan(domain_text, problem_text) of the shipped 5-block problem.
void BM_PlanBlocks5(benchmark::State& state) {
  const std::string domain_text = di::read_file(di::data_path("pddl/blocksworld/domain.pddl"));
  const std::string problem_text = di::read_file(di::data_path("pddl/blocksworld/p5.pddl"));
  for (auto _ : state) {
    const di::pddl::Domain domain = di::pddl::parse_domain(domain_text, "domain.pddl");
    const di::pddl::Problem problem = di::pddl::parse_problem(problem_text, domain, "problem.pddl");
    const di::planner::Result r = di::planner::solve(domain, problem);
    std::vector<std::string> steps;
    for (const di::pddl::PlanStep& step : r.plan)
      steps.push_back(di::pddl::to_string(domain, problem, step));
    std::string text = di::pddl::write_plan(domain, problem, r.plan);
    if (!r.solved())
      state.SkipWithError("not solved");
    benchmark::DoNotOptimize(steps);
    benchmark::DoNotOptimize(text);
  }
}
BENCHMARK(BM_PlanBlocks5)->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();

// domain_infer.infer([data/demos/stacking-n3-s0.json], validation=3): the demonstration read, three
// validation problems generated, the shipped estimators' scores, Algorithm 1 with TAMP tests, the
// report and the domain's text.
void BM_InferStacking(benchmark::State& state) {
  const std::string path = di::data_path("demos/stacking-n3-s0.json");
  const di::tamp::Vocabulary& vocabulary = di::tamp::Vocabulary::standard();
  for (auto _ : state) {
    di::demo::Demonstration demo = di::demo::load_demonstration(path);
    std::vector<di::tamp::TampProblem> problems = di::tasks::generate_many(
        demo.task, di::tasks::default_validation_objects(demo.task), 3, 1000);
    di::inference::DomainInference inference(
        vocabulary, {di::demo::logical_trajectory(vocabulary, demo)}, std::move(problems),
        [&](const std::vector<di::demo::LogicalTrajectory>& trajectories) {
          return di::learning::RelevanceModel::load(di::learning::default_model_path(),
                                                    vocabulary.signature())
              .predict(trajectories);
        },
        {}, path);
    const di::inference::InferenceResult inferred = inference.run();
    const di::inference::SearchResult& r = inferred.search;
    const di::inference::Scores& scores = *inferred.scores;
    di::Json report = di::inference::to_json(vocabulary.signature(), r);
    report["scores"] = di::inference::scores_to_json(vocabulary.signature(), scores);
    report["domain"] = di::pddl::write_domain(r.domain);
    if (!r.solved)
      state.SkipWithError("not solved");
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_InferStacking)->Unit(benchmark::kMillisecond)->Iterations(1)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();

// consumer PDDL_DIR DEMO: plans PDDL_DIR/domain.pddl with PDDL_DIR/p5.pddl, then infers the
// domain of the demonstration's task (Algorithm 1, the shipped estimators, 2 validation problems)
// and prints it. Exit 0 when both succeed.
#include <fmt/core.h>

#include <exception>
#include <string>

#include "core/data_dir.h"
#include "core/error.h"
#include "demo/demonstration.h"
#include "inference/domain_inference.h"
#include "learning/relevance_model.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "planner/planner.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    fmt::print(stderr, "usage: consumer PDDL_DIR DEMO\n");
    return 2;
  }
  try {
    const std::string dir = argv[1];
    const di::pddl::Domain domain = di::pddl::load_domain(dir + "/domain.pddl");
    const di::pddl::Problem problem = di::pddl::load_problem(dir + "/p5.pddl", domain);
    const di::planner::Result plan = di::planner::solve(domain, problem);
    fmt::print("plan: {}, {} steps\n", di::planner::to_string(plan.status), plan.plan.size());

    const di::tamp::Vocabulary& vocabulary = di::tamp::Vocabulary::standard();
    const di::demo::Demonstration demo = di::demo::load_demonstration(argv[2]);
    di::inference::DomainInference inference(
        vocabulary, {di::demo::logical_trajectory(vocabulary, demo)},
        di::tasks::generate_many(demo.task, 3, 2, 1000),
        [&](const std::vector<di::demo::LogicalTrajectory>& trajectories) {
          return di::learning::RelevanceModel::load(di::learning::default_model_path(),
                                                    vocabulary.signature())
              .predict(trajectories);
        });
    const di::inference::SearchResult result = inference.run().search;
    fmt::print("data: {}\ninfer: {} with {} elements, {} tests\n{}", di::data_dir(),
               result.solved ? "solved" : "not solved", result.size, result.tests,
               di::pddl::write_domain(result.domain));
    return plan.solved() && result.solved ? 0 : 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
}

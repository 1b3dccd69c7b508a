// domain-infer predict: relevance scores (scores@1) for demonstrations or a TAMP problem, from the
// trained estimators.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/files.h"
#include "demo/demonstration.h"
#include "inference/scores.h"
#include "learning/relevance_model.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct PredictFlags {
  std::vector<std::string> demos;
  std::string problem;
  std::string model;
  std::string output;
  bool json = false;
};

int run_predict(const PredictFlags& f) {
  if (f.demos.empty() == f.problem.empty())
    throw InputError("give either --demo F (repeatable) or --problem F");
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  const std::string model_path = f.model.empty() ? learning::default_model_path() : f.model;
  const learning::RelevanceModel model = learning::RelevanceModel::load(model_path, signature);
  inference::Scores scores;
  if (!f.problem.empty()) {
    scores = model.predict(tamp::Vocabulary::standard(), tasks::load_problem(f.problem));
  } else {
    std::vector<demo::LogicalTrajectory> trajectories;
    for (const std::string& path : f.demos)
      trajectories.push_back(
          demo::logical_trajectory(tamp::Vocabulary::standard(), demo::load_demonstration(path)));
    scores = model.predict(trajectories);
  }
  const Json out = inference::scores_to_json(signature, scores);
  if (!f.output.empty())
    write_json_file(f.output, out);
  if (f.json) {
    fmt::print("{}\n", out.dump());
    return kExitSuccess;
  }
  const inference::DomainSet top = inference::top_domain_set(signature, scores);
  fmt::print("omega_top {} (model {})\n", inference::to_string(signature, top), model_path);
  for (const inference::Element e :
       inference::by_descending_score(signature, scores, inference::all_elements(signature))) {
    fmt::print("  {:<9} {:<12} {:.3f}{}\n", e.is_predicate() ? "predicate" : "action",
               inference::element_name(signature, e), scores.of(e), top.contains(e) ? "  *" : "");
  }
  if (!f.output.empty())
    fmt::print("scores written to {}\n", f.output);
  return kExitSuccess;
}

}  // namespace

void add_predict_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<PredictFlags>();
  CLI::App* cmd = app.add_subcommand(
      "predict", "Relevance scores of every predicate and action (scores@1) from the estimators");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->inputs("--demo", f->demos,
                "Demonstration (demonstration@1): its first and last frames; repeatable "
                "(scores averaged)");
  flags->input("--problem", f->problem, "TAMP problem (tamp-problem@1): its scene and goal");
  flags->input("--model", f->model, "Model file (default: data/models/relevance.pt)");
  flags->output("-o,--output", f->output, "Write the scores@1 file here");
  flags->json(f->json)->description("Print the scores@1 object");
  cmd->callback(
      [f, flags, &exit_code] { exit_code = guarded(*flags, [&] { return run_predict(*f); }); });
}

}  // namespace di::cli

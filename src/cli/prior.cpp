// domain-infer prior: the precondition prior of the refinement (precondition-prior@1), counted on a
// dataset@1 training set of the basic tasks (learning/prior_training.h).
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "inference/precondition_prior.h"
#include "learning/dataset.h"
#include "learning/prior_training.h"
#include "tamp/vocabulary.h"

namespace di::cli {

namespace {

struct PriorFlags {
  std::string dataset;
  std::string output;
  double strength = inference::PreconditionPrior::kDefaultStrength;
  bool json = false;
};

int run_prior(const PriorFlags& f) {
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  const learning::Dataset dataset = learning::load_dataset(f.dataset, signature);
  const inference::PreconditionPrior prior =
      learning::count_precondition_prior(dataset, signature, f.strength);
  write_json_file_checked(
      f.output, inference::precondition_prior_to_json(prior, signature), "precondition prior",
      [&](const Json& j) { (void)inference::parse_precondition_prior(j, signature, f.output); });
  std::int64_t seen = 0, needed = 0;
  for (const auto& [atom, c] : prior.counts()) {
    seen += c.seen;
    needed += c.needed;
  }
  if (f.json) {
    fmt::print("{}\n", Json({{"output", f.output},
                             {"problems", prior.training.problems},
                             {"atoms", prior.counts().size()},
                             {"observations", seen},
                             {"needed", needed}})
                           .dump());
  } else {
    fmt::print(
        "counted {} observations of {} precondition atoms ({} needed by their task's oracle) on "
        "{} training problems -> {}\n",
        seen, prior.counts().size(), needed, prior.training.problems, f.output);
  }
  return kExitSuccess;
}

}  // namespace

void add_prior_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<PriorFlags>();
  CLI::App* cmd = app.add_subcommand(
      "prior",
      "Count the precondition prior of the refinement (precondition-prior@1) on a dataset@1 "
      "file of the basic tasks");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("--dataset", f->dataset, "dataset@1 file (domain-infer dataset)")->required();
  flags->output("-o,--output", f->output, "Prior file to write")->required();
  flags->number("--strength", f->strength, 0.001, 1000,
                "Weight of the predicate's and the overall rate against an atom's own counts");
  flags->json(f->json);
  cmd->callback(
      [f, flags, &exit_code] { exit_code = guarded(*flags, [&] { return run_prior(*f); }); });
}

}  // namespace di::cli

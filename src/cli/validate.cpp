// domain-infer validate DOMAIN PROBLEM PLAN [--json]: applies a plan and says whether it reaches
// the goal, or which step fails and why, or which goal literals are left unmet.
#include <fmt/core.h>

#include <memory>
#include <string>

#include "cli/command.h"
#include "core/json.h"
#include "pddl/parser.h"
#include "pddl/validator.h"

namespace di::cli {

namespace {

struct ValidateArgs {
  std::string domain;
  std::string problem;
  std::string plan;
  bool json = false;
};

int run_validate(const ValidateArgs& args) {
  pddl::Domain domain = pddl::load_domain(args.domain);
  pddl::Problem problem = pddl::load_problem(args.problem, domain);
  pddl::Plan plan = pddl::load_plan(args.plan, domain, problem);
  pddl::ValidationResult result = pddl::validate(domain, problem, plan);
  std::string text = result.describe(domain, problem, plan);
  if (args.json) {
    nlohmann::ordered_json out;  // keys in the documented order
    out["valid"] = result.valid;
    out["steps"] = plan.size();
    // Counted from 1, as in the human text ("step 3 (stack a b): ...").
    out["failed_step"] = result.failed_step ? nlohmann::ordered_json(*result.failed_step + 1)
                                            : nlohmann::ordered_json(nullptr);
    out["reason"] = text;
    nlohmann::ordered_json unmet = nlohmann::ordered_json::array();
    for (const pddl::GroundLiteral& g : result.unmet_goals) {
      unmet.push_back(pddl::to_string(domain, problem, g));
    }
    out["unmet_goals"] = std::move(unmet);
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("{}\n", text);
  }
  return result.valid ? kExitSuccess : kExitNegative;
}

}  // namespace

void add_validate_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate",
      "Check a plan against a domain and problem (exit 0 valid, 1 invalid, 2 bad input)");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("domain", args->domain, "PDDL domain file")->required();
  flags->input("problem", args->problem, "PDDL problem file")->required();
  flags->input("plan", args->plan, "Plan file: one (action arg ...) per line, ';' comments")
      ->required();
  flags->json(args->json);
  cmd->callback([args, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_validate(*args); });
  });
}

}  // namespace di::cli

// domain-infer plan DOMAIN PROBLEM: run the in-process planner and print the plan.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "planner/planner.h"

namespace di::cli {

namespace {

struct PlanFlags {
  std::string domain;
  std::string problem;
  std::string search = "gbfs-ff";
  std::string heuristic = "lmcut";
  double time_limit = 30;
  std::size_t memory_limit = 4096;
  std::int64_t max_expansions = -1;
  bool json = false;
};

int exit_code_for(planner::Status status) {
  switch (status) {
    case planner::Status::kSolved:
      return kExitSuccess;
    case planner::Status::kUnsolvable:
      return kExitNegative;
    default:
      return kExitLimit;
  }
}

int run_plan(const PlanFlags& flags) {
  planner::Options options;
  options.search = planner::parse_search_kind(flags.search);
  options.admissible = flags.heuristic == "hmax" ? planner::AdmissibleHeuristic::kHmax
                                                 : planner::AdmissibleHeuristic::kLmCut;
  options.limits.time_s = flags.time_limit;
  options.limits.memory_mb = flags.memory_limit;
  options.limits.max_expansions = flags.max_expansions;

  pddl::Domain domain = pddl::load_domain(flags.domain);
  pddl::Problem problem = pddl::load_problem(flags.problem, domain);
  planner::Result result = planner::solve(domain, problem, options);

  std::vector<std::string> steps;
  for (const auto& step : result.plan)
    steps.push_back(pddl::to_string(domain, problem, step));
  const auto& s = result.stats;
  if (flags.json) {
    Json out = {{"solved", result.solved()},
                {"status", planner::to_string(result.status)},
                {"plan", steps},
                {"length", steps.size()},
                {"search", planner::to_string(options.search)},
                {"facts", s.facts},
                {"operators", s.operators},
                {"expanded", s.expanded},
                {"evaluated", s.evaluated},
                {"generated", s.generated},
                {"states", s.states},
                {"grounding_s", s.grounding_s},
                {"search_s", s.search_s},
                {"time_s", s.grounding_s + s.search_s}};
    fmt::print("{}\n", out.dump());
  } else {
    if (result.solved()) {
      fmt::print("{}", pddl::write_plan(domain, problem, result.plan));
      fmt::print("; plan length {}\n", steps.size());
    } else {
      fmt::print("; no plan: {}\n", planner::to_string(result.status));
    }
    fmt::print(stderr,
               "{}: {} facts, {} operators, {} expanded, {} evaluated; grounding {:.4f} s, search "
               "{:.4f} s\n",
               planner::to_string(result.status), s.facts, s.operators, s.expanded, s.evaluated,
               s.grounding_s, s.search_s);
  }
  return exit_code_for(result.status);
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<PlanFlags>();
  CLI::App* cmd = app.add_subcommand("plan", "Solve a PDDL problem with the in-process planner");
  cmd->add_option("domain", flags->domain, "PDDL domain file")->required();
  cmd->add_option("problem", flags->problem, "PDDL problem file")->required();
  cmd->add_option("--search", flags->search, "gbfs-ff (fast, default) or astar (shortest plans)")
      ->check(CLI::IsMember({"gbfs-ff", "astar"}));
  cmd->add_option("--heuristic", flags->heuristic, "A*'s admissible heuristic: lmcut or hmax")
      ->check(CLI::IsMember({"lmcut", "hmax"}));
  cmd->add_option("--time-limit", flags->time_limit, "Seconds for grounding and search")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--memory-limit", flags->memory_limit, "Megabytes for the search")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-expansions", flags->max_expansions, "Stop after this many expansions");
  cmd->add_flag("--json", flags->json, "Print one JSON object");
  cmd->callback([flags, &exit_code] { exit_code = guarded([&] { return run_plan(*flags); }); });
}

}  // namespace di::cli

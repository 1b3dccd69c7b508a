// domain-infer plan DOMAIN PROBLEM: run the in-process planner and print the plan.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/error.h"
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

// Which limit stopped the search, in terms of the flag that set it.
std::string limit_text(planner::Status status, const PlanFlags& f) {
  switch (status) {
    case planner::Status::kTimeLimit:
      return fmt::format(" (--time-limit {} s)", f.time_limit);
    case planner::Status::kMemoryLimit:
      return fmt::format(" (--memory-limit {} MB)", f.memory_limit);
    case planner::Status::kExpansionLimit:
      return fmt::format(" (--max-expansions {})", f.max_expansions);
    default:
      return "";
  }
}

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

int run_plan(const PlanFlags& flags, bool heuristic_given) {
  if (heuristic_given && flags.search != "astar") {
    throw InputError(fmt::format(
        "--heuristic {} chooses A*'s heuristic: give --search astar too (gbfs-ff uses FF)",
        flags.heuristic));
  }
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
  const std::string status = planner::to_string(result.status);

  std::vector<std::string> steps;
  for (const auto& step : result.plan)
    steps.push_back(pddl::to_string(domain, problem, step));
  const auto& s = result.stats;
  if (flags.json) {
    Json out = {{"solved", result.solved()},
                {"status", status},
                {"limit", result.limit_hit() ? Json(status) : Json(nullptr)},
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
      fmt::print("; no plan: {}{}\n", status,
                 result.limit_hit() ? limit_text(result.status, flags) : std::string());
    }
    fmt::print(stderr,
               "{}: {} facts, {} operators, {} expanded, {} evaluated; grounding {:.4f} s, search "
               "{:.4f} s\n",
               status, s.facts, s.operators, s.expanded, s.evaluated, s.grounding_s, s.search_s);
  }
  return exit_code_for(result.status);
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<PlanFlags>();
  CLI::App* cmd = app.add_subcommand("plan", "Solve a PDDL problem with the in-process planner");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("domain", f->domain, "PDDL domain file")->required();
  flags->input("problem", f->problem, "PDDL problem file")->required();
  flags->choice("--search", f->search, {"gbfs-ff", "astar"},
                "gbfs-ff: greedy best-first with FF (fast); astar: shortest plans");
  flags->choice("--heuristic", f->heuristic, {"lmcut", "hmax"},
                "A*'s admissible heuristic (only with --search astar)");
  flags->seconds("--time-limit", f->time_limit,
                 "Seconds for grounding and search, checked inside both");
  flags->megabytes("--memory-limit", f->memory_limit,
                   "Megabytes for the planner's own data: the grounded task (atoms, operators, "
                   "their lists) and the search (states, open lists, per-state bookkeeping); the "
                   "parsed PDDL and the rest of the process are not counted");
  flags->limit("--max-expansions", f->max_expansions, "Stop after this many expansions");
  flags->json(f->json);
  cmd->callback([f, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_plan(*f, flags->given("--heuristic")); });
  });
}

}  // namespace di::cli

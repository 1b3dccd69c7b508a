// domain-infer solve (--task T --objects N --seed S | --problem F [--seed S]) [--domain
// oracle|FILE] [--plan F]: one TAMP solve of a generated problem or of a tamp-problem@1 file (task
// planner, skills, motion planner, execution, goal check), or the execution of a given plan.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/json.h"
#include "motion/skills.h"
#include "pddl/parser.h"
#include "tamp/solver.h"
#include "tasks/tasks.h"
#include "world/render.h"

namespace di::cli {

namespace {

struct SolveFlags {
  ProblemFlags named;
  std::string domain = "oracle";
  std::string plan;  // a plan to execute instead of planning
  int replans = 0;
  double time_limit = 30;
  bool json = false;
  std::string render;
};

// Every check of the flags alone, before any file is read: a bad combination is reported as such,
// also when a file it names is missing or malformed.
void check_flags(const SolveFlags& f) {
  f.named.check();
  if (!f.plan.empty() && f.replans > 0)
    throw InputError("--replans applies to planning, not to executing a given --plan");
}

void render_execution(const tamp::TampProblem& problem, const tamp::SolveResult& r,
                      const std::string& path) {
  const world::Robot robot = world::Robot::panda();
  std::vector<world::Scene> frames{problem.scene};
  for (const tamp::ExecutedStep& s : r.steps) {
    auto more = motion::trajectory_frames(s.before, s.trajectory, robot, 2);
    frames.push_back(more.back());
  }
  // Eight of the scenes at the steps' ends. motion::trajectory_frames thins the dense states
  // within one trajectory (to the nearest index); this is across the steps, and keeps its picture.
  if (frames.size() > 8) {
    std::vector<world::Scene> pick;
    for (int k = 0; k < 8; ++k)
      pick.push_back(frames[static_cast<std::size_t>(k) * (frames.size() - 1) / 7]);
    frames = pick;
  }
  world::RenderOptions ro;
  ro.panel_width = 320;
  ro.title = problem.name + (r.success ? ": solved" : ": failed");
  world::render_strip_png(frames, robot, path, ro);
}

int run_solve(const SolveFlags& f) {
  check_flags(f);
  const tamp::TampProblem problem = f.named.load();
  if (f.domain == "oracle" && problem.task.empty()) {
    throw InputError(SourceLocation{f.named.problem, 0, 0},
                     "the problem names no task, so it has no oracle domain: give --domain FILE");
  }
  pddl::DomainSource source;
  const pddl::Domain domain = f.domain == "oracle" ? tasks::oracle_domain(problem.task)
                                                   : pddl::load_domain(f.domain, &source);
  tamp::check_domain(tamp::Vocabulary::standard().signature(), domain,
                     f.domain == "oracle" ? nullptr : &source);
  tamp::SolveOptions options;
  options.replans = f.replans;
  options.time_limit = f.time_limit;
  options.seed = f.named.generated.seed;
  options.keep_trajectory = !f.render.empty();
  const tamp::SolveResult r = solve_or_execute(domain, problem, f.plan, options);
  if (!f.render.empty())
    render_execution(problem, r, f.render);
  if (f.json) {
    fmt::print("{}\n", solve_result_json(problem.name, r, f.render).dump());
  } else {
    fmt::print("{}: {}\n", problem.name, r.success ? "solved" : "failed");
    for (std::size_t i = 0; i < r.plan.size(); ++i)
      fmt::print("  {:>3}. {}\n", i + 1, r.plan[i]);
    if (!r.success)
      fmt::print("reason: {}\n", r.reason);
    fmt::print(
        "motion queries {}, planner calls {}, replans {}, time {:.3f} s (planning {:.3f} s, "
        "motion {:.3f} s)\n",
        r.motion_queries, r.planner_calls, r.replans, r.time_s, r.planning_s, r.motion_s);
    if (!f.render.empty())
      fmt::print("picture of the execution written to {}\n", f.render);
  }
  if (r.success)
    return kExitSuccess;
  return r.limit_hit ? kExitLimit : kExitNegative;
}

}  // namespace

void add_solve_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<SolveFlags>();
  CLI::App* cmd =
      app.add_subcommand("solve", "TAMP-solve a generated problem or a problem file with a domain");
  auto flags = std::make_shared<FlagSet>(*cmd);
  add_generator_options(*cmd, *flags, f->named.generated,
                        "Problem seed (also seeds the skills' sampling; with --problem only that)");
  flags->input("--problem", f->named.problem,
               "tamp-problem@1 file to solve, instead of --task/--objects");
  flags->input("--domain", f->domain, "`oracle` (data/domains/<task>.pddl) or a PDDL file")
      ->capture_default_str();
  flags->input("--plan", f->plan,
               "Execute this plan (one (action arg ...) per line, any planner's) step by step "
               "with the skills instead of planning; the first refused step fails the solve");
  flags->count("--replans", f->replans, 0, 1000,
               "Replans allowed after a failed skill (0: strict, the failure ends the solve)");
  flags->seconds("--time-limit", f->time_limit, "Seconds for the whole solve");
  flags->json(f->json);
  flags->output("--render", f->render, "Write a PNG strip of the execution (also of a failed one)");
  cmd->callback([f, flags, cmd, &exit_code] {
    f->named.objects_given = cmd->count("--objects") > 0;
    exit_code = guarded(*flags, [&] { return run_solve(*f); });
  });
}

}  // namespace di::cli

// domain-infer solve (--task T --objects N --seed S | --problem F [--seed S]) [--domain
// oracle|FILE]: one TAMP solve of a generated problem or of a tamp-problem@1 file (task planner,
// skills, motion planner, execution, goal check).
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
  GeneratorFlags generated;
  std::string problem;  // a tamp-problem@1 file instead of --task/--objects
  bool objects_given = false;
  std::string domain = "oracle";
  int replans = 0;
  double time_limit = 30;
  bool json = false;
  std::string render;
};

// Exactly one of the two ways to name the problem.
tamp::TampProblem problem_of(const SolveFlags& f) {
  if (!f.problem.empty()) {
    if (!f.generated.task.empty() || f.objects_given)
      throw InputError("give either --problem F or --task T [--objects N], not both");
    return tasks::load_problem(f.problem);
  }
  const GeneratorFlags& g = f.generated;
  if (g.task.empty())
    throw InputError("give the problem: --task T [--objects N] [--seed S], or --problem F");
  return tasks::generate(g.task, g.objects, g.seed);
}

int run_solve(const SolveFlags& f) {
  const tamp::TampProblem problem = problem_of(f);
  if (f.domain == "oracle" && problem.task.empty()) {
    throw InputError(
        fmt::format("{}: the problem names no task, so it has no oracle domain: give "
                    "--domain FILE",
                    f.problem));
  }
  const pddl::Domain domain =
      f.domain == "oracle" ? tasks::oracle_domain(problem.task) : pddl::load_domain(f.domain);
  if (f.replans < 0)
    throw InputError("--replans must be >= 0");
  if (!(f.time_limit > 0))
    throw InputError("--time-limit must be positive");
  tamp::SolveOptions options;
  options.replans = f.replans;
  options.time_limit = f.time_limit;
  options.seed = f.generated.seed;
  options.keep_trajectory = !f.render.empty();
  const tamp::SolveResult r = tamp::solve(domain, problem, options);
  if (!f.render.empty()) {
    const world::Robot robot = world::Robot::panda();
    std::vector<world::Scene> frames{problem.scene};
    for (const tamp::ExecutedStep& s : r.steps) {
      auto more = motion::trajectory_frames(s.before, s.trajectory, robot, 2);
      frames.push_back(more.back());
    }
    if (frames.size() > 8) {
      std::vector<world::Scene> pick;
      for (int k = 0; k < 8; ++k) {
        pick.push_back(frames[static_cast<std::size_t>(k) * (frames.size() - 1) / 7]);
      }
      frames = pick;
    }
    world::RenderOptions ro;
    ro.panel_width = 320;
    ro.title = problem.name + (r.success ? ": solved" : ": failed");
    world::render_strip_png(frames, robot, f.render, ro);
  }
  if (f.json) {
    Json out = {{"success", r.success},
                {"problem", problem.name},
                {"plan", r.plan},
                {"motion_queries", r.motion_queries},
                {"planner_calls", r.planner_calls},
                {"replans", r.replans},
                {"time_s", r.time_s},
                {"planning_s", r.planning_s},
                {"motion_s", r.motion_s},
                {"limit_hit", r.limit_hit},
                {"reason", r.success ? Json(nullptr) : Json(r.reason)}};
    fmt::print("{}\n", out.dump());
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
  add_generator_options(*cmd, f->generated,
                        "Problem seed (also seeds the skills' sampling; with --problem only that)");
  cmd->add_option("--problem", f->problem,
                  "tamp-problem@1 file to solve, instead of --task/--objects");
  cmd->add_option("--domain", f->domain, "`oracle` (data/domains/<task>.pddl) or a PDDL file");
  cmd->add_option("--replans", f->replans,
                  "Replans allowed after a failed skill (0: strict, the failure ends the solve)");
  cmd->add_option("--time-limit", f->time_limit, "Seconds for the whole solve");
  cmd->add_flag("--json", f->json, "Print one JSON object");
  cmd->add_option("--render", f->render, "Write a PNG strip of the execution");
  cmd->callback([f, cmd, &exit_code] {
    f->objects_given = cmd->count("--objects") > 0;
    exit_code = guarded([&] { return run_solve(*f); });
  });
}

}  // namespace di::cli

// domain-infer record (--task T [--objects N] [--seed S] | --problem F) [--domain D] [--plan P]
// -o demo.json: execute a problem (generated, or a tamp-problem@1 file of any task) solved with a
// domain (the task's reference domain, or a PDDL file), or a given plan step by step with the
// skills (the stand-in for teleoperation), and write the execution as a demonstration@1 file.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "demo/demonstration.h"
#include "pddl/parser.h"
#include "tamp/signature.h"
#include "tamp/solver.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct RecordFlags {
  ProblemFlags named;
  std::string domain;  // a PDDL file; empty: the task's reference domain
  std::string plan;    // a plan to execute instead of planning
  std::string output;
  int frames_per_action = 8;
  double time_limit = 30;
  bool json = false;
};

// The domain the problem is solved with, or the plan read against: --domain, else the problem's
// task's reference domain, else (for a given plan only) the vocabulary's actions unconstrained.
pddl::Domain domain_for(const RecordFlags& f, const tamp::TampProblem& problem) {
  if (!f.domain.empty()) {
    pddl::DomainSource source;
    pddl::Domain d = pddl::load_domain(f.domain, &source);
    tamp::check_domain(tamp::Vocabulary::standard().signature(), d, &source);
    return d;
  }
  const tasks::TaskInfo* task = tasks::known_task(problem.task);
  if (task && !task->reference_domain.empty())
    return tasks::oracle_domain(task->name);
  if (!f.plan.empty())
    return tamp::unconstrained_domain(tamp::Vocabulary::standard().signature());
  throw InputError(fmt::format(
      "{} has no reference domain to solve it with: give --domain D, or --plan P to execute",
      problem.task.empty() ? "the problem names no task, so it"
                           : fmt::format("task '{}'", problem.task)));
}

int run_record(const RecordFlags& f) {
  f.named.check();
  const tamp::TampProblem problem = f.named.load();
  const pddl::Domain domain = domain_for(f, problem);
  tamp::SolveOptions options;
  options.seed = f.named.generated.seed;
  options.time_limit = f.time_limit;
  options.keep_trajectory = true;
  const tamp::SolveResult r = solve_or_execute(domain, problem, f.plan, options);
  if (!r.success) {
    fmt::print(stderr, "record: the {} of {} failed: {}\n",
               f.plan.empty() ? "solve" : "execution of the plan", problem.name, r.reason);
    return r.limit_hit ? kExitLimit : kExitNegative;
  }
  const demo::Demonstration d =
      demo::record_demonstration(problem, r, world::Robot::panda(), f.frames_per_action);
  demo::save_demonstration(d, f.output);
  if (f.json) {
    fmt::print("{}\n", Json{{"output", f.output},
                            {"problem", problem.name},
                            {"task", problem.task},
                            {"frames", d.frames.size()},
                            {"actions", d.actions.size()},
                            {"motion_queries", r.motion_queries}}
                           .dump());
  } else {
    fmt::print(stderr, "{}: {} actions, {} frames -> {}\n", problem.name, d.actions.size(),
               d.frames.size(), f.output);
  }
  return kExitSuccess;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<RecordFlags>();
  CLI::App* cmd = app.add_subcommand(
      "record",
      "Execute a problem (solved with a domain, or a given plan) and write a demonstration");
  auto flags = std::make_shared<FlagSet>(*cmd);
  add_generator_options(*cmd, *flags, f->named.generated,
                        "Problem seed (also seeds the skills' sampling; with --problem only that)");
  flags->input("--problem", f->named.problem,
               "tamp-problem@1 file to record, of any task, instead of --task/--objects");
  flags->input("--domain", f->domain,
               "PDDL domain to solve the problem with (default: the task's reference domain)");
  flags->input("--plan", f->plan,
               "Execute this plan (one (action arg ...) per line) step by step with the skills "
               "instead of planning, as a teleoperated demonstration would; the first refused "
               "step fails the recording");
  flags
      ->output("-o,--output", f->output,
               "demonstration@1 JSON file to write, only when the execution succeeds (- for "
               "stdout)")
      ->required();
  flags->count("--frames-per-action", f->frames_per_action, 2, 1000, "Frames sampled per action");
  flags->seconds("--time-limit", f->time_limit, "Seconds for the solve");
  flags->json(f->json);
  cmd->callback([f, flags, cmd, &exit_code] {
    f->named.objects_given = cmd->count("--objects") > 0;
    exit_code = guarded(*flags, [&] { return run_record(*f); });
  });
}

}  // namespace di::cli

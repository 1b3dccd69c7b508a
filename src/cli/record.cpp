// domain-infer record --task T --objects N --seed S -o demo.json: solve a generated problem with
// the oracle domain and write the execution as a demonstration@1 file.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "demo/demonstration.h"
#include "tamp/solver.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct RecordFlags {
  GeneratorFlags problem;
  std::string output;
  int frames_per_action = 8;
  double time_limit = 30;
  bool json = false;
};

int run_record(const RecordFlags& f) {
  const tamp::TampProblem problem =
      tasks::generate(f.problem.task, f.problem.objects, f.problem.seed);
  tamp::SolveOptions options;
  options.seed = f.problem.seed;
  options.time_limit = f.time_limit;
  options.keep_trajectory = true;
  const tamp::SolveResult r = tamp::solve(tasks::oracle_domain(f.problem.task), problem, options);
  if (!r.success) {
    fmt::print(stderr, "record: the oracle solve of {} failed: {}\n", problem.name, r.reason);
    return r.limit_hit ? kExitLimit : kExitNegative;
  }
  const demo::Demonstration d =
      demo::record_demonstration(problem, r, world::Robot::panda(), f.frames_per_action);
  demo::save_demonstration(d, f.output);
  if (f.json) {
    fmt::print("{}\n", Json{{"output", f.output},
                            {"problem", problem.name},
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
      "record", "Solve a generated problem with the oracle domain and write a demonstration");
  auto flags = std::make_shared<FlagSet>(*cmd);
  add_generator_options(*cmd, *flags, f->problem)->required();
  flags
      ->output("-o,--output", f->output,
               "demonstration@1 JSON file to write, only when the solve succeeds (- for stdout)")
      ->required();
  flags->count("--frames-per-action", f->frames_per_action, 2, 1000, "Frames sampled per action");
  flags->seconds("--time-limit", f->time_limit, "Seconds for the solve");
  flags->json(f->json);
  cmd->callback(
      [f, flags, &exit_code] { exit_code = guarded(*flags, [&] { return run_record(*f); }); });
}

}  // namespace di::cli

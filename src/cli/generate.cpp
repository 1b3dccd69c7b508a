// domain-infer generate --task T --objects N --seed S -o problem.json: write a generated problem of
// a task as a tamp-problem@1 file (for `solve --problem` and `infer --validation-file`).
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "tamp/problem_io.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct GenerateFlags {
  GeneratorFlags problem;
  std::string output;
  bool json = false;
};

int run_generate(const GenerateFlags& f) {
  const tamp::TampProblem problem =
      tasks::generate(f.problem.task, f.problem.objects, f.problem.seed);
  tamp::save_problem_file(problem, f.output);
  if (f.json) {
    fmt::print("{}\n", Json{{"output", f.output},
                            {"problem", problem.name},
                            {"objects", problem.objects.size()},
                            {"goal", problem.goal.size()}}
                           .dump());
  } else {
    fmt::print("{}: {} objects, {} goal atoms -> {}\n", problem.name, problem.objects.size(),
               problem.goal.size(), f.output);
  }
  return kExitSuccess;
}

}  // namespace

void add_generate_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<GenerateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "generate", "Write a generated problem of a task as a tamp-problem@1 file");
  add_generator_options(*cmd, f->problem)->required();
  cmd->add_option("-o,--output", f->output, "tamp-problem@1 JSON file to write")->required();
  cmd->add_flag("--json", f->json, "Print one JSON object");
  cmd->callback([f, &exit_code] { exit_code = guarded([&] { return run_generate(*f); }); });
}

}  // namespace di::cli

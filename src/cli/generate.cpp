// domain-infer generate --task T --objects N --seed S [-o problem.json] [--pddl problem.pddl
// [--domain D]]: write a generated problem of a task as a tamp-problem@1 file (for `solve
// --problem` and `infer --validation-file`) and/or its symbolic problem as standard PDDL (for any
// PDDL planner; `solve --plan` executes what it finds).
#include <fmt/core.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/files.h"
#include "core/json.h"
#include "pddl/parser.h"
#include "pddl/writer.h"
#include "tamp/problem_io.h"
#include "tamp/solver.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct GenerateFlags {
  GeneratorFlags problem;
  std::string output;
  std::string pddl;
  std::string domain = "oracle";
  bool json = false;
};

int run_generate(const GenerateFlags& f, bool domain_given) {
  if (f.output.empty() && f.pddl.empty())
    throw InputError("give -o problem.json, --pddl problem.pddl, or both");
  if (domain_given && f.pddl.empty())
    throw InputError("--domain chooses the predicates of --pddl: give --pddl too");
  const tamp::TampProblem problem =
      tasks::generate(f.problem.task, f.problem.objects, f.problem.seed);
  // Everything is checked before anything is written.
  std::string pddl_text;
  if (!f.pddl.empty()) {
    pddl::DomainSource source;
    const pddl::Domain domain = f.domain == "oracle" ? tasks::oracle_domain(problem.task)
                                                     : pddl::load_domain(f.domain, &source);
    tamp::check_domain(tamp::Vocabulary::standard().signature(), domain,
                       f.domain == "oracle" ? nullptr : &source);
    pddl::Problem symbolic;
    std::string why;
    if (!tamp::build_planning_problem(tamp::Vocabulary::standard(), domain, problem, problem.scene,
                                      symbolic, why))
      throw InputError(fmt::format("--domain {}: {}", f.domain, why));
    pddl_text = pddl::write_problem(domain, symbolic);
  }
  if (!f.output.empty())
    tamp::save_problem_file(problem, f.output);
  if (!f.pddl.empty())
    write_file_atomically(f.pddl, pddl_text);
  const auto or_null = [](const std::string& s) { return s.empty() ? Json(nullptr) : Json(s); };
  if (f.json) {
    fmt::print("{}\n", Json{{"output", or_null(f.output)},
                            {"pddl", or_null(f.pddl)},
                            {"problem", problem.name},
                            {"objects", problem.objects.size()},
                            {"goal", problem.goal.size()}}
                           .dump());
  } else {
    fmt::print(stderr, "{}: {} objects, {} goal atoms", problem.name, problem.objects.size(),
               problem.goal.size());
    for (const std::string& path : {f.output, f.pddl}) {
      if (!path.empty())
        fmt::print(stderr, " -> {}", path);
    }
    fmt::print(stderr, "\n");
  }
  return kExitSuccess;
}

}  // namespace

void add_generate_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<GenerateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "generate", "Write a generated problem of a task as a tamp-problem@1 file and/or as PDDL");
  auto flags = std::make_shared<FlagSet>(*cmd);
  add_generator_options(*cmd, *flags, f->problem)->required();
  flags->output("-o,--output", f->output, "tamp-problem@1 JSON file to write (- for stdout)");
  flags->output("--pddl", f->pddl,
                "Also write the symbolic problem as PDDL (typed objects, init from the scene's "
                "classifiers, goal) for any PDDL planner (- for stdout)");
  flags
      ->input("--domain", f->domain,
              "The domain whose predicates and types --pddl uses: `oracle` "
              "(data/domains/<task>.pddl) or a PDDL file, such as an inferred one")
      ->capture_default_str();
  flags->json(f->json);
  cmd->callback([f, flags, cmd, &exit_code] {
    const bool domain_given = cmd->count("--domain") > 0;
    exit_code = guarded(*flags, [&] { return run_generate(*f, domain_given); });
  });
}

}  // namespace di::cli

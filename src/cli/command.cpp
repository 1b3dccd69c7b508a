#include "cli/command.h"

#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "core/error.h"

namespace di::cli {

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "error: out of memory\n");
    return kExitLimit;
  } catch (const std::exception& e) {
    fmt::print(stderr, "internal error: {}\n", e.what());
    return kExitBadInput;
  }
}

CLI::Option* add_generator_options(CLI::App& cmd, GeneratorFlags& flags,
                                   const std::string& seed_help) {
  CLI::Option* task = cmd.add_option("--task", flags.task, "Task name (see `domain-infer tasks`)");
  cmd.add_option("--objects", flags.objects, "Number of task objects");
  cmd.add_option("--seed", flags.seed, seed_help);
  return task;
}

void add_tester_options(CLI::App& cmd, int& tie_breakings, int& rebound_plans) {
  cmd.add_option("--tie-breakings", tie_breakings,
                 "A validation problem counts as solved only if it is under this many task-planner "
                 "tie-breakings: the grounding's order, then seeded random ones")
      ->capture_default_str();
  cmd.add_option("--rebound-plans", rebound_plans,
                 "Per validation problem, also execute this many plans the domain admits as well, "
                 "which differ in an argument no precondition constrains")
      ->capture_default_str();
}

}  // namespace di::cli

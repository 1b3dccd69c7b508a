// domain-infer tasks [--json]: the twelve task families and their object-count ranges.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "tasks/tasks.h"

namespace di::cli {

void add_tasks_command(CLI::App& app, int& exit_code) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("tasks", "List the task families (basic and composed)");
  cmd->add_flag("--json", *json, "Print {\"tasks\": [{\"name\", \"kind\", \"min_objects\", ...}]}");
  cmd->callback([json, &exit_code] {
    exit_code = guarded([&] {
      if (*json) {
        Json list = Json::array();
        for (const tasks::TaskInfo& t : tasks::task_list()) {
          list.push_back({{"name", t.name},
                          {"kind", t.kind},
                          {"min_objects", t.min_objects},
                          {"max_objects", t.max_objects}});
        }
        fmt::print("{}\n", Json{{"tasks", list}}.dump());
        return kExitSuccess;
      }
      fmt::print("{:<16} {:<9} {:>7}  {}\n", "task", "kind", "objects", "goal");
      for (const tasks::TaskInfo& t : tasks::task_list()) {
        fmt::print("{:<16} {:<9} {:>3}-{:<3}  {}\n", t.name, t.kind, t.min_objects, t.max_objects,
                   t.description);
      }
      return kExitSuccess;
    });
  });
}

}  // namespace di::cli

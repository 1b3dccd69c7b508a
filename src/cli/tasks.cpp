// domain-infer tasks [--json]: the twelve task families, the object counts their generators make
// (and the paper's range within them), and why a task stops short of 20 objects.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "tasks/tasks.h"

namespace di::cli {

void add_tasks_command(CLI::App& app, int& exit_code) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("tasks", "List the task families (basic and composed)");
  cmd->add_flag("--json", *json,
                "Print {\"tasks\": [{\"name\", \"kind\", \"min_objects\", \"max_objects\", "
                "\"paper_max_objects\", \"limit_reason\", ...}]}");
  cmd->callback([json, &exit_code] {
    exit_code = guarded([&] {
      if (*json) {
        Json list = Json::array();
        for (const tasks::TaskInfo& t : tasks::task_list()) {
          list.push_back({{"name", t.name},
                          {"kind", t.kind},
                          {"min_objects", t.min_objects},
                          {"max_objects", t.max_objects},
                          {"paper_max_objects", t.paper_max_objects},
                          {"limit_reason", t.limit_reason}});
        }
        fmt::print("{}\n", Json{{"tasks", list}}.dump());
        return kExitSuccess;
      }
      fmt::print("{:<16} {:<9} {:>7} {:>5}  {}\n", "task", "kind", "objects", "paper", "goal");
      for (const tasks::TaskInfo& t : tasks::task_list()) {
        fmt::print("{:<16} {:<9} {:>3}-{:<3} {:>2}-{:<2}  {}\n", t.name, t.kind, t.min_objects,
                   t.max_objects, t.min_objects, t.paper_max_objects, t.description);
      }
      for (const tasks::TaskInfo& t : tasks::task_list()) {
        if (!t.limit_reason.empty())
          fmt::print("{} stops at {} objects: {}\n", t.name, t.max_objects, t.limit_reason);
      }
      return kExitSuccess;
    });
  });
}

}  // namespace di::cli

// domain-infer tasks [--json]: the paper's twelve tasks and the shipped task files beside them,
// the object counts their generators make (and the paper's range within them), why a task stops
// short of 20 objects, and where each is defined.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

Json task_json(const tasks::TaskInfo& t) {
  return {
      {"name", t.name},
      {"kind", t.kind},
      {"min_objects", t.min_objects},
      {"max_objects", t.max_objects},
      {"paper_max_objects", t.paper_max_objects},
      {"limit_reason", t.limit_reason},
      {"description", t.description},
      {"paper", t.paper},
      {"file", t.file.empty() ? Json(nullptr) : Json(t.file)},
      {"reference_domain", t.reference_domain.empty() ? Json(nullptr) : Json(t.reference_domain)}};
}

void print_rows(const std::vector<tasks::TaskInfo>& list) {
  for (const tasks::TaskInfo& t : list) {
    fmt::print("{:<16} {:<9} {:>3}-{:<3} {:>2}-{:<2}  {}\n", t.name, t.kind, t.min_objects,
               t.max_objects, t.min_objects, t.paper_max_objects, t.description);
  }
}

}  // namespace

void add_tasks_command(CLI::App& app, int& exit_code) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd =
      app.add_subcommand("tasks", "List the tasks: the paper's twelve and the shipped task files");
  cmd->add_flag("--json", *json,
                "Print {\"tasks\": [{\"name\", \"kind\", \"min_objects\", \"max_objects\", "
                "\"paper_max_objects\", \"limit_reason\", \"paper\", \"file\", ...}]}");
  cmd->callback([json, &exit_code] {
    exit_code = guarded([&] {
      const std::vector<tasks::TaskInfo>& paper = tasks::task_list();
      const std::vector<tasks::TaskInfo> files = tasks::shipped_tasks();
      if (*json) {
        Json list = Json::array();
        for (const auto* group : {&paper, &files})
          for (const tasks::TaskInfo& t : *group)
            list.push_back(task_json(t));
        fmt::print("{}\n", Json{{"tasks", list}}.dump());
        return kExitSuccess;
      }
      fmt::print("{:<16} {:<9} {:>7} {:>5}  {}\n", "task", "kind", "objects", "paper", "goal");
      print_rows(paper);
      if (!files.empty()) {
        fmt::print(
            "\ntask files (data/tasks/, not in the paper; `--task NAME` or `--task "
            "FILE.json` takes any task file):\n");
        print_rows(files);
      }
      for (const auto* group : {&paper, &files}) {
        for (const tasks::TaskInfo& t : *group) {
          if (!t.limit_reason.empty())
            fmt::print("{} stops at {} objects: {}\n", t.name, t.max_objects, t.limit_reason);
        }
      }
      return kExitSuccess;
    });
  });
}

}  // namespace di::cli

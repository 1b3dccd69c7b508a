// domain-infer dataset: the estimators' training set (dataset@1) from oracle solves of sampled
// problems of the basic tasks.
#include <fmt/core.h>
#include <unistd.h>

#include "cli/command.h"
#include "core/error.h"
#include "core/timer.h"
#include "learning/dataset.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::cli {

namespace {

struct DatasetFlags {
  std::vector<std::string> tasks{"basic"};
  int per_task = 30;
  std::string objects = "2-4";
  std::uint64_t seed = 0;
  int threads = 0;
  double time_limit = 30;
  std::string output;
  bool json = false;
};

int run_dataset(const DatasetFlags& f) {
  learning::DatasetOptions options;
  for (const std::string& t : f.tasks) {
    if (t == "basic") {
      for (const tasks::TaskInfo& info : tasks::task_list())
        if (info.kind == "basic")
          options.tasks.push_back(info.name);
    } else {
      options.tasks.push_back(tasks::find_task(t).name);
    }
  }
  std::tie(options.min_objects, options.max_objects) = parse_range(f.objects, "--objects");
  options.per_task = f.per_task;
  options.seed = f.seed;
  options.threads = f.threads;
  options.time_limit = f.time_limit;
  const Stopwatch clock;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  learning::DatasetStats stats;
  const learning::Dataset d = learning::generate_dataset(
      tamp::Vocabulary::standard(), options,
      [&](int done, int total) {
        if (terminal)
          fmt::print(stderr, "\rdataset: {}/{} problems", done, total);
      },
      &stats);
  if (terminal)
    fmt::print(stderr, "\n");
  const tamp::Signature& signature = tamp::Vocabulary::standard().signature();
  learning::save_dataset(d, signature, f.output);
  std::size_t steps = 0;
  for (const auto& p : d.problems)
    steps += p.steps.size();
  if (f.json) {
    fmt::print("{}\n", Json{{"output", f.output},
                            {"problems", d.problems.size()},
                            {"state_action_pairs", steps},
                            {"tasks", d.options.tasks},
                            {"time_s", clock.seconds()},
                            {"longest_solve_s", stats.longest_solve_s},
                            {"limited_solves", stats.limited_solves}}
                           .dump());
  } else {
    fmt::print("{} problems of {} tasks ({} state-action pairs) in {:.1f} s -> {}\n",
               d.problems.size(), d.options.tasks.size(), steps, clock.seconds(), f.output);
  }
  return kExitSuccess;
}

}  // namespace

void add_dataset_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<DatasetFlags>();
  CLI::App* cmd = app.add_subcommand(
      "dataset",
      "The estimators' training set: oracle-solved problems of basic tasks, labelled by the "
      "oracle domains (dataset@1)");
  cmd->add_option("--tasks", f->tasks, "Tasks, or 'basic' for all nine basic ones")
      ->capture_default_str();
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->count("--per-task", f->per_task, 1, 100000, "Problems kept per task");
  cmd->add_option("--objects", f->objects, "Objects per problem: N or MIN-MAX")
      ->capture_default_str();
  flags->seed("--seed", f->seed, "First generator seed");
  flags->count("--threads", f->threads, 0, 1024,
               "Threads (0: all cores; the file does not depend on it)");
  flags->seconds("--time-limit", f->time_limit, "Seconds per oracle solve");
  flags->output("-o,--output", f->output, "dataset@1 JSON file to write")->required();
  flags->json(f->json);
  cmd->callback(
      [f, flags, &exit_code] { exit_code = guarded(*flags, [&] { return run_dataset(*f); }); });
}

}  // namespace di::cli

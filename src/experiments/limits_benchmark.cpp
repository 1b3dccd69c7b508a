#include "experiments/limits_benchmark.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/files.h"
#include "core/timer.h"
#include "tamp/problem_io.h"
#include "tasks/tasks.h"

extern char** environ;

namespace di::experiments {

namespace {

// A table-cleaning problem of 20 items with 980 more blocks standing in rows far beyond the
// robot's reach: 1,000 bodies whose every abstraction and policy step is slow.
std::string write_crowded_problem(const std::string& dir) {
  tamp::TampProblem p = tasks::generate("table-cleaning", 20, 4242);
  p.name = "crowded-1000";
  for (int i = 0; i < 980; ++i) {
    world::Body b;
    b.name = "extra" + std::to_string(i);
    b.extents = {0.04, 0.04, 0.04};
    b.properties = {{"mass", 0.2}};
    b.pose =
        world::make_pose(2.0 + 0.1 * (i / 40), -2.0 + 0.1 * (i % 40), p.scene.table.top() + 0.02);
    p.scene.bodies.push_back(b);
    p.objects.push_back({b.name, "block"});
  }
  const std::string path = (std::filesystem::path(dir) / "crowded-1000.json").string();
  tamp::save_problem_file(p, path);
  return path;
}

std::vector<std::string> with_limit(const std::vector<std::string>& args, double limit) {
  std::vector<std::string> out;
  for (const std::string& a : args)
    out.push_back(a == "{limit}" ? fmt::format("{}", limit) : a);
  return out;
}

// Runs the process; returns its exit status (128 + signal when killed) and what it printed.
int run_process(const std::string& binary, const std::vector<std::string>& args, std::string& out) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0)
    throw std::runtime_error("bench limits: cannot create a pipe");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> argv_text = {binary};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (spawned != 0) {
    ::close(pipe_fds[0]);
    throw std::runtime_error("bench limits: cannot start " + binary);
  }
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    out.append(buffer, static_cast<std::size_t>(n));
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::vector<CommandLimitCase> command_limit_cases(const std::string& scratch_dir) {
  const std::string crowded = write_crowded_problem(scratch_dir);
  return {
      {"infer-hanoi-q10",
       "infer",
       {"infer", "--demo", data_path("demos/hanoi-n3-s0.json"), "--task", "hanoi",
        "--validation-objects", "10", "--time-limit", "{limit}", "--json"}},
      {"solve-hanoi-12",
       "solve",
       {"solve", "--task", "hanoi", "--objects", "12", "--time-limit", "{limit}", "--json"}},
      {"bc-solve-1000-bodies",
       "bc solve",
       {"bc", "solve", "--problem", crowded, "--policy",
        data_path("models/bc/table-cleaning-logical.pt"), "--time-limit", "{limit}", "--json"}},
      {"dataset-hanoi-2-9",
       "dataset",
       {"dataset", "--tasks", "hanoi", "--objects", "2-9", "--per-task", "8", "--threads", "1",
        "--time-limit", "{limit}", "-o", (std::filesystem::path(scratch_dir) / "ds.json").string(),
        "--json"},
       "each solve"},
  };
}

CommandLimitResult run_command_limit_case(const std::string& binary, const CommandLimitCase& c,
                                          double limit_s) {
  CommandLimitResult r;
  r.name = c.name;
  r.command = c.command;
  r.limit_s = limit_s;
  r.bounds = c.bounds;
  std::string out;
  const Stopwatch clock;
  r.exit_status = run_process(binary, with_limit(c.args, limit_s), out);
  r.elapsed_s = clock.seconds();
  if (c.bounds == "each solve") {
    // The command reports its longest solve, cut by the limit or not (also in a limit's error).
    const Json j = parse_json(out.empty() ? "{}" : out.substr(0, out.find('\n')), c.name);
    r.elapsed_s = j.contains("longest_solve_s") ? j["longest_solve_s"].get<double>() : -1;
  }
  return r;
}

double process_start_up_seconds(const std::string& binary) {
  std::vector<double> runs;
  for (int i = 0; i < 3; ++i) {
    std::string out;
    const Stopwatch clock;
    run_process(binary, {"--help"}, out);
    runs.push_back(clock.seconds());
  }
  std::sort(runs.begin(), runs.end());
  return runs[1];
}

Json to_json(const CommandLimitResult& r) {
  return {{"name", r.name},
          {"command", r.command},
          {"limit_s", r.limit_s},
          {"elapsed_s", r.elapsed_s},
          {"allowed_s", r.allowed_s()},
          {"exit", r.exit_status},
          {"bounds", r.bounds},
          {"kept", r.kept()}};
}

}  // namespace di::experiments

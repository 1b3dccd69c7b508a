// How closely the commands keep their time limits (issue 22: `bench limits`). Each case runs a
// whole domain-infer command as a child process, on an input that outlasts the limit, and times
// the process from start to exit: what a user waits for, start-up, reading and model loading
// included. The target is the planner's: within 10 % + 50 ms of the limit, and exit status 3.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"

namespace di::experiments {

struct CommandLimitCase {
  std::string name;
  std::string command;            // the subcommand, for the table: "infer", "bc solve", ...
  std::vector<std::string> args;  // after the binary; "{limit}" stands for the time limit
  // What the limit bounds: "the command" (the process), or "each solve" (dataset's per-solve
  // limit: the longest solve it reports is compared, not the whole run).
  std::string bounds = "the command";
};

struct CommandLimitResult {
  std::string name;
  std::string command;
  double limit_s = 0;
  double elapsed_s = 0;  // the process, or the longest solve for a per-solve limit
  int exit_status = -1;
  std::string bounds;
  double allowed_s() const { return limit_s * 1.1 + 0.05; }
  // Within the time allowed, and ended as a limit (exit 3) when the limit bounds the command.
  bool kept() const {
    return elapsed_s >= 0 && elapsed_s <= allowed_s() &&
           (bounds == "each solve" || exit_status == 3);
  }
};

// The cases; the inputs they need (a 1,000-body problem) are written into `scratch_dir`.
std::vector<CommandLimitCase> command_limit_cases(const std::string& scratch_dir);

// Runs `binary` with the case's arguments and `limit_s`, standard output captured (for a
// per-solve case's report), standard error discarded.
CommandLimitResult run_command_limit_case(const std::string& binary, const CommandLimitCase& c,
                                          double limit_s);

Json to_json(const CommandLimitResult& r);

// What a process of `binary` costs before any work: the median of three `binary --help` runs
// (loading the shared libraries, libtorch's among them), reported beside the cases.
double process_start_up_seconds(const std::string& binary);

}  // namespace di::experiments

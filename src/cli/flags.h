// The one validator of the subcommands' value flags: times, limits, counts, seeds, numbers and
// choices. A subcommand declares each flag through its FlagSet, which registers it on CLI11 as
// text (so CLI11 neither converts nor wraps anything) with its default shown in --help, and
// checks every given value when the subcommand runs (FlagSet::check, called by guarded()), so that
// a bad value is exit 2 with the same message for the same kind of flag in every subcommand:
//
//   --seed: expected an integer from 0 to 18446744073709551615, got '-1'
//   --time-limit: expected seconds, a number > 0 and at most 1000000, got '0'
//
// Use:
//   auto flags = std::make_shared<FlagSet>(*cmd);
//   flags->seconds("--time-limit", f->time_limit, "Seconds for grounding and search");
//   flags->count("--objects", f->objects, 1, 1000, "Number of task objects");
//   flags->seed("--seed", f->seed, "Problem seed");
//   cmd->callback([flags, f, &exit_code] { exit_code = guarded(*flags, [&] { return run(*f); });
//   });
// The targets must outlive the FlagSet (keep both in the subcommand's shared state).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/io_plan.h"

namespace di::cli {

// A megabytes value as FlagSet::megabytes checks it (for flags outside a FlagSet, such as the
// global --max-input-mb); throws InputError "<name>: expected ..." otherwise.
std::size_t parse_megabytes(const std::string& name, const std::string& raw);

class FlagSet {
 public:
  // Longest time limit a flag accepts: beyond it a deadline is as good as none.
  static constexpr double kMaxSeconds = 1e6;

  explicit FlagSet(CLI::App& cmd);
  ~FlagSet();
  FlagSet(const FlagSet&) = delete;
  FlagSet& operator=(const FlagSet&) = delete;

  // Seconds: a number > 0 and at most kMaxSeconds.
  CLI::Option* seconds(const std::string& name, double& target, const std::string& help);
  // The same, or "none" (the default: nullopt).
  CLI::Option* seconds(const std::string& name, std::optional<double>& target,
                       const std::string& help);
  // An integer in [lo, hi].
  CLI::Option* count(const std::string& name, int& target, int lo, int hi, const std::string& help);
  // The same, or absent: `default_text` says in --help what absent means.
  CLI::Option* count(const std::string& name, std::optional<int>& target, int lo, int hi,
                     const std::string& help, const std::string& default_text);
  // A non-negative integer, or "none" (the default: -1).
  CLI::Option* limit(const std::string& name, std::int64_t& target, const std::string& help);
  // Megabytes: an integer from 1 to 1048576 (1 TB).
  CLI::Option* megabytes(const std::string& name, std::size_t& target, const std::string& help);
  // An integer from 0 to 2^64 - 1, written in decimal.
  CLI::Option* seed(const std::string& name, std::uint64_t& target, const std::string& help);
  // A finite number in [lo, hi].
  CLI::Option* number(const std::string& name, double& target, double lo, double hi,
                      const std::string& help);
  // One of `choices`.
  CLI::Option* choice(const std::string& name, std::string& target,
                      const std::vector<std::string>& choices, const std::string& help);

  // Paths: registered on CLI11 as given (a name without a dash is a positional argument), and
  // declared in the command's input/output plan (core/io_plan.h), which check() verifies before
  // the body runs: no output is an input, every output can be written, and so on.
  CLI::Option* input(const std::string& name, std::string& target, const std::string& help);
  CLI::Option* inputs(const std::string& name, std::vector<std::string>& target,
                      const std::string& help);
  CLI::Option* output(const std::string& name, std::string& target, const std::string& help);
  // A folder the command writes whole, with these files (written through a StagedFolder).
  CLI::Option* output_folder(const std::string& name, std::string& target, const std::string& help,
                             std::vector<std::string> files);
  // A folder the command keeps and writes these files into, one by one.
  CLI::Option* output_files_in(const std::string& name, std::string& target,
                               const std::string& help, std::vector<std::string> files);
  // --json: one JSON object on standard output, which then no output may take.
  CLI::Option* json(bool& target);

  // The plan of the given path flags; a command that finds further inputs while reading (a file
  // another file names) adds them and checks the plan again.
  IoPlan io_plan() const;

  enum class PathRole { kInput, kOutput, kOutputFolder, kOutputFilesIn };
  struct PathFlag {
    std::string name;  // "--demo", "-o", or a positional's name
    PathRole role;
    bool positional = false;
  };
  // The declared path flags, in declaration order (for the test that tries each input as each
  // output of every subcommand).
  std::vector<PathFlag> path_flags() const;
  CLI::App& command() const { return cmd_; }

  // Whether the flag was given on the command line.
  bool given(const std::string& name) const;
  // Parses every given value into its target and checks the input/output plan; throws InputError
  // "<flag>: <what>" for the first bad value. Absent flags keep their targets' defaults.
  void check() const;

  // Every FlagSet alive, in creation order (one per subcommand that has flags).
  static const std::vector<const FlagSet*>& all();

 private:
  struct Entry {
    std::string name;
    std::string raw;  // what the command line gave
    CLI::Option* option = nullptr;
    std::function<void(const std::string&)> parse;  // throws InputError naming the flag
  };
  CLI::Option* add(const std::string& name, const std::string& help, const std::string& shown,
                   std::function<void(const std::string&)> parse);

  struct PathEntry {
    PathFlag flag;
    const std::string* single = nullptr;
    const std::vector<std::string>* many = nullptr;
    std::vector<std::string> files;  // of a folder
  };
  CLI::Option* add_path(const std::string& name, PathRole role, std::string* single,
                        std::vector<std::string>* many, const std::string& help,
                        std::vector<std::string> files = {});

  CLI::App& cmd_;
  std::deque<Entry> entries_;  // stable addresses: CLI11 writes into Entry::raw
  std::vector<PathEntry> paths_;
  const bool* json_ = nullptr;
};

}  // namespace di::cli

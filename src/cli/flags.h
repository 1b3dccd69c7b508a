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

namespace di::cli {

class FlagSet {
 public:
  // Longest time limit a flag accepts: beyond it a deadline is as good as none.
  static constexpr double kMaxSeconds = 1e6;

  explicit FlagSet(CLI::App& cmd) : cmd_(cmd) {}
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

  // Whether the flag was given on the command line.
  bool given(const std::string& name) const;
  // Parses every given value into its target; throws InputError "<flag>: <what>" for the first
  // bad one. Absent flags keep their targets' defaults.
  void check() const;

 private:
  struct Entry {
    std::string name;
    std::string raw;  // what the command line gave
    CLI::Option* option = nullptr;
    std::function<void(const std::string&)> parse;  // throws InputError naming the flag
  };
  CLI::Option* add(const std::string& name, const std::string& help, const std::string& shown,
                   std::function<void(const std::string&)> parse);

  CLI::App& cmd_;
  std::deque<Entry> entries_;  // stable addresses: CLI11 writes into Entry::raw
};

}  // namespace di::cli

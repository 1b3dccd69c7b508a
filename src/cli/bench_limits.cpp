// domain-infer bench limits [--filter S] [--limits 1,3,6] [--json]: how closely infer, solve,
// bc solve and dataset keep their --time-limit (experiments/limits_benchmark.h), each run as a
// whole process on an input that outlasts the limit.
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>

#include "cli/bench_limits.h"
#include "cli/command.h"
#include "core/error.h"
#include "experiments/limits_benchmark.h"

namespace di::cli {

namespace {

struct LimitsBenchFlags {
  std::string filter;
  std::vector<double> limits{1.0, 3.0, 6.0};
  bool json = false;
};

// This executable: the one the commands are run with.
std::string own_binary() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("bench limits: cannot find its own executable: " + ec.message());
  return self.string();
}

int run_limits_bench(const LimitsBenchFlags& f) {
  for (const double limit : f.limits)
    if (!(limit > 0 && limit <= 600))
      throw InputError(fmt::format("--limits: expected seconds from 0 to 600, got {}", limit));
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("di-bench-limits-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  } cleanup{scratch};
  const std::string binary = own_binary();
  Json rows = Json::array();
  int missed = 0;
  const double start_up_s = experiments::process_start_up_seconds(binary);
  if (!f.json) {
    fmt::print("process start-up (domain-infer --help, median of 3): {:.3f} s\n", start_up_s);
    fmt::print("{:<22} {:<9} {:>7} {:>9} {:>9} {:>4} {:>5}  {}\n", "case", "command", "limit",
               "elapsed", "allowed", "exit", "kept", "what is timed");
  }
  for (const experiments::CommandLimitCase& c : experiments::command_limit_cases(scratch)) {
    if (!f.filter.empty() && c.name.find(f.filter) == std::string::npos)
      continue;
    for (const double limit : f.limits) {
      const experiments::CommandLimitResult r =
          experiments::run_command_limit_case(binary, c, limit);
      missed += r.kept() ? 0 : 1;
      rows.push_back(experiments::to_json(r));
      if (f.json) {
        fmt::print(stderr, "{} {} s: {:.3f} s (exit {})\n", r.name, r.limit_s, r.elapsed_s,
                   r.exit_status);
      } else {
        fmt::print("{:<22} {:<9} {:>6.2f}s {:>8.3f}s {:>8.3f}s {:>4} {:>5}  {}\n", r.name,
                   r.command, r.limit_s, r.elapsed_s, r.allowed_s(), r.exit_status,
                   r.kept() ? "yes" : "NO", r.bounds);
      }
    }
  }
  if (f.json)
    fmt::print("{}\n",
               Json{{"limits", rows}, {"missed", missed}, {"start_up_s", start_up_s}}.dump());
  return missed == 0 ? kExitSuccess : kExitNegative;
}

}  // namespace

void add_limits_bench(CLI::App& bench, int& exit_code) {
  auto f = std::make_shared<LimitsBenchFlags>();
  CLI::App* cmd = bench.add_subcommand(
      "limits",
      "How closely infer, solve, bc solve and dataset keep --time-limit, timed as whole processes "
      "on inputs that outlast it (target: within 10 % + 50 ms, exit 3)");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->json(f->json);
  cmd->add_option("--filter", f->filter, "Only cases whose name contains this");
  cmd->add_option("--limits", f->limits, "Time limits to try, seconds, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->callback([f, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_limits_bench(*f); });
  });
}

}  // namespace di::cli

// Shared plumbing of the domain-infer subcommands: each subcommand lives in its own file, registers
// itself on the CLI11 app, and reports its exit status through `exit_code` (DESIGN.md: 0 success,
// 1 a negative answer, 2 bad input or usage, 3 a limit hit).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>

namespace di::cli {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitNegative = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitLimit = 3;

// Runs a subcommand body; bad input (di::InputError) prints "error: ..." on stderr and gives 2,
// any other exception prints "internal error: ..." and gives 2 too, never a crash.
int guarded(const std::function<int()>& body);

// A generated problem of a task (tasks::generate).
struct GeneratorFlags {
  std::string task;
  int objects = 3;
  std::uint64_t seed = 0;
};

// Adds --task, --objects and --seed (described by `seed_help`) to `cmd`; returns --task.
CLI::Option* add_generator_options(CLI::App& cmd, GeneratorFlags& flags,
                                   const std::string& seed_help = "Problem seed");

// Adds the TAMP tester's --tie-breakings K and --rebound-plans R (inference/tamp_tester.h).
void add_tester_options(CLI::App& cmd, int& tie_breakings, int& rebound_plans);

void add_plan_command(CLI::App& app, int& exit_code);
void add_validate_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_infer_command(CLI::App& app, int& exit_code);
void add_tasks_command(CLI::App& app, int& exit_code);
void add_vocabulary_command(CLI::App& app, int& exit_code);
void add_solve_command(CLI::App& app, int& exit_code);
void add_record_command(CLI::App& app, int& exit_code);
void add_abstract_command(CLI::App& app, int& exit_code);
void add_generate_command(CLI::App& app, int& exit_code);
void add_dataset_command(CLI::App& app, int& exit_code);
void add_train_command(CLI::App& app, int& exit_code);
void add_predict_command(CLI::App& app, int& exit_code);
void add_import_track_command(CLI::App& app, int& exit_code);
void add_export_track_command(CLI::App& app, int& exit_code);

}  // namespace di::cli

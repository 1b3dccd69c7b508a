// Shared plumbing of the domain-infer subcommands: each subcommand lives in its own file, registers
// itself on the CLI11 app, and reports its exit status through `exit_code` (cli/exit_status.h:
// 0 success, 1 a negative answer, 2 bad input or usage, 3 a limit hit, 4 an internal error).
//
// Conventions every subcommand follows through the helpers here:
//   - value flags go through a FlagSet (cli/flags.h), checked before the body runs;
//   - errors are reported by guarded(): "error: <file>:<line>:<column>: <what>" on stderr and, when
//     --json was given, also one JSON object on stdout (report_error);
//   - every path flag is declared with its role (FlagSet::input, output, output_folder, ...):
//     the command's input/output plan (core/io_plan.h) is checked before any work, and outputs
//     are written atomically, only on success.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cli/exit_status.h"
#include "cli/flags.h"
#include "core/error.h"
#include "core/json.h"
#include "experiments/protocol.h"
#include "inference/refinement.h"
#include "tamp/problem.h"
#include "tamp/solver.h"

namespace di::cli {

// Set by main from the whole command line, before any subcommand runs.
void set_json_errors(bool on);  // --json was given: errors are JSON objects too
bool json_errors();
void set_verbosity(int level);  // -v: progress of long runs on stderr
int verbosity();
void set_command_line(std::string line);  // the whole command line, for reports
const std::string& command_line();

// "error: <message>" on stderr; with json_errors() also, on stdout, one shape for every error:
//   {"error": "<what>", "file": "<file>"|null, "line": n|null, "column": n|null,
//    "field": "<path in the file>"|null, "message": "<message>", "exit": n}
// where <what> is the message without its location, and <message> also without the field.
void report_error(const ErrorReport& report);
void report_error(const std::string& what, const SourceLocation& where, int exit_code);
// Reports the exception being handled as describe_exception() says and returns its exit status.
int report_current_exception();

// Runs a subcommand body; an exception is reported and gives its status (cli/exit_status.h): bad
// input (di::InputError, also a FlagSet value) 2, running out of memory 3, any other exception an
// "internal error (a bug in domain-infer)" with 4: never a crash.
int guarded(const std::function<int()>& body);
// flags.check() first, inside the same guard.
int guarded(const FlagSet& flags, const std::function<int()>& body);

// A generated problem of a task (tasks::generate).
struct GeneratorFlags {
  std::string task;
  int objects = 3;
  std::uint64_t seed = 0;
};

// Adds --task, --objects and --seed (described by `seed_help`) to `cmd` through `flags`; returns
// --task.
CLI::Option* add_generator_options(CLI::App& cmd, FlagSet& flags, GeneratorFlags& generator,
                                   const std::string& seed_help = "Problem seed");

// A problem named by --task/--objects/--seed or by --problem F (exactly one of the two; InputError
// otherwise, before any file is read), and the problem itself.
struct ProblemFlags {
  GeneratorFlags generated;
  std::string problem;  // a tamp-problem@1 file instead
  bool objects_given = false;
  void check() const;
  tamp::TampProblem load() const;  // after check()
};

// Executes the plan file `plan` (a PDDL plan over `domain`) when one is given, else TAMP-solves
// the problem: what `solve --plan` and `record --plan` do.
tamp::SolveResult solve_or_execute(const pddl::Domain& domain, const tamp::TampProblem& problem,
                                   const std::string& plan, const tamp::SolveOptions& options);

// The JSON of `solve --json` (and of `bc solve --json`, which adds its own fields).
Json solve_result_json(const std::string& problem, const tamp::SolveResult& r,
                       const std::string& render = "");

// Adds the TAMP tester's --tie-breakings K and --rebound-plans R (inference/tamp_tester.h).
void add_tester_options(FlagSet& flags, int& tie_breakings, int& rebound_plans);

// Where a benchmark's relevance scores come from: the learned estimators (--model F, default the
// shipped one) or, with --scores-from-oracle, scores around the oracle domain (--noise,
// --scores-seed).
struct ScoresFlags {
  std::string model;
  bool from_oracle = false;
  double noise = 0.1;
  std::uint64_t seed = 0;
};
void add_scores_options(CLI::App& cmd, FlagSet& flags, ScoresFlags& scores);
experiments::NamedScoresProvider scores_provider(const ScoresFlags& scores);

// The precondition refinement (inference/refinement.h): --refine prior|none and --prior F.
void add_refine_options(FlagSet& flags, std::string& mode, std::string& prior);
// What those flags ask for: "prior" loads the prior (`prior`, or the shipped
// data/models/precondition-prior.json); "none" is Algorithm 1 alone (and refuses --prior).
inference::RefineOptions refine_options(const std::string& mode, const std::string& prior,
                                        const tamp::Signature& signature);

// "2-4" or "3" (a count range of a flag such as --objects); InputError naming `flag` otherwise.
std::pair<int, int> parse_range(const std::string& text, const std::string& flag);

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
void add_prior_command(CLI::App& app, int& exit_code);
void add_predict_command(CLI::App& app, int& exit_code);
void add_import_track_command(CLI::App& app, int& exit_code);
void add_import_problem_command(CLI::App& app, int& exit_code);
void add_export_track_command(CLI::App& app, int& exit_code);
void add_bc_command(CLI::App& app, int& exit_code);
void add_evaluate_command(CLI::App& app, int& exit_code);

// Every subcommand above, in the order `domain-infer --help` lists them.
void add_all_commands(CLI::App& app, int& exit_code);

}  // namespace di::cli

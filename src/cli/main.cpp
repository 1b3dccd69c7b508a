// domain-infer: infer PDDL planning domains for task and motion planning from demonstrations.
#include <CLI/CLI.hpp>

#include "cli/command.h"
#include "core/logging.h"

#ifndef DI_VERSION
#define DI_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "domain-infer: planning domains for task and motion planning, inferred from demonstrations"};
  app.set_version_flag("--version", std::string("domain-infer ") + DI_VERSION);
  app.require_subcommand(1);
  int verbosity = 0;
  app.add_flag("-v,--verbose", verbosity, "More log output on stderr (repeat for debug)");

  int exit_code = di::cli::kExitSuccess;
  di::cli::add_plan_command(app, exit_code);
  di::cli::add_validate_command(app, exit_code);
  di::cli::add_bench_command(app, exit_code);
  di::cli::add_render_command(app, exit_code);
  di::cli::add_infer_command(app, exit_code);
  di::cli::add_tasks_command(app, exit_code);
  di::cli::add_vocabulary_command(app, exit_code);
  di::cli::add_solve_command(app, exit_code);
  di::cli::add_record_command(app, exit_code);
  di::cli::add_abstract_command(app, exit_code);
  di::cli::add_generate_command(app, exit_code);
  di::cli::add_dataset_command(app, exit_code);
  di::cli::add_train_command(app, exit_code);
  di::cli::add_predict_command(app, exit_code);
  di::cli::add_import_track_command(app, exit_code);
  di::cli::add_export_track_command(app, exit_code);

  app.parse_complete_callback([&] { di::setup_logging(verbosity); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : di::cli::kExitBadInput;
  }
  return exit_code;
}

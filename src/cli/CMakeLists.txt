# One file per subcommand; each only parses flags, calls a layer and prints. The subcommands are a
# library (di_cli) so that tests can walk their declared flags; the executable is main.cpp.
# The exit statuses and the one mapping of exceptions to messages, apart: the Python module
# (src/python) reports errors with the same words.
add_library(di_cli_errors STATIC exit_status.cpp)
target_link_libraries(di_cli_errors PUBLIC di_core)
add_library(di_cli STATIC command.cpp flags.cpp plan.cpp validate.cpp bench.cpp render.cpp bench_motion.cpp infer.cpp
  tasks.cpp vocabulary.cpp solve.cpp bench_tasks.cpp record.cpp abstract.cpp
  generate.cpp dataset.cpp train.cpp prior.cpp predict.cpp
  import_track.cpp import_problem.cpp export_track.cpp bench_tracks.cpp bench_limits.cpp bc.cpp evaluate.cpp
  infer_traces.cpp bench_amlgym.cpp)
target_compile_definitions(di_cli PRIVATE DI_VERSION="${PROJECT_VERSION}")
target_link_libraries(di_cli PUBLIC di_cli_errors di_experiments_mpi di_experiments di_learning di_inference di_demo di_tasks di_tamp di_motion di_world di_planner di_pddl di_core CLI11::CLI11)
target_compile_definitions(di_cli PRIVATE DI_SHARED_IPC_DIR="${DI_SHARED_DIR}/benchmarks/ipc"
                                         DI_SHARED_AMLGYM_DIR="${DI_SHARED_DIR}/benchmarks/amlgym")
# Every subcommand includes the same heavy headers (CLI11, nlohmann/json, the layers' interfaces):
# parsed once, not once per file.
target_precompile_headers(di_cli PRIVATE <cli/command.h> <core/json.h> <fmt/core.h> <fmt/format.h>)
add_executable(domain-infer main.cpp)
target_compile_definitions(domain-infer PRIVATE DI_VERSION="${PROJECT_VERSION}")
target_link_libraries(domain-infer PRIVATE di_cli)
set_target_properties(domain-infer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# One file per subcommand; each only parses flags, calls a layer and prints.
add_executable(domain-infer main.cpp command.cpp exit_status.cpp flags.cpp plan.cpp validate.cpp bench.cpp render.cpp bench_motion.cpp infer.cpp
  tasks.cpp vocabulary.cpp solve.cpp bench_tasks.cpp record.cpp abstract.cpp
  generate.cpp dataset.cpp train.cpp prior.cpp predict.cpp
  import_track.cpp export_track.cpp bench_tracks.cpp bc.cpp evaluate.cpp)
target_compile_definitions(domain-infer PRIVATE DI_VERSION="${PROJECT_VERSION}")
target_link_libraries(domain-infer PRIVATE di_experiments_mpi di_experiments di_learning di_inference di_demo di_tasks di_tamp di_motion di_world di_planner di_pddl di_core CLI11::CLI11)
set_target_properties(domain-infer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(domain-infer PRIVATE DI_SHARED_IPC_DIR="${DI_SHARED_DIR}/benchmarks/ipc")
# Every subcommand includes the same heavy headers (CLI11, nlohmann/json, the layers' interfaces):
# parsed once, not once per file.
target_precompile_headers(domain-infer PRIVATE <cli/command.h> <core/json.h> <fmt/core.h> <fmt/format.h>)

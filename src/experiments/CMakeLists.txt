# Evaluation protocols over the whole stack (DESIGN.md: uses every layer above it).
add_library(di_experiments STATIC inference_benchmark.cpp estimator_benchmark.cpp protocol.cpp
                                  generalisation.cpp
                                  track_benchmark.cpp bc_benchmark.cpp evaluation.cpp
                                  evaluation_report.cpp evaluation_session.cpp plot.cpp cell_runner.cpp
                                  results_file.cpp
                                  limits_benchmark.cpp action_model_metrics.cpp amlgym_benchmark.cpp
                                  physics_benchmark.cpp)
target_link_libraries(di_experiments PUBLIC di_learning di_inference di_tasks PRIVATE TBB::tbb PkgConfig::CAIRO)
# The MPI channel is the one file that includes mpi.h (MPI is initialised only under mpirun).
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(di_experiments_mpi STATIC mpi_channel.cpp)
target_link_libraries(di_experiments_mpi PUBLIC di_experiments PRIVATE MPI::MPI_CXX)

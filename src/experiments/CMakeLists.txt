# Evaluation protocols over the whole stack (DESIGN.md: uses every layer above it).
add_library(di_experiments STATIC inference_benchmark.cpp estimator_benchmark.cpp protocol.cpp
                                  generalisation.cpp
                                  track_benchmark.cpp bc_benchmark.cpp)
target_link_libraries(di_experiments PUBLIC di_learning di_inference di_tasks PRIVATE TBB::tbb)

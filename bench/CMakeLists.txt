# Google Benchmark micro-benchmarks (figures, not tests): build/planner_micro_bench
add_executable(planner_micro_bench planner_bench.cpp)
target_link_libraries(planner_micro_bench PRIVATE di_planner benchmark::benchmark)
set_target_properties(planner_micro_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(motion_micro_bench motion_bench.cpp)
target_link_libraries(motion_micro_bench PRIVATE di_motion di_world benchmark::benchmark)
set_target_properties(motion_micro_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(learning_micro_bench learning_bench.cpp)
target_link_libraries(learning_micro_bench PRIVATE di_learning di_learning_nn di_tasks
                      benchmark::benchmark)
set_target_properties(learning_micro_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The C++ side of bench/python_overhead.py (the Python module's cost over the same calls).
add_executable(api_micro_bench api_bench.cpp)
target_link_libraries(api_micro_bench PRIVATE di_learning di_tasks benchmark::benchmark)
set_target_properties(api_micro_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

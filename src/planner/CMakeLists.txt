add_library(di_planner STATIC grounding.cpp heuristics.cpp successor_generator.cpp search.cpp
                              planner.cpp benchmarks.cpp)
target_link_libraries(di_planner PUBLIC di_pddl)

add_library(di_inference STATIC domain_set.cpp domain_builder.cpp scores.cpp tester.cpp
                                symbolic_tester.cpp search.cpp search_methods.cpp tamp_tester.cpp
                                domain_inference.cpp traces.cpp
                                lifted_atom.cpp precondition_prior.cpp refinement.cpp)
target_link_libraries(di_inference PUBLIC di_tamp di_demo di_planner di_pddl di_core)

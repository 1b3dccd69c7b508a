# The vocabulary (P with classifiers, A with skills), abstraction, the TAMP solver and
# tamp-problem@1 files.
add_library(di_tamp STATIC signature.cpp vocabulary.cpp solver.cpp execution.cpp problem_io.cpp
            skill_memo.cpp)
target_include_directories(di_tamp PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
target_link_libraries(di_tamp PUBLIC di_motion di_world di_planner di_pddl di_core)

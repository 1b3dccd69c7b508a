include(GoogleTest)

# di_add_test(NAME SOURCES ... LIBS ... [LABEL slow]): one GoogleTest program, its tests labelled
# "unit" (ctest -L unit: the fast suite, also run under the sanitizers) or LABEL when given. Tests
# of a suite whose name ends in Slow (the end-to-end sweeps that start the executable a hundred
# times) are labelled slow whatever the program's label: they run in the Release suite only.
# Tests find shipped data under DI_SOURCE_DIR and the developers' shared data under DI_SHARED_DIR
# (absent for users: such tests skip, saying so).
function(di_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS" ${ARGN})
  # One label: gtest_discover_tests would split a list of them into separate properties.
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  # The sanitized build runs the tests labelled unit only: it does not build the other programs.
  if(DI_SANITIZE AND NOT ARG_LABEL STREQUAL "unit")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  # tests/support/*.h: helpers several test programs share.
  target_include_directories(${name} PRIVATE ${DI_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DI_SOURCE_DIR="${DI_SOURCE_DIR}"
                                             DI_SHARED_DIR="${DI_SHARED_DIR}"
                                             DI_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} TEST_FILTER "-*Slow.*" PROPERTIES LABELS ${ARG_LABEL}
                       DISCOVERY_TIMEOUT 60)
  if(NOT DI_SANITIZE)
    gtest_discover_tests(${name} TEST_FILTER "*Slow.*" PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# The layer check (scripts/check_layers.py: every #include "layer/..." in src/ against the layer
# table of DESIGN.md), and its self-test on a temporary tree with bad includes.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layer_check COMMAND ${Python3_EXECUTABLE} ${DI_SOURCE_DIR}/scripts/check_layers.py
                                  ${DI_SOURCE_DIR}/src)
add_test(NAME layer_check_self_test
         COMMAND ${Python3_EXECUTABLE} ${DI_SOURCE_DIR}/scripts/check_layers.py --self-test)
set_tests_properties(layer_check layer_check_self_test PROPERTIES LABELS unit)
# make test's summary line of each suite (scripts/test_summary.py) on a junit file of known counts.
add_test(NAME test_summary_self_test
         COMMAND ${Python3_EXECUTABLE} ${DI_SOURCE_DIR}/scripts/test_summary.py --self-test)
set_tests_properties(test_summary_self_test PROPERTIES LABELS unit)

foreach(layer core pddl planner world motion tamp tasks demo inference learning experiments cli
              python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt AND (TARGET di_${layer} OR layer STREQUAL "cli"))
    add_subdirectory(${layer})
  endif()
endforeach()

# The installed package (cmake --install) and a project built against it.
add_subdirectory(install)

include(GoogleTest)

# di_add_test(NAME SOURCES ... LIBS ...): one GoogleTest program, labelled "unit" for ctest -L unit.
# Tests find shipped data under DI_SOURCE_DIR and the developers' shared data under DI_SHARED_DIR
# (absent for users: such tests skip, saying so).
function(di_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE DI_SOURCE_DIR="${DI_SOURCE_DIR}"
                                             DI_SHARED_DIR="${DI_SHARED_DIR}"
                                             DI_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(labels unit ${ARG_LABELS})
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

foreach(layer core pddl planner world motion tamp tasks demo inference experiments cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt AND (TARGET di_${layer} OR layer STREQUAL "cli"))
    add_subdirectory(${layer})
  endif()
endforeach()

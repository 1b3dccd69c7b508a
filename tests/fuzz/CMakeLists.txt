# libFuzzer targets: the PDDL parser, its trace parser (AMLGym's traces) and every loader (scene@1,
# tamp-problem@1, demonstration@1, scores@1, dataset@1, precondition-prior@1, track-objects@1,
# track-actions@1, task@1, the BOP files, gripper.csv). The model
# file's libtorch archive is not fuzzed (libtorch is not in this build); its JSON metadata
# (relevance-model@1, bc-policy@1) is, and so is results@1 of evaluate. Built only in a clang build directory configured with -DDI_FUZZ=ON
# (see the top-level CMakeLists.txt), e.g.
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DDI_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz && ctest --test-dir build-fuzz --output-on-failure
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DI_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# Coverage instrumentation and sanitizers for the code under test; the drivers link libFuzzer.
set(DI_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)

# The loaders and only what they need: they read through core/json.h and the vocabulary's
# signature, never the world's robot, collision or motion code, so the fuzz build compiles these
# few files instead of the whole stack (keep it so: a loader that needs more makes this build, and
# `make test`, slower).
add_library(di_loaders_fuzz STATIC
            ${DI_SOURCE_DIR}/src/world/scene.cpp
            ${DI_SOURCE_DIR}/src/world/scene_io.cpp
            ${DI_SOURCE_DIR}/src/tamp/signature.cpp
            ${DI_SOURCE_DIR}/src/tamp/problem_io.cpp
            ${DI_SOURCE_DIR}/src/demo/demonstration_io.cpp
            ${DI_SOURCE_DIR}/src/demo/bop.cpp
            ${DI_SOURCE_DIR}/src/demo/track_files.cpp
            ${DI_SOURCE_DIR}/src/learning/dataset_io.cpp
            ${DI_SOURCE_DIR}/src/learning/graph_batch.cpp
            ${DI_SOURCE_DIR}/src/learning/scene_graph.cpp
            ${DI_SOURCE_DIR}/src/learning/model_metadata.cpp
            ${DI_SOURCE_DIR}/src/learning/policy_features.cpp
            ${DI_SOURCE_DIR}/src/inference/scores.cpp
            ${DI_SOURCE_DIR}/src/inference/lifted_atom.cpp
            ${DI_SOURCE_DIR}/src/inference/precondition_prior.cpp
            ${DI_SOURCE_DIR}/src/inference/domain_set.cpp
            ${DI_SOURCE_DIR}/src/inference/search_methods.cpp
            ${DI_SOURCE_DIR}/src/experiments/results_file.cpp
            ${DI_SOURCE_DIR}/src/tasks/task_file.cpp)
target_link_libraries(di_loaders_fuzz PUBLIC di_pddl di_core Eigen3::Eigen)
target_compile_definitions(di_loaders_fuzz PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)

foreach(lib di_core di_pddl di_loaders_fuzz)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${DI_FUZZ_SANITIZERS})
endforeach()

enable_testing()

# di_add_fuzzer(NAME SOURCE LIBS ... SECONDS s MAX_LEN n DICT file CORPUS dir ...): the driver and
# a short fixed-time run in `ctest`. New inputs go to a corpus in the build tree, seeded read-only
# from the CORPUS directories, so the source tree never changes. A crash's input is written to the
# build tree (crash-*); keep it in tests/data/json/regressions/<loader>/, which the unit test
# LoaderRegressions runs and which seeds the fuzzer's corpus.
function(di_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SOURCE;SECONDS;MAX_LEN;DICT" "LIBS;CORPUS" ${ARGN})
  set(dict)
  if(ARG_DICT)
    set(dict -dict=${ARG_DICT})
  endif()
  # A regression folder exists once a finding is kept in it (git keeps no empty folder).
  set(corpora)
  foreach(dir ${ARG_CORPUS})
    if(IS_DIRECTORY ${dir})
      list(APPEND corpora ${dir})
    endif()
  endforeach()
  add_executable(${name} ${ARG_SOURCE})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${DI_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus-${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME ${name}_run
           COMMAND ${name} -max_total_time=${ARG_SECONDS} -rss_limit_mb=2048 -timeout=10
                   -max_len=${ARG_MAX_LEN} ${dict} -print_final_stats=1
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${work} ${corpora}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name}_run PROPERTIES LABELS "fuzz" TIMEOUT 600
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

set(DI_FUZZ_LOADER_SECONDS 10 CACHE STRING "Seconds the fuzz test runs each JSON loader's fuzzer")

di_add_fuzzer(pddl_parser_fuzz SOURCE pddl_parser_fuzz.cpp LIBS di_pddl di_core
              SECONDS ${DI_FUZZ_SECONDS} MAX_LEN 4096 DICT ${CMAKE_CURRENT_SOURCE_DIR}/pddl.dict
              CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
di_add_fuzzer(trace_parser_fuzz SOURCE trace_parser_fuzz.cpp LIBS di_pddl di_core
              SECONDS ${DI_FUZZ_LOADER_SECONDS} MAX_LEN 4096 DICT ${CMAKE_CURRENT_SOURCE_DIR}/pddl.dict
              CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus-trace)
foreach(loader scene problem demonstration scores dataset model_metadata policy_metadata
               track_objects track_actions bop results task precondition_prior)
  di_add_fuzzer(${loader}_loader_fuzz SOURCE ${loader}_loader_fuzz.cpp LIBS di_loaders_fuzz
                SECONDS ${DI_FUZZ_LOADER_SECONDS} MAX_LEN 8192
                DICT ${CMAKE_CURRENT_SOURCE_DIR}/json.dict
                CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus-${loader}
                       ${DI_SOURCE_DIR}/tests/data/json/regressions/${loader})
endforeach()
di_add_fuzzer(gripper_csv_loader_fuzz SOURCE gripper_csv_loader_fuzz.cpp LIBS di_loaders_fuzz
              SECONDS ${DI_FUZZ_LOADER_SECONDS} MAX_LEN 4096
              CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus-gripper_csv
                     ${DI_SOURCE_DIR}/tests/data/json/regressions/gripper_csv)

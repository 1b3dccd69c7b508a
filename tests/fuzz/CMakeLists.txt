# libFuzzer target for the PDDL parser. Built only in a clang build directory configured with
# -DDI_FUZZ=ON (see the top-level CMakeLists.txt), e.g.
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DDI_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz && ctest --test-dir build-fuzz --output-on-failure
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DI_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()

# Coverage instrumentation and sanitizers for the code under test; the driver links libFuzzer.
set(DI_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                       -fno-omit-frame-pointer)
foreach(lib di_core di_pddl)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${DI_FUZZ_SANITIZERS})
endforeach()

add_executable(pddl_parser_fuzz pddl_parser_fuzz.cpp)
target_link_libraries(pddl_parser_fuzz PRIVATE di_pddl di_core)
target_compile_options(pddl_parser_fuzz PRIVATE -fsanitize=fuzzer ${DI_FUZZ_SANITIZERS})
target_link_options(pddl_parser_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)

# A short fixed-time run in `ctest`: new inputs go to a corpus in the build tree, seeded read-only
# from tests/fuzz/corpus, so the source tree never changes.
enable_testing()
set(DI_FUZZ_WORK_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
file(MAKE_DIRECTORY ${DI_FUZZ_WORK_CORPUS})
add_test(NAME pddl_parser_fuzz_run
         COMMAND pddl_parser_fuzz -max_total_time=${DI_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=10
                 -max_len=4096 -dict=${CMAKE_CURRENT_SOURCE_DIR}/pddl.dict -print_final_stats=1
                 ${DI_FUZZ_WORK_CORPUS} ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties(pddl_parser_fuzz_run PROPERTIES LABELS "fuzz" TIMEOUT 600
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1")

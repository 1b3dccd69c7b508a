cmake_minimum_required(VERSION 3.25)
project(domain_infer VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(DI_WERROR "Treat warnings as errors" ON)
option(DI_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(DI_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
option(DI_TESTS "Build the test suite" ON)
option(DI_BENCH "Build the Google Benchmark micro-benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string at -O2/-O3 (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(DI_WERROR)
  add_compile_options(-Werror)
endif()
if(DI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(DI_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# Shared benchmark data lives beside the checkout for developers; users do not have it.
get_filename_component(DI_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)

find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)

if(DI_FUZZ)
  # A clang build of the parser and its fuzz driver only (see Makefile: make fuzz).
  add_subdirectory(src/core)
  add_subdirectory(src/pddl)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(CLI11 REQUIRED)

add_subdirectory(src/core)
add_subdirectory(src/pddl)
add_subdirectory(src/planner)
add_subdirectory(src/cli)

if(DI_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  add_subdirectory(tests)
endif()
if(DI_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

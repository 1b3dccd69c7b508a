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
# The Python module needs an interpreter built without the sanitizers' run-time, so the sanitized
# build leaves it out.
if(DI_SANITIZE)
  set(_di_python_default OFF)
else()
  set(_di_python_default ON)
endif()
option(DI_PYTHON "Build the Python module domain_infer (pybind11)" ${_di_python_default})
set(DI_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "Python the module is built for and its tests run with (Debian's, which has python3-numpy and python3-pytest)")

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string at -O2/-O3 (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()
if(DI_WERROR)
  add_compile_options(-Werror)
endif()
# Unity builds: each target's sources are compiled as one translation unit, so that the header-only
# libraries every file includes (CLI11, nlohmann/json, Eigen, GoogleTest) are parsed and their inline
# code generated once per target, not once per file. The sanitized build, whose time is mostly code
# generation, gains the most (the subcommands: 71 s against 182 s in batches of eight and about
# 590 s file by file). Files whose names would clash are named apart; a file that cannot share a
# unit says so with SKIP_UNITY_BUILD_INCLUSION.
option(DI_UNITY_BUILD "Compile each target's sources as one translation unit" ON)
if(DI_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)
endif()
if(DI_SANITIZE)
  # -O1 with line tables only: the sanitized build compiles in less than half the time of -O2 -g
  # (Eigen- and JSON-heavy files: 29 s against 68 s for src/demo/track_import.cpp), and its reports
  # still name files and lines.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(DI_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# Where `cmake --install` puts things (relative to the prefix; the FULL_ ones are compiled in as
# the fall-backs of core/data_dir.h and learning/backend.h).
include(GNUInstallDirs)
set(DI_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/domain-infer)
set(DI_INSTALL_LIBDIR ${CMAKE_INSTALL_LIBDIR}/domain-infer)
set(DI_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/domain-infer/data)
set(DI_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/DomainInfer)
set(DI_INSTALL_FULL_LIBDIR ${CMAKE_INSTALL_PREFIX}/${DI_INSTALL_LIBDIR})
set(DI_INSTALL_FULL_DATADIR ${CMAKE_INSTALL_PREFIX}/${DI_INSTALL_DATADIR})
# Shared benchmark data lives beside the checkout for developers; users do not have it.
get_filename_component(DI_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" ABSOLUTE)

find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)

if(DI_FUZZ)
  # A clang build of the parser, the JSON loaders and their fuzz drivers only (see Makefile: make
  # test-fuzz).
  set(DI_FUZZ_SECONDS 30 CACHE STRING "Seconds the fuzz test runs the parser fuzzer")
  find_package(Eigen3 REQUIRED NO_MODULE)
  enable_testing()
  add_subdirectory(src/core)
  add_subdirectory(src/pddl)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(CLI11 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)  # urdfdom reports through it; we silence it
find_package(orocos_kdl REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
find_package(TBB REQUIRED)
find_package(Torch REQUIRED)
if(DI_PYTHON)
  # pybind11 with CMake's FindPython, on Debian's interpreter (see DI_PYTHON_EXECUTABLE).
  set(Python_EXECUTABLE ${DI_PYTHON_EXECUTABLE})
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()

add_subdirectory(src/core)
add_subdirectory(src/pddl)
add_subdirectory(src/planner)
add_subdirectory(src/world)
add_subdirectory(src/motion)
add_subdirectory(src/tamp)
add_subdirectory(src/tasks)
add_subdirectory(src/demo)
add_subdirectory(src/inference)
add_subdirectory(src/learning)
add_subdirectory(src/experiments)
add_subdirectory(src/cli)
if(DI_PYTHON)
  add_subdirectory(src/python)
endif()

include(cmake/install.cmake)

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

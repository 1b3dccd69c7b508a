# A program built against an installed domain-infer (tests/install/CMakeLists.txt builds it):
# what a user's own CMake project writes.
cmake_minimum_required(VERSION 3.25)
project(domain_infer_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(DomainInfer 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE DomainInfer::learning DomainInfer::planner)

# The twelve task families: generators and goals; oracle domains live in data/domains/.
add_library(di_tasks STATIC tasks.cpp benchmark.cpp)
target_include_directories(di_tasks PUBLIC ${DI_SOURCE_DIR}/src)
target_link_libraries(di_tasks PUBLIC di_tamp)

# The twelve task families: generators and goals; oracle domains live in data/domains/.
add_library(di_tasks STATIC tasks.cpp benchmark.cpp)
target_include_directories(di_tasks PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
target_link_libraries(di_tasks PUBLIC di_tamp)

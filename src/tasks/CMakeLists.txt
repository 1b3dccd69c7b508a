# The tasks: the placement machinery, the compiled generators, task files (task@1) and their
# generator, the resolver of task references; reference domains live in data/domains/, task files
# in data/tasks/.
add_library(di_tasks STATIC builder.cpp tasks.cpp task_file.cpp file_generator.cpp benchmark.cpp)
target_include_directories(di_tasks PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
target_link_libraries(di_tasks PUBLIC di_tamp)

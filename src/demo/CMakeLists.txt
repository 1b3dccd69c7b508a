# Demonstrations: recording, demonstration@1 files, scenes from frames, logical trajectories.
add_library(di_demo STATIC demonstration.cpp demonstration_io.cpp)
target_include_directories(di_demo PUBLIC ${DI_SOURCE_DIR}/src)
target_link_libraries(di_demo PUBLIC di_tamp)

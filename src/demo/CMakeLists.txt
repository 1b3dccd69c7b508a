# Demonstrations: recording, demonstration@1 files, scenes from frames, logical trajectories;
# pose tracks (BOP files) in and out, their segmentation.
add_library(di_demo STATIC demonstration.cpp demonstration_io.cpp bop.cpp track_files.cpp
  track_import.cpp track_segmentation.cpp track_export.cpp support.cpp problem_import.cpp)
target_include_directories(di_demo PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
target_link_libraries(di_demo PUBLIC di_tamp)

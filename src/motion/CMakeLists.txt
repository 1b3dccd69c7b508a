# Motion planning (OMPL, kept private to this layer) and the skills built on it.
add_library(di_motion STATIC planner.cpp skills.cpp grasp.cpp benchmark.cpp)
target_include_directories(di_motion PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
# Debian's omplConfig.cmake lists the Boost development symlinks (libboost_serialization.so, ...)
# in OMPL_LIBRARIES, which only the -dev packages install; libompl.so carries its own run-time
# dependencies on Boost, so link it alone.
set(_di_ompl_libraries ${OMPL_LIBRARIES})
list(FILTER _di_ompl_libraries INCLUDE REGEX "ompl")
# libompl.so exports its own instantiations of Eigen templates (JacobiSVD, ...) that KDL's shared
# library uses too; the dynamic linker binds KDL's calls to whichever library is loaded first, and
# OMPL's copies break KDL's IK (an Eigen assertion inside ChainIkSolverPos_LMA) in executables whose
# link line happens to list OMPL first. KDL is named here by path (so that CMake does not merge it
# with di_world's -lorocos-kdl further down the line) and kept even under --as-needed, so that it
# is loaded ahead of OMPL.
find_library(DI_KDL_LIBRARY NAMES orocos-kdl REQUIRED)
target_link_libraries(di_motion PUBLIC di_world
                      PRIVATE "-Wl,--push-state,--no-as-needed" ${DI_KDL_LIBRARY} "-Wl,--pop-state"
                              ${_di_ompl_libraries})
# Debian's OMPL headers are not warning-clean under -Wall -Wextra.
target_include_directories(di_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})

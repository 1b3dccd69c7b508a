# Motion planning (OMPL, kept private to this layer) and the skills built on it.
add_library(di_motion STATIC planner.cpp skills.cpp benchmark.cpp)
target_include_directories(di_motion PUBLIC ${DI_SOURCE_DIR}/src)
# Debian's omplConfig.cmake lists the Boost development symlinks (libboost_serialization.so, ...)
# in OMPL_LIBRARIES, which only the -dev packages install; libompl.so carries its own run-time
# dependencies on Boost, so link it alone.
set(_di_ompl_libraries ${OMPL_LIBRARIES})
list(FILTER _di_ompl_libraries INCLUDE REGEX "ompl")
target_link_libraries(di_motion PUBLIC di_world PRIVATE ${_di_ompl_libraries})
# Debian's OMPL headers are not warning-clean under -Wall -Wextra.
target_include_directories(di_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})

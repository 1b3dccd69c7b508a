# The physical world: scenes as MuJoCo models, trajectories executed by a position-controlled arm
# and a friction gripper, settling. MuJoCo stays private: no public header of this layer includes
# it.
find_package(mujoco REQUIRED)
# Debian's mujocoTargets.cmake (2.2.2) lists /usr/include/libqhull_r/, which only libqhull-dev
# installs and which MuJoCo's public headers never include; CMake refuses a missing include path.
get_target_property(_di_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _di_mujoco_includes EXCLUDE REGEX "qhull")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                                                "${_di_mujoco_includes}")
add_library(di_physics STATIC mjcf.cpp timing.cpp world.cpp)
target_include_directories(di_physics PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                             $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
target_link_libraries(di_physics PUBLIC di_motion di_world di_core PRIVATE mujoco::mujoco)

# The robot world: scene, robot kinematics (urdfdom + KDL), collision (FCL), pictures (cairo).
# FCL, KDL, urdfdom and cairo stay private: no public header of this layer includes them.
add_library(di_world STATIC robot.cpp gripper.cpp scene.cpp scene_io.cpp collision.cpp render.cpp)
target_include_directories(di_world PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
# CollisionChecker::Impl holds types of collision.cpp's anonymous namespace, which GCC allows only
# in the main file of a translation unit (-Wsubobject-linkage): that file is its own unit.
set_source_files_properties(collision.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(di_world PUBLIC di_core Eigen3::Eigen
                               PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge ${orocos_kdl_LIBRARIES} fcl
                                       PkgConfig::CAIRO PkgConfig::FONTCONFIG)
# KDL's shared library frees Eigen temporaries with plain free(); under AddressSanitizer Eigen would
# otherwise allocate them with its own aligned allocator in our code (a bad-free). malloc is 16-byte
# aligned on this platform, which is all Eigen needs without AVX.
target_compile_definitions(di_world PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
# Debian's FCL, KDL and Eigen headers are not warning-clean under -Wall -Wextra.
get_target_property(_di_fcl_inc fcl INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(di_world SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${_di_fcl_inc})

add_library(di_core STATIC data_dir.cpp error.cpp files.cpp input_limits.cpp io_plan.cpp json.cpp names.cpp enum_names.cpp logging.cpp)
target_include_directories(di_core PUBLIC $<BUILD_INTERFACE:${DI_SOURCE_DIR}/src>
                                          $<INSTALL_INTERFACE:${DI_INSTALL_INCLUDEDIR}>)
target_link_libraries(di_core PUBLIC fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json)
# The shipped data directory's defaults (core/data_dir.h: $DI_DATA_DIR overrides them at run time):
# the source tree's, and the installed copy's (cmake --install, top-level CMakeLists.txt).
target_compile_definitions(di_core PRIVATE DI_DEFAULT_DATA_DIR="${DI_SOURCE_DIR}/data"
                                           DI_INSTALLED_DATA_DIR="${DI_INSTALL_FULL_DATADIR}")

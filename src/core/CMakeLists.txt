add_library(di_core STATIC data_dir.cpp error.cpp files.cpp input_limits.cpp io_plan.cpp json.cpp names.cpp logging.cpp)
target_include_directories(di_core PUBLIC ${DI_SOURCE_DIR}/src)
target_link_libraries(di_core PUBLIC fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json)
# The shipped data directory's default (core/data_dir.h: $DI_DATA_DIR overrides it at run time).
target_compile_definitions(di_core PRIVATE DI_DEFAULT_DATA_DIR="${DI_SOURCE_DIR}/data")

add_library(di_core STATIC error.cpp files.cpp json.cpp logging.cpp)
target_include_directories(di_core PUBLIC ${DI_SOURCE_DIR}/src)
target_link_libraries(di_core PUBLIC fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json)

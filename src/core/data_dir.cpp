#include "core/data_dir.h"

#include <cstdlib>

// The source tree's data/, set by src/core/CMakeLists.txt.
#ifndef DI_DEFAULT_DATA_DIR
#error "DI_DEFAULT_DATA_DIR must name the shipped data directory"
#endif

namespace di {

std::string data_dir() {
  if (const char* env = std::getenv("DI_DATA_DIR"); env != nullptr && *env != '\0')
    return env;
  return DI_DEFAULT_DATA_DIR;
}

std::string data_path(std::string_view relative) {
  std::string path = data_dir();
  path += '/';
  path += relative;
  return path;
}

}  // namespace di

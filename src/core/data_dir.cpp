#include "core/data_dir.h"

#include <cstdlib>
#include <filesystem>

// The source tree's data/ and the copy `cmake --install` makes under the prefix configured at build
// time, set by src/core/CMakeLists.txt: data_dir() is $DI_DATA_DIR, else the source tree's while it
// exists, else the installed one.
#ifndef DI_DEFAULT_DATA_DIR
#error "DI_DEFAULT_DATA_DIR must name the shipped data directory"
#endif
#ifndef DI_INSTALLED_DATA_DIR
#define DI_INSTALLED_DATA_DIR DI_DEFAULT_DATA_DIR
#endif

namespace di {

std::string data_dir() {
  if (const char* env = std::getenv("DI_DATA_DIR"); env != nullptr && *env != '\0')
    return env;
  // The source tree's while it is there (a developer's build), else the installed one (a program
  // built against the installed package after the source tree has gone).
  static const bool in_source_tree = std::filesystem::is_directory(DI_DEFAULT_DATA_DIR);
  return in_source_tree ? DI_DEFAULT_DATA_DIR : DI_INSTALLED_DATA_DIR;
}

std::string data_path(std::string_view relative) {
  std::string path = data_dir();
  path += '/';
  path += relative;
  return path;
}

}  // namespace di

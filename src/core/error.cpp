#include "core/error.h"

#include <fmt/format.h>

namespace di {

std::string SourceLocation::to_string() const {
  std::string name = file.empty() ? "<input>" : file;
  if (line <= 0)
    return name;
  if (column <= 0)
    return fmt::format("{}:{}", name, line);
  return fmt::format("{}:{}:{}", name, line, column);
}

InputError::InputError(const SourceLocation& where, const std::string& what)
    : std::runtime_error(where.to_string() + ": " + what), where_(where), detail_(what) {}

}  // namespace di

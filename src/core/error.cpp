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

namespace {

std::string located(const SourceLocation& where, const std::string& what) {
  return where.to_string() + ": " + what;
}

}  // namespace

InputError::InputError(const SourceLocation& where, const std::string& what)
    : std::runtime_error(located(where, what)), where_(where), message_(what), detail_(what) {}

InputError::InputError(const SourceLocation& where, const std::string& field,
                       const std::string& message)
    : std::runtime_error(located(where, field.empty() ? message : field + ": " + message)),
      where_(where),
      field_(field),
      message_(message),
      detail_(field.empty() ? message : field + ": " + message) {}

LimitError::LimitError(const SourceLocation& where, const std::string& what)
    : std::runtime_error(located(where, what)), where_(where), message_(what) {}

}  // namespace di

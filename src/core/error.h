// Errors raised at the boundaries of domain-infer: bad input (files, flags) and limits.
#pragma once

#include <stdexcept>
#include <string>

namespace di {

// Where in an input text something was found; line and column start at 1, 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  std::string to_string() const;
};

// Bad input: a malformed file, an undefined name, a wrong flag. The CLI maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  InputError(const SourceLocation& where, const std::string& what);

  const SourceLocation& where() const { return where_; }
  // The message without the location prefix.
  const std::string& detail() const { return detail_; }

 private:
  SourceLocation where_;
  std::string detail_;
};

}  // namespace di

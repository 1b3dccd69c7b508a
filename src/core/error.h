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
// what() is "<file>:<line>:<column>: <field>: <message>", each part present only when known.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what), message_(what) {}
  InputError(const SourceLocation& where, const std::string& what);
  // A field of a structured file: `field` is its path inside the file ("bodies[2].pose").
  InputError(const SourceLocation& where, const std::string& field, const std::string& message);

  const SourceLocation& where() const { return where_; }
  // The message without the location prefix ("<field>: <message>" for a field).
  const std::string& detail() const { return detail_; }
  const std::string& field() const { return field_; }  // "" when no field is known
  // The message alone, without location and field.
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string field_;
  std::string message_;
  std::string detail_;
};

// A limit hit: an input larger than the size cap, an allocation that would exceed the memory the
// process may use. The CLI maps it to exit status 3, like the time and search limits.
class LimitError : public std::runtime_error {
 public:
  explicit LimitError(const std::string& what) : std::runtime_error(what), message_(what) {}
  LimitError(const SourceLocation& where, const std::string& what);

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

// Runs a reader whose errors name their file at the start of the message ("<source>: frame 3,
// pose 1: ..."), as the readers over `where` texts do (core/json.h field::), and gives them the
// shape every other error has: the file in the location, the rest as the message.
template <typename F>
auto with_file_located(const std::string& source, F&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::string prefix = source + ": ";
    if (!e.where().file.empty() || source.empty() || what.rfind(prefix, 0) != 0)
      throw;
    throw InputError(SourceLocation{source, 0, 0}, what.substr(prefix.size()));
  }
}

}  // namespace di

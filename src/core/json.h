// JSON helpers: every file domain-infer writes carries "format": "domain-infer/<kind>@<n>", and
// every file it reads goes through the checked readers below, so that a wrong field is an
// InputError naming the file and the field, never a library exception.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/names.h"

namespace di {

using Json = nlohmann::json;

std::string format_tag(const std::string& kind, int version);

// Throws InputError (naming `source`) unless json is an object whose "format" is kind@version.
void check_format(const Json& json, const std::string& kind, int version,
                  const std::string& source);

// Parses JSON text; a syntax error or a number out of range becomes an InputError naming
// `source`.
Json parse_json(const std::string& text, const std::string& source);

// A whole JSON file (read_file + parse_json: errors name the path).
Json read_json_file(const std::string& path);
// Writes json with `indent` and a final newline, atomically (write_file_atomically; "-" is
// standard output).
void write_json_file(const std::string& path, const Json& json, int indent = 1);
// The same, once `read_back` (the loader of the file's format, over the document as it will be
// read) accepts it: a file that would not load is never written. Throws InputError "the <what>
// would not read back: <the loader's error>".
void write_json_file_checked(const std::string& path, const Json& json, const std::string& what,
                             const std::function<void(const Json&)>& read_back, int indent = 1);

// The checked reader of a loader: a JSON value together with where it sits, the file and the path
// of the field inside it ("bodies[2].pose"). Every accessor checks the kind and range of what it
// reads and fails with an InputError "<file>: <path>: <what>" (its where() is the file, its
// detail() the rest), so a loader that reads every field through a JsonField cannot leak a
// library exception or read a value it did not check. A loader is written as
//
//   Scene scene_from_json(const Json& json, const std::string& file) {
//     const JsonField root(json, file);
//     root.check_format("scene", 1);
//     const JsonField robot = root["robot"];                      // required
//     for (const JsonField& j : robot["joints"].elements(7, 7))   // exactly 7
//       ... j.number() ...
//     if (const auto g = robot.optional("gripper"))              // absent or null: default
//       gripper = g->number_in(0.0, 1.0);
//     const int last = action["last"].integer<int>();             // no silent truncation
//
// The referenced Json must outlive the fields made from it.
class JsonField {
 public:
  // The document root of `file` (the file name starts every message).
  JsonField(const Json& value, std::string file);
  // A value described by `where` alone (messages "<where>: <what>", no file of their own).
  static JsonField described(const Json& value, std::string where);

  const Json& json() const { return *value_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }  // "" at the root
  std::string where() const;                         // "file: path", or "file" at the root
  [[noreturn]] void fail(const std::string& what) const;

  // Throws unless this is an object whose "format" is domain-infer/kind@version.
  void check_format(const std::string& kind, int version) const;

  // Members of an object; this must be an object ("expected an object" otherwise).
  bool has(const char* key) const;                           // present and not null
  JsonField operator[](const char* key) const;               // required: "missing field 'key'"
  std::optional<JsonField> optional(const char* key) const;  // absent or null: nullopt
  // Every member, in the file's order (keys sorted, as nlohmann keeps them).
  std::vector<std::pair<std::string, JsonField>> members() const;

  // Elements of an array with min_size <= size <= max_size.
  std::vector<JsonField> elements(
      std::size_t min_size = 0,
      std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;

  double number() const;                         // finite
  double number_in(double lo, double hi) const;  // finite, lo <= x <= hi
  std::string text() const;                      // any string
  std::string name() const;                      // a non-empty string
  // A PDDL name (core/names.h) declared in `scope`: refused when it is no PDDL name, or when the
  // scope has it already without regard to case.
  std::string declared_name(NameScope& scope) const;
  // A PDDL name (core/names.h) that refers to a declaration; `what` says of what ("object").
  std::string pddl_name(const std::string& what) const;
  bool boolean() const;
  // An integer (no fraction, no exponent form such as 1e3) with lo <= x <= hi.
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  std::uint64_t unsigned_integer(
      std::uint64_t hi = std::numeric_limits<std::uint64_t>::max()) const;
  template <class T>
  T integer() const {
    static_assert(std::is_signed_v<T> && sizeof(T) <= sizeof(std::int64_t));
    return static_cast<T>(integer(std::numeric_limits<T>::min(), std::numeric_limits<T>::max()));
  }

 private:
  JsonField(const Json& value, std::string file, std::string path);
  const Json& object() const;

  const Json* value_;
  std::string file_;
  std::string path_;
};

// The same checks as free functions over a `where` text ("scene.json: bodies[2].pose"), for code
// that carries a description instead of a JsonField; each failure is an InputError
// "<where>: <what>".
namespace field {

[[noreturn]] void fail(const std::string& where, const std::string& what);
// The member `key` of object j ("missing field 'key'" when j is no object or lacks it).
const Json& member(const Json& j, const char* key, const std::string& where);
double number(const Json& j, const std::string& where);  // finite
std::string text(const Json& j, const std::string& where);
int integer(const Json& j, const std::string& where);  // within int's range

}  // namespace field

}  // namespace di

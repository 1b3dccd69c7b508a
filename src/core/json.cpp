#include "core/json.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "core/files.h"

namespace di {

std::string format_tag(const std::string& kind, int version) {
  return fmt::format("domain-infer/{}@{}", kind, version);
}

void check_format(const Json& json, const std::string& kind, int version,
                  const std::string& source) {
  std::string expected = format_tag(kind, version);
  if (!json.is_object())
    throw InputError(source + ": expected a JSON object of format " + expected);
  auto it = json.find("format");
  if (it == json.end() || !it->is_string())
    throw InputError(source + ": missing \"format\": \"" + expected + "\"");
  if (it->get<std::string>() != expected)
    throw InputError(source + ": format is \"" + it->get<std::string>() + "\", expected \"" +
                     expected + "\"");
}

Json parse_json(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {  // also a number out of range: "1e999"
    throw InputError(source + ": invalid JSON: " + e.what());
  }
}

Json read_json_file(const std::string& path) {
  return parse_json(read_file(path), path);
}

void write_json_file(const std::string& path, const Json& json, int indent) {
  write_file_atomically(path, json.dump(indent) + "\n");
}

namespace field {

void fail(const std::string& where, const std::string& what) {
  throw InputError(fmt::format("{}: {}", where, what));
}

const Json& member(const Json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    fail(where, fmt::format("missing field '{}'", key));
  return j[key];
}

double number(const Json& j, const std::string& where) {
  if (!j.is_number())
    fail(where, "expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v))
    fail(where, "not a finite number");
  return v;
}

std::string text(const Json& j, const std::string& where) {
  if (!j.is_string())
    fail(where, "expected a string");
  return j.get<std::string>();
}

int integer(const Json& j, const std::string& where) {
  if (!j.is_number_integer())
    fail(where, "expected an integer");
  return j.get<int>();
}

}  // namespace field

}  // namespace di

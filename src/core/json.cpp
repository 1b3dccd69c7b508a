#include "core/json.h"

#include <fmt/format.h>

#include "core/error.h"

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
  } catch (const Json::parse_error& e) {
    throw InputError(source + ": invalid JSON: " + e.what());
  }
}

}  // namespace di

// JSON helpers: every file domain-infer writes carries "format": "domain-infer/<kind>@<n>".
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace di {

using Json = nlohmann::json;

std::string format_tag(const std::string& kind, int version);

// Throws InputError (naming `source`) unless json is an object whose "format" is kind@version.
void check_format(const Json& json, const std::string& kind, int version,
                  const std::string& source);

// Parses JSON text; a syntax error becomes an InputError naming `source`.
Json parse_json(const std::string& text, const std::string& source);

}  // namespace di

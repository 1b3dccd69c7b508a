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

// Parses JSON text; a syntax error or a number out of range becomes an InputError naming
// `source`.
Json parse_json(const std::string& text, const std::string& source);

// A whole JSON file (read_file + parse_json: errors name the path).
Json read_json_file(const std::string& path);
// Writes json with `indent` and a final newline, atomically (write_file_atomically).
void write_json_file(const std::string& path, const Json& json, int indent = 1);

// Field readers for the loaders of JSON files. `where` names the file and the field
// ("scene.json: bodies[2].pose"); every failure is an InputError "<where>: <what>".
namespace field {

[[noreturn]] void fail(const std::string& where, const std::string& what);
// The member `key` of object j ("missing field 'key'" when j is no object or lacks it).
const Json& member(const Json& j, const char* key, const std::string& where);
double number(const Json& j, const std::string& where);  // finite
std::string text(const Json& j, const std::string& where);
int integer(const Json& j, const std::string& where);

}  // namespace field

}  // namespace di

// A reader of RFC 4180 CSV for the tests of files domain-infer writes (results.csv).
#pragma once

#include <string>
#include <vector>

namespace di::test_support {

// RFC 4180 fields of a CSV text (quoted fields may hold commas, quotes and line breaks).
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> out(1);
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.back().push_back(field);
      field.clear();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      out.back().push_back(field);
      field.clear();
      out.emplace_back();
      ++i;
    } else {
      field += c;
    }
  }
  if (out.back().empty())
    out.pop_back();
  return out;
}

}  // namespace di::test_support

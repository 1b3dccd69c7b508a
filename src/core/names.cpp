#include "core/names.h"

#include <fmt/format.h>

#include "core/error.h"

namespace di {

namespace {

bool is_letter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// A name as a message shows it: control characters and bytes beyond ASCII escaped, long ones cut.
std::string shown(std::string_view name) {
  std::string out;
  for (const char c : name.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return name.size() > 40 ? out + "..." : out;
}

}  // namespace

bool is_pddl_name(std::string_view name) {
  if (name.empty() || !is_letter(name[0]))
    return false;
  for (const char c : name) {
    if (!is_letter(c) && !is_digit(c) && c != '-' && c != '_')
      return false;
  }
  return true;
}

std::string pddl_folded(std::string_view name) {
  std::string out(name);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z')
      c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& field,
                       const std::string& message) {
  if (file.empty())
    throw InputError(field.empty() ? message : field + ": " + message);
  throw InputError(SourceLocation{file, 0, 0}, field, message);
}

}  // namespace

void check_pddl_name(std::string_view name, const std::string& what, const std::string& file,
                     const std::string& field) {
  if (is_pddl_name(name))
    return;
  fail(file, field,
       fmt::format("{} '{}' is not a PDDL name (a letter, then letters, digits, '-' or '_')", what,
                   shown(name)));
}

void NameScope::declare(std::string_view name, const std::string& file, const std::string& field) {
  check_pddl_name(name, what_, file, field);
  const auto [it, fresh] = seen_.emplace(pddl_folded(name), field);
  if (!fresh) {
    fail(file, field,
         fmt::format("{} '{}' is declared twice: PDDL does not tell names apart by case, and {} "
                     "declares it already",
                     what_, shown(name), it->second.empty() ? "an earlier one" : it->second));
  }
}

}  // namespace di

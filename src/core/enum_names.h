// The one enum <-> string helper: an enum's names are a table of {value, name} rows, declared once
// next to the enum's to_string; the name of a value, the value of a name (with an InputError that
// lists the known names) and the list for a flag's choices all read that table.
//
//   constexpr EnumName<Status> kStatusNames[] = {{Status::kSolved, "solved"}, ...};
//   std::string to_string(Status s) { return std::string(enum_name(kStatusNames, s)); }
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace di {

template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

// "a", "a or b", "a, b or c".
std::string choices_text(const std::vector<std::string>& names);

// `value`'s name in `table`; "?" for a value the table lacks (a missing row).
template <typename E>
std::string_view enum_name(std::span<const EnumName<E>> table, E value) {
  for (const EnumName<E>& row : table)
    if (row.value == value)
      return row.name;
  return "?";
}

// Every name of `table`, in its order.
template <typename E>
std::vector<std::string> enum_names(std::span<const EnumName<E>> table) {
  std::vector<std::string> out;
  for (const EnumName<E>& row : table)
    out.emplace_back(row.name);
  return out;
}

// The value named `name`; throws InputError("unknown <what> 'name' (expected a, b or c)").
template <typename E>
E parse_enum(std::span<const EnumName<E>> table, std::string_view name, std::string_view what) {
  for (const EnumName<E>& row : table)
    if (row.name == name)
      return row.value;
  throw InputError("unknown " + std::string(what) + " '" + std::string(name) + "' (expected " +
                   choices_text(enum_names(table)) + ")");
}

}  // namespace di

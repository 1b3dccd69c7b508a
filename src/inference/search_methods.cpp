#include "inference/search_methods.h"

#include <span>
#include <stdexcept>

#include "core/enum_names.h"

namespace di::inference {

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> table = {
      {Method::kOurs, "ours", true},
      {Method::kRib, "rib", false},
      {Method::kContraction, "contraction", false},
      {Method::kHillClimbing, "hill-climbing", false},
  };
  return table;
}

const MethodInfo& method_info(Method method) {
  for (const MethodInfo& info : methods())
    if (info.method == method)
      return info;
  throw std::logic_error("a search method without a row in search_methods.cpp's table");
}

namespace {

// The methods' names as the enum <-> string helper (core/enum_names.h) reads them.
std::span<const EnumName<Method>> method_name_table() {
  static const std::vector<EnumName<Method>> table = [] {
    std::vector<EnumName<Method>> out;
    for (const MethodInfo& info : methods())
      out.push_back({info.method, info.name});
    return out;
  }();
  return table;
}

}  // namespace

std::vector<std::string> method_names() {
  return enum_names(method_name_table());
}

std::string to_string(Method method) {
  return std::string(enum_name(method_name_table(), method));
}

Method parse_method(const std::string& name) {
  return parse_enum(method_name_table(), name, "search method");
}

}  // namespace di::inference

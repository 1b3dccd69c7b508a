// A systematic test of a JSON loader's checks: every value of a valid document is replaced in turn
// by values of every other kind (and every object member is removed), and the loader must accept
// the result or refuse it with an InputError naming the file, never let a library exception (a
// nlohmann type_error) or a wrapped integer through. One helper for the tests of every loader.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/json.h"

namespace di::testing {

// Pointers to every value of `j` but the root, parents before children.
inline void collect_pointers(const Json& j, const Json::json_pointer& at,
                             std::vector<Json::json_pointer>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      out.push_back(at / key);
      collect_pointers(value, at / key, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      out.push_back(at / i);
      collect_pointers(j[i], at / i, out);
    }
  }
}

// Values of every JSON kind, integers beyond int and uint32 among them.
inline std::vector<Json> confusing_values() {
  return {Json("x"),     Json(""),          Json(true),         Json(nullptr), Json(-1),
          Json(0),       Json(4294967324u), Json(-99999999999), Json(2.5),     Json(1e300),
          Json::array(), Json::object(),    Json::array({1})};
}

// Loads every variant with load(json, "mutated.json"); returns how many were refused.
template <class Load>
int expect_only_input_errors(const Json& doc, Load load) {
  std::vector<Json::json_pointer> pointers;
  collect_pointers(doc, Json::json_pointer(), pointers);
  int refused = 0;
  const auto attempt = [&](const Json& variant, const std::string& what) {
    try {
      (void)load(variant, std::string("mutated.json"));
    } catch (const InputError& e) {
      ++refused;
      EXPECT_NE(std::string(e.what()).find("mutated.json"), std::string::npos)
          << what << ": " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": not an InputError: " << e.what();
    }
  };
  for (const Json::json_pointer& p : pointers) {
    for (const Json& v : confusing_values()) {
      Json variant = doc;
      variant[p] = v;
      attempt(variant, p.to_string() + " = " + v.dump());
    }
    if (doc[p.parent_pointer()].is_object()) {
      Json variant = doc;
      variant[p.parent_pointer()].erase(p.back());
      attempt(variant, p.to_string() + " removed");
    }
  }
  return refused;
}

}  // namespace di::testing

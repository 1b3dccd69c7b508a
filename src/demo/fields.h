// Field readers the demo layer's JSON files share beyond core/json.h's.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/json.h"

namespace di::demo {

// Three finite numbers; throws InputError naming `where` ("f.json: objects[2].size").
inline Eigen::Vector3d vec3_from_json(const Json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3)
    field::fail(where, "expected an array of 3 numbers");
  return {field::number(j[0], where + "[0]"), field::number(j[1], where + "[1]"),
          field::number(j[2], where + "[2]")};
}

// The same through a JsonField (the file and the field's path in the error).
inline Eigen::Vector3d vec3_from_json(const JsonField& j) {
  const std::vector<JsonField> v = j.elements(3, 3);
  return {v[0].number(), v[1].number(), v[2].number()};
}

}  // namespace di::demo

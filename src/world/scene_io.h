// Scenes as JSON ("format": "domain-infer/scene@1"). Poses are {"position": [x, y, z],
// "quaternion": [x, y, z, w]}; box sizes are full extents [x, y, z]; cylinders and discs have
// "radius" and "height"; properties are {"name": number}. A grasped body is named in
// robot.attached with its pose in the tool centre point frame.
#pragma once

#include <string>

#include "core/json.h"
#include "world/scene.h"

namespace di::world {

Json pose_to_json(const Pose& p);
// Throws InputError naming `where` (e.g. "scene.json: bodies[2].pose").
Pose pose_from_json(const Json& j, const std::string& where);

Json scene_to_json(const Scene& scene);
// Throws InputError naming `source` and the offending field.
Scene scene_from_json(const Json& json, const std::string& source);

Scene load_scene(const std::string& path);
// Atomic: a reader sees the old file or the complete new one.
void save_scene(const Scene& scene, const std::string& path);

}  // namespace di::world

// Scenes as JSON ("format": "domain-infer/scene@1"). Poses are {"position": [x, y, z],
// "quaternion": [x, y, z, w]}; box sizes are full extents [x, y, z]; cylinders and discs have
// "radius" and "height"; properties are {"name": number}. A grasped body is named in
// robot.attached with its pose in the tool centre point frame.
#pragma once

#include <string>

#include "core/json.h"
#include "world/scene.h"

namespace di::world {

// The ranges every reader of scene pieces keeps (positions and quaternion components, extents,
// property values): beyond them a value is a mistake, and it would overflow what is computed from
// it (the learned estimators' features, the collision checker).
inline constexpr double kMaxCoordinate = 1000.0;  // metres
inline constexpr double kMaxExtent = 100.0;       // metres
inline constexpr double kMaxPropertyValue = 1e6;

// Readers of the pieces of a scene, for the loaders of files that embed them (tamp-problem@1,
// demonstration@1). Each throws InputError naming the file and the field, with the ranges above.
Pose pose_from_json(const JsonField& j);
Pose pose_from_json(const Json& j,
                    const std::string& where);  // where: "scene.json: bodies[2].pose"
// [x, y, z] full extents: positive, or with flat_allowed a positive footprint and height >= 0.
Eigen::Vector3d extents_from_json(const JsonField& j, bool flat_allowed);
// {"name": number, ...}
Properties properties_from_json(const JsonField& j);

Json pose_to_json(const Pose& p);

Json scene_to_json(const Scene& scene);
// Every field through the checked readers of core/json.h; throws InputError naming the file and
// the offending field. The robot's joints are not checked against a robot's joint limits here
// (the scene names no robot): see check_joint_limits in world/robot.h.
Scene scene_from_json(const JsonField& json);
Scene scene_from_json(const Json& json, const std::string& source);

Scene load_scene(const std::string& path);
// Atomic: a reader sees the old file or the complete new one.
void save_scene(const Scene& scene, const std::string& path);

}  // namespace di::world

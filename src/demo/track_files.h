// The files of a pose track besides BOP's own (bop.h): the object map (track-objects@1), the
// gripper log (CSV) and optional action labels (track-actions@1). docs/formats.md describes them.
//
// objects.json:
//   {"format": "domain-infer/track-objects@1",
//    "task": "stacking",                  optional
//    "fps": 10,                           frame rate: im_id k is at time k / fps seconds
//    "setting": SCENE,                    scene@1: table, fixtures, robot base (no bodies)
//    "camera_in_base": POSE,              optional: the camera frame in the robot base frame,
//                                         for frames of scene_camera.json without cam_R_w2c
//    "models_info": "models_info.json",   optional, relative to objects.json: sizes by obj_id
//    "objects": [
//      {"obj_id": 1, "name": "b0", "type": "block", "shape": "box",
//       "size": [0.04, 0.04, 0.04],       metres; or from models_info
//       "at": [0.4, 0.1, 0.02],           optional: where it starts (names identical instances)
//       "properties": {"mass": 0.3,       a constant, or a series of [im_id, value] pairs, each
//                      "dirt": [[0, 0.8], [57, 0.0]]}},     value held until the next one
//      {"name": "sink", "type": "sink", "fixture": true}]}  a fixture of the setting
//   Entries sharing an obj_id are instances of one model (identical blocks): same type, shape
//   and size.
//
// gripper.csv: a header "time,width" or "time,width,j1,...,j7", then one row per sample: seconds
//   on the clock of the frames, the opening between the fingers in metres, the arm's joints in
//   radians. Rows in increasing time; frames between samples are interpolated linearly.
//
// actions.json: {"format": "domain-infer/track-actions@1",
//                "actions": [{"name": "pick", "args": ["b1"], "first": 0, "last": 7}, ...]}
//   with first and last as im_ids.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "demo/demonstration.h"
#include "world/scene.h"

namespace di::demo {

// A property of a tracked object over the frames: (im_id, value) pairs in increasing im_id, each
// value held until the next pair (before the first pair, the first value).
using PropertySeries = std::vector<std::pair<int, double>>;

struct TrackObject {
  DemoObject object;                  // name, type, fixture, shape, size (metres)
  int obj_id = -1;                    // -1 for fixtures without a model
  std::optional<Eigen::Vector3d> at;  // where it starts (world, metres)
  std::map<std::string, PropertySeries> properties;
};

struct TrackObjects {
  std::string task;
  double fps = 10.0;
  world::Scene setting;  // no bodies
  std::optional<world::Pose> camera_in_base;
  std::vector<TrackObject> objects;  // movable first, then fixtures (as in the file order)
  // The models_info file the sizes were read from (load_track_objects), "" when none: an input
  // the command did not name, which its output must not replace either.
  std::string models_info_path;
};

// Throws InputError naming `source` and the field. Sizes missing from the objects come from
// `models_info` (sizes by obj_id, see bop::read_models_info); an object without either is an
// error.
TrackObjects track_objects_from_json(const Json& json, const std::string& source,
                                     const std::map<int, Eigen::Vector3d>& models_info = {});
// Reads the file, and the models_info file it names (relative to its folder).
TrackObjects load_track_objects(const std::string& path);
Json track_objects_to_json(const TrackObjects& t);

// The value of a series at an im_id.
double property_at(const PropertySeries& series, int im_id);

struct GripperSample {
  double time = 0.0;
  double width = 0.0;
  std::optional<world::JointVector> joints;
};

// Throws InputError naming `source` and the line.
std::vector<GripperSample> parse_gripper_csv(const std::string& text, const std::string& source);
std::vector<GripperSample> load_gripper_csv(const std::string& path);
std::string gripper_csv(const std::vector<GripperSample>& samples);

std::vector<ActionSegment> track_actions_from_json(const Json& json, const std::string& source);
Json track_actions_to_json(const std::vector<ActionSegment>& actions);

}  // namespace di::demo

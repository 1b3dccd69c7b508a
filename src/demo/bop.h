// BOP files (Benchmark for 6D Object Pose estimation, github.com/thodan/bop_toolkit,
// docs/bop_datasets_format.md): what 6D pose estimators and trackers such as FoundationPose write.
//
//   scene_gt.json      {"<im_id>": [{"obj_id": 2, "cam_R_m2c": [9 numbers, row-major],
//                                     "cam_t_m2c": [3 numbers, mm]}, ...], ...}
//   scene_camera.json  {"<im_id>": {"cam_K": [9 numbers, row-major], "depth_scale": 1.0,
//                                   "cam_R_w2c": [9], "cam_t_w2c": [3, mm]}, ...}
//                      (cam_R_w2c / cam_t_w2c are optional, but come together)
//   models_info.json   {"<obj_id>": {"diameter": mm, "min_x": mm, ..., "size_x": mm,
//                                     "size_y": mm, "size_z": mm}, ...}
//
// R_m2c, t_m2c map model coordinates to camera coordinates (p_c = R p_m + t); R_w2c, t_w2c map
// world coordinates to camera coordinates. A model frame has its origin at the centre of the
// model's 3D bounding box and z up, as domain-infer's body frames; the camera frame is OpenCV's
// (z forward, y down). Here every pose is returned in metres.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "world/geometry.h"

namespace di::demo::bop {

struct Detection {
  int obj_id = 0;
  world::Pose model_to_camera = world::Pose::Identity();  // metres
};

struct GtFrame {
  int id = 0;  // im_id
  std::vector<Detection> detections;
};

struct CameraFrame {
  int id = 0;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  std::optional<world::Pose> world_to_camera;  // metres
};

// Frames sorted by im_id. Throws InputError naming `source`, the frame and the detection for a key
// that is not an im_id, a missing or malformed field, a non-finite number or a matrix that is no
// rotation.
std::vector<GtFrame> read_scene_gt(const Json& json, const std::string& source);
// The same from the file's text, streamed without a document when it is well-formed (the checked
// reader above names any problem).
std::vector<GtFrame> read_scene_gt_text(const std::string& text, const std::string& source);
std::map<int, CameraFrame> read_scene_camera(const Json& json, const std::string& source);
// Object sizes (size_x, size_y, size_z) in metres by obj_id.
std::map<int, Eigen::Vector3d> read_models_info(const Json& json, const std::string& source);

Json scene_gt_to_json(const std::vector<GtFrame>& frames);
Json scene_camera_to_json(const std::vector<CameraFrame>& frames);

// A row-major 3x3 rotation matrix: 9 finite numbers, orthonormal within 1e-3 (what a tracker's
// printed digits keep) with determinant +1; returns the nearest exact rotation.
Eigen::Matrix3d rotation_from_json(const Json& j, const std::string& where);
Json rotation_to_json(const Eigen::Matrix3d& r);

}  // namespace di::demo::bop

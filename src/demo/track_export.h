// A demonstration written as the files of a pose track (the inverse of track_import.h), for tests
// and for users who want to see what a tracker would have seen: BOP scene_gt.json and
// scene_camera.json, objects.json, gripper.csv and, only when asked, actions.json. Object poses
// get Gaussian noise in the camera frame and detections are dropped at random, so that every
// path of the importer runs on tracks that look like a tracker's.
//
// obj_ids: movable objects of the same type, shape and size share one (they are one model, as
// identical cubes are in BOP files); the others get their own, numbered from 1 in the order of
// the demonstration. Each frame lists its poses in a shuffled order. Frame k is im_id k. The
// camera looks at the table from the front, 1.1 m away, its pose in scene_camera.json
// (cam_R_w2c / cam_t_w2c) or, with camera_in_objects, in objects.json (camera_in_base).
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "demo/demonstration.h"
#include "demo/track_import.h"

namespace di::demo {

struct TrackExportOptions {
  double noise_mm = 0.0;   // σ of each position coordinate, camera frame
  double noise_deg = 0.0;  // σ of each rotation-vector coordinate
  double drop = 0.0;       // probability that a detection is left out
  std::uint64_t seed = 0;
  bool with_actions = false;       // also actions.json, the demonstration's segments
  bool camera_in_objects = false;  // the camera pose in objects.json, not scene_camera.json
  bool joints = true;              // gripper.csv with the arm's joints
  // gripper.csv at all: without it the track is what a camera sees of a human demonstration,
  // and the importer decides holding from the objects' motion alone.
  bool gripper = true;
  // Seconds of still frames before the first frame and after the last one, as a camera that
  // starts before the robot moves and stops after it comes to rest (the segments shift with it).
  double pad_s = 0.0;
  // Frames per second of the track: 0 keeps the demonstration's rate; a higher rate adds frames
  // between the recorded ones (see resampled), as a tracker's video has more of them.
  double fps = 0.0;
};

// The demonstration at `factor` times its frame rate: between two recorded frames the arm's
// joints are interpolated, and so is the pose of a body held in both; everything else (other
// bodies, the gripper, properties, what is held) keeps the earlier frame's value until the later
// frame. Segments are renumbered.
Demonstration resampled(const Demonstration& d, int factor, const world::Robot& robot);

// The track of `d` as the importer reads it. Needs frames at a fixed rate (times k · dt); throws
// InputError otherwise.
TrackInputs export_track(const Demonstration& d, const TrackExportOptions& options = {});

// File name -> contents: scene_gt.json, scene_camera.json, objects.json, gripper.csv and
// actions.json (when the track has actions).
std::map<std::string, std::string> track_file_texts(const TrackInputs& track);
// The same files parsed back (as read_track_inputs reads them from a folder).
TrackInputs parse_track_texts(const std::map<std::string, std::string>& texts);
// Every file name track_file_texts may give.
const std::vector<std::string>& track_file_names();
// Writes the files as folder `dir`, replacing it whole (core/io_plan.h StagedFolder): a failure
// leaves `dir` as it was. The texts are first read back with the importer's readers.
void write_track(const TrackInputs& track, const std::string& dir);

}  // namespace di::demo

// Demonstrations from pose tracks: BOP-format 6D poses of the objects per video frame (bop.h), the
// object map, the gripper log and optional action labels (track_files.h) in; a demonstration@1
// out, whose logical states do not flicker under tracking noise.
//
// The pipeline, in order:
//   1. World poses: every detection's model-to-camera pose times the frame's camera pose
//      (scene_camera.json's cam_R_w2c / cam_t_w2c, else objects.json's camera_in_base after the
//      setting's robot base).
//   2. Association (track_association.h): instances of one obj_id follow their detections by pose
//      continuity; a held one follows the hand.
//   3. Gaps: a missing detection is interpolated (position linearly, rotation by slerp) when the
//      gap is at most max_gap frames; a longer gap is an InputError naming object and frames.
//   4. Holding: a grasp is a run of frames in which the gripper is closed on an object's width
//      (with hysteresis: it closes at the width band and opens at the band plus gripper_margin)
//      while that object is lifted with the hand (the mean of 3 frames moves more than `lift`
//      from where it was);
//      with joints in the gripper log it must also be at the tool centre point. Without a gripper
//      log (a human demonstration seen by a camera), from the objects' motion alone: a run of
//      frames in which an object is off its support (its bottom `lifted` above the surface under
//      it, until it is back within `set_down`) and moves more than `lift`; two objects off their
//      supports at once are ambiguous. A track may end right after the release: there the object
//      is let go at the first of the final frames in which it is seen within `lifted` of a
//      support (the others where they came to rest); not seen after it, it stays held.
//      Then each gap is filled again by what the object did: at rest it stays where it was seen
//      last (or first) in that rest, in the hand it moves with the hand (with joints).
//   5. Smoothing: each object's pose is averaged over a window centred on the frame, at most
//      rest_window frames to a side while the object is not held, never across its own grasp or
//      release; then every object at rest within `settle` of the surface under it is set down
//      upright on it, and one not seen once in its rest (lost right after a release) is set down
//      straight below where it was last seen. A held object is averaged in the tool centre point
//      frame over the rest window (it does not move in the hand) when the gripper log has joints,
//      else in the world over smooth_window frames.
//   6. The demonstration: smoothed poses, properties, gripper, joints (zero without a joint log),
//      what the hand holds in every frame, and the hysteresis margins of the classifiers.
//   7. Segments: from actions.json when given, else by automatic segmentation
//      (track_segmentation.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "demo/bop.h"
#include "demo/demonstration.h"
#include "demo/track_files.h"
#include "demo/track_segmentation.h"
#include "tamp/vocabulary.h"

namespace di::demo {

struct TrackImportOptions {
  int max_gap = 10;               // frames an object may go undetected (interpolated)
  int smooth_window = 2;          // half-width of the pose window while held
  int rest_window = 15;           // half-width of the pose window while not held
  double gate = 0.05;             // m: a detection farther from every prediction is not matched
  double max_jump = 0.3;          // m: how far an unmatched instance may have moved (second pass)
  double ambiguity = 0.01;        // m: two candidates closer than this in distance are ambiguous
  double lift = 0.03;             // m: a held object moves at least this far with the hand
  double gripper_margin = 0.002;  // m: hysteresis of the gripper's closed-on-object band
  double tcp_distance = 0.05;     // m: a held object's centre is this close to the tcp (joints)
  // Without a gripper log: an object is held from when its bottom is `lifted` above the surface
  // under it (means of 3 frames) until it is back within `set_down` of one.
  double lifted = 0.02;
  double set_down = 0.01;
  // An object at rest within this of the surface under it is set down upright on it after
  // smoothing (demo/support.h settle): how high it is then does not depend on how many frames of
  // the rest the averaging had (a track that ends right after a release has one or two).
  double settle = 0.02;
  tamp::Slack hysteresis{0.0015, 0.035, 0.05};  // classifier margins (1.5 mm, 2 degrees, 5 %)
};

// What the import noticed without failing: associations it could not make (the detection was
// left out and the frame interpolated), detections matching no instance.
struct TrackWarning {
  int frame = 0;  // im_id
  std::string message;
};

struct TrackImportReport {
  int frames = 0;
  int detections = 0;
  int interpolated = 0;  // object-frames filled in
  int grasps = 0;
  std::vector<TrackWarning> warnings;
  Segmentation segmentation;  // empty when the actions came from actions.json
  bool labelled = false;      // actions.json was given
};

struct TrackImportResult {
  Demonstration demonstration;
  TrackImportReport report;
};

// Inputs already read; `*_source` name them in errors.
struct TrackInputs {
  std::vector<bop::GtFrame> poses;
  std::string poses_source = "scene_gt.json";
  std::map<int, bop::CameraFrame> cameras;
  std::string cameras_source = "scene_camera.json";
  TrackObjects objects;
  std::string objects_source = "objects.json";
  std::optional<std::vector<GripperSample>> gripper;
  std::string gripper_source = "gripper.csv";
  std::optional<std::vector<ActionSegment>> actions;  // frames as im_ids
  std::string actions_source = "actions.json";
};

// Throws InputError for bad input (naming the file and the frame). Segments the automatic
// segmentation cannot explain are in report.segmentation.problems, not in the demonstration's
// actions; the caller decides whether that is acceptable. The logical states and the automatic
// segmentation's labels are those of `vocabulary`.
TrackImportResult import_track(const tamp::Vocabulary& vocabulary, const TrackInputs& inputs,
                               const TrackImportOptions& options = {});

// Reads the files (gripper and actions optional: empty paths).
TrackInputs read_track_inputs(const std::string& poses, const std::string& camera,
                              const std::string& objects, const std::string& gripper,
                              const std::string& actions);

Json to_json(const TrackImportReport& report);

// The world-from-camera pose of frame `im_id`: scene_camera.json's cam_R_w2c / cam_t_w2c, else
// objects.json's camera_in_base after the setting's robot base. Throws InputError naming the file
// and the frame when there is neither.
world::Pose camera_in_world(const TrackInputs& inputs, int im_id);

// Which detection each of several identical instances is: order[t] is the index into `poses` of
// instance t. With `hints` (one position per instance, world), the assignment of smallest total
// distance (exact up to 7 instances, greedy beyond); without, in the order of x, then y, then z.
std::vector<std::size_t> assign_instances(const std::vector<world::Pose>& poses,
                                          const std::vector<Eigen::Vector3d>* hints);

}  // namespace di::demo

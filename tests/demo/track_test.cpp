#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "core/error.h"
#include "core/files.h"
#include "demo/bop.h"
#include "demo/demonstration.h"
#include "demo/track_export.h"
#include "demo/track_import.h"
#include "demo/track_segmentation.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"
#include "tests/support/json_mutations.h"

namespace di::demo {
namespace {

const tamp::Vocabulary& vocabulary() {
  return tamp::Vocabulary::standard();
}

Demonstration record(tamp::TampProblem problem, std::uint64_t seed) {
  tamp::SolveOptions o;
  o.seed = seed;
  o.keep_trajectory = true;
  const tamp::SolveResult r = tamp::solve(tasks::oracle_domain(problem.task), problem, o);
  EXPECT_TRUE(r.success) << problem.name << ": " << r.reason;
  return record_demonstration(problem, r, world::Robot::panda());
}

Demonstration record(const std::string& task, int n, std::uint64_t seed) {
  return record(tasks::generate(task, n, seed), seed);
}

std::vector<std::pair<std::string, std::vector<std::string>>> sequence(
    const std::vector<ActionSegment>& actions) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  for (const ActionSegment& a : actions)
    out.emplace_back(a.action, a.args);
  return out;
}

std::string temp_dir(const std::string& name) {
  const auto p = std::filesystem::path(DI_BINARY_DIR) / ("track_test_" + name);
  std::filesystem::remove_all(p);
  return p.string();
}

// Through the files: export, write, read back, import.
TrackImportResult through_files(const Demonstration& d, const TrackExportOptions& e,
                                const std::string& name) {
  const std::string dir = temp_dir(name);
  write_track(export_track(d, e), dir);
  auto path = [&](const char* f) { return (std::filesystem::path(dir) / f).string(); };
  const std::string actions = e.with_actions ? path("actions.json") : "";
  TrackImportResult r =
      import_track(tamp::Vocabulary::standard(),
                   read_track_inputs(path("scene_gt.json"), path("scene_camera.json"),
                                     path("objects.json"), path("gripper.csv"), actions));
  std::filesystem::remove_all(dir);
  return r;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

// record -> export-track (no noise) -> import-track: the same logical trajectory, with the
// recorded labels and with the automatic segmentation.
TEST_P(RoundTrip, GivesTheSameLogicalTrajectory) {
  const std::string task = GetParam();
  const Demonstration d = record(task, 3, 0);
  const LogicalTrajectory clean = logical_trajectory(vocabulary(), d);
  TrackExportOptions labelled;
  labelled.with_actions = true;
  const TrackImportResult with = through_files(d, labelled, task + "-labelled");
  EXPECT_TRUE(with.report.warnings.empty());
  EXPECT_EQ(with.demonstration.actions, d.actions);
  EXPECT_EQ(logical_trajectory(vocabulary(), with.demonstration), clean);

  const TrackImportResult automatic = through_files(d, {}, task + "-auto");
  EXPECT_TRUE(automatic.report.segmentation.ok())
      << fmt::format("{}", fmt::join(automatic.report.segmentation.problems, "\n"));
  EXPECT_EQ(sequence(automatic.demonstration.actions), sequence(d.actions));
  EXPECT_EQ(logical_trajectory(vocabulary(), automatic.demonstration), clean);
}

INSTANTIATE_TEST_SUITE_P(BasicTasks, RoundTrip,
                         ::testing::Values("stacking", "unstacking", "sorting", "washing",
                                           "grilling", "cooking", "table-cleaning", "painting",
                                           "hanoi"),
                         [](const auto& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

// Identical blocks are one model: one obj_id, listed in a shuffled order in every frame.
TEST(Track, IdenticalBlocksImportToTheSameTrajectory) {
  tamp::TampProblem p = tasks::generate("stacking", 4, 2);
  for (world::Body& b : p.scene.bodies) {
    const double z = b.pose.translation().z() - b.extents.z() / 2;
    b.extents = {0.044, 0.044, 0.044};
    b.pose.translation().z() = z + 0.022;
  }
  const Demonstration d = record(p, 2);
  TrackExportOptions e;
  e.seed = 5;
  const TrackInputs t = export_track(d, e);
  for (const TrackObject& o : t.objects.objects) {
    if (!o.object.fixture) {
      EXPECT_EQ(o.obj_id, 1) << o.object.name;
    }
  }
  // Shuffled: not every frame lists the instances in the same order.
  int reordered = 0;
  for (const bop::GtFrame& f : t.poses)
    reordered += f.detections.front().model_to_camera.isApprox(
                     t.poses.front().detections.front().model_to_camera, 1e-9)
                     ? 0
                     : 1;
  EXPECT_GT(reordered, 0);
  const TrackImportResult r = import_track(vocabulary(), parse_track_texts(track_file_texts(t)));
  EXPECT_TRUE(r.report.segmentation.ok());
  EXPECT_EQ(sequence(r.demonstration.actions), sequence(d.actions));
  EXPECT_EQ(logical_trajectory(vocabulary(), r.demonstration), logical_trajectory(vocabulary(), d));

  // Without the "at" hints, instances are named in order of x then y: the trajectory is the same
  // up to the names, so the action sequence has the same shape.
  TrackInputs unnamed = t;
  for (TrackObject& o : unnamed.objects.objects)
    o.at.reset();
  const TrackImportResult u = import_track(vocabulary(), unnamed);
  EXPECT_TRUE(u.report.segmentation.ok());
  ASSERT_EQ(u.demonstration.actions.size(), d.actions.size());
  for (std::size_t i = 0; i < d.actions.size(); ++i)
    EXPECT_EQ(u.demonstration.actions[i].action, d.actions[i].action);
}

// The camera pose in objects.json instead of scene_camera.json, sizes from models_info.json,
// no joints in the gripper log: the same trajectory.
TEST(Track, OtherWaysOfGivingTheCameraAndTheSizes) {
  const Demonstration d = record("unstacking", 3, 1);
  TrackExportOptions e;
  e.camera_in_objects = true;
  e.joints = false;
  TrackInputs t = export_track(d, e);
  for (const auto& [id, cam] : t.cameras)
    EXPECT_FALSE(cam.world_to_camera.has_value());
  ASSERT_TRUE(t.objects.camera_in_base.has_value());
  Json models = Json::object();
  Json objects = track_objects_to_json(t.objects);
  for (Json& o : objects["objects"]) {
    if (o.value("fixture", false))
      continue;
    models[std::to_string(o["obj_id"].get<int>())] = {
        {"diameter", 80.0},
        {"size_x", o["size"][0].get<double>() * 1000},
        {"size_y", o["size"][1].get<double>() * 1000},
        {"size_z", o["size"][2].get<double>() * 1000}};
    o.erase("size");
  }
  t.objects = track_objects_from_json(objects, "objects.json",
                                      bop::read_models_info(models, "models_info.json"));
  const TrackImportResult r = import_track(vocabulary(), t);
  EXPECT_TRUE(r.report.segmentation.ok());
  EXPECT_EQ(sequence(r.demonstration.actions), sequence(d.actions));
  EXPECT_EQ(logical_trajectory(vocabulary(), r.demonstration), logical_trajectory(vocabulary(), d));
}

// Noise, drops and gaps: the segmentation still finds the demonstrated sequence.
TEST(Track, NoisyTracksSegmentLikeTheRecording) {
  for (const char* task : {"stacking", "washing", "hanoi"}) {
    const Demonstration d = record(task, 3, 1);
    // As a tracker's video: 30 frames per second, a second before and after.
    TrackExportOptions e;
    e.noise_mm = 5;
    e.noise_deg = 2;
    e.drop = 0.05;
    e.seed = 3;
    e.fps = 30;
    e.pad_s = 1;
    const TrackImportResult r = import_track(vocabulary(), export_track(d, e));
    EXPECT_TRUE(r.report.segmentation.ok())
        << task << fmt::format(": {}", fmt::join(r.report.segmentation.problems, "\n"));
    EXPECT_EQ(sequence(r.demonstration.actions), sequence(d.actions)) << task;
    EXPECT_GT(r.report.interpolated, 0) << task;
  }
}

// --- hand-written BOP files -----------------------------------------------------------------

// One block at rest on the table, seen from two camera poses given as cam_R_w2c / cam_t_w2c.
struct HandWritten {
  Json scene_gt, scene_camera, objects;
  std::string gripper = "time,width\n0,0.08\n0.1,0.08\n";

  HandWritten() {
    // Frame 0: camera straight above the block; frame 1: the camera moved 0.1 m along x and
    // turned a quarter turn about its z axis; the block stays where it is in the world.
    // World block centre (0.4, 0.1, 0.02); table top at z = 0.
    // Frame 0: R_w2c = diag(1, -1, -1) (z down), t_w2c = -R c with c = (0.4, 0, 1.0).
    //   p_c = R p_w + t = (0.4, -0.1, -0.02) + (-0.4, 0, 1.0) = (0, -0.1, 0.98).
    // Frame 1: R_w2c = Rz(90)_c * diag(1, -1, -1) = [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
    //   c = (0.5, 0, 1.0): t = -R c = (0, -0.5, 1.0); p_c = (0.1, 0.4, -0.02) + t = (0.1, -0.1,
    //   0.98). R_m2c = R_w2c for a block aligned with the world.
    scene_gt = Json::parse(R"({
      "0": [{"obj_id": 7, "cam_R_m2c": [1, 0, 0, 0, -1, 0, 0, 0, -1], "cam_t_m2c": [0, -100, 980]}],
      "1": [{"obj_id": 7, "cam_R_m2c": [0, 1, 0, 1, 0, 0, 0, 0, -1], "cam_t_m2c": [100, -100, 980]}]
    })");
    scene_camera = Json::parse(R"({
      "0": {"cam_K": [600, 0, 320, 0, 600, 240, 0, 0, 1], "depth_scale": 1.0,
            "cam_R_w2c": [1, 0, 0, 0, -1, 0, 0, 0, -1], "cam_t_w2c": [-400, 0, 1000]},
      "1": {"cam_K": [600, 0, 320, 0, 600, 240, 0, 0, 1], "depth_scale": 1.0,
            "cam_R_w2c": [0, 1, 0, 1, 0, 0, 0, 0, -1], "cam_t_w2c": [0, -500, 1000]}
    })");
    Json setting = Json::parse(R"({"format": "domain-infer/scene@1", "fixtures": [], "bodies": [],
                                   "robot": {"joints": [0, 0, 0, 0, 0, 0, 0], "gripper": 0.08}})");
    objects = {{"format", "domain-infer/track-objects@1"},
               {"fps", 10},
               {"setting", setting},
               {"objects",
                {{{"obj_id", 7},
                  {"name", "cube"},
                  {"type", "block"},
                  {"shape", "box"},
                  {"size", {0.04, 0.04, 0.04}}}}}};
  }

  TrackInputs inputs() const {
    TrackInputs in;
    in.poses = bop::read_scene_gt(scene_gt, "scene_gt.json");
    in.cameras = bop::read_scene_camera(scene_camera, "scene_camera.json");
    in.objects = track_objects_from_json(objects, "objects.json");
    in.gripper = parse_gripper_csv(gripper, "gripper.csv");
    return in;
  }
};

TEST(Track, HandWrittenFilesGiveTheExpectedPosesAndAtoms) {
  const HandWritten h;
  TrackImportOptions o;
  o.rest_window = 0;  // each frame's own pose
  const TrackImportResult r = import_track(vocabulary(), h.inputs(), o);
  const Demonstration& d = r.demonstration;
  ASSERT_EQ(d.frames.size(), 2u);
  for (const Frame& f : d.frames) {
    EXPECT_TRUE(f.poses[0].translation().isApprox(Eigen::Vector3d(0.4, 0.1, 0.02), 1e-9))
        << f.poses[0].translation().transpose();
    EXPECT_TRUE(f.poses[0].linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
    EXPECT_EQ(f.held, -1);
  }
  EXPECT_DOUBLE_EQ(d.frames[1].time, 0.1);
  const StateSequence states = logical_states(vocabulary(), d, world::Robot::panda());
  const LogicalState expected = {{"clear", {"cube"}},
                                 {"hand-empty", {}},
                                 {"on-table", {"cube"}},
                                 {"upright", {"cube"}},
                                 {"clean", {"cube"}}};
  EXPECT_EQ(states.at(0), expected);
  EXPECT_EQ(states.at(1), expected);
  EXPECT_TRUE(d.actions.empty());
  EXPECT_TRUE(r.report.segmentation.ok());

  // The same with the camera in objects.json: the camera of frame 0, in the robot base frame.
  HandWritten fixed = h;
  for (auto& [id, cam] : fixed.scene_camera.items()) {
    cam.erase("cam_R_w2c");
    cam.erase("cam_t_w2c");
  }
  fixed.scene_gt["1"] = fixed.scene_gt["0"];
  fixed.objects["camera_in_base"] = {{"position", {0.4, 0.0, 1.0}},
                                     {"quaternion", {1.0, 0.0, 0.0, 0.0}}};
  const TrackImportResult f = import_track(vocabulary(), fixed.inputs(), o);
  EXPECT_TRUE(f.demonstration.frames[1].poses[0].translation().isApprox(
      Eigen::Vector3d(0.4, 0.1, 0.02), 1e-9));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Track, BadInputGetsAClearError) {
  const HandWritten good;
  EXPECT_EQ(error_of([&] { import_track(vocabulary(), good.inputs()); }), "");
  struct Case {
    std::string expected;
    std::function<void(HandWritten&)> damage;
  };
  const std::vector<Case> cases = {
      {"scene_gt.json: cube (obj_id 7) is never detected",
       [](HandWritten& h) {
         h.scene_gt["0"] = Json::array();
         h.scene_gt["1"] = Json::array();
       }},
      {"scene_gt.json: frame 1, pose 0 (obj_id 7): cam_R_m2c: not a rotation matrix",
       [](HandWritten& h) { h.scene_gt["1"][0]["cam_R_m2c"][0] = 2.0; }},
      {"scene_gt.json: frame 1, pose 0 (obj_id 7): cam_R_m2c: not a rotation matrix (a "
       "reflection",
       [](HandWritten& h) { h.scene_gt["1"][0]["cam_R_m2c"] = {0, 1, 0, 1, 0, 0, 0, 0, 1}; }},
      {"scene_gt.json: frame 1, pose 0 (obj_id 7): cam_t_m2c: expected an array of 3 numbers",
       [](HandWritten& h) {
         h.scene_gt["1"][0]["cam_t_m2c"] = {1, 2};
       }},
      {"scene_gt.json: frame 1: obj_id 3 is not in objects.json",
       [](HandWritten& h) { h.scene_gt["1"][0]["obj_id"] = 3; }},
      {"scene_gt.json: frame 1: 2 poses of obj_id 7, but objects.json declares 1",
       [](HandWritten& h) { h.scene_gt["1"].push_back(h.scene_gt["1"][0]); }},
      {"scene_gt.json: key 'x1' is not an id",
       [](HandWritten& h) { h.scene_gt["x1"] = Json::array(); }},
      {"scene_camera.json: no camera for frame 1",
       [](HandWritten& h) { h.scene_camera.erase("1"); }},
      {"scene_camera.json: frame 0 has no cam_R_w2c / cam_t_w2c, and objects.json gives no "
       "camera_in_base",
       [](HandWritten& h) {
         h.scene_camera["0"].erase("cam_R_w2c");
         h.scene_camera["0"].erase("cam_t_w2c");
       }},
      {"gripper.csv: the log covers 0 s to 0.05 s, but frame 1 is at 0.1 s",
       [](HandWritten& h) { h.gripper = "time,width\n0,0.08\n0.05,0.08\n"; }},
      {"gripper.csv:3: width: 'wide' is not a finite number",
       [](HandWritten& h) { h.gripper = "time,width\n0,0.08\n0.1,wide\n"; }},
      // Accepted once, then refused by every reader of the demonstration (issue 22): a translation
      // of 1e308 mm (averaged into neighbouring frames) and joints beyond the arm's limits.
      {"scene_gt.json: frame 1, pose 0 (obj_id 7): cam_t_m2c: translation (1e+308, 0, 0) mm is "
       "beyond 1000 m",
       [](HandWritten& h) {
         h.scene_gt["1"][0]["cam_t_m2c"] = {1e308, 0, 0};
       }},
      {"scene_camera.json: frame 0: cam_t_w2c: translation",
       [](HandWritten& h) {
         h.scene_camera["0"]["cam_t_w2c"] = {0, -2e6, 0};
       }},
      {"gripper.csv: the sample at 0.1 s: joint 1 (panda_joint1) is 100 rad, outside the limits",
       [](HandWritten& h) {
         h.gripper =
             "time,width,j1,j2,j3,j4,j5,j6,j7\n0,0.08,0,-0.78,0,-2.35,0,1.57,0.78\n"
             "0.1,0.08,100,-0.78,0,-2.35,0,1.57,0.78\n";
       }},
      {"objects.json: objects[0].type: 'unicorn' is not a type of the vocabulary",
       [](HandWritten& h) { h.objects["objects"][0]["type"] = "unicorn"; }},
      {"objects.json: objects[0]: no size: give \"size\" or a models_info entry for obj_id 7",
       [](HandWritten& h) { h.objects["objects"][0].erase("size"); }},
  };
  for (const Case& c : cases) {
    HandWritten h = good;
    c.damage(h);
    const std::string e = error_of([&] { import_track(vocabulary(), h.inputs()); });
    EXPECT_NE(e.find(c.expected), std::string::npos)
        << "expected: " << c.expected << "\ngot: " << e;
  }
}

// Every field of every pose-track file is read through the checked readers: a value of any other
// kind anywhere (or a member removed) is an InputError naming the file, never a library exception.
TEST(Track, AValueOfAnyKindInAnyTrackFileIsAnInputError) {
  using di::testing::expect_only_input_errors;
  HandWritten h;
  // The optional fields too, so that each is mutated.
  h.objects["task"] = "stacking";
  h.objects["camera_in_base"] = {{"position", {0.4, 0.0, 1.0}},
                                 {"quaternion", {1.0, 0.0, 0.0, 0.0}}};
  h.objects["objects"][0]["at"] = {0.4, 0.1, 0.02};
  h.objects["objects"][0]["fixture"] = false;
  h.objects["objects"][0]["properties"] = {{"dirt", 0.5}, {"heat", {{0, 0.1}, {1, 0.9}}}};
  ASSERT_NO_THROW(track_objects_from_json(h.objects, "objects.json"));
  EXPECT_GT(expect_only_input_errors(
                h.objects,
                [](const Json& j, const std::string& s) { return track_objects_from_json(j, s); }),
            100);
  EXPECT_GT(
      expect_only_input_errors(
          h.scene_gt, [](const Json& j, const std::string& s) { return bop::read_scene_gt(j, s); }),
      100);
  // The streamed reader of the same text, whose errors must name the file as well.
  EXPECT_GT(expect_only_input_errors(h.scene_gt,
                                     [](const Json& j, const std::string& s) {
                                       return bop::read_scene_gt_text(j.dump(), s);
                                     }),
            100);
  EXPECT_GT(expect_only_input_errors(
                h.scene_camera,
                [](const Json& j, const std::string& s) { return bop::read_scene_camera(j, s); }),
            100);
  const Json models_info =
      Json::parse(R"({"7": {"size_x": 40, "size_y": 40, "size_z": 40, "diameter": 69.3}})");
  ASSERT_NO_THROW(bop::read_models_info(models_info, "models_info.json"));
  EXPECT_GT(expect_only_input_errors(
                models_info,
                [](const Json& j, const std::string& s) { return bop::read_models_info(j, s); }),
            20);
  const Json actions = Json::parse(R"({"format": "domain-infer/track-actions@1", "actions": [
      {"name": "pick", "args": ["cube"], "first": 0, "last": 1}]})");
  ASSERT_NO_THROW(track_actions_from_json(actions, "actions.json"));
  EXPECT_GT(expect_only_input_errors(
                actions,
                [](const Json& j, const std::string& s) { return track_actions_from_json(j, s); }),
            40);
}

// gripper.csv: a cell of any other kind, a missing or extra cell, is an error naming the file and
// the line.
TEST(Track, AnyBadCellOfTheGripperLogNamesItsLine) {
  const std::string good =
      "time,width,j1,j2,j3,j4,j5,j6,j7\n0,0.08,0,0,0,0,0,0,0\n0.1,0.08,0,0,0,0,0,0,0\n";
  ASSERT_EQ(parse_gripper_csv(good, "gripper.csv").size(), 2u);
  for (const std::string bad : {"x", "", "nan", "inf", "1e999", "0x1", "1,2", "true", "-"}) {
    for (int cell = 0; cell < 9; ++cell) {
      std::string text = "time,width,j1,j2,j3,j4,j5,j6,j7\n0,0.08,0,0,0,0,0,0,0\n";
      std::vector<std::string> cells(9, "0.2");
      cells[1] = "0.08";
      cells[static_cast<std::size_t>(cell)] = bad;
      text += fmt::format("{}\n", fmt::join(cells, ","));
      const std::string e = error_of([&] { parse_gripper_csv(text, "gripper.csv"); });
      EXPECT_NE(e.find("gripper.csv:3"), std::string::npos) << bad << " at " << cell << ": " << e;
    }
  }
}

// Two identical blocks and, in frame 1, one pose halfway between them: which block it is cannot be
// told, so the pose is left out (and the frame interpolated), with a warning naming the frame.
TEST(Track, AnAmbiguousAssociationIsReportedWithItsFrame) {
  HandWritten h;
  const Json identity = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  auto pose = [&](double y_mm) {
    return Json{{"obj_id", 1}, {"cam_R_m2c", identity}, {"cam_t_m2c", {400, y_mm, 20}}};
  };
  h.scene_gt = {{"0", {pose(100), pose(160)}}, {"1", {pose(130)}}, {"2", {pose(160), pose(100)}}};
  h.scene_camera = Json::object();
  for (const char* k : {"0", "1", "2"}) {
    h.scene_camera[k] = {{"cam_K", {600, 0, 320, 0, 600, 240, 0, 0, 1}},
                         {"cam_R_w2c", identity},
                         {"cam_t_w2c", {0, 0, 0}}};
  }
  h.gripper = "time,width\n0,0.08\n0.2,0.08\n";
  Json block = h.objects["objects"][0];
  block["obj_id"] = 1;
  Json a = block, b = block;
  a["name"] = "a";
  a["at"] = {0.4, 0.1, 0.02};
  b["name"] = "b";
  b["at"] = {0.4, 0.16, 0.02};
  h.objects["objects"] = {a, b};
  const TrackImportResult r = import_track(vocabulary(), h.inputs());
  ASSERT_EQ(r.report.warnings.size(), 1u);
  EXPECT_EQ(r.report.warnings[0].frame, 1);
  EXPECT_NE(r.report.warnings[0].message.find(
                "scene_gt.json: frame 1: the pose of obj_id 1 at (0.400, 0.130, 0.020) could be a "
                "or b; left out"),
            std::string::npos)
      << r.report.warnings[0].message;
  EXPECT_EQ(r.report.interpolated, 2);
  // Named by "at" in frame 0, kept apart in frame 2 whatever the order of the list.
  const Demonstration& d = r.demonstration;
  EXPECT_NEAR(d.frames[2].poses[0].translation().y(), 0.1, 1e-9);
  EXPECT_NEAR(d.frames[2].poses[1].translation().y(), 0.16, 1e-9);
}

TEST(Track, GapsAreInterpolatedUpToTheLimitAndRefusedBeyond) {
  const Demonstration d = record("stacking", 2, 0);
  TrackInputs t = export_track(d);
  // b1 (the second movable object, obj_id 2) is missing from frames 3 to 7.
  auto remove = [&](TrackInputs& in, int from, int to) {
    for (bop::GtFrame& f : in.poses) {
      if (f.id < from || f.id > to)
        continue;
      std::erase_if(f.detections, [](const bop::Detection& x) { return x.obj_id == 2; });
    }
  };
  TrackInputs short_gap = t;
  remove(short_gap, 3, 7);
  const TrackImportResult ok = import_track(vocabulary(), short_gap);
  EXPECT_TRUE(ok.report.segmentation.ok())
      << fmt::format("{}", fmt::join(ok.report.segmentation.problems, "\n"));
  EXPECT_EQ(ok.report.interpolated, 5);
  EXPECT_EQ(sequence(ok.demonstration.actions), sequence(d.actions));
  TrackInputs long_gap = t;
  remove(long_gap, 3, 14);
  EXPECT_EQ(error_of([&] { import_track(vocabulary(), long_gap); }),
            "scene_gt.json: b1 (obj_id 2) is missing from frame 3 to frame 14 (12 frames; at most "
            "10 are interpolated)");
  // Whole frames missing from scene_gt.json.
  TrackInputs no_frames = t;
  no_frames.poses.erase(no_frames.poses.begin() + 2, no_frames.poses.begin() + 14);
  EXPECT_EQ(error_of([&] { import_track(vocabulary(), no_frames); }),
            "scene_gt.json: frames 2 to 13 are missing (12 frames; at most 10 are interpolated)");
}

TEST(Track, LabelledActionsAreChecked) {
  const Demonstration d = record("stacking", 2, 0);
  TrackExportOptions e;
  e.with_actions = true;
  TrackInputs t = export_track(d, e);
  (*t.actions)[0].action = "fly";
  EXPECT_NE(error_of([&] {
              import_track(vocabulary(), t);
            }).find("actions.json: actions[0].name: unknown action"),
            std::string::npos);
  t = export_track(d, e);
  (*t.actions)[1].last = 10000;
  EXPECT_NE(
      error_of([&] { import_track(vocabulary(), t); }).find("actions.json: actions[1]: segment"),
      std::string::npos);
}

// --- hysteresis -------------------------------------------------------------------------------

TEST(Hysteresis, AJitteringPoseDoesNotFlicker) {
  // A block whose bottom jitters around the on-table tolerance (6 mm): plain states flicker,
  // filtered ones keep the last settled value.
  Demonstration d;
  d.setting = world::make_empty_scene(world::Robot::panda().home());
  d.objects.push_back({"b", "block", false, "box", {0.04, 0.04, 0.04}});
  const double heights[] = {0.0, 0.0058, 0.0062, 0.0059, 0.0063, 0.0061, 0.012, 0.0085, 0.0061};
  for (const double h : heights) {
    Frame f;
    f.time = d.frames.size() * 0.1;
    f.poses.push_back(world::make_pose(0.4, 0.0, 0.02 + h));
    f.properties.emplace_back();
    f.held = -1;
    d.frames.push_back(f);
  }
  const std::vector<std::string> only = {"on-table"};
  auto on_table = [&](const StateSequence& s) {
    std::vector<bool> out;
    for (int k = 0; k < s.frames(); ++k)
      out.push_back(s.at(k).contains({"on-table", {"b"}}));
    return out;
  };
  const std::vector<bool> plain =
      on_table(logical_states(vocabulary(), d, world::Robot::panda(), only));
  EXPECT_EQ(plain, (std::vector<bool>{1, 1, 0, 1, 0, 0, 0, 0, 0}));
  d.hysteresis = tamp::Slack{0.003, 0.0, 0.0};
  const std::vector<bool> filtered =
      on_table(logical_states(vocabulary(), d, world::Robot::panda(), only));
  // True until the bottom is 9 mm up; then false until it is back within 3 mm.
  EXPECT_EQ(filtered, (std::vector<bool>{1, 1, 1, 1, 1, 1, 0, 0, 0}));
}

TEST(Hysteresis, StepKeepsWhatTheLenientClassifiersStillAccept) {
  const NamedAtom a{"on", {"x", "y"}}, b{"clear", {"x"}}, c{"hot", {"x"}};
  EXPECT_EQ(hysteresis_step({a, b}, {c}, {a, c}), (LogicalState{a, c}));
}

TEST(Hysteresis, RoundTripsThroughTheFile) {
  const Demonstration d = record("stacking", 2, 0);
  TrackImportResult r = import_track(vocabulary(), export_track(d));
  const std::string path = std::string(DI_BINARY_DIR) + "/track_test_hysteresis.json";
  save_demonstration(r.demonstration, path);
  const Demonstration back = load_demonstration(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(back.hysteresis.has_value());
  EXPECT_EQ(*back.hysteresis, *r.demonstration.hysteresis);
  for (std::size_t k = 0; k < back.frames.size(); ++k)
    EXPECT_EQ(back.frames[k].held, r.demonstration.frames[k].held) << k;
  EXPECT_EQ(logical_trajectory(vocabulary(), back),
            logical_trajectory(vocabulary(), r.demonstration));
}

// --- segmentation -----------------------------------------------------------------------------

TEST(Segmentation, LabelsByTheImagesTheSegmentsMatch) {
  // Sorting: a block released in a zone on the table is put-in (two arguments beat one).
  const Demonstration sorting = record("sorting", 2, 0);
  const TrackImportResult s = import_track(vocabulary(), export_track(sorting));
  ASSERT_TRUE(s.report.segmentation.ok());
  for (const Segment& seg : s.report.segmentation.segments) {
    if (seg.kind == EventKind::kRelease) {
      EXPECT_EQ(seg.candidates.front().action, "put-in");
    }
  }
  // Hanoi: a disc's grasp and release are one move.
  const Demonstration hanoi = record("hanoi", 2, 0);
  const TrackImportResult h = import_track(vocabulary(), export_track(hanoi));
  ASSERT_TRUE(h.report.segmentation.ok());
  for (const Segment& seg : h.report.segmentation.segments)
    EXPECT_EQ(seg.kind, EventKind::kTransfer);
}

TEST(Segmentation, ReportsWhatItCannotExplain) {
  // Dirt that falls while the food is on the table, not in the sink: no action explains it.
  Demonstration d = record("painting", 2, 0);
  TrackInputs t = export_track(d);
  for (TrackObject& o : t.objects.objects) {
    if (o.object.fixture)
      continue;
    o.properties.erase("paint");
  }
  t.objects.objects[0].properties["dirt"] = {{0, 0.8}, {4, 0.0}};
  const TrackImportResult r = import_track(vocabulary(), t);
  ASSERT_FALSE(r.report.segmentation.ok());
  EXPECT_NE(r.report.segmentation.problems.front().find("the effect of b0 at frame 4 matches no "
                                                        "action of the vocabulary"),
            std::string::npos)
      << r.report.segmentation.problems.front();
  // The touches that changed nothing any more are reported too, never labelled.
  EXPECT_LT(r.demonstration.actions.size(), d.actions.size());
}

}  // namespace
}  // namespace di::demo

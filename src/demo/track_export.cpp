#include "demo/track_export.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/input_limits.h"
#include "core/io_plan.h"
#include "core/rng.h"
#include "demo/bop.h"
#include "world/robot.h"

namespace di::demo {

namespace {

using world::Pose;

// The camera in the world: 1.1 m in front of the table (on the far side from the robot), 0.5 m
// above it, looking at the middle of the workspace; OpenCV axes (z forward, y down).
Pose camera_pose(const world::Scene& setting) {
  const Eigen::Vector3d target = setting.table.pose.translation() + Eigen::Vector3d(0.05, 0, 0.05);
  const Eigen::Vector3d eye = target + Eigen::Vector3d(1.0, 0.0, 0.45);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Pose p = Pose::Identity();
  p.linear().col(0) = x;
  p.linear().col(1) = y;
  p.linear().col(2) = z;
  p.translation() = eye;
  return p;
}

Eigen::Matrix3d intrinsics() {
  Eigen::Matrix3d k;
  k << 600.0, 0.0, 320.0, 0.0, 600.0, 240.0, 0.0, 0.0, 1.0;
  return k;
}

bool same_model(const DemoObject& a, const DemoObject& b) {
  return a.type == b.type && a.shape == b.shape && a.size.isApprox(b.size, 1e-9);
}

}  // namespace

Demonstration resampled(const Demonstration& d, int factor, const world::Robot& robot) {
  if (factor <= 1 || d.frames.size() < 2)
    return d;
  Demonstration out = d;
  out.frames.clear();
  const double dt = (d.frames[1].time - d.frames[0].time) / factor;
  std::vector<int> held(d.frames.size(), -1);
  for (std::size_t k = 0; k < d.frames.size(); ++k) {
    const world::Scene s = scene_at(d, static_cast<int>(k), robot);
    held[k] = s.robot.attached ? s.robot.attached->body : -1;
  }
  for (std::size_t k = 0; k < d.frames.size(); ++k) {
    const Frame& a = d.frames[k];
    if (k + 1 == d.frames.size()) {
      out.frames.push_back(a);
      out.frames.back().time = d.frames[0].time + static_cast<double>(out.frames.size() - 1) * dt;
      break;
    }
    const Frame& b = d.frames[k + 1];
    for (int step = 0; step < factor; ++step) {
      const double u = static_cast<double>(step) / factor;
      Frame f = a;
      f.time = d.frames[0].time + static_cast<double>(out.frames.size()) * dt;
      f.joints = (1 - u) * a.joints + u * b.joints;
      const int h = held[k];
      if (h >= 0 && held[k + 1] == h) {
        const auto i = static_cast<std::size_t>(h);
        f.poses[i].translation() =
            (1 - u) * a.poses[i].translation() + u * b.poses[i].translation();
        f.poses[i].linear() = Eigen::Quaterniond(a.poses[i].linear())
                                  .slerp(u, Eigen::Quaterniond(b.poses[i].linear()))
                                  .toRotationMatrix();
      }
      out.frames.push_back(std::move(f));
    }
  }
  for (ActionSegment& s : out.actions) {
    s.first *= factor;
    s.last *= factor;
  }
  return out;
}

namespace {

// Memory an exported track takes while it is made and written, per frame and per object in a frame
// (the frames, the detections, the files' JSON documents and texts). Measured peak growth with
// export-track at 100 and 1,000 fps (2026-12-18): 4 KB per frame with 3 objects, 12.5 KB with 10,
// i.e. about 0.4 KB + 1.2 KB per object; the constants keep a margin of about 2.5.
constexpr std::size_t kBytesPerFrame = 2 << 10;
constexpr std::size_t kBytesPerObjectFrame = 3 << 10;

// The frames of the exported track: the demonstration's at the new rate, and the padding.
void check_export_memory(const Demonstration& d, const TrackExportOptions& o) {
  if (d.frames.size() < 2)
    return;
  const double dt = d.frames[1].time - d.frames[0].time;
  if (!(dt > 0))
    return;  // refused below, with its reason
  const double rate = o.fps > 0 ? std::max(o.fps, 1.0 / dt) : 1.0 / dt;
  const double seconds = d.frames.back().time - d.frames.front().time + 2 * o.pad_s;
  const double frames = std::ceil(seconds * rate) + 1;
  const double objects = static_cast<double>(d.objects.size());
  const double bytes = frames * (static_cast<double>(kBytesPerFrame) +
                                 objects * static_cast<double>(kBytesPerObjectFrame));
  check_memory_estimate(
      bytes >= 1e18 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(bytes),
      fmt::format("export-track: a track of {:.0f} frames ({:.0f} s at {:.0f} fps) of {} objects",
                  frames, seconds, rate, d.objects.size()));
}

}  // namespace

TrackInputs export_track(const Demonstration& d, const TrackExportOptions& o) {
  check_export_memory(d, o);
  if (o.fps > 0 && d.frames.size() > 1) {
    const double rate = 1.0 / (d.frames[1].time - d.frames[0].time);
    const int factor = static_cast<int>(std::lround(o.fps / rate));
    if (factor > 1) {
      TrackExportOptions same = o;
      same.fps = 0;
      return export_track(resampled(d, factor, world::Robot::panda()), same);
    }
  }
  if (d.frames.empty())
    throw InputError("export-track: the demonstration has no frames");
  if (o.noise_mm < 0 || o.noise_deg < 0 || o.drop < 0 || o.drop >= 1 || o.pad_s < 0 || o.fps < 0)
    throw InputError(
        "export-track: noise and padding must not be negative and --drop lies in [0, 1)");
  const std::size_t n = d.frames.size();
  const double dt = n > 1 ? d.frames[1].time - d.frames[0].time : 0.1;
  if (dt <= 0)
    throw InputError("export-track: frames must follow each other in time");
  for (std::size_t k = 0; k < n; ++k) {
    const double expected = d.frames[0].time + static_cast<double>(k) * dt;
    if (std::abs(d.frames[k].time - expected) > 1e-6 * std::max(1.0, expected)) {
      throw InputError(fmt::format(
          "export-track: frame {} is at {} s, not {} s: a track needs a fixed frame rate", k,
          d.frames[k].time, expected));
    }
  }
  TrackInputs t;
  t.objects.task = d.task;
  t.objects.fps = 1.0 / dt;
  // The exported frames: `pad` copies of the first, the demonstration's, `pad` of the last.
  const int pad = static_cast<int>(std::lround(o.pad_s / dt));
  std::vector<const Frame*> frames;
  for (int k = 0; k < pad; ++k)
    frames.push_back(&d.frames.front());
  for (const Frame& f : d.frames)
    frames.push_back(&f);
  for (int k = 0; k < pad; ++k)
    frames.push_back(&d.frames.back());
  const std::size_t total = frames.size();
  t.objects.setting = d.setting;
  t.objects.setting.bodies.clear();
  const Pose camera = camera_pose(d.setting);
  if (o.camera_in_objects)
    t.objects.camera_in_base = d.setting.robot.base.inverse() * camera;

  // Objects and obj_ids.
  std::vector<int> movable;  // indices into d.objects
  for (std::size_t i = 0; i < d.objects.size(); ++i)
    if (!d.objects[i].fixture)
      movable.push_back(static_cast<int>(i));
  int next_id = 1;
  for (std::size_t m = 0; m < movable.size(); ++m) {
    const DemoObject& obj = d.objects[static_cast<std::size_t>(movable[m])];
    TrackObject to;
    to.object = obj;
    for (const TrackObject& earlier : t.objects.objects)
      if (same_model(earlier.object, obj))
        to.obj_id = earlier.obj_id;
    if (to.obj_id < 0)
      to.obj_id = next_id++;
    to.at = d.frames[0].poses[m].translation();
    // Each property as the values where it changes (absent counts as 0, as for the classifiers).
    std::set<std::string> names;
    for (const Frame& f : d.frames)
      for (const auto& [name, value] : f.properties[m])
        names.insert(name);
    for (const std::string& name : names) {
      PropertySeries s;
      for (std::size_t k = 0; k < total; ++k) {
        const auto it = frames[k]->properties[m].find(name);
        const double v = it == frames[k]->properties[m].end() ? 0.0 : it->second;
        if (s.empty() || s.back().second != v)
          s.emplace_back(static_cast<int>(k), v);
      }
      to.properties[name] = std::move(s);
    }
    t.objects.objects.push_back(std::move(to));
  }
  for (const DemoObject& obj : d.objects) {
    if (!obj.fixture)
      continue;
    TrackObject to;
    to.object = obj;
    t.objects.objects.push_back(std::move(to));
  }

  // Poses, noise, drops, shuffles; one camera per frame; the gripper log.
  Rng rng(o.seed);
  const double sigma_m = o.noise_mm / 1000.0;
  const double sigma_rad = o.noise_deg * std::numbers::pi / 180.0;
  const Pose world_to_camera = camera.inverse();
  for (std::size_t k = 0; k < total; ++k) {
    const Frame& f = *frames[k];
    bop::GtFrame g;
    g.id = static_cast<int>(k);
    for (std::size_t m = 0; m < movable.size(); ++m) {
      Pose in_camera = world_to_camera * f.poses[m];
      if (sigma_m > 0) {
        in_camera.translation() +=
            Eigen::Vector3d(rng.normal(0, sigma_m), rng.normal(0, sigma_m), rng.normal(0, sigma_m));
      }
      if (sigma_rad > 0) {
        const Eigen::Vector3d w(rng.normal(0, sigma_rad), rng.normal(0, sigma_rad),
                                rng.normal(0, sigma_rad));
        if (w.norm() > 0)
          in_camera.linear() =
              Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * in_camera.linear();
      }
      if (o.drop > 0 && rng.bernoulli(o.drop))
        continue;
      g.detections.push_back({t.objects.objects[m].obj_id, in_camera});
    }
    std::shuffle(g.detections.begin(), g.detections.end(), rng.engine());
    t.poses.push_back(std::move(g));
    bop::CameraFrame c;
    c.id = static_cast<int>(k);
    c.K = intrinsics();
    if (!o.camera_in_objects)
      c.world_to_camera = world_to_camera;
    t.cameras[c.id] = c;
  }
  std::vector<GripperSample> gripper;
  for (std::size_t k = 0; k < total; ++k) {
    GripperSample s;
    s.time = static_cast<double>(k) * dt;
    s.width = frames[k]->gripper;
    if (o.joints)
      s.joints = frames[k]->joints;
    gripper.push_back(s);
  }
  if (o.gripper)
    t.gripper = std::move(gripper);
  if (o.with_actions) {
    t.actions = d.actions;
    for (ActionSegment& a : *t.actions) {
      a.first += pad;
      a.last += pad;
    }
  }
  return t;
}

const std::vector<std::string>& track_file_names() {
  static const std::vector<std::string> names = {"scene_gt.json", "scene_camera.json",
                                                 "objects.json", "gripper.csv", "actions.json"};
  return names;
}

std::map<std::string, std::string> track_file_texts(const TrackInputs& t) {
  std::map<std::string, std::string> out;
  out["scene_gt.json"] = bop::scene_gt_to_json(t.poses).dump() + "\n";
  std::vector<bop::CameraFrame> cams;
  for (const auto& [id, c] : t.cameras)
    cams.push_back(c);
  out["scene_camera.json"] = bop::scene_camera_to_json(cams).dump() + "\n";
  out["objects.json"] = track_objects_to_json(t.objects).dump(1) + "\n";
  if (t.gripper)
    out["gripper.csv"] = gripper_csv(*t.gripper);
  if (t.actions)
    out["actions.json"] = track_actions_to_json(*t.actions).dump(1) + "\n";
  return out;
}

TrackInputs parse_track_texts(const std::map<std::string, std::string>& texts) {
  auto text = [&](const std::string& name) -> const std::string& {
    const auto it = texts.find(name);
    if (it == texts.end())
      throw InputError(fmt::format("the track has no {}", name));
    return it->second;
  };
  TrackInputs t;
  t.poses = bop::read_scene_gt_text(text("scene_gt.json"), "scene_gt.json");
  t.cameras = bop::read_scene_camera(parse_json(text("scene_camera.json"), "scene_camera.json"),
                                     "scene_camera.json");
  t.objects =
      track_objects_from_json(parse_json(text("objects.json"), "objects.json"), "objects.json");
  if (texts.contains("gripper.csv"))
    t.gripper = parse_gripper_csv(text("gripper.csv"), "gripper.csv");
  if (texts.contains("actions.json")) {
    t.actions =
        track_actions_from_json(parse_json(text("actions.json"), "actions.json"), "actions.json");
  }
  return t;
}

void write_track(const TrackInputs& t, const std::string& dir) {
  const std::map<std::string, std::string> texts = track_file_texts(t);
  // What is written is what import-track will read: checked with the same readers first.
  try {
    (void)parse_track_texts(texts);
  } catch (const InputError& e) {
    throw InputError(SourceLocation{dir, 0, 0},
                     std::string("the track would not read back: ") + e.what());
  }
  StagedFolder folder(dir);
  for (const auto& [name, content] : texts)
    write_file_atomically(folder.file(name), content);
  folder.commit();
}

}  // namespace di::demo

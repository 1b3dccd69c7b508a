// domain-infer export-track demo.json --noise-mm S --noise-deg D --drop P --seed K -o DIR: a
// demonstration written as a pose track (BOP files, objects.json, gripper.csv), with tracker-like
// noise and dropped detections.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "demo/track_export.h"

namespace di::cli {

namespace {

struct ExportFlags {
  std::string demo, output;
  demo::TrackExportOptions options;
  bool no_joints = false;
  bool no_gripper = false;
  bool json = false;
};

int run_export(ExportFlags& f) {
  if (f.no_gripper && f.no_joints)
    throw InputError("--no-gripper writes no gripper.csv at all: --no-joints says nothing more");
  f.options.joints = !f.no_joints;
  f.options.gripper = !f.no_gripper;
  const demo::Demonstration d = demo::load_demonstration(f.demo);
  const demo::TrackInputs t = demo::export_track(d, f.options);
  demo::write_track(t, f.output);
  int detections = 0;
  for (const auto& frame : t.poses)
    detections += static_cast<int>(frame.detections.size());
  if (f.json) {
    fmt::print("{}\n", Json{{"output", f.output},
                            {"frames", t.poses.size()},
                            {"detections", detections},
                            {"with_actions", f.options.with_actions}}
                           .dump());
  } else {
    fmt::print("{} frames, {} detections -> {}/\n", t.poses.size(), detections, f.output);
  }
  return kExitSuccess;
}

}  // namespace

void add_export_track_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ExportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "export-track", "Write a demonstration as a pose track (BOP files) with tracker-like noise");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("demonstration", f->demo, "demonstration@1 JSON file")->required();
  flags->number("--noise-mm", f->options.noise_mm, 0, 1000,
                "Position noise sigma (mm, camera frame)");
  flags->number("--noise-deg", f->options.noise_deg, 0, 180, "Rotation noise sigma (degrees)");
  flags->number("--drop", f->options.drop, 0, 0.999, "Probability that a detection is left out");
  flags->seed("--seed", f->options.seed, "Seed of the noise");
  flags->number("--pad", f->options.pad_s, 0, 3600,
                "Seconds of still frames before the first frame and after the last");
  flags->number("--fps", f->options.fps, 0, 1000,
                "Frame rate of the track (more frames between the recorded ones; 0: the "
                "demonstration's)");
  flags
      ->output_folder("-o,--output", f->output, "Folder to write the files into (replaced whole)",
                      demo::track_file_names())
      ->required();
  cmd->add_flag("--with-actions", f->options.with_actions,
                "Also write actions.json with the demonstration's segments");
  cmd->add_flag("--camera-in-objects", f->options.camera_in_objects,
                "Camera pose in objects.json (camera_in_base), not in scene_camera.json");
  cmd->add_flag("--no-joints", f->no_joints, "gripper.csv without the arm's joints");
  cmd->add_flag("--no-gripper", f->no_gripper,
                "No gripper.csv (a human demonstration seen by a camera): the importer decides "
                "holding from the objects' motion alone");
  flags->json(f->json);
  cmd->callback(
      [f, flags, &exit_code] { exit_code = guarded(*flags, [&] { return run_export(*f); }); });
}

}  // namespace di::cli

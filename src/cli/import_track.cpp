// domain-infer import-track --poses scene_gt.json --camera scene_camera.json --objects objects.json
// [--gripper gripper.csv] [--actions actions.json] -o demo.json: a demonstration@1 from a pose
// track (BOP files), with automatic segmentation when no labels are given.
#include <fmt/format.h>

#include "cli/command.h"
#include "core/json.h"
#include "demo/track_import.h"

namespace di::cli {

namespace {

struct ImportFlags {
  std::string poses, camera, objects, gripper, actions, output;
  demo::TrackImportOptions options;
  bool allow_unexplained = false;
  bool json = false;
};

int run_import(const ImportFlags& f, const FlagSet& flags) {
  const demo::TrackInputs in =
      demo::read_track_inputs(f.poses, f.camera, f.objects, f.gripper, f.actions);
  // objects.json may name a models_info file: an input too, checked before any work is done.
  IoPlan plan = flags.io_plan();
  plan.input("models_info of --objects", in.objects.models_info_path);
  plan.check();
  const demo::TrackImportResult r = demo::import_track(tamp::Vocabulary::standard(), in, f.options);
  const demo::TrackImportReport& report = r.report;
  const bool ok = report.labelled || report.segmentation.ok();
  if (ok || f.allow_unexplained)
    demo::save_demonstration(r.demonstration, f.output);
  if (f.json) {
    Json out = demo::to_json(report);
    out["output"] = ok || f.allow_unexplained ? Json(f.output) : Json(nullptr);
    out["actions"] = Json::array();
    for (const demo::ActionSegment& a : r.demonstration.actions)
      out["actions"].push_back(
          {{"name", a.action}, {"args", a.args}, {"first", a.first}, {"last", a.last}});
    fmt::print("{}\n", out.dump());
  } else {
    for (const demo::TrackWarning& w : report.warnings)
      fmt::print(stderr, "warning: {}\n", w.message);
    fmt::print("{} frames, {} detections, {} object-frames interpolated, {} grasps\n",
               report.frames, report.detections, report.interpolated, report.grasps);
    for (const demo::ActionSegment& a : r.demonstration.actions)
      fmt::print("  frames {:>4}-{:<4} ({}{}{})\n", a.first, a.last, a.action,
                 a.args.empty() ? "" : " ", fmt::join(a.args, " "));
    for (const std::string& p : report.segmentation.problems)
      fmt::print(stderr, "unexplained: {}\n", p);
    if (ok || f.allow_unexplained)
      fmt::print("{} actions -> {}\n", r.demonstration.actions.size(), f.output);
  }
  if (!ok) {
    if (!f.json && !f.allow_unexplained)
      fmt::print(stderr,
                 "import-track: {} segment(s) left unexplained; nothing written (label them with "
                 "--actions, or keep the explained ones with --allow-unexplained)\n",
                 report.segmentation.problems.size());
    return kExitNegative;
  }
  return kExitSuccess;
}

}  // namespace

void add_import_track_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ImportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "import-track",
      "A demonstration from a pose track (BOP scene_gt.json and scene_camera.json)");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("--poses", f->poses, "BOP scene_gt.json: object poses per frame")->required();
  flags->input("--camera", f->camera, "BOP scene_camera.json: the camera per frame")->required();
  flags->input("--objects", f->objects, "objects.json (track-objects@1): obj_id -> objects")
      ->required();
  flags->input("--gripper", f->gripper, "gripper.csv: time,width[,j1..j7]");
  flags->input("--actions", f->actions, "actions.json (track-actions@1): labelled segments");
  flags->output("-o,--output", f->output, "demonstration@1 JSON file to write")->required();
  flags->count("--max-gap", f->options.max_gap, 0, 100000, "Frames an object may go undetected");
  flags->count("--smooth-window", f->options.smooth_window, 0, 100000,
               "Half-width (frames) of the pose window while held");
  flags->count("--rest-window", f->options.rest_window, 0, 100000,
               "Half-width (frames) of the pose window at rest");
  flags->number("--gate", f->options.gate, 1e-6, 10, "Metres: association distance gate");
  cmd->add_flag("--allow-unexplained", f->allow_unexplained,
                "Write the demonstration with the explained segments only (exit 1 still)");
  flags->json(f->json);
  cmd->callback([f, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_import(*f, *flags); });
  });
}

}  // namespace di::cli

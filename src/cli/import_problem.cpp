// domain-infer import-problem (--poses scene_gt.json --camera scene_camera.json --objects
// objects.json --initial-frame K --goal-frame K | --initial-scene F --goal-scene F [--type
// NAME=TYPE ...]) [--goal-predicates P,...] [--task T] [--name N] -o problem.json: a
// tamp-problem@1 from a perceived initial and goal configuration (demo/problem_import.h), for
// `infer --validation-file` and `solve --problem`.
#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <optional>

#include "cli/command.h"
#include "core/files.h"
#include "core/json.h"
#include "demo/problem_import.h"
#include "demo/track_import.h"
#include "tamp/problem_io.h"
#include "world/scene_io.h"

namespace di::cli {

namespace {

struct ImportProblemFlags {
  std::string poses, camera, objects;
  std::optional<int> initial_frame, goal_frame;
  std::string initial_scene, goal_scene;
  std::vector<std::string> types;  // NAME=TYPE
  std::vector<std::string> goal_predicates;
  std::string task, name, output;
  bool json = false;
};

// One way or the other, checked before any file is read.
bool from_track(const ImportProblemFlags& f) {
  const bool track = !f.poses.empty() || !f.camera.empty() || !f.objects.empty() ||
                     f.initial_frame || f.goal_frame;
  const bool scenes = !f.initial_scene.empty() || !f.goal_scene.empty() || !f.types.empty();
  if (track == scenes) {
    throw InputError(
        "give either a track (--poses F --camera F --objects F --initial-frame K --goal-frame K) "
        "or two scenes (--initial-scene F --goal-scene F [--type NAME=TYPE]), one of the two");
  }
  if (track && (f.poses.empty() || f.camera.empty() || f.objects.empty() || !f.initial_frame ||
                !f.goal_frame))
    throw InputError(
        "a track needs --poses, --camera, --objects, --initial-frame and --goal-frame");
  if (scenes && (f.initial_scene.empty() || f.goal_scene.empty()))
    throw InputError("two scenes need --initial-scene and --goal-scene");
  return track;
}

std::map<std::string, std::string> parse_types(const std::vector<std::string>& list) {
  std::map<std::string, std::string> out;
  for (const std::string& t : list) {
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.size())
      throw InputError(fmt::format("--type takes NAME=TYPE, not '{}'", t));
    if (!out.emplace(t.substr(0, eq), t.substr(eq + 1)).second)
      throw InputError(fmt::format("--type {}: given twice", t.substr(0, eq)));
  }
  return out;
}

int run_import_problem(const ImportProblemFlags& f) {
  const bool track = from_track(f);
  const std::map<std::string, std::string> types = parse_types(f.types);
  demo::ProblemImportOptions options;
  options.task = f.task;
  options.goal_predicates = f.goal_predicates;
  options.name = !f.name.empty()               ? f.name
                 : f.output == kStandardOutput ? "imported"
                                               : std::filesystem::path(f.output).stem().string();
  const tamp::Vocabulary& vocabulary = tamp::Vocabulary::standard();
  tamp::TampProblem problem;
  if (track) {
    const demo::TrackInputs in = demo::read_track_inputs(f.poses, f.camera, f.objects, "", "");
    problem = demo::import_problem(vocabulary, in, *f.initial_frame, *f.goal_frame, options);
  } else {
    problem = demo::import_problem(vocabulary, world::load_scene(f.initial_scene), f.initial_scene,
                                   world::load_scene(f.goal_scene), f.goal_scene, types, options);
  }
  tamp::save_problem_file(problem, f.output);
  std::vector<std::string> goal;
  for (const tamp::NamedAtom& a : problem.goal)
    goal.push_back(tamp::atom_to_text(a));
  if (f.json) {
    fmt::print("{}\n", Json{{"output", f.output},
                            {"problem", problem.name},
                            {"task", problem.task},
                            {"objects", problem.objects.size()},
                            {"goal", goal}}
                           .dump());
  } else {
    fmt::print(stderr, "{}: {} objects, goal {} -> {}\n", problem.name, problem.objects.size(),
               fmt::join(goal, " "), f.output);
  }
  return kExitSuccess;
}

}  // namespace

void add_import_problem_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<ImportProblemFlags>();
  CLI::App* cmd = app.add_subcommand(
      "import-problem",
      "A tamp-problem@1 from a perceived initial and goal configuration (two frames of a pose "
      "track, or two scenes): the goal is what holds in the goal configuration and not before");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("--poses", f->poses, "BOP scene_gt.json: object poses per frame");
  flags->input("--camera", f->camera, "BOP scene_camera.json: the camera per frame");
  flags->input("--objects", f->objects, "objects.json (track-objects@1): obj_id -> objects");
  flags->count("--initial-frame", f->initial_frame, 0, 1000000000,
               "im_id of the frame that shows the initial configuration", "none");
  flags->count("--goal-frame", f->goal_frame, 0, 1000000000,
               "im_id of the frame that shows the goal configuration", "none");
  flags->input("--initial-scene", f->initial_scene, "scene@1 of the initial configuration");
  flags->input("--goal-scene", f->goal_scene, "scene@1 of the goal configuration");
  cmd->add_option("--type", f->types,
                  "NAME=TYPE: an object's vocabulary type, with two scenes (default: by its kind: "
                  "box block, cylinder food, disc disc, a fixture its kind); repeatable");
  cmd->add_option("--goal-predicates", f->goal_predicates,
                  "Only atoms of these predicates go into the goal (default: every predicate)")
      ->delimiter(',');
  cmd->add_option("--task", f->task, "The problem's task label (default: objects.json's task)");
  cmd->add_option("--name", f->name, "The problem's name (default: the output file's name)");
  flags->output("-o,--output", f->output, "tamp-problem@1 JSON file to write (- for stdout)")
      ->required();
  flags->json(f->json);
  cmd->callback([f, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_import_problem(*f); });
  });
}

}  // namespace di::cli

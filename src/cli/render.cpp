// `domain-infer render SCENE.json -o scene.png`: a picture of a scene, top and side views.
#include <fmt/core.h>

#include "cli/command.h"
#include "world/render.h"
#include "world/scene_io.h"

namespace di::cli {

void add_render_command(CLI::App& app, int& exit_code) {
  auto* cmd =
      app.add_subcommand("render", "Draw a scene (top and side views, robot included) as PNG");
  struct Args {
    std::string scene;
    std::string output = "scene.png";
    std::string robot;
    int width = 480;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("scene", args->scene, "Scene file (domain-infer/scene@1 JSON)")->required();
  flags->output("-o,--output", args->output, "PNG file to write (- for stdout)")
      ->capture_default_str();
  flags->input("--robot", args->robot, "Robot URDF")->default_str("the shipped Panda");
  flags->count("--width", args->width, 100, 4000, "Pixels per view");
  flags->json(args->json);
  cmd->callback([args, flags, &exit_code] {
    exit_code = guarded(*flags, [&] {
      const world::Scene scene = world::load_scene(args->scene);
      const world::Robot robot =
          args->robot.empty() ? world::Robot::panda() : world::Robot::load(args->robot);
      robot.check_configuration(scene.robot.joints, scene.robot.gripper, args->scene + ": robot");
      world::RenderOptions options;
      options.panel_width = args->width;
      options.title = args->scene;
      world::render_scene_png(scene, robot, args->output, options);
      if (args->json)
        fmt::print("{}\n", Json{{"output", args->output}, {"width", args->width}}.dump());
      else
        fmt::print(stderr, "wrote {}\n", args->output);
      return kExitSuccess;
    });
  });
}

}  // namespace di::cli

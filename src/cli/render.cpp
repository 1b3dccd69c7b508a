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
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scene", args->scene, "Scene file (domain-infer/scene@1 JSON)")->required();
  cmd->add_option("-o,--output", args->output, "PNG file to write")->capture_default_str();
  cmd->add_option("--robot", args->robot, "Robot URDF (default: the shipped Panda)");
  cmd->add_option("--width", args->width, "Pixels per view")
      ->check(CLI::Range(100, 4000))
      ->capture_default_str();
  cmd->callback([args, &exit_code] {
    exit_code = guarded([&] {
      const world::Scene scene = world::load_scene(args->scene);
      const world::Robot robot =
          args->robot.empty() ? world::Robot::panda() : world::Robot::load(args->robot);
      world::RenderOptions options;
      options.panel_width = args->width;
      options.title = args->scene;
      world::render_scene_png(scene, robot, args->output, options);
      fmt::print(stderr, "wrote {}\n", args->output);
      return kExitSuccess;
    });
  });
}

}  // namespace di::cli

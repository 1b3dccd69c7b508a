// Pictures of scenes (cairo PNG): a top view and a side view side by side, robot included; a
// trajectory is drawn as a strip of such frames, one column per frame.
#pragma once

#include <span>
#include <string>

#include "world/robot.h"
#include "world/scene.h"

namespace di::world {

struct RenderOptions {
  int panel_width = 480;  // pixels per view; the height follows from the drawn region
  bool labels = true;
  std::string title = {};  // printed above the views when not empty
};

// Writes a PNG (atomically) of the scene; throws InputError when the file cannot be written.
void render_scene_png(const Scene& scene, const Robot& robot, const std::string& path,
                      const RenderOptions& options = {});

// One row per view (top, side), one column per frame.
void render_strip_png(std::span<const Scene> frames, const Robot& robot, const std::string& path,
                      const RenderOptions& options = {});

// Text loads cairo's and fontconfig's caches, which otherwise live to the end of the process and
// show up as leaks under LeakSanitizer; pictures are rare, so every drawing of text (the scene
// pictures here, the evaluation's figures) frees them when done and pays for loading them again.
// Not while another thread draws.
void release_text_caches();

}  // namespace di::world

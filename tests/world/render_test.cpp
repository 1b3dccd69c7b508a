#include "world/render.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "core/rng.h"

namespace di::world {
namespace {

TEST(Render, WritesPng) {
  const Robot r = Robot::panda();
  Rng rng(2);
  Scene s = make_tabletop_scene(r.home(), 4, rng);
  s.fixtures.push_back({"bin", Fixture::Kind::Bin, {0.2, 0.2, 0.1}, make_pose(0.3, -0.5, 0), {}});
  const std::string path = (std::filesystem::temp_directory_path() / "di_render.png").string();
  render_scene_png(s, r, path, {.title = "test"});
  const std::string png = read_file(path);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  std::vector<Scene> frames(3, s);
  frames[1].robot.joints[0] += 0.5;
  render_strip_png(frames, r, path);
  EXPECT_GT(read_file(path).size(), png.size());
  std::filesystem::remove(path);
  EXPECT_THROW(render_scene_png(s, r, "/nonexistent/dir/x.png"), InputError);
}

}  // namespace
}  // namespace di::world

// import-track and export-track end to end: files in a folder, exit statuses, messages.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_support.h"
#include "core/files.h"
#include "core/json.h"

namespace {

namespace fs = std::filesystem;

using di::cli_test::Outcome;
using di::cli_test::run;

fs::path work_dir() {
  static const fs::path dir = di::cli_test::test_folder("track-cli");
  return dir;
}

std::string in_dir(const std::string& name) {
  return (work_dir() / name).string();
}

std::string import_args(const std::string& track, const std::string& output, bool gripper = true) {
  const std::string t = in_dir(track) + "/";
  return "import-track --poses " + t + "scene_gt.json --camera " + t +
         "scene_camera.json --objects " + t + "objects.json" +
         (gripper ? " --gripper " + t + "gripper.csv" : std::string()) + " -o " + in_dir(output);
}

class TrackCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ASSERT_EQ(run("record --task stacking --objects 3 --seed 0 -o " + in_dir("demo.json")).status,
              0);
    ASSERT_EQ(run("export-track " + in_dir("demo.json") +
                  " --noise-mm 5 --noise-deg 2 --drop 0.05 --seed 1 --fps 30 --pad 1 -o " +
                  in_dir("noisy"))
                  .status,
              0);
  }
  static void TearDownTestSuite() { fs::remove_all(work_dir()); }
};

TEST_F(TrackCli, ExportsAndImportsANoisyTrack) {
  for (const char* f : {"scene_gt.json", "scene_camera.json", "objects.json", "gripper.csv"})
    EXPECT_TRUE(fs::exists(in_dir("noisy") + "/" + f)) << f;
  EXPECT_FALSE(fs::exists(in_dir("noisy") + "/actions.json"));
  const Outcome r = run(import_args("noisy", "imported.json") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const di::Json j = di::Json::parse(r.out);
  EXPECT_TRUE(j["segmentation"]["ok"].get<bool>());
  ASSERT_EQ(j["actions"].size(), 4u);
  EXPECT_EQ(j["actions"][0]["name"], "pick");
  EXPECT_EQ(j["actions"][1]["name"], "stack");
  // The imported demonstration is a demonstration@1 that abstract reads.
  const Outcome a = run("abstract " + in_dir("imported.json") + " --json");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(di::Json::parse(a.out)["steps"].size(), 4u);
}

TEST_F(TrackCli, BadInputExitsTwoNamingFileAndFrame) {
  // A rotation that is no rotation, in frame 3.
  di::Json gt = di::Json::parse(di::read_file(in_dir("noisy") + "/scene_gt.json"));
  gt["3"][0]["cam_R_m2c"][0] = 5.0;
  fs::create_directories(in_dir("bad"));
  for (const char* f : {"scene_camera.json", "objects.json", "gripper.csv"})
    fs::copy_file(in_dir("noisy") + "/" + f, in_dir("bad") + "/" + f,
                  fs::copy_options::overwrite_existing);
  di::write_json_file(in_dir("bad") + "/scene_gt.json", gt);
  Outcome r = run(import_args("bad", "out.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("scene_gt.json: frame 3, pose 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a rotation matrix"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(in_dir("out.json")));

  // Not JSON at all.
  std::ofstream(in_dir("bad") + "/scene_gt.json") << "{\"0\": [";
  r = run(import_args("bad", "out.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("scene_gt.json:1:8: invalid JSON"), std::string::npos) << r.err;

  // Without the gripper log and without labels, holding is read from the objects' motion alone
  // (issue 21): the same track imports, the same actions.
  r = run(import_args("noisy", "no-gripper.json", false) + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  const auto labels = [](const di::Json& demo) {
    std::string out;
    for (const di::Json& a : demo["actions"])
      out += a["name"].get<std::string>() + " " + a["args"].dump() + "; ";
    return out;
  };
  EXPECT_EQ(labels(di::read_json_file(in_dir("no-gripper.json"))),
            labels(di::read_json_file(in_dir("demo.json"))));

  // A missing file.
  r = run("import-track --poses " + in_dir("nothing.json") + " --camera x --objects y -o z");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nothing.json"), std::string::npos) << r.err;

  // Usage: --drop out of range.
  r = run("export-track " + in_dir("demo.json") + " --drop 2 -o " + in_dir("x"));
  EXPECT_EQ(r.status, 2);
}

TEST_F(TrackCli, UnexplainedSegmentsExitOneAndWriteNothing) {
  // The last release frame's poses moved 5 cm up: the block floats, no action explains it.
  fs::create_directories(in_dir("floating"));
  for (const char* f : {"scene_camera.json", "objects.json", "gripper.csv"})
    fs::copy_file(in_dir("noisy") + "/" + f, in_dir("floating") + "/" + f,
                  fs::copy_options::overwrite_existing);
  di::Json gt = di::Json::parse(di::read_file(in_dir("noisy") + "/scene_gt.json"));
  di::Json objects = di::Json::parse(di::read_file(in_dir("noisy") + "/objects.json"));
  // The camera looks along -x tilted down: shifting every pose of b2 along the camera's -y axis
  // lifts it in the world. Over the last 40 frames b2 rests on b1; lift it there.
  const int last = static_cast<int>(gt.size()) - 1;
  int b2 = -1;
  for (const auto& o : objects["objects"])
    if (o["name"] == "b2")
      b2 = o["obj_id"].get<int>();
  for (int k = last - 40; k <= last; ++k) {
    for (auto& det : gt[std::to_string(k)])
      if (det["obj_id"].get<int>() == b2)
        det["cam_t_m2c"][1] = det["cam_t_m2c"][1].get<double>() - 60.0;
  }
  di::write_json_file(in_dir("floating") + "/scene_gt.json", gt);
  const Outcome r = run(import_args("floating", "floating.json"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("unexplained: frames"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(in_dir("floating.json")));
  const Outcome kept = run(import_args("floating", "floating.json") + " --allow-unexplained");
  EXPECT_EQ(kept.status, 1);
  EXPECT_TRUE(fs::exists(in_dir("floating.json")));
}

}  // namespace

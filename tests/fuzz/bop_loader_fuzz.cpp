// libFuzzer driver for the BOP readers (demo/bop.h): every input goes through scene_gt.json's
// streamed reader and its document reader (which must agree when the streamed one accepts),
// scene_camera.json's and models_info.json's readers; what loads is written and loads again.
#include <cstdio>
#include <cstdlib>

#include "demo/bop.h"
#include "loader_fuzz.h"

namespace {

[[noreturn]] void die(const char* what) {
  std::fprintf(stderr, "%s\n", what);
  std::abort();
}

bool same_frames(const std::vector<di::demo::bop::GtFrame>& a,
                 const std::vector<di::demo::bop::GtFrame>& b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].id != b[i].id || a[i].detections.size() != b[i].detections.size())
      return false;
    for (std::size_t k = 0; k < a[i].detections.size(); ++k) {
      const auto& x = a[i].detections[k];
      const auto& y = b[i].detections[k];
      if (x.obj_id != y.obj_id || !x.model_to_camera.isApprox(y.model_to_camera, 1e-12))
        return false;
    }
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  using namespace di::demo;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<bop::GtFrame> streamed = bop::read_scene_gt_text(text, "input");
    std::vector<bop::GtFrame> whole;
    try {
      whole = bop::read_scene_gt(parse_json(text, "input"), "input");
    } catch (const InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      die("scene_gt.json: the streamed reader accepts what the document reader refuses");
    }
    if (!same_frames(streamed, whole))
      die("scene_gt.json: the streamed and the document readers disagree");
  } catch (const InputError&) {
  }
  fuzz::fuzz_loader(
      data, size, [](const Json& j, const std::string& s) { return bop::read_scene_gt(j, s); },
      [](const std::vector<bop::GtFrame>& f) { return bop::scene_gt_to_json(f); });
  fuzz::fuzz_loader(
      data, size, [](const Json& j, const std::string& s) { return bop::read_scene_camera(j, s); },
      [](const std::map<int, bop::CameraFrame>& m) {
        std::vector<bop::CameraFrame> frames;
        for (const auto& [id, c] : m)
          frames.push_back(c);
        return bop::scene_camera_to_json(frames);
      });
  try {
    (void)bop::read_models_info(parse_json(text, "input"), "input");
  } catch (const InputError&) {
  }
  return 0;
}

// libFuzzer driver for the scene@1 loader (world/scene_io.h).
#include "loader_fuzz.h"
#include "world/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  return fuzz::fuzz_loader(
      data, size, [](const Json& j, const std::string& s) { return world::scene_from_json(j, s); },
      [](const world::Scene& scene) { return world::scene_to_json(scene); });
}

// libFuzzer driver for the track-objects@1 loader (demo/track_files.h: objects.json of a pose
// track), without a models_info file.
#include "demo/track_files.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  return fuzz::fuzz_loader(
      data, size,
      [](const Json& j, const std::string& s) { return demo::track_objects_from_json(j, s); },
      [](const demo::TrackObjects& t) { return demo::track_objects_to_json(t); });
}

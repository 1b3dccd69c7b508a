// libFuzzer driver for the track-actions@1 loader (demo/track_files.h: actions.json of a pose
// track).
#include "demo/track_files.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  return fuzz::fuzz_loader(
      data, size,
      [](const Json& j, const std::string& s) { return demo::track_actions_from_json(j, s); },
      [](const std::vector<demo::ActionSegment>& a) { return demo::track_actions_to_json(a); });
}

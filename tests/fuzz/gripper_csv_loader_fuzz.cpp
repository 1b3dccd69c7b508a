// libFuzzer driver for the gripper.csv reader (demo/track_files.h): any bytes either load or raise
// di::InputError, and what loads is written and loads again to the same samples.
#include <cstdio>
#include <cstdlib>

#include "core/error.h"
#include "demo/track_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<demo::GripperSample> samples;
  try {
    samples = demo::parse_gripper_csv(text, "input");
  } catch (const InputError&) {
    return 0;
  }
  try {
    const std::vector<demo::GripperSample> again =
        demo::parse_gripper_csv(demo::gripper_csv(samples), "written");
    bool same = again.size() == samples.size();
    for (std::size_t i = 0; same && i < again.size(); ++i)
      same = again[i].time == samples[i].time && again[i].width == samples[i].width &&
             again[i].joints.has_value() == samples[i].joints.has_value() &&
             (!again[i].joints || *again[i].joints == *samples[i].joints);
    if (!same) {
      std::fprintf(stderr, "gripper.csv: written samples read back differently\n");
      std::abort();
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "what loaded does not load again once written: %s\n", e.what());
    std::abort();
  }
  return 0;
}

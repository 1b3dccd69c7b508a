// libFuzzer driver for the demonstration@1 loader (demo/demonstration.h).
#include "demo/demonstration.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  return fuzz::fuzz_loader(
      data, size,
      [](const Json& j, const std::string& s) { return demo::demonstration_from_json(j, s); },
      [](const demo::Demonstration& d) { return demo::demonstration_to_json(d); });
}

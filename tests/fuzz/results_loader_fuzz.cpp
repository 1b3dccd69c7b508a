// libFuzzer driver for the results@1 loader (experiments/results_file.h) of domain-infer evaluate.
#include "experiments/results_file.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  return fuzz::fuzz_loader(
      data, size,
      [](const Json& j, const std::string& s) { return experiments::results_from_json(j, s); },
      [](const experiments::ResultsFile& f) { return experiments::results_json(f); });
}

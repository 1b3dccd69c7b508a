// libFuzzer driver for the dataset@1 loader (learning/dataset.h: parse_dataset, every check but
// the task names, which need the tasks layer), over the vocabulary's signature.
#include "learning/dataset.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  const tamp::Signature& sig = tamp::standard_signature();
  return fuzz::fuzz_loader(
      data, size,
      [&](const Json& j, const std::string& s) { return learning::parse_dataset(j, sig, s); },
      [&](const learning::Dataset& d) { return learning::dataset_to_json(d, sig); });
}

// libFuzzer driver for a model file's metadata (learning/model_metadata.h: relevance-model@1, the
// JSON record of the libtorch archive; the archive and its tensors are not fuzzed here, libtorch
// is not in the fuzz build), over the vocabulary's signature.
#include "learning/model_metadata.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  const tamp::Signature& sig = tamp::standard_signature();
  const learning::FeatureLayout layout(sig);
  return fuzz::fuzz_loader(
      data, size,
      [&](const Json& j, const std::string& s) { return learning::read_model_metadata(j, sig, s); },
      [&](const learning::ModelMetadata& m) { return learning::model_metadata_json(layout, m); });
}

// libFuzzer driver for a behaviour-cloning policy file's metadata (learning/model_metadata.h:
// bc-policy@1, the JSON record of the libtorch archive; the archive itself is not fuzzed here),
// over the vocabulary's signature.
#include "learning/model_metadata.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  const tamp::Signature& sig = tamp::standard_signature();
  return fuzz::fuzz_loader(
      data, size,
      [&](const Json& j, const std::string& s) {
        return learning::read_policy_metadata(j, sig, s);
      },
      [&](const learning::PolicyMetadata& m) { return learning::policy_metadata_json(sig, m); });
}

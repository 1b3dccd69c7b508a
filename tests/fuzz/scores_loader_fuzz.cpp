// libFuzzer driver for the scores@1 loader (inference/scores.h), over the vocabulary's signature.
#include "inference/scores.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  const tamp::Signature& sig = tamp::standard_signature();
  return fuzz::fuzz_loader(
      data, size,
      [&](const Json& j, const std::string& s) { return inference::parse_scores(j, sig, s); },
      [&](const inference::Scores& scores) { return inference::scores_to_json(sig, scores); });
}

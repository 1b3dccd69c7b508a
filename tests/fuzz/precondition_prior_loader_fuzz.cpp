// libFuzzer driver for the precondition-prior@1 loader (inference/precondition_prior.h), over the
// vocabulary's signature.
#include "inference/precondition_prior.h"
#include "loader_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  const tamp::Signature& sig = tamp::standard_signature();
  return fuzz::fuzz_loader(
      data, size,
      [&](const Json& j, const std::string& s) {
        return inference::parse_precondition_prior(j, sig, s);
      },
      [&](const inference::PreconditionPrior& prior) {
        return inference::precondition_prior_to_json(prior, sig);
      });
}

// libFuzzer driver for the tamp-problem@1 loader (tamp/problem_io.h).
#include "loader_fuzz.h"
#include "tamp/problem_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  return fuzz::fuzz_loader(
      data, size, [](const Json& j, const std::string& s) { return tamp::problem_from_json(j, s); },
      [](const tamp::TampProblem& p) { return tamp::problem_to_json(p); });
}

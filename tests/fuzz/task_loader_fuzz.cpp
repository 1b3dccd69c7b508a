// libFuzzer driver for the task@1 loader (tasks/task_file.h).
#include "loader_fuzz.h"
#include "tasks/task_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace di;
  return fuzz::fuzz_loader(
      data, size,
      [](const Json& j, const std::string& s) { return tasks::task_definition_from_json(j, s); },
      [](const tasks::TaskDefinition& d) { return tasks::task_definition_to_json(d); });
}

// The twelve tasks' generators make the same problems, byte for byte, as when the shipped data
// (demonstrations, models, figures) was made from them: a digest of every generated problem's
// tamp-problem@1 text, per task over all its object counts and five seeds, against the digests
// taken before the generators were refactored onto the shared placement (tasks/builder.h) and the
// composed tasks became task files.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>

#include "tamp/problem_io.h"
#include "tasks/tasks.h"

namespace di::tasks {
namespace {

std::uint64_t fnv(std::uint64_t h, const std::string& s) {
  for (const char c : s)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

std::uint64_t task_digest(const TaskInfo& t) {
  std::uint64_t h = 1469598103934665603ull;
  for (int n = t.min_objects; n <= t.max_objects; ++n) {
    for (const std::uint64_t seed : {0ull, 1ull, 2ull, 7ull, 90001ull}) {
      const tamp::TampProblem p = generate(t.name, n, seed);
      h = fnv(h, tamp::problem_to_json(p).dump());
      for (const tamp::TaskRule& r : p.rules)
        h = fnv(h, r.name);
    }
  }
  return h;
}

TEST(GenerationDigest, TheTwelveTasksGenerateTheProblemsTheyAlwaysDid) {
  const std::map<std::string, std::uint64_t> expected = {
      {"stacking", 0x01ed3b86dce10fb1ull},
      {"unstacking", 0x4b697fde411f9c1cull},
      {"sorting", 0x68ba1e5ae560144bull},
      {"washing", 0x5d2d9aba11a0cb4full},
      {"grilling", 0x80faf0f2ad62be09ull},
      {"cooking", 0x98b134f515415bf2ull},
      {"table-cleaning", 0xc68eb00054ef928dull},
      {"painting", 0x83fdabdc0fbee81aull},
      {"hanoi", 0x0e53ef84a09d8833ull},
      {"unpack-and-cook", 0x32c3205631e194abull},
      {"cook-and-plate", 0x53927f00022c7527ull},
      {"labeling", 0xfed1921020a818ffull},
  };
  for (const TaskInfo& t : task_list()) {
    const std::uint64_t d = task_digest(t);
    ASSERT_TRUE(expected.count(t.name)) << t.name;
    EXPECT_EQ(d, expected.at(t.name)) << t.name;
  }
  EXPECT_EQ(expected.size(), 12u);
}

}  // namespace
}  // namespace di::tasks

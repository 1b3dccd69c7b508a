// The twelve tasks' generators make the same problems, byte for byte, as when the shipped data
// (demonstrations, models, figures) was made from them: a digest of every generated problem's
// tamp-problem@1 text, per task over all its object counts and five seeds, against the digests
// taken before the generators were refactored onto the shared placement (tasks/builder.h), whose
// grasp checks must reject none of the spots they drew, and the composed tasks became task files
// (data/tasks/).
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "tamp/problem_io.h"
#include "tasks/tasks.h"

namespace di::tasks {
namespace {

std::uint64_t fnv(std::uint64_t h, const std::string& s) {
  for (const char c : s)
    h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

std::uint64_t add(std::uint64_t h, const TaskInfo& t, int n, std::uint64_t seed) {
  const tamp::TampProblem p = generate(t.name, n, seed);
  h = fnv(h, tamp::problem_to_json(p).dump());
  for (const tamp::TaskRule& r : p.rules)
    h = fnv(h, r.name);
  return h;
}

// Every count the task makes, with five seeds.
std::uint64_t task_digest(const TaskInfo& t) {
  std::uint64_t h = 1469598103934665603ull;
  for (int n = t.min_objects; n <= t.max_objects; ++n)
    for (const std::uint64_t seed : {0ull, 1ull, 2ull, 7ull, 90001ull})
      h = add(h, t, n, seed);
  return h;
}

// The seeds the shipped figures were measured on: evaluate's test problems (30000-30009 at 2-9
// and at the scale counts), demonstrations (30500-30502) and Q_v (30600-30604), infer's default
// Q_v (1000-1004), the benches' fresh problems (5000-5009, 7000-7009).
std::uint64_t protocol_digest(const TaskInfo& t) {
  std::uint64_t h = 1469598103934665603ull;
  std::vector<std::uint64_t> seeds;
  for (const std::uint64_t first : {30000ull, 30500ull, 30600ull, 1000ull, 5000ull, 7000ull})
    for (std::uint64_t i = 0; i < 10; ++i)
      seeds.push_back(first + i);
  for (int n = t.min_objects; n <= t.paper_max_objects; ++n)
    for (const std::uint64_t seed : seeds)
      h = add(h, t, n, seed);
  for (const int n : {10, 12, 15, 20})
    if (n <= t.max_objects)
      for (std::uint64_t seed = 30000; seed < 30010; ++seed)
        h = add(h, t, n, seed);
  return h;
}

TEST(GenerationDigest, TheTwelveTasksGenerateTheProblemsTheyAlwaysDid) {
  const std::map<std::string, std::uint64_t> expected = {
      {"stacking", 0x01ed3b86dce10fb1ull},       {"unstacking", 0x4b697fde411f9c1cull},
      {"sorting", 0x68ba1e5ae560144bull},        {"washing", 0x5d2d9aba11a0cb4full},
      {"grilling", 0x80faf0f2ad62be09ull},       {"cooking", 0x98b134f515415bf2ull},
      {"table-cleaning", 0xc68eb00054ef928dull}, {"painting", 0x83fdabdc0fbee81aull},
      {"hanoi", 0x0e53ef84a09d8833ull},          {"unpack-and-cook", 0x32c3205631e194abull},
      {"cook-and-plate", 0x53927f00022c7527ull}, {"labeling", 0xfed1921020a818ffull},
  };
  for (const TaskInfo& t : task_list()) {
    const std::uint64_t d = task_digest(t);
    ASSERT_TRUE(expected.count(t.name)) << t.name;
    EXPECT_EQ(d, expected.at(t.name)) << t.name;
  }
  EXPECT_EQ(expected.size(), 12u);
}

TEST(GenerationDigest, TheShippedFiguresSeedsGenerateTheProblemsTheyAlwaysDid) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "Release only: the same code paths as the test above, on 20 times the problems";
#endif
  const std::map<std::string, std::uint64_t> expected = {
      {"stacking", 0x8f3fce56b4113877ull},       {"unstacking", 0xcf572937387faed9ull},
      {"sorting", 0x1c5d579b143793ecull},        {"washing", 0x18b7dc2de31f7c01ull},
      {"grilling", 0x57b042ce2a55849eull},       {"cooking", 0x27ca80d1893b126cull},
      {"table-cleaning", 0xedbe7c7b5eb73434ull}, {"painting", 0xb643aecb0d29e5c8ull},
      {"hanoi", 0xe27ded2d8adb4f61ull},          {"unpack-and-cook", 0x08fd3facc6b699a4ull},
      {"cook-and-plate", 0x7f9f15b133a21e1full}, {"labeling", 0x86ae59463e8fae36ull},
  };
  for (const TaskInfo& t : task_list()) {
    ASSERT_TRUE(expected.count(t.name)) << t.name;
    EXPECT_EQ(protocol_digest(t), expected.at(t.name)) << t.name;
  }
  EXPECT_EQ(expected.size(), 12u);
}

}  // namespace
}  // namespace di::tasks

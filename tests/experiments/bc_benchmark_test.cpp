#include "experiments/bc_benchmark.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace di::experiments {
namespace {

BcBenchmarkOptions small(int threads) {
  BcBenchmarkOptions o;
  o.tasks = {"painting", "stacking"};
  o.features = {"logical", "hybrid"};
  o.min_objects = 2;
  o.max_objects = 3;
  o.problems = 3;
  o.threads = threads;
  return o;
}

TEST(BcBenchmark, OneRowPerTaskFeaturesAndCountWhateverTheThreads) {
  const auto one = run_bc_benchmark(small(1));
  ASSERT_EQ(one.size(), 2u * 2u * 2u);
  for (const auto& r : one) {
    EXPECT_EQ(r.problems, 3);
    EXPECT_GE(r.solved, 0);
    EXPECT_LE(r.solved, 3);
    EXPECT_GE(r.objects, 2);
    EXPECT_LE(r.objects, 3);
  }
  EXPECT_EQ(one.front().task, "painting");
  EXPECT_EQ(one.front().features, "logical");
  // The shipped painting policy solves its small problems.
  EXPECT_EQ(one.front().solved, 3);
  const auto two = run_bc_benchmark(small(2));
  ASSERT_EQ(two.size(), one.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(two[i].solved, one[i].solved) << i;
    EXPECT_EQ(two[i].motion_queries, one[i].motion_queries) << i;
  }
  const Json j = to_json(one);
  ASSERT_EQ(j["rows"].size(), one.size());
  EXPECT_EQ(j["rows"][0]["task"], "painting");
  EXPECT_TRUE(j["rows"][0].contains("time_s"));
}

TEST(BcBenchmark, AMissingPolicyIsAnInputError) {
  BcBenchmarkOptions o = small(1);
  o.policy_dir = "/nonexistent";
  EXPECT_THROW(run_bc_benchmark(o), InputError);
}

}  // namespace
}  // namespace di::experiments

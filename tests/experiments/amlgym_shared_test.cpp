// bench amlgym on the five AMLGym domains in ../shared/benchmarks/amlgym (skipped without them):
// the targets of issue 27 on the learning split, and a safe model on every split.
#include <gtest/gtest.h>

#include <filesystem>

#include "experiments/amlgym_benchmark.h"

namespace di::experiments {
namespace {

TEST(AmlgymShared, TheFiveDomainsMeetTheTargets) {
  const std::filesystem::path dir = std::filesystem::path(DI_SHARED_DIR) / "benchmarks" / "amlgym";
  if (!std::filesystem::exists(dir))
    GTEST_SKIP() << "shared AMLGym benchmark absent (" << dir << ")";
  AmlgymOptions options;
  options.dir = dir.string();
  const std::vector<AmlgymRow> rows = run_amlgym_benchmark(options);
  ASSERT_EQ(rows.size(), 10u);
  for (const AmlgymRow& r : rows) {
    SCOPED_TRACE(r.domain + " " + r.split);
    ASSERT_EQ(r.error, "");
    EXPECT_TRUE(r.safe);
    EXPECT_EQ(r.solving.false_plans, 0);
    EXPECT_EQ(r.predictive.traces, 100);
    if (r.split != "learning")
      continue;
    EXPECT_TRUE(r.unbuilt_actions.empty());
    EXPECT_TRUE(r.effects_exact);
    for (std::size_t k = 0; k < 4; ++k)
      EXPECT_EQ(r.syntactic.recall[k], 1.0) << kModelPartNames[k];
    EXPECT_GE(r.solving.solving_ratio, 0.9);
    EXPECT_EQ(r.predictive.applicability.overall_precision, 1.0);
  }
}

}  // namespace
}  // namespace di::experiments

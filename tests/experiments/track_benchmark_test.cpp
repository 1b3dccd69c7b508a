#include "experiments/track_benchmark.h"

#include <gtest/gtest.h>

namespace di::experiments {
namespace {

// The target of the pose-track issue: 5 mm / 2 degrees of noise, 5 % of the detections dropped,
// no labels, nine basic tasks by three seeds: the segmentation recovers the demonstrated
// sequence and infer finds the clean recording's domain in at least 95 % of the cases.
TEST(TrackBenchmark, NoisyTracksGiveTheCleanDomains) {
  TrackBenchOptions o;
  o.sweep = false;
  o.timing = false;
  const TrackBenchResult r = run_track_benchmark(o);
  ASSERT_EQ(r.cases.size(), 27u);
  for (const TrackCase& c : r.cases) {
    EXPECT_TRUE(c.segmentation_exact) << c.task << " " << c.seed << ": " << c.segmentation_problem;
    EXPECT_TRUE(c.same_domain) << c.task << " " << c.seed << ": " << c.clean_domain << " vs "
                               << c.track_domain;
  }
  EXPECT_GE(r.both, 26);
}

TEST(TrackBenchmark, SweepFindsWhereATaskBreaksAndTimesALongTrack) {
  TrackBenchOptions o;
  o.tasks = {"stacking"};
  o.seeds = 2;
  o.infer = false;
  // 0 and 40 mm: clean tracks import as recorded; at 40 mm of position noise (4 cm, most of a
  // block's height) the stacking tracks no longer give the recorded logical trajectory (objects at
  // rest are set down on the surface under them within 2 cm, so 20 mm is not enough to break it).
  o.sweep_step_mm = 40;
  o.sweep_max_mm = 40;
  o.timing_frames = 2000;
  const TrackBenchResult r = run_track_benchmark(o);
  ASSERT_EQ(r.sweeps.size(), 1u);
  ASSERT_EQ(r.sweeps[0].points.size(), 2u);
  EXPECT_EQ(r.sweeps[0].points[0].passed, 2);  // no noise
  ASSERT_TRUE(r.sweeps[0].breaks_at_mm.has_value());
  EXPECT_EQ(*r.sweeps[0].breaks_at_mm, 40.0);
  EXPECT_LT(r.sweeps[0].points[1].passed, 2);
  ASSERT_TRUE(r.timing.has_value());
  EXPECT_EQ(r.timing->frames, 2000);
  EXPECT_EQ(r.timing->objects, 10);
  EXPECT_TRUE(r.timing->segmentation_ok);
  EXPECT_GT(r.timing->import_ms, 0);
}

}  // namespace
}  // namespace di::experiments

#include "core/timer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace di {
namespace {

TEST(Deadline, LaterByMovesAFiniteDeadlineOnAndLeavesNeverAlone) {
  const Deadline passed = Deadline::after_seconds(0);
  EXPECT_TRUE(passed.expired());
  const Deadline moved = passed.later_by(3600);
  EXPECT_FALSE(moved.expired());
  EXPECT_TRUE(moved.finite());
  EXPECT_GT(moved.seconds_left(), 3500);
  EXPECT_LE(moved.seconds_left(), 3600);
  // Moved back, it has passed again.
  EXPECT_TRUE(moved.later_by(-3600).expired());
  const Deadline never = Deadline::never().later_by(5);
  EXPECT_FALSE(never.finite());
  EXPECT_TRUE(std::isinf(never.seconds_left()));
}

}  // namespace
}  // namespace di

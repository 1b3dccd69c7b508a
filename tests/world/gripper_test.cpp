#include "world/gripper.h"

#include <gtest/gtest.h>

namespace di::world {
namespace {

// data/robots/panda.urdf: each finger's collision box is 0.02 x 0.018 x 0.05 m, centred 0.03 m
// below its joint, which sits 0.0584 m below the hand; the tcp is 0.1034 m below the hand. So the
// fingers are 1.8 cm thick along the closing axis and their tips reach 0.0584 + 0.03 + 0.025 -
// 0.1034 = 1 cm beyond the tcp.
TEST(FingerGeometry, PandaFromItsUrdf) {
  const FingerGeometry f = finger_geometry(Robot::panda());
  EXPECT_NEAR(f.thickness, 0.018, 1e-9);
  EXPECT_NEAR(f.reach, 0.01, 1e-9);
}

}  // namespace
}  // namespace di::world

#include "world/robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "core/error.h"

namespace di::world {
namespace {

constexpr double kPi = std::numbers::pi;

// Franka Emika's modified DH table, independently of the URDF: T_i = RotX(alpha_{i-1})
// TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i).
Pose dh(double a, double d, double alpha, double theta) {
  Pose t = Pose::Identity();
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  t.translate(Eigen::Vector3d(a, 0, 0));
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, d));
  return t;
}

Pose dh_tcp(const JointVector& q) {
  const double a[] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  Pose t = Pose::Identity();
  for (int i = 0; i < 7; ++i) {
    t = t * dh(a[i], d[i], alpha[i], q[i]);
  }
  t = t * dh(0, 0.107, 0, 0);                                           // flange
  t = t * Pose(Eigen::AngleAxisd(-kPi / 4, Eigen::Vector3d::UnitZ()));  // hand
  t = t * Pose(Eigen::Translation3d(0, 0, 0.1034));                     // tcp
  return t;
}

void expect_pose_near(const Pose& a, const Pose& b, double tol = 1e-9) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol)
      << a.translation().transpose() << " vs " << b.translation().transpose();
  EXPECT_LT((a.linear() - b.linear()).norm(), tol);
}

TEST(Robot, LoadsPandaWithLimits) {
  const Robot r = Robot::panda();
  EXPECT_EQ(r.name(), "panda");
  EXPECT_NEAR(r.lower()[3], -3.0718, 1e-12);
  EXPECT_NEAR(r.upper()[3], -0.0698, 1e-12);
  EXPECT_NEAR(r.lower()[5], -0.0175, 1e-12);
  EXPECT_NEAR(r.upper()[5], 3.7525, 1e-12);
  EXPECT_NEAR(r.upper()[1], 1.7628, 1e-12);
  EXPECT_NEAR(r.max_gripper_width(), 0.08, 1e-12);
  EXPECT_TRUE(r.within_limits(r.home()));
  EXPECT_GE(r.find_link("panda_leftfinger"), 0);
  EXPECT_TRUE(r.adjacent(r.find_link("panda_link7"), r.hand_link()));
  EXPECT_FALSE(r.adjacent(r.find_link("panda_link5"), r.hand_link()));
}

TEST(Robot, ForwardKinematicsAtZeroMatchesHandComputation) {
  const Robot r = Robot::panda();
  const Pose tcp = r.tcp_pose(JointVector::Zero());
  // By hand: flange at (a7, 0, d1 + d3 + d5 - d_flange), pointing down; tcp 0.1034 below it.
  EXPECT_NEAR(tcp.translation().x(), 0.088, 1e-12);
  EXPECT_NEAR(tcp.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(tcp.translation().z(), 0.333 + 0.316 + 0.384 - 0.107 - 0.1034, 1e-12);
  EXPECT_NEAR(tcp.linear().col(2).z(), -1.0, 1e-12);
  expect_pose_near(tcp, dh_tcp(JointVector::Zero()));
}

TEST(Robot, ForwardKinematicsMatchesDhTable) {
  const Robot r = Robot::panda();
  JointVector q;
  q << 0.3, -0.5, 0.2, -2.0, 0.4, 1.6, -0.7;
  expect_pose_near(r.tcp_pose(q), dh_tcp(q));
  expect_pose_near(r.tcp_pose(r.home()), dh_tcp(r.home()));
  Rng rng(7);
  for (int i = 0; i < 50; ++i) {
    const JointVector x = r.random_configuration(rng);
    expect_pose_near(r.tcp_pose(x), dh_tcp(x));
  }
}

TEST(Robot, LinkFramesEndAtTcpAndFingersOpen) {
  const Robot r = Robot::panda();
  std::vector<Pose> frames;
  r.link_frames(r.home(), 0.06, frames);
  expect_pose_near(frames[static_cast<std::size_t>(r.tcp_frame())], r.tcp_pose(r.home()));
  const auto& links = r.links();
  const Pose& left = frames[static_cast<std::size_t>(links[r.find_link("panda_leftfinger")].frame)];
  const Pose& right =
      frames[static_cast<std::size_t>(links[r.find_link("panda_rightfinger")].frame)];
  EXPECT_NEAR((left.translation() - right.translation()).norm(), 0.06, 1e-12);
}

TEST(Robot, IkRoundTripsFromRandomReachablePoses) {
  const Robot r = Robot::panda();
  Rng rng(42);
  int solved = 0;
  constexpr int kTrials = 100;
  for (int i = 0; i < kTrials; ++i) {
    const JointVector truth = r.random_configuration(rng);
    const Pose target = r.tcp_pose(truth);
    auto q = r.ik(target, r.home(), rng);
    if (!q) {
      continue;
    }
    ++solved;
    EXPECT_TRUE(r.within_limits(*q));
    expect_pose_near(r.tcp_pose(*q), target, 2e-4);
  }
  EXPECT_GE(solved, kTrials * 95 / 100);
}

TEST(Robot, IkIsDeterministicForASeed) {
  const Robot r = Robot::panda();
  const Pose target = r.tcp_pose(r.home()) * Pose(Eigen::Translation3d(0.1, 0.05, -0.1));
  Rng a(5), b(5);
  auto qa = r.ik(target, JointVector::Zero(), a);
  auto qb = r.ik(target, JointVector::Zero(), b);
  ASSERT_TRUE(qa && qb);
  EXPECT_EQ(*qa, *qb);
}

// One Robot used by two threads at once gives what it gives on one: forward kinematics and IK keep
// no state between calls (KDL's joints cache their last pose, which raced and changed results
// with the thread count before).
TEST(Robot, ConcurrentUseGivesTheSameResultsAsSequential) {
  const Robot robot = Robot::panda();
  Rng rng(21);
  std::vector<JointVector> qs;
  for (int i = 0; i < 100000; ++i)
    qs.push_back(robot.random_configuration(rng));
  auto work = [&](std::size_t begin, std::size_t step, std::vector<Pose>& poses,
                  std::vector<std::optional<JointVector>>& solutions) {
    for (std::size_t i = begin; i < qs.size(); i += step) {
      poses[i] = robot.tcp_pose(qs[i]);
      if (i % 500 < 2) {
        Rng local(i);
        solutions[i] = robot.ik(poses[i], robot.home(), local, {.restarts = 2});
      }
    }
  };
  std::vector<Pose> alone(qs.size());
  std::vector<std::optional<JointVector>> alone_ik(qs.size());
  work(0, 1, alone, alone_ik);
  std::vector<Pose> shared(qs.size());
  std::vector<std::optional<JointVector>> shared_ik(qs.size());
  std::thread a([&] { work(0, 2, shared, shared_ik); });
  std::thread b([&] { work(1, 2, shared, shared_ik); });
  a.join();
  b.join();
  for (std::size_t i = 0; i < qs.size(); ++i) {
    EXPECT_TRUE(shared[i].matrix() == alone[i].matrix()) << i;
    ASSERT_EQ(shared_ik[i].has_value(), alone_ik[i].has_value()) << i;
    if (alone_ik[i]) {
      EXPECT_TRUE(*shared_ik[i] == *alone_ik[i]) << i;
    }
  }
}

TEST(Robot, IkFailsForUnreachablePose) {
  const Robot r = Robot::panda();
  Rng rng(1);
  IkOptions opt;
  opt.restarts = 5;
  EXPECT_FALSE(r.ik(make_pose(2.0, 0, 0.5), r.home(), rng, opt));
}

TEST(Robot, BadUrdfFails) {
  EXPECT_THROW(Robot::load("/nonexistent/robot.urdf"), InputError);
}

}  // namespace
}  // namespace di::world

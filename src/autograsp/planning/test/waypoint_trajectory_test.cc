#include "autograsp/planning/waypoint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autograsp::planning {
namespace {

TimingLimits Limits(double v, double a, int n = 2) {
  TimingLimits l;
  l.max_velocity = Eigen::VectorXd::Constant(n, v);
  l.max_acceleration = Eigen::VectorXd::Constant(n, a);
  return l;
}

TEST(WaypointTrajectoryTest, VelocityBoundSegmentPeaksAtTheLimitHalfway) {
  // 1 rad at 1 rad/s: T = 15/8 s (the quintic's peak rate is 15 / (8 T)).
  auto t = WaypointTrajectory::Create({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0.5)},
                                      Limits(1, 10));
  ASSERT_TRUE(t.ok()) << t.status().ToString();
  EXPECT_NEAR(t->duration_s(), 1.875, 1e-12);
  const JointState mid = t->Sample(0.9375);
  EXPECT_NEAR(mid.qd[0], 1.0, 1e-12);
  EXPECT_NEAR(mid.q[0], 0.5, 1e-12);
  EXPECT_NEAR(mid.q[1], 0.25, 1e-12);  // on the straight line
  const LimitCheck c = CheckLimits(*t, Limits(1, 10));
  EXPECT_EQ(c.violations(), 0);
  EXPECT_NEAR(c.peak_velocity_ratio, 1.0, 1e-6);  // 1 kHz samples straddle the peak
}

TEST(WaypointTrajectoryTest, AccelerationAndJerkBoundSegments) {
  // 0.01 rad with a = 1: T = sqrt(10/sqrt(3) * 0.01) s; peak |qdd| = a.
  TimingLimits l = Limits(1, 1);
  auto t = WaypointTrajectory::Create({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.01, 0)}, l);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->duration_s(), std::sqrt(10 / std::sqrt(3.0) * 0.01), 1e-12);
  LimitCheck c = CheckLimits(*t, l, 100000);
  EXPECT_EQ(c.violations(), 0);
  EXPECT_NEAR(c.peak_acceleration_ratio, 1.0, 1e-3);
  // A jerk limit that binds: T = cbrt(60 d / j).
  l.max_jerk = Eigen::VectorXd::Constant(2, 2.0);
  t = WaypointTrajectory::Create({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.01, 0)}, l);
  ASSERT_TRUE(t.ok());
  EXPECT_NEAR(t->duration_s(), std::cbrt(60 * 0.01 / 2.0), 1e-12);
  EXPECT_EQ(CheckLimits(*t, l).violations(), 0);
}

TEST(WaypointTrajectoryTest, StopsAtEveryWaypointAndTheCheckCanFail) {
  const std::vector<Eigen::VectorXd> w = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                          Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 2)};
  auto t = WaypointTrajectory::Create(w, Limits(2, 5));
  ASSERT_TRUE(t.ok());
  ASSERT_EQ(t->segment_starts_s().size(), 4u);
  for (size_t k = 0; k < w.size(); ++k) {
    const JointState s = t->Sample(t->segment_starts_s()[k]);
    EXPECT_TRUE(s.q.isApprox(w[k], 1e-12)) << k;
    EXPECT_LT(s.qd.norm(), 1e-12) << k;
  }
  EXPECT_EQ(CheckLimits(*t, Limits(2, 5)).violations(), 0);
  // Checked against limits tighter than it was timed for, it breaks them.
  const LimitCheck tight = CheckLimits(*t, Limits(1.5, 3));
  EXPECT_GT(tight.velocity_violations, 0);
  EXPECT_GT(tight.acceleration_violations, 0);
}

TEST(WaypointTrajectoryTest, BadInputIsNamed) {
  EXPECT_FALSE(WaypointTrajectory::Create({Eigen::Vector2d(0, 0)}, Limits(1, 1)).ok());
  auto bad = WaypointTrajectory::Create({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)},
                                        Limits(1, -1));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("max_acceleration[0]"), std::string::npos);
  auto size = WaypointTrajectory::Create({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)},
                                         Limits(1, 1, 3));
  ASSERT_FALSE(size.ok());
  EXPECT_NE(size.status().message().find("max_velocity has 3 entries"), std::string::npos);
}

}  // namespace
}  // namespace autograsp::planning

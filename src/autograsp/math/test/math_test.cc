#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/math/pose.h"
#include "autograsp/math/statistics.h"

namespace autograsp {
namespace {

TEST(PoseTest, ComposeFollowsFrameNotation) {
  const Pose X_WA = MakePose(RotZ(M_PI / 2), Vec3(1, 0, 0));
  const Pose X_AB = Translation(Vec3(1, 0, 0));
  const Pose X_WB = X_WA * X_AB;
  EXPECT_NEAR((X_WB.translation() - Vec3(1, 1, 0)).norm(), 0, 1e-12);
}

TEST(PoseTest, MujocoQuaternionOrder) {
  // 90 deg about z in MuJoCo's (w, x, y, z).
  const Quat q = QuatFromWxyz({std::sqrt(0.5), 0, 0, std::sqrt(0.5)});
  EXPECT_NEAR((q * Vec3::UnitX() - Vec3::UnitY()).norm(), 0, 1e-12);
  const auto wxyz = QuatToWxyz(q);
  EXPECT_NEAR(wxyz[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(wxyz[3], std::sqrt(0.5), 1e-12);
}

TEST(PoseTest, PeriodicDistance) {
  EXPECT_NEAR(PeriodicAngleDistance(179 * M_PI / 180, 1 * M_PI / 180, M_PI), 2 * M_PI / 180,
              1e-12);
  EXPECT_NEAR(WrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(RotationAngle(RotZ(0.3), RotZ(-0.2)), 0.5, 1e-12);
}

TEST(StatisticsTest, SummaryAndWilson) {
  const SampleSummary s = Summarize({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.max, 5);
  EXPECT_NEAR(s.p95, 4.8, 1e-12);
  // Wilson interval for 19/20 (known value ~[0.764, 0.991]).
  const auto [lo, hi] = Wilson95(19, 20);
  EXPECT_NEAR(lo, 0.7639, 1e-3);
  EXPECT_NEAR(hi, 0.9911, 1e-3);
}

}  // namespace
}  // namespace autograsp

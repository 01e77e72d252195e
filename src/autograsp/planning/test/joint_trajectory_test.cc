#include "autograsp/planning/joint_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace autograsp::planning {
namespace {

using Eigen::VectorXd;

VectorXd V2(double a, double b) { return (VectorXd(2) << a, b).finished(); }

// q(t) = (t^3 - 2t, 0.5 t^2 + 1): a cubic, so Hermite with exact velocities
// reproduces it exactly between any samples.
VectorXd Q(double t) { return V2(t * t * t - 2 * t, 0.5 * t * t + 1); }
VectorXd Qd(double t) { return V2(3 * t * t - 2, t); }
VectorXd Qdd(double t) { return V2(6 * t, 1); }

TEST(JointTrajectoryTest, HermiteReproducesCubicsAndPassesThroughSamples) {
  std::vector<double> t = {0.0, 0.3, 0.5, 1.2, 2.0};
  std::vector<VectorXd> q, qd;
  for (double ti : t) q.push_back(Q(ti)), qd.push_back(Qd(ti));
  auto r = JointTrajectory::Create(t, q, qd, {{"a", 0.0, 1.2}, {"b", 1.2, 2.0}});
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const JointTrajectory& traj = r.value();
  EXPECT_EQ(traj.num_joints(), 2);
  EXPECT_EQ(traj.num_samples(), 5);
  EXPECT_DOUBLE_EQ(traj.duration_s(), 2.0);
  for (double ti = 0; ti <= 2.0; ti += 0.05) {
    const JointState s = traj.Sample(ti);
    EXPECT_LT((s.q - Q(ti)).norm(), 1e-12) << ti;
    EXPECT_LT((s.qd - Qd(ti)).norm(), 1e-11) << ti;
    EXPECT_LT((s.qdd - Qdd(ti)).norm(), 1e-9) << ti;
  }
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_LT((traj.Sample(t[i]).q - q[i]).norm(), 1e-14);
    EXPECT_LT((traj.Sample(t[i]).qd - qd[i]).norm(), 1e-12);
  }
  // Clamped outside.
  EXPECT_LT((traj.Sample(-1).q - Q(0)).norm(), 1e-14);
  EXPECT_LT((traj.Sample(5).q - Q(2)).norm(), 1e-12);
  // max |qd|: joint 0 peaks at t = 2 (3*4 - 2 = 10), joint 1 at t = 2 (2).
  EXPECT_DOUBLE_EQ(traj.MaxAbsVelocity()[0], 10.0);
  EXPECT_DOUBLE_EQ(traj.MaxAbsVelocity()[1], 2.0);
  EXPECT_DOUBLE_EQ(traj.max_abs_velocity(), 10.0);
  EXPECT_EQ(traj.SpanIndexAt(0.7), 0);
  EXPECT_EQ(traj.SpanIndexAt(1.2), 1);
  EXPECT_EQ(traj.SpanIndexAt(3.0), -1);
}

TEST(JointTrajectoryTest, RejectsMalformedSamples) {
  const std::vector<VectorXd> q2 = {V2(0, 0), V2(1, 1)};
  EXPECT_EQ(JointTrajectory::Create({0.0}, {V2(0, 0)}, {V2(0, 0)}).status().code(),
            StatusCode::kInvalidInput);
  auto not_increasing = JointTrajectory::Create({0.0, 0.0}, q2, q2);
  EXPECT_NE(not_increasing.status().message().find("sample 1"), std::string::npos);
  auto sizes = JointTrajectory::Create({0.0, 1.0}, {V2(0, 0), VectorXd::Zero(3)}, q2);
  EXPECT_EQ(sizes.status().code(), StatusCode::kInvalidInput);
  auto nan = JointTrajectory::Create({0.0, 1.0}, {V2(0, NAN), V2(0, 0)}, q2);
  EXPECT_NE(nan.status().message().find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace autograsp::planning

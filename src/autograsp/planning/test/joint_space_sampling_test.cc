#include "autograsp/planning/joint_space_sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "autograsp/robot/robot_model.h"

namespace autograsp::planning {
namespace {

using Eigen::VectorXd;
namespace sn = segment_names;

// The Baxter-like right arm, base B -> grasp site G (so X_PG = identity), and
// the pick-and-place scene of models/scenes/pick_place.{xml,json}.
const robot::ArmKinematics& RightArm() {
  static const robot::ArmKinematics arm = [] {
    auto model = robot::RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                             "/models/robots/baxter_like/model.xml");
    if (!model.ok()) throw std::runtime_error(model.status().ToString());
    auto a = robot::ArmKinematics::Create(model.value(), "base", "r_grip");
    if (!a.ok()) throw std::runtime_error(a.status().ToString());
    return std::move(a).value();
  }();
  return arm;
}

VectorXd HomeQ() {
  VectorXd q(7);
  q << -0.3912, -1.4593, 0.5526, 1.8082, -0.0618, 1.2389, -2.1774;
  return q;
}

// Table frame T: on the table top (z = 0.72 in B), at the table's centre.
const Pose kX_BT = Translation(Vec3(0.72, -0.2, 0.72));
// Item centres in T (scene: object (0.69, 0, 0.745), obstacle (0.69, -0.215,
// 0.79), pad (0.69, -0.43, 0.722) in B), heights from pick_place_items.json.
const Vec3 kObject(-0.03, 0.2, 0.025);
const Vec3 kObstacle(-0.03, -0.015, 0.07);
const Vec3 kPad(-0.03, -0.23, 0.002);
constexpr double kHObject = 0.05, kHObstacle = 0.14, kHPad = 0.004;

SampleOptions Options() {
  SampleOptions o;
  o.X_RT = kX_BT;
  return o;
}

// A full pick-and-place: approach, grasp, lift, carry_over (the spline, with a
// yaw), place, release, retreat, from the home configuration.
// `obstacle_offset` moves the obstacle off the object-pad midpoint, so the
// paper closure's horizontal velocity jump at t_opr/2 is exercised.
CartesianPath PickAndPlacePath(double carry_yaw_rad, const Vec3& obstacle_offset = Vec3::Zero()) {
  const Pose X_TG_home = kX_BT.inverse() * RightArm().ForwardKinematics(HomeQ());
  // Top grasp, jaws (G y) across the object's narrow side (its y): G x = -T x
  // (of the two symmetric choices, the one a -90 deg yaw from home, which keeps
  // r_w2 away from its lower limit).
  const Mat3 R_TG_grasp = RotZ(M_PI) * RotX(M_PI);
  const Pose X_OG = MakePose(R_TG_grasp, Vec3(0, 0, 0.01));  // object yaw 0: R_TO = I
  const Pose X_TO_rest = Translation(kObject);
  const Pose X_TG_grasp = X_TO_rest * X_OG;
  const Pose X_TG_pre = Translation(Vec3(0, 0, 0.10)) * X_TG_grasp;
  const Vec3 lift(0, 0, 0.03);

  LiftOverSplineOptions so;
  so.duration_s = 4.0;
  auto spline = LiftOverSpline::Create(kObject + lift, kHObject, kObstacle + obstacle_offset,
                                       kHObstacle, kPad, kHPad, so);
  EXPECT_TRUE(spline.ok()) << spline.status().ToString();
  auto carry = LiftOverSegment::Create(spline.value(), Mat3::Identity(), carry_yaw_rad, X_OG);
  EXPECT_TRUE(carry.ok());

  CartesianPath path(X_TG_home);
  EXPECT_TRUE(path.AppendLine(sn::kApproach, X_TG_pre, 4.5).ok());
  EXPECT_TRUE(path.AppendLine(sn::kApproach, X_TG_grasp, 1.5).ok());
  EXPECT_TRUE(path.AppendDwell(sn::kGrasp, 0.5).ok());
  EXPECT_TRUE(path.AppendLine(sn::kLift, Translation(lift) * X_TG_grasp, 1.0).ok());
  EXPECT_TRUE(path.Append(sn::kCarryOver, carry.value()).ok());
  // K2 = 0.6 ends the object's bottom 0.1 h_obj above the pad: set it down.
  const double above = (so.k2 - 0.5) * kHObject;
  EXPECT_TRUE(
      path.AppendLine(sn::kPlace, Translation(Vec3(0, 0, -above)) * path.end_pose(), 0.5).ok());
  EXPECT_TRUE(path.AppendDwell(sn::kRelease, 0.5).ok());
  EXPECT_TRUE(
      path.AppendLine(sn::kRetreat, Translation(Vec3(0, 0, 0.10)) * path.end_pose(), 1.0).ok());
  return path;
}

void ExpectReachablePathMatchesFk(const Vec3& obstacle_offset) {
  const CartesianPath path = PickAndPlacePath(0.4, obstacle_offset);
  SampleDiagnostics diag;
  auto r = SampleIntoJointSpace(path, RightArm(), HomeQ(), Options(), &diag);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const JointTrajectory& traj = r.value();
  EXPECT_NEAR(traj.duration_s(), path.duration_s(), 1e-12);
  EXPECT_GE(traj.num_samples(), static_cast<int>(path.duration_s() / 0.02));
  EXPECT_EQ(diag.num_samples, traj.num_samples());
  ASSERT_EQ(traj.spans().size(), path.segments().size());
  EXPECT_EQ(traj.spans()[4].name, sn::kCarryOver);

  // Every stored sample: FK matches the path.
  for (int k = 0; k < traj.num_samples(); ++k) {
    const double t = traj.times_s()[k];
    const Pose X_BG = RightArm().ForwardKinematics(traj.positions()[k]);
    const Pose X_BG_path = kX_BT * path.PoseAt(t);
    ASSERT_LT((X_BG.translation() - X_BG_path.translation()).norm(), 5e-4) << "t=" << t;
    ASSERT_LT(RotationAngle(X_BG.linear(), X_BG_path.linear()), 5e-3) << "t=" << t;
    ASSERT_TRUE(RightArm().WithinLimits(traj.positions()[k], -0.02 + 1e-12));
  }
  // Between samples too (Hermite interpolation), and the stored velocities
  // reproduce the path's twist through the Jacobian.
  for (double t = 0.013; t < path.duration_s(); t += 0.37) {
    const JointState s = traj.Sample(t);
    const Pose X_BG = RightArm().ForwardKinematics(s.q);
    EXPECT_LT((X_BG.translation() - (kX_BT * path.PoseAt(t)).translation()).norm(), 5e-4)
        << "t=" << t;
  }
  for (int k = 0; k < traj.num_samples(); k += 25) {
    const Twist V = RightArm().Jacobian(traj.positions()[k]) * traj.velocities()[k];
    const Twist V_path = path.TwistAt(traj.times_s()[k]);  // T and B axes agree here
    EXPECT_LT((V - V_path).norm(), 1e-3 + 0.02 * V_path.norm()) << "k=" << k;
  }
  // Starts and ends at rest; velocities below the limit.
  EXPECT_LT(traj.velocities().front().norm(), 1e-12);
  EXPECT_LT(traj.velocities().back().norm(), 1e-12);
  EXPECT_LE(traj.max_abs_velocity(), 1.5);
  EXPECT_LT(diag.max_joint_step_rad, 0.1);
  EXPECT_LT(diag.max_interpolation_error_m, 1e-3);
}

TEST(JointSpaceSamplingTest, ReachablePathMatchesFkWithinHalfMillimetre) {
  ExpectReachablePathMatchesFk(Vec3::Zero());
}

TEST(JointSpaceSamplingTest, ReachablePathWithMidpointVelocityJump) {
  // 3 cm off the midpoint in x and y: a 6 cm/s jump per axis at t_opr/2.
  ExpectReachablePathMatchesFk(Vec3(0.03, 0.03, 0));
}

TEST(JointSpaceSamplingTest, UnreachableSegmentIsNamed) {
  const Pose X_TG_home = kX_BT.inverse() * RightArm().ForwardKinematics(HomeQ());
  CartesianPath path(X_TG_home);
  ASSERT_TRUE(
      path.AppendLine(sn::kApproach, Translation(Vec3(0.05, 0, -0.05)) * X_TG_home, 1.0).ok());
  // 1.5 m further out along T's x: far beyond the arm's reach. Near the
  // boundary the arm straightens (a singularity), so the velocity or step
  // check usually fires before IK itself fails; either names the segment.
  ASSERT_TRUE(
      path.AppendLine("reach_far", Translation(Vec3(1.5, 0, 0)) * path.end_pose(), 4.0).ok());
  auto r = SampleIntoJointSpace(path, RightArm(), HomeQ(), Options());
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(r.status().code() == StatusCode::kNoSolution ||
              r.status().code() == StatusCode::kLimitExceeded)
      << r.status().ToString();
  EXPECT_NE(r.status().message().find("segment 'reach_far'"), std::string::npos)
      << r.status().message();
  EXPECT_EQ(r.status().message().find("segment 'approach'"), std::string::npos);

  // A target far away from the first pose fails IK at once (kNoSolution).
  CartesianPath jump(X_TG_home);
  ASSERT_TRUE(jump.AppendLine(sn::kApproach, Translation(Vec3(0, 0, -0.1)) * X_TG_home, 1.0).ok());
  ASSERT_TRUE(
      jump.AppendLine(sn::kCarryOver, Translation(Vec3(2.0, 0, 0)) * jump.end_pose(), 0.04).ok());
  auto rj = SampleIntoJointSpace(jump, RightArm(), HomeQ(), Options());
  ASSERT_FALSE(rj.ok());
  EXPECT_NE(rj.status().message().find("segment 'carry_over'"), std::string::npos)
      << rj.status().message();
}

TEST(JointSpaceSamplingTest, TooFastSegmentExceedsVelocityLimit) {
  const Pose X_TG_home = kX_BT.inverse() * RightArm().ForwardKinematics(HomeQ());
  CartesianPath path(X_TG_home);
  // 30 cm in 0.3 s: peak tool speed ~1.9 m/s.
  ASSERT_TRUE(path.AppendLine(sn::kRetreat, Translation(Vec3(0.3, 0, 0)) * X_TG_home, 0.3).ok());
  auto r = SampleIntoJointSpace(path, RightArm(), HomeQ(), Options());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kLimitExceeded) << r.status().ToString();
  EXPECT_NE(r.status().message().find("segment 'retreat'"), std::string::npos);
  EXPECT_NE(r.status().message().find("joint r_"), std::string::npos) << r.status().message();
  // The same line slowed down is fine.
  CartesianPath slow(X_TG_home);
  ASSERT_TRUE(slow.AppendLine(sn::kRetreat, Translation(Vec3(0.3, 0, 0)) * X_TG_home, 3.0).ok());
  EXPECT_TRUE(SampleIntoJointSpace(slow, RightArm(), HomeQ(), Options()).ok());
}

TEST(JointSpaceSamplingTest, RejectsStartAwayFromArmAndBadOptions) {
  const CartesianPath path = PickAndPlacePath(0.0);
  VectorXd q = HomeQ();
  q[0] += 0.2;  // the tool is ~15 cm from the path's start
  auto r = SampleIntoJointSpace(path, RightArm(), q, Options());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find("segment 'approach' starts"), std::string::npos)
      << r.status().message();

  SampleOptions o = Options();
  o.dt_s = 0;
  EXPECT_NE(SampleIntoJointSpace(path, RightArm(), HomeQ(), o).status().message().find("dt_s"),
            std::string::npos);
  o = Options();
  o.max_joint_velocities_radps = VectorXd::Constant(3, 1.0);
  EXPECT_EQ(SampleIntoJointSpace(path, RightArm(), HomeQ(), o).status().code(),
            StatusCode::kInvalidInput);
}

}  // namespace
}  // namespace autograsp::planning

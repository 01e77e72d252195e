#include "autograsp/planning/joint_space_sampling.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "autograsp/planning/test/pick_place_segment_names.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::planning {
namespace {

using Eigen::VectorXd;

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

// Per joint, the peak |dq/dt| of a trajectory's interpolation, by central
// differences on a fine grid (independent of the stored velocities).
VectorXd DensePeakVelocity(const JointTrajectory& traj) {
  const double h = 1e-4;
  VectorXd peak = VectorXd::Zero(traj.num_joints());
  for (double t = traj.start_time_s() + h; t < traj.end_time_s() - h; t += 0.002) {
    const VectorXd v = (traj.Sample(t + h).q - traj.Sample(t - h).q) / (2 * h);
    peak = peak.cwiseMax(v.cwiseAbs());
  }
  return peak;
}

TEST(JointSpaceSamplingTest, TooFastSegmentExceedsVelocityLimitWithoutTimeScaling) {
  const Pose X_TG_home = kX_BT.inverse() * RightArm().ForwardKinematics(HomeQ());
  CartesianPath path(X_TG_home);
  // 30 cm in 0.3 s: peak tool speed ~1.9 m/s.
  ASSERT_TRUE(path.AppendLine(sn::kRetreat, Translation(Vec3(0.3, 0, 0)) * X_TG_home, 0.3).ok());
  SampleOptions o = Options();
  o.max_time_scale = 1;  // no slowing down
  auto r = SampleIntoJointSpace(path, RightArm(), HomeQ(), o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kLimitExceeded) << r.status().ToString();
  EXPECT_NE(r.status().message().find("segment 'retreat'"), std::string::npos);
  EXPECT_NE(r.status().message().find("joint r_"), std::string::npos) << r.status().message();
  // The same line slowed down is fine.
  CartesianPath slow(X_TG_home);
  ASSERT_TRUE(slow.AppendLine(sn::kRetreat, Translation(Vec3(0.3, 0, 0)) * X_TG_home, 3.0).ok());
  EXPECT_TRUE(SampleIntoJointSpace(slow, RightArm(), HomeQ(), o).ok());
  // With time scaling allowed but not enough of it, the error says so.
  CartesianPath medium(X_TG_home);
  ASSERT_TRUE(medium.AppendLine(sn::kRetreat, Translation(Vec3(0.3, 0, 0)) * X_TG_home, 1.0).ok());
  o.max_joint_velocity_radps = 0.1;
  o.max_time_scale = 1.5;
  auto r2 = SampleIntoJointSpace(medium, RightArm(), HomeQ(), o);
  ASSERT_EQ(r2.status().code(), StatusCode::kLimitExceeded) << r2.status().ToString();
  EXPECT_NE(r2.status().message().find("slow-down 1.5"), std::string::npos)
      << r2.status().message();
  // The default largest slow-down (issue 15: slow a segment down, do not
  // refuse it) times the first, too-fast line to the limits.
  SampleOptions by_default = Options();
  by_default.max_time_scale = SampleOptions().max_time_scale;
  by_default.max_joint_velocity_radps = 0.2;  // peak 2.4 rad/s: 12 x too fast
  SampleDiagnostics diag;
  auto r3 = SampleIntoJointSpace(medium, RightArm(), HomeQ(), by_default, &diag);
  ASSERT_TRUE(r3.ok()) << r3.status().ToString();
  ASSERT_EQ(diag.segment_time_scales.size(), 1u);
  EXPECT_GT(diag.segment_time_scales[0], 4.0);  // more than the old cap of 4
  EXPECT_LE(diag.max_velocity_ratio, 1.0 + 1e-9);
}

// A segment too fast for the speed limit is slowed down uniformly: the same
// joint-space samples, its duration times r = (peak joint speed at the path's
// timing) / limit, its peak joint speed the limit; a slow segment before it
// keeps its timing.
TEST(JointSpaceSamplingTest, TooFastSegmentIsTimeScaledToTheLimit) {
  const Pose X_TG_home = kX_BT.inverse() * RightArm().ForwardKinematics(HomeQ());
  CartesianPath path(X_TG_home);
  ASSERT_TRUE(path.AppendLine(sn::kApproach, Translation(Vec3(0, 0, -0.05)) * X_TG_home, 2.0).ok());
  // 30 cm in 1 s: peak tool speed 0.56 m/s.
  ASSERT_TRUE(
      path.AppendLine(sn::kRetreat, Translation(Vec3(0.3, 0, 0)) * path.end_pose(), 1.0).ok());

  // Unlimited: the path's own timing; its peak joint speed on the fast segment.
  SampleOptions fast = Options();
  fast.max_joint_velocity_radps = 1e3;
  SampleDiagnostics diag_fast;
  auto r_fast = SampleIntoJointSpace(path, RightArm(), HomeQ(), fast, &diag_fast);
  ASSERT_TRUE(r_fast.ok()) << r_fast.status().ToString();
  EXPECT_NEAR(r_fast->duration_s(), path.duration_s(), 1e-12);
  EXPECT_EQ(diag_fast.segment_time_scales, std::vector<double>({1.0, 1.0}));
  const VectorXd peak_fast = DensePeakVelocity(*r_fast);

  SampleOptions o = Options();
  o.max_joint_velocities_radps = VectorXd::Constant(7, 0.3);
  o.max_joint_velocities_radps[0] = 0.2;  // per-joint limits
  o.max_time_scale = 20;
  SampleDiagnostics diag;
  auto r = SampleIntoJointSpace(path, RightArm(), HomeQ(), o, &diag);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  const JointTrajectory& traj = *r;
  const double ratio = peak_fast.cwiseQuotient(o.max_joint_velocities_radps).maxCoeff();
  ASSERT_GT(ratio, 2.0);  // the fast segment really is too fast
  ASSERT_EQ(diag.segment_time_scales.size(), 2u);
  EXPECT_DOUBLE_EQ(diag.segment_time_scales[0], 1.0);
  EXPECT_NEAR(diag.segment_time_scales[1], ratio, 0.02 * ratio);
  EXPECT_NEAR(traj.duration_s(), 2.0 + 1.0 * diag.segment_time_scales[1], 1e-9);
  ASSERT_EQ(traj.spans().size(), 2u);
  EXPECT_DOUBLE_EQ(traj.spans()[0].t_end_s, 2.0);
  EXPECT_DOUBLE_EQ(traj.spans()[1].t_start_s, 2.0);
  EXPECT_NEAR(traj.spans()[1].t_end_s, traj.end_time_s(), 1e-9);
  // Same geometry: the same samples in joint space.
  ASSERT_EQ(traj.num_samples(), r_fast->num_samples());
  for (int k = 0; k < traj.num_samples(); ++k) {
    ASSERT_LT((traj.positions()[k] - r_fast->positions()[k]).norm(), 1e-12) << k;
  }
  // The peak joint speed of the interpolated motion is the limit (the joint
  // that needed the largest slow-down reaches it, no joint exceeds its own).
  const VectorXd peak = DensePeakVelocity(traj).cwiseQuotient(o.max_joint_velocities_radps);
  EXPECT_NEAR(peak.maxCoeff(), 1.0, 0.02);
  EXPECT_NEAR(diag.max_velocity_ratio, 1.0, 1e-9);
  // Still at rest at both ends, and on the path.
  EXPECT_LT(traj.velocities().back().norm(), 1e-12);
  for (double t = 2.0; t < traj.end_time_s(); t += 0.05) {
    const double t_path = 2.0 + (t - 2.0) / diag.segment_time_scales[1];
    const Pose X_BG = RightArm().ForwardKinematics(traj.Sample(t).q);
    EXPECT_LT((X_BG.translation() - (kX_BT * path.PoseAt(t_path)).translation()).norm(), 1e-3);
  }
}

// Redundancy: while the tool travels, the self-motion drifts toward the
// preferred posture; at a constrained minimum of |q - q_posture|^2 over the
// self-motion (the known answer) the null-space part of q_posture - q is zero.
// The tool's path is the same with and without it; at rest nothing drifts.
TEST(JointSpaceSamplingTest, PostureDriftReachesTheSelfMotionOptimumOnThePath) {
  const robot::ArmKinematics& arm = RightArm();
  const Pose X_TG_home = kX_BT.inverse() * arm.ForwardKinematics(HomeQ());
  CartesianPath path(X_TG_home);
  // Out and back three times: 1.2 m of travel, ending where it started.
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(path.AppendLine(sn::kApproach, Translation(Vec3(0, 0.2, 0)) * X_TG_home, 1.5).ok());
    ASSERT_TRUE(path.AppendLine(sn::kRetreat, X_TG_home, 1.5).ok());
  }
  auto null_space = [&](const VectorXd& q) {
    const robot::Jacobian6X J = arm.Jacobian(q);
    return Eigen::MatrixXd(Eigen::MatrixXd::Identity(7, 7) -
                           J.completeOrthogonalDecomposition().pseudoInverse() * J);
  };
  // A preferred posture 1 rad along the self-motion from home.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(arm.Jacobian(HomeQ()), Eigen::ComputeFullV);
  const VectorXd q_posture = HomeQ() + 1.0 * svd.matrixV().col(6);
  auto null_gap = [&](const VectorXd& q) { return (null_space(q) * (q_posture - q)).norm(); };

  SampleOptions off = Options();
  off.posture_travel_m = 0;
  auto r_off = SampleIntoJointSpace(path, arm, HomeQ(), off);
  ASSERT_TRUE(r_off.ok()) << r_off.status().ToString();
  SampleOptions on = Options();
  on.posture_travel_m = 0.1;
  on.q_posture = q_posture;
  auto r_on = SampleIntoJointSpace(path, arm, HomeQ(), on);
  ASSERT_TRUE(r_on.ok()) << r_on.status().ToString();
  // Without q_posture: the centres of the joint ranges (models/robots/baxter_like/model.xml).
  SampleOptions centres = on;
  centres.q_posture.resize(0);
  auto r_default = SampleIntoJointSpace(path, arm, HomeQ(), centres);
  centres.q_posture = (VectorXd(7) << 0, -0.55, 0, 1.284, 0, 0.26165, 0).finished();
  auto r_centres = SampleIntoJointSpace(path, arm, HomeQ(), centres);
  ASSERT_TRUE(r_default.ok() && r_centres.ok());
  EXPECT_LT((r_default->positions().back() - r_centres->positions().back()).norm(), 1e-9);

  const double gap_start = null_gap(HomeQ());
  const double gap_off = null_gap(r_off->positions().back());
  const double gap_on = null_gap(r_on->positions().back());
  ASSERT_GT(gap_start, 0.9);            // home is far from the optimum
  EXPECT_GT(gap_off, 0.5 * gap_start);  // minimum norm keeps (about) the posture
  // 12 e-foldings of travel: at the optimum, up to the drift's first-order
  // lag behind it (the optimum moves with the tool; 0.019 here).
  EXPECT_LT(gap_on, 0.04 * gap_start);
  // The same tool path, samples and between them.
  for (double t = 0; t <= path.duration_s(); t += 0.031) {
    const Pose X_on = arm.ForwardKinematics(r_on->Sample(t).q);
    EXPECT_LT((X_on.translation() - (kX_BT * path.PoseAt(t)).translation()).norm(), 1e-3) << t;
    EXPECT_LT(RotationAngle(X_on.linear(), (kX_BT * path.PoseAt(t)).linear()), 5e-3) << t;
  }
  // The stored velocities include the drift: they integrate to the samples.
  for (int k = 0; k + 1 < r_on->num_samples(); ++k) {
    const double dt = r_on->times_s()[k + 1] - r_on->times_s()[k];
    const VectorXd mid = 0.5 * (r_on->velocities()[k] + r_on->velocities()[k + 1]) * dt;
    ASSERT_LT((mid - (r_on->positions()[k + 1] - r_on->positions()[k])).norm(), 2e-3) << k;
  }

  // A dwell: the tool rests, so the posture does not move.
  CartesianPath dwell(X_TG_home);
  ASSERT_TRUE(dwell.AppendDwell(sn::kGrasp, 1.0).ok());
  auto r_dwell = SampleIntoJointSpace(dwell, arm, HomeQ(), on);
  ASSERT_TRUE(r_dwell.ok());
  for (const VectorXd& q : r_dwell->positions()) EXPECT_LT((q - HomeQ()).norm(), 1e-9);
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

// The panda_like package: it loads, and its manipulator chain is Franka Emika
// Panda's modified (Craig) DH table, checked against an independent product of
// the table's rows (not the MJCF reader).
#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/common/rng.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"

namespace autograsp::robot {
namespace {

const std::string kPanda = std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/panda_like";

/// Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i): one row of a modified DH table.
Pose ModifiedDhRow(double a, double alpha, double theta, double d) {
  return MakePose(RotX(alpha), Vec3::Zero()) * Translation(Vec3(a, 0, 0)) *
         MakePose(RotZ(theta), Vec3::Zero()) * Translation(Vec3(0, 0, d));
}

/// X_B_E (flange) of the Panda from its published table, m.
Pose PandaDhFlangePose(const Eigen::VectorXd& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Pose X = Pose::Identity();
  for (int i = 0; i < 7; ++i) X = X * ModifiedDhRow(a[i], alpha[i], q[i], d[i]);
  return X * Translation(Vec3(0, 0, 0.107));
}

/// X_B_G: the flange, the hand turned -pi/4 about E z, the tool centre point
/// 0.1034 m along the hand's z.
Pose PandaDhToolPose(const Eigen::VectorXd& q) {
  return PandaDhFlangePose(q) * MakePose(RotZ(-M_PI / 4), Vec3::Zero()) *
         Translation(Vec3(0, 0, 0.1034));
}

double MaxAbsDifference(const Pose& a, const Pose& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

TEST(PandaLikePackage, LoadsWithPublishedLimits) {
  Result<RobotPackage> p = LoadRobotPackage(kPanda);
  ASSERT_TRUE(p.ok()) << p.status().ToString();
  const RobotDescription& d = p->description;
  EXPECT_EQ(d.name, "panda_like");
  const ChainDescription& chain = d.manipulator_chain();
  EXPECT_EQ(chain.control, ControlMode::kTorque);
  Result<ArmKinematics> arm = ArmKinematics::Create(p->model, chain.base, d.tool_frame);
  ASSERT_TRUE(arm.ok()) << arm.status().ToString();
  ASSERT_EQ(arm->num_joints(), 7);
  EXPECT_EQ(arm->joint_names(), chain.joints);
  const double lower[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(arm->lower_limits()[i], lower[i]) << i;
    EXPECT_DOUBLE_EQ(arm->upper_limits()[i], upper[i]) << i;
    EXPECT_DOUBLE_EQ(arm->effort_limits()[i], i < 4 ? 87 : 12) << i;
    EXPECT_DOUBLE_EQ(chain.max_velocity_rad_s[i], i < 4 ? 2.175 : 2.61) << i;
  }
  const HandDescription& hand = d.manipulator_hand();
  EXPECT_EQ(hand.kind, HandKind::kParallelJaw);
  EXPECT_DOUBLE_EQ(hand.max_opening_m, 0.08);
  for (const char* role : {"stereo_reference", "stereo_second", "hand_eye"}) {
    Result<CameraDescription> cam = d.CameraForRole(role);
    ASSERT_TRUE(cam.ok()) << role;
    EXPECT_FALSE(cam->optical_frame.empty()) << role;
    EXPECT_TRUE(arm->HasFrame(cam->optical_frame)) << role;
  }
  EXPECT_EQ(d.scenes.count("pick_place"), 1u);
  EXPECT_EQ(d.calibrations.count("stereo"), 1u);
}

TEST(PandaLikePackage, ChainMatchesModifiedDhTable) {
  Result<RobotPackage> p = LoadRobotPackage(kPanda);
  ASSERT_TRUE(p.ok()) << p.status().ToString();
  Result<ArmKinematics> arm = ArmKinematics::Create(p->model, "base", "tcp");
  ASSERT_TRUE(arm.ok()) << arm.status().ToString();
  Rng rng(11);
  std::vector<Eigen::VectorXd> qs = {arm->MidRange(), arm->lower_limits(), arm->upper_limits(),
                                     p->description.manipulator_chain().home_q};
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = rng.Uniform(arm->lower_limits()[i], arm->upper_limits()[i]);
    qs.push_back(q);
  }
  for (const Eigen::VectorXd& q : qs) {
    EXPECT_LT(MaxAbsDifference(arm->ForwardKinematics(q), PandaDhToolPose(q)), 1e-9) << q.transpose();
    EXPECT_LT(MaxAbsDifference(arm->FramePose(q, "flange"), PandaDhFlangePose(q)), 1e-9)
        << q.transpose();
  }
  // The stereo rig is fixed to the base: its optical frames do not move with q.
  const Pose X0 = arm->FramePose(qs[0], "rig_left_optical");
  const Pose X1 = arm->FramePose(qs[5], "rig_left_optical");
  EXPECT_LT(MaxAbsDifference(X0, X1), 1e-15);
}

TEST(PandaLikePackage, HomePointsTheGripperDown) {
  Result<RobotPackage> p = LoadRobotPackage(kPanda);
  ASSERT_TRUE(p.ok()) << p.status().ToString();
  Result<ArmKinematics> arm = ArmKinematics::Create(p->model, "base", "tcp");
  ASSERT_TRUE(arm.ok());
  const Pose X_BG = arm->ForwardKinematics(p->description.manipulator_chain().home_q);
  EXPECT_NEAR(X_BG.linear().col(2).z(), -1.0, 1e-6);
}

}  // namespace
}  // namespace autograsp::robot

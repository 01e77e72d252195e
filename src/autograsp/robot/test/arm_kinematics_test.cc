#include "autograsp/robot/arm_kinematics.h"

#include <gtest/gtest.h>

#include "autograsp/common/check.h"
#include "autograsp/common/rng.h"
#include "autograsp/robot/test/robot_test_util.h"

namespace autograsp::robot {
namespace {

using testing::Baxter;
using testing::DhFlangePose;
using testing::DhGripPose;
using testing::RightArm;

Eigen::VectorXd RandomQ(const ArmKinematics& arm, Rng& rng) {
  Eigen::VectorXd q(arm.num_joints());
  for (int i = 0; i < q.size(); ++i)
    q[i] = rng.Uniform(arm.lower_limits()[i], arm.upper_limits()[i]);
  return q;
}

double PoseDistance(const Pose& a, const Pose& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

TEST(ArmKinematicsTest, ChainJointsLimitsAndEfforts) {
  const ArmKinematics& arm = RightArm();
  ASSERT_EQ(arm.num_joints(), 7);
  const std::vector<std::string> names = {"r_s0", "r_s1", "r_e0", "r_e1", "r_w0", "r_w1", "r_w2"};
  EXPECT_EQ(arm.joint_names(), names);
  EXPECT_DOUBLE_EQ(arm.lower_limits()[1], -2.147);
  EXPECT_DOUBLE_EQ(arm.upper_limits()[3], 2.618);
  EXPECT_DOUBLE_EQ(arm.effort_limits()[0], 50);
  EXPECT_DOUBLE_EQ(arm.effort_limits()[3], 50);
  EXPECT_DOUBLE_EQ(arm.effort_limits()[4], 15);
  EXPECT_DOUBLE_EQ(arm.effort_limits()[6], 15);
  EXPECT_DOUBLE_EQ(arm.armature()[2], 0.05);
  EXPECT_DOUBLE_EQ(arm.damping()[5], 1.0);
  // Links 1-7 (11.4 kg) + flange 0.4 kg + two fingers 0.05 kg.
  EXPECT_NEAR(arm.MovingMass(), 3.0 + 2.0 + 2.5 + 1.2 + 1.3 + 0.9 + 0.5 + 0.4 + 0.1, 1e-12);
}

TEST(ArmKinematicsTest, ForwardKinematicsMatchesPaperDhTable) {
  const ArmKinematics& arm = RightArm();
  Rng rng(7);
  std::vector<Eigen::VectorXd> qs = {Eigen::VectorXd::Zero(7), arm.MidRange(), arm.lower_limits(),
                                     arm.upper_limits()};
  Eigen::VectorXd q(7);
  q << 0.3, -0.6, 1.1, 1.4, -0.7, 0.9, 2.0;
  qs.push_back(q);
  for (int k = 0; k < 20; ++k) qs.push_back(RandomQ(arm, rng));
  for (const Eigen::VectorXd& qk : qs) {
    EXPECT_LT(PoseDistance(arm.ForwardKinematics(qk), DhGripPose(qk)), 1e-9) << qk.transpose();
    EXPECT_LT(PoseDistance(arm.FramePose(qk, "r_flange"), DhFlangePose(qk)), 1e-9)
        << qk.transpose();
  }
}

TEST(ArmKinematicsTest, FramePoseOfCamerasAndRootFrames) {
  const ArmKinematics& arm = RightArm();
  Eigen::VectorXd q(7);
  q << -0.2, 0.4, 0.1, 1.2, 0.3, -0.5, 0.8;
  const Pose X_BC = arm.FramePose(q, "right_hand_camera_optical");
  EXPECT_LT(PoseDistance(X_BC, DhFlangePose(q) * Translation(Vec3(0.045, 0, 0.01))), 1e-9);
  // The head camera is fixed to the root: independent of q.
  const Pose X_BH0 = arm.FramePose(Eigen::VectorXd::Zero(7), "head_camera_optical");
  const Pose X_BH1 = arm.FramePose(q, "head_camera_optical");
  EXPECT_LT(PoseDistance(X_BH0, X_BH1), 1e-15);
  EXPECT_TRUE(X_BH0.translation().isApprox(Vec3(0.15, 0, 1.50), 1e-12));
  EXPECT_TRUE(arm.HasFrame("base"));
  EXPECT_TRUE(arm.FramePose(q, "base").isApprox(Pose::Identity()));
}

TEST(ArmKinematicsTest, FramePoseRejectsNonRigidAndUnknownFrames) {
  const ArmKinematics& arm = RightArm();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  EXPECT_FALSE(arm.HasFrame("r_finger_left"));
  try {
    arm.FramePose(q, "r_finger_left");
    FAIL() << "no throw";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("r_finger_left_joint"), std::string::npos) << e.what();
  }
  EXPECT_THROW(arm.FramePose(q, "no_such_frame"), UsageError);
  EXPECT_THROW(arm.ForwardKinematics(Eigen::VectorXd::Zero(6)), UsageError);
}

TEST(ArmKinematicsTest, CreateErrors) {
  EXPECT_EQ(ArmKinematics::Create(Baxter(), "no_body", "r_grip").status().code(),
            StatusCode::kNotFound);
  EXPECT_EQ(ArmKinematics::Create(Baxter(), "base", "no_site").status().code(),
            StatusCode::kNotFound);
  const Result<ArmKinematics> r = ArmKinematics::Create(Baxter(), "r_link3", "head_camera_optical");
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(ArmKinematics::Create(Baxter(), "r_flange", "r_grip").status().code(),
            StatusCode::kInvalidInput);
}

/// Central-difference Jacobian of a frame: linear from positions, angular from
/// the rotation log of R(q + h e_i) R(q - h e_i)^T.
Jacobian6X NumericJacobian(const std::function<Pose(const Eigen::VectorXd&)>& fk,
                           const Eigen::VectorXd& q) {
  const double h = 1e-6;
  Jacobian6X J(6, q.size());
  for (int i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Pose Xp = fk(qp), Xm = fk(qm);
    J.col(i).head<3>() = (Xp.translation() - Xm.translation()) / (2 * h);
    const Eigen::AngleAxisd aa(Mat3(Xp.linear() * Xm.linear().transpose()));
    J.col(i).tail<3>() = aa.angle() * aa.axis() / (2 * h);
  }
  return J;
}

TEST(ArmKinematicsTest, JacobianMatchesFiniteDifferences) {
  const ArmKinematics& arm = RightArm();
  Rng rng(11);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = RandomQ(arm, rng);
    const Jacobian6X J = arm.Jacobian(q);
    const Jacobian6X Jn =
        NumericJacobian([&](const Eigen::VectorXd& x) { return arm.ForwardKinematics(x); }, q);
    EXPECT_LT((J - Jn).cwiseAbs().maxCoeff(), 1e-7) << "q = " << q.transpose();
    const Jacobian6X Jc = arm.FrameJacobian(q, "right_hand_camera_optical");
    const Jacobian6X Jcn = NumericJacobian(
        [&](const Eigen::VectorXd& x) { return arm.FramePose(x, "right_hand_camera_optical"); }, q);
    EXPECT_LT((Jc - Jcn).cwiseAbs().maxCoeff(), 1e-7);
    // A frame on link 3 does not move with joints 4-7.
    const Jacobian6X J3 = arm.FrameJacobian(q, "r_link3");
    EXPECT_TRUE(J3.rightCols(4).isZero());
    const Jacobian6X J3n =
        NumericJacobian([&](const Eigen::VectorXd& x) { return arm.FramePose(x, "r_link3"); }, q);
    EXPECT_LT((J3 - J3n).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(ArmKinematicsTest, SlideJointsAndJointAnchors) {
  // A slide joint followed by a hinge whose anchor is off the body origin.
  Result<RobotModel> m =
      RobotModel::ParseMjcfString(R"(<mujoco><compiler angle="radian"/><worldbody>
    <body name="root">
      <body name="carriage" pos="0 0 1">
        <joint name="lift" type="slide" axis="0 0 1" range="0 0.5" limited="true"/>
        <body name="arm" pos="0.2 0 0">
          <joint name="swing" axis="0 1 0" pos="-0.1 0 0" ref="0.3"/>
          <site name="tip" pos="0.5 0 0"/>
        </body>
      </body>
    </body></worldbody></mujoco>)");
  ASSERT_TRUE(m.ok()) << m.status().ToString();
  Result<ArmKinematics> arm = ArmKinematics::Create(*m, "root", "tip");
  ASSERT_TRUE(arm.ok()) << arm.status().ToString();
  ASSERT_EQ(arm->num_joints(), 2);
  Eigen::VectorXd q(2);
  q << 0.25, 0.3 + 0.4;  // ref 0.3: rotation by 0.4 about y through (0.1, 0, 1.25)
  const Vec3 pivot(0.1, 0, 1.25);
  const Vec3 expect = pivot + RotY(0.4) * Vec3(0.6, 0, 0);
  EXPECT_TRUE(arm->ForwardKinematics(q).translation().isApprox(expect, 1e-12));
  const Jacobian6X Jn =
      NumericJacobian([&](const Eigen::VectorXd& x) { return arm->ForwardKinematics(x); }, q);
  EXPECT_LT((arm->Jacobian(q) - Jn).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_TRUE(std::isinf(arm->effort_limits()[0]));  // no actuator
  EXPECT_TRUE(std::isinf(arm->upper_limits()[1]));   // unlimited hinge
}

}  // namespace
}  // namespace autograsp::robot

// The head camera's pose in B from the nao_like package's kinematics (base -> torso chain ->
// neck -> optical frame, or a calibrated mount), the joints gathered from chain readings,
// and the handle angle of a pose; the detector's input checks.
#include "autograsp/perception/contour/head_mug_detector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autograsp::perception {
namespace {

const std::string kNao = std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/nao_like";

const robot::RobotPackage& Nao() {
  static const robot::RobotPackage p = robot::LoadRobotPackage(kNao).value();
  return p;
}

TEST(HeadCameraKinematics, NaoLeftEyeThroughTorsoAndNeck) {
  Result<HeadCameraKinematics> k = HeadCameraKinematics::Create(Nao());
  ASSERT_TRUE(k.ok()) << k.status().ToString();
  EXPECT_EQ(k->camera(), "left_eye_camera");
  EXPECT_FALSE(k->calibrated_mount());
  EXPECT_EQ(k->joint_names(),
            (std::vector<std::string>{"TorsoLift", "TorsoRoll", "HeadYaw", "HeadPitch"}));
  // Independent product of the published offsets (docs/nao_like.md): the
  // torso 0.085 m above the base, HeadYaw 0.1265 m above the torso, the eye at
  // (0.055, 0.03, 0.04) from HeadPitch, its optical axis 40 deg below the
  // head's x axis. Standing, HeadYaw 0.3, HeadPitch 0.2.
  Result<Eigen::VectorXd> q =
      k->JointsFromChains({{"torso", Eigen::Vector2d(0, 0)}, {"neck", Eigen::Vector2d(0.3, 0.2)}});
  ASSERT_TRUE(q.ok()) << q.status().ToString();
  const Pose X_BL = k->CameraPose(*q);
  const Mat3 R_yaw(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const Mat3 R_pitch(Eigen::AngleAxisd(0.2, Vec3::UnitY()));
  const Vec3 p_B = Vec3(0, 0, 0.085 + 0.1265) + R_yaw * R_pitch * Vec3(0.055, 0.03, 0.04);
  EXPECT_LT((X_BL.translation() - p_B).norm(), 1e-9) << X_BL.translation().transpose();
  const Vec3 z_head = Vec3(std::cos(40 * M_PI / 180), 0, -std::sin(40 * M_PI / 180));
  EXPECT_LT((X_BL.linear().col(2) - R_yaw * R_pitch * z_head).norm(), 1e-9);
  // Leaning the torso turns the camera with it.
  Result<Eigen::VectorXd> lean = k->JointsFromChains(
      {{"torso", Eigen::Vector2d(0, 0.3)}, {"neck", Eigen::Vector2d(0.3, 0.2)}});
  ASSERT_TRUE(lean.ok());
  EXPECT_GT((k->CameraPose(*lean).translation() - p_B).norm(), 0.05);
}

TEST(HeadCameraKinematics, ACalibratedMountReplacesTheOpticalFrame) {
  StereoCalibration cal;
  CameraMount m;
  m.camera = "left_eye_camera";
  m.body = "head";
  m.X_MC = MakePose(Mat3::Identity(), Vec3(0.1, 0, 0));
  cal.mounts.push_back(m);
  Result<HeadCameraKinematics> k = HeadCameraKinematics::Create(Nao(), &cal);
  ASSERT_TRUE(k.ok()) << k.status().ToString();
  EXPECT_TRUE(k->calibrated_mount());
  const Pose X_BL = k->CameraPose(Eigen::Vector4d(0, 0, 0, 0));
  EXPECT_LT((X_BL.translation() - Vec3(0.1, 0, 0.085 + 0.1265)).norm(), 1e-9);
  EXPECT_LT((X_BL.linear() - Mat3::Identity()).norm(), 1e-9);
}

TEST(HeadCameraKinematics, MissingChainsAndCamerasAreNamed) {
  Result<HeadCameraKinematics> k = HeadCameraKinematics::Create(Nao());
  ASSERT_TRUE(k.ok());
  Result<Eigen::VectorXd> q = k->JointsFromChains({{"neck", Eigen::Vector2d(0, 0)}});
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("TorsoLift"), std::string::npos) << q.status().message();
  q = k->JointsFromChains({{"neck", Eigen::Vector3d(0, 0, 0)}, {"torso", Eigen::Vector2d(0, 0)}});
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("neck"), std::string::npos);
  q = k->JointsFromChains({{"tail", Eigen::Vector2d(0, 0)}});
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.status().message().find("tail"), std::string::npos);
  Result<HeadCameraKinematics> none = HeadCameraKinematics::Create(Nao(), nullptr, "nose_camera");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.status().code(), StatusCode::kNotFound);
}

TEST(HeadMugDetector, HandleYawAboutBaseZ) {
  EXPECT_NEAR(HandleYaw(MakePose(Mat3(Eigen::AngleAxisd(-1.5, Vec3::UnitZ())), Vec3(1, 2, 3))),
              -1.5, 1e-12);
  // A tilted mug: the projection of its x axis.
  const Mat3 R =
      Mat3(Eigen::AngleAxisd(2.5, Vec3::UnitZ())) * Mat3(Eigen::AngleAxisd(0.2, Vec3::UnitY()));
  EXPECT_NEAR(HandleYaw(MakePose(R, Vec3::Zero())), 2.5, 1e-12);
}

TEST(HeadMugDetector, OptionsAndInputsAreChecked) {
  HeadMugDetectorOptions o;
  EXPECT_TRUE(o.Check().ok());
  o.up_B = Vec3::Zero();
  EXPECT_FALSE(o.Check().ok());
  o = HeadMugDetectorOptions();
  o.tracker.lost_threshold = 0.9;  // above detect_threshold
  EXPECT_FALSE(o.Check().ok());
}

}  // namespace
}  // namespace autograsp::perception

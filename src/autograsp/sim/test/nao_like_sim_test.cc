// The nao_like package in the sim: a SimWorld from the paper-000 mug scene
// (models/scenes/nao_mug.json) holds the right arm under the stack's gravity
// torques, moves the torso chain to its named poses, closes the one-motor hand
// (all three fingers; with a stop on one finger's path that finger stays while
// the others go on), and renders the stereo pair's 640x480 images with the
// mug in them where the cameras' true pinhole model puts it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/robot_package.h"
#include "autograsp/sim/sim_world.h"

namespace autograsp::sim {
namespace {

const std::string kSourceDir = AUTOGRASP_SOURCE_DIR;
const std::string kMugScene = kSourceDir + "/models/scenes/nao_mug.json";
const std::string kBlockScene =
    kSourceDir + "/src/autograsp/sim/test/data/nao_hand_block_scene.json";
const std::string kPackage = kSourceDir + "/models/robots/nao_like";

std::unique_ptr<SimWorld> MakeWorld(const std::string& scene, bool instance_errors = false) {
  SimOptions options;
  options.scene_path = scene;
  options.seed = 3;
  options.instance_errors.enabled = instance_errors;
  Result<std::unique_ptr<SimWorld>> w = SimWorld::Create(options);
  EXPECT_TRUE(w.ok()) << w.status().ToString();
  return w.ok() ? std::move(w).value() : nullptr;
}

const robot::RobotPackage& Nao() {
  static const robot::RobotPackage p = robot::LoadRobotPackage(kPackage).value();
  return p;
}

/// The right arm from the torso to the palm, as the stack sees it.
const robot::ArmKinematics& Arm() {
  static const robot::ArmKinematics arm =
      robot::ArmKinematics::Create(Nao().model, "torso", "palm").value();
  return arm;
}

/// One control period of the stack's joint PD with gravity feed-forward about
/// q_ref (gains for Nao's light links), the hand's motor at `hand_Nm`.
void HoldArm(SimWorld& world, const Eigen::VectorXd& q_ref, double hand_Nm, double kp = 8,
             double kd = 0.3) {
  const robot::ArmState s = world.manipulator_arm().Read();
  const Eigen::VectorXd tau = Arm().GravityTorques(s.q) + kp * (q_ref - s.q) - kd * s.qd;
  world.manipulator_arm().Command(robot::ControlMode::kTorque, tau);
  world.manipulator_hand().CommandActuators(robot::ControlMode::kTorque,
                                            Eigen::VectorXd::Constant(1, hand_Nm));
  ASSERT_TRUE(world.Advance().ok());
}

int Steps(const SimWorld& world, double seconds) {
  return static_cast<int>(std::lround(seconds / world.control_period_s()));
}

TEST(NaoLikeSim, MugSceneHasEveryDeviceAndTheArmHoldsUnderGravityFeedForward) {
  std::unique_ptr<SimWorld> world = MakeWorld(kMugScene);
  ASSERT_TRUE(world);
  const robot::DeviceNames& dev = world->devices();
  EXPECT_EQ(dev.arms, (std::vector<std::string>{"arm", "left_arm", "neck", "torso"}));
  EXPECT_EQ(dev.hands, std::vector<std::string>{"right_hand"});
  EXPECT_EQ(dev.cameras, (std::vector<std::string>{"left_eye_camera", "right_eye_camera"}));
  // The one motor is the hand's one actuator.
  EXPECT_EQ(world->manipulator_hand().actuator_names(), std::vector<std::string>{"r_hand_motor"});
  EXPECT_EQ(world->manipulator_hand().joint_names().size(), 6u);

  const Eigen::VectorXd home = Nao().description.manipulator_chain().home_q;
  const robot::ArmState s0 = world->manipulator_arm().Read();
  EXPECT_LT((s0.q - home).cwiseAbs().maxCoeff(), 1e-12);
  // The tool frame where the stack's kinematics put it: base -> torso chain -> arm.
  const GroundTruth t0 = world->ReadGroundTruth();
  const robot::ArmKinematics whole =
      robot::ArmKinematics::Create(Nao().model, "base", "palm").value();
  Eigen::VectorXd q7(7);
  q7 << world->arm("torso").Read().q, s0.q;
  EXPECT_LT((t0.X_WB * whole.ForwardKinematics(q7).translation() - t0.X_WG.translation()).norm(),
            1e-6);

  // Gravity torques alone (the stack's model of the arm and the open hand) hold it.
  for (int k = 0; k < Steps(*world, 0.5); ++k) HoldArm(*world, home, -0.05, 0, 0);
  const robot::ArmState s1 = world->manipulator_arm().Read();
  EXPECT_LT((s1.q - home).cwiseAbs().maxCoeff(), 0.002) << s1.q.transpose();
  // The held chains stay at their home_q.
  for (const char* chain : {"left_arm", "neck", "torso"}) {
    const robot::ArmState s = world->arm(chain).Read();
    EXPECT_LT((s.q - Nao().description.chain(chain).home_q).cwiseAbs().maxCoeff(), 0.005) << chain;
  }
  // Without them it falls.
  for (int k = 0; k < Steps(*world, 0.5); ++k) {
    world->manipulator_arm().Command(robot::ControlMode::kTorque, Eigen::VectorXd::Zero(5));
    ASSERT_TRUE(world->Advance().ok());
  }
  EXPECT_GT((world->manipulator_arm().Read().q - home).cwiseAbs().maxCoeff(), 0.05);
}

TEST(NaoLikeSim, TorsoPosesMoveTheHand) {
  // The block scene: nothing near the hand (at the mug table, sitting would put
  // the hand held at home into the table's edge).
  std::unique_ptr<SimWorld> world = MakeWorld(kBlockScene);
  ASSERT_TRUE(world);
  const Eigen::VectorXd home = Nao().description.manipulator_chain().home_q;
  const Vec3 p_stand = world->ReadGroundTruth().X_WG.translation();
  // Sitting: the torso chain's servos take it 0.12 m down; the arm, held in the
  // torso frame, goes with it.
  const Eigen::VectorXd sit = Nao().description.NamedPose("torso", "sit").value();
  const Eigen::VectorXd stand = Nao().description.chain("torso").home_q;
  const int ramp = Steps(*world, 1.0);
  for (int k = 0; k < Steps(*world, 2.5); ++k) {
    const double a = std::min(1.0, static_cast<double>(k) / ramp);
    world->arm("torso").Command(robot::ControlMode::kPosition, stand + a * (sit - stand));
    HoldArm(*world, home, -0.05);
  }
  EXPECT_LT((world->arm("torso").Read().q - sit).cwiseAbs().maxCoeff(), 0.003);
  const Vec3 p_sit = world->ReadGroundTruth().X_WG.translation();
  EXPECT_NEAR(p_sit.z() - p_stand.z(), -0.12, 0.005) << p_sit.transpose();
  EXPECT_NEAR((p_sit - p_stand).head<2>().norm(), 0, 0.005);
}

TEST(NaoLikeSim, TheOneMotorClosesAllThreeFingers) {
  std::unique_ptr<SimWorld> world = MakeWorld(kMugScene);
  ASSERT_TRUE(world);
  const Eigen::VectorXd home = Nao().description.manipulator_chain().home_q;
  for (int k = 0; k < Steps(*world, 1.0); ++k) HoldArm(*world, home, 0.1);
  const robot::HandState h = world->manipulator_hand().Read();
  // Joints: f1, f2, thumb, proximal then distal, coupled 1:1; the distal limit is 1.0.
  for (int j = 0; j < 6; ++j) EXPECT_GT(h.q[j], 0.95) << world->manipulator_hand().joint_names()[j];
  for (int f = 0; f < 3; ++f) EXPECT_EQ(h.finger_contact[f], 0) << f;
  // Opening brings them back.
  for (int k = 0; k < Steps(*world, 1.0); ++k) HoldArm(*world, home, -0.1);
  EXPECT_LT(world->manipulator_hand().Read().q.cwiseAbs().maxCoeff(), 0.02);
}

TEST(NaoLikeSim, AFingerStoppedOnTheWayStaysWhileTheOthersClose) {
  std::unique_ptr<SimWorld> world = MakeWorld(kBlockScene);
  ASSERT_TRUE(world);
  const Eigen::VectorXd home = Nao().description.manipulator_chain().home_q;
  // The arm held stiffly (the finger's push on the stop, ~4 N, would turn a
  // soft arm away and let the finger slip by).
  for (int k = 0; k < Steps(*world, 1.0); ++k) HoldArm(*world, home, 0.1, 100, 2);
  const robot::HandState h = world->manipulator_hand().Read();
  // f1 stops where its distal link (radius 4 mm) meets the 3 mm stop: at 0.242 rad
  // by the closed form of nao_hand_block_scene.xml (the link's centre would pass
  // the stop's at 0.4 rad), plus the few mm the held arm yields to the push
  // (measured 0.274 rad).
  for (int j = 0; j < 2; ++j) {
    EXPECT_GT(h.q[j], 0.235);
    EXPECT_LT(h.q[j], 0.31);
  }
  EXPECT_EQ(h.finger_contact[0], 1);
  // f2 and the thumb went on to the limit: the tendon still pulls them.
  for (int j = 2; j < 6; ++j) EXPECT_GT(h.q[j], 0.95) << world->manipulator_hand().joint_names()[j];
  EXPECT_EQ(h.finger_contact[1], 0);
  EXPECT_EQ(h.finger_contact[2], 0);
  EXPECT_NEAR(h.actuator_effort[0], 0.1, 1e-9);
  // Opening, f1 leaves the stop and all come back.
  for (int k = 0; k < Steps(*world, 1.0); ++k) HoldArm(*world, home, -0.1, 100, 2);
  EXPECT_LT(world->manipulator_hand().Read().q.cwiseAbs().maxCoeff(), 0.02);
}

/// Mean RGB of the 7x7 block around pixel (u, v).
Vec3 MeanColour(const robot::CameraImage& im, int u, int v) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (int y = v - 3; y <= v + 3; ++y) {
    for (int x = u - 3; x <= u + 3; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * im.width + x);
      sum += Vec3(im.rgb[i], im.rgb[i + 1], im.rgb[i + 2]);
      ++n;
    }
  }
  return sum / n;
}

TEST(NaoLikeSim, TheStereoPairSeesTheMug) {
  std::unique_ptr<SimWorld> world = MakeWorld(kMugScene);
  ASSERT_TRUE(world);
  const GroundTruth t = world->ReadGroundTruth();
  const ObjectTruth* mug = t.FindObject("mug");
  ASSERT_NE(mug, nullptr);
  // A point on the mug's wall facing the cameras, 2 cm below its centre (the
  // centre itself may show through the opening from above).
  const Vec3 centre = mug->box.X_WO.translation();
  const Vec3 to_head = (world->ReadCameraTruth("left_eye_camera").X_WC.translation() - centre)
                           .cwiseProduct(Vec3(1, 1, 0))
                           .normalized();
  const Vec3 p_W = centre + 0.039 * to_head - Vec3(0, 0, 0.02);
  double u_left = 0;
  for (const char* name : {"left_eye_camera", "right_eye_camera"}) {
    Result<robot::CameraImage> im = world->camera(name).Capture(false);
    ASSERT_TRUE(im.ok()) << im.status().ToString();
    EXPECT_EQ(im->width, 640);
    EXPECT_EQ(im->height, 480);
    const CameraTruth c = world->ReadCameraTruth(name);
    EXPECT_NEAR(c.fy, 240 / std::tan(0.5 * 47.64 * M_PI / 180), 1e-6);
    const Vec3 p_C = c.X_WC.inverse() * p_W;
    ASSERT_GT(p_C.z(), 0.15) << name;
    const double u = c.fx * p_C.x() / p_C.z() + c.cx, v = c.fy * p_C.y() / p_C.z() + c.cy;
    EXPECT_GT(u, 80) << name;
    EXPECT_LT(u, 560) << name;
    EXPECT_GT(v, 80) << name;
    EXPECT_LT(v, 400) << name;
    if (u < 10 || u > 630 || v < 10 || v > 470) continue;
    // The mug (albedo 0.85 0.8 0.7) against the dark table (0.32 0.3 0.28) 8 cm to
    // the robot's left of the mug's foot, on the table top.
    const Vec3 at_mug = MeanColour(*im, static_cast<int>(u), static_cast<int>(v));
    const Vec3 q_C = c.X_WC.inverse() * (centre + Vec3(0, 0.08, -0.0475));
    const Vec3 at_table = MeanColour(*im, static_cast<int>(c.fx * q_C.x() / q_C.z() + c.cx),
                                     static_cast<int>(c.fy * q_C.y() / q_C.z() + c.cy));
    EXPECT_GT(at_mug.x(), 1.25 * at_table.x())
        << name << " at (" << u << ", " << v << "): " << at_mug.transpose() << " vs "
        << at_table.transpose();
    EXPECT_NEAR(at_mug.x() / at_mug.z(), 0.85 / 0.7, 0.04) << "the mug's red/blue, not the table's";
    if (std::string(name) == "left_eye_camera") {
      u_left = u;
    } else {
      EXPECT_GT(u_left - u, 5) << "disparity: the left camera sees the mug further right";
    }
  }
}

TEST(NaoLikeSim, InstanceErrorsAndNoiseApply) {
  SimOptions options;
  options.scene_path = kMugScene;
  options.seed = 11;
  options.noise.pixel_sigma = 4;
  options.randomize_lighting = true;
  options.streams.encoders.lag_s = 0.004;
  Result<std::unique_ptr<SimWorld>> w = SimWorld::Create(options);
  ASSERT_TRUE(w.ok()) << w.status().ToString();
  const InstanceTruth& truth = (*w)->ReadInstanceTruth();
  EXPECT_TRUE(truth.enabled);
  EXPECT_EQ(truth.cameras.size(), 2u);
  EXPECT_EQ(truth.encoder_offset_rad.size(), 5);
  EXPECT_GT(truth.encoder_offset_rad.cwiseAbs().maxCoeff(), 0);
  Result<robot::CameraImage> im = (*w)->camera("left_eye_camera").Capture(false);
  ASSERT_TRUE(im.ok()) << im.status().ToString();
  for (int k = 0; k < 10; ++k) ASSERT_TRUE((*w)->Advance().ok());
}

}  // namespace
}  // namespace autograsp::sim

// Tests of the sim's drivers behind robot::Robot: device lookup and command
// checks, a position-servoed chain (the Baxter-like left arm) following its
// command, the streamed samples' lag and losses (seeded), and the F/T and
// tactile drivers of test_sensor_rig against known loads: the tool's weight
// hanging from the wrist sensor, and a known push onto a fixed bump under one
// tactile cell (force, torque about the sensor, the cell that reads it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "autograsp/common/check.h"
#include "autograsp/sim/sim_world.h"
#include "sim_test_util.h"

namespace autograsp::sim {
namespace {

const std::string kSourceDir = AUTOGRASP_SOURCE_DIR;
const std::string kPickPlace = kSourceDir + "/models/scenes/pick_place.json";
const std::string kRig = kSourceDir + "/src/autograsp/sim/test/data/sensor_rig_scene.json";
const std::string kHandScene = kSourceDir + "/src/autograsp/sim/test/data/three_finger_scene.json";
const std::string kHandPackage = kSourceDir + "/models/robots/test_three_finger_hand";
constexpr double kG = 9.81;

std::unique_ptr<SimWorld> Make(const std::string& scene, SimOptions options = {}) {
  options.scene_path = scene;
  Result<std::unique_ptr<SimWorld>> w = SimWorld::Create(options);
  if (!w.ok()) ADD_FAILURE() << w.status().ToString();
  return w.ok() ? std::move(w).value() : nullptr;
}

/// Holds the manipulator near its start with a stiff PD for one period.
Status HoldManipulator(SimWorld& w, const Eigen::VectorXd& q_hold) {
  const robot::ArmState s = w.manipulator_arm().Read();
  w.manipulator_arm().Command(robot::ControlMode::kTorque, 400.0 * (q_hold - s.q) - 20.0 * s.qd);
  return w.Advance();
}

TEST(SimDevices, BaxterListsItsDevicesAndRefusesWrongCommands) {
  auto w = Make(kPickPlace);
  ASSERT_TRUE(w);
  const robot::DeviceNames& n = w->devices();
  EXPECT_EQ(n.arms, (std::vector<std::string>{"right_arm", "left_arm"}));
  EXPECT_EQ(n.hands, std::vector<std::string>{"right_gripper"});
  EXPECT_EQ(n.cameras,
            (std::vector<std::string>{"head_camera", "left_hand_camera", "right_hand_camera"}));
  EXPECT_TRUE(n.ft_sensors.empty());
  EXPECT_EQ(w->arm("right_arm").control_mode(), robot::ControlMode::kTorque);
  EXPECT_EQ(w->arm("left_arm").control_mode(), robot::ControlMode::kPosition);
  EXPECT_EQ(w->hand("right_gripper").kind(), robot::HandKind::kParallelJaw);
  try {
    w->camera("nose_camera");
    ADD_FAILURE() << "no throw";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("no camera 'nose_camera'; the robot has: head_camera"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(w->ft_sensor("wrist"), UsageError);
  robot::ArmDriver& left = w->arm("left_arm");
  EXPECT_THROW(left.Command(robot::ControlMode::kTorque, Eigen::VectorXd::Zero(7)), UsageError);
  EXPECT_THROW(left.Command(robot::ControlMode::kPosition, Eigen::VectorXd::Zero(6)), UsageError);
  EXPECT_THROW(left.Command(robot::ControlMode::kPosition, Eigen::VectorXd::Constant(7, NAN)),
               UsageError);
  EXPECT_THROW(w->hand("right_gripper").CommandActuators(robot::ControlMode::kPosition,
                                                         Eigen::Vector2d::Zero()),
               UsageError);
}

TEST(SimDevices, APositionServoedChainGoesWhereItIsCommanded) {
  auto w = Make(kPickPlace);
  ASSERT_TRUE(w);
  const Eigen::VectorXd q_right = w->manipulator_arm().Read().q;
  robot::ArmDriver& left = w->arm("left_arm");
  const Eigen::VectorXd q0 = left.Read().q;
  Eigen::VectorXd target = q0;
  // Moves whose gravity load stays within the servos' force range (the
  // shoulder pitch, near its 50 N m, is left alone).
  target[0] += 0.15;  // shoulder yaw
  target[5] += 0.10;  // wrist pitch
  left.Command(robot::ControlMode::kPosition, target);
  // The servos ring after a step command (kp only, joint damping): 6 s settles them.
  for (int k = 0; k < 3000; ++k) ASSERT_TRUE(HoldManipulator(*w, q_right).ok());
  const robot::ArmState s = left.Read();
  EXPECT_NEAR(s.stamp_s, w->time_s(), 1e-12);
  EXPECT_LT((s.q - target).cwiseAbs().maxCoeff(), 0.01) << (s.q - target).transpose();
}

TEST(SimDevices, StreamedSamplesArriveLateAndSomeAreLostBySeed) {
  SimOptions ideal_options;
  ideal_options.seed = 5;
  SimOptions late_options = ideal_options;
  late_options.streams.encoders.lag_s = 0.010;  // 5 control periods
  SimOptions lossy_options = ideal_options;
  lossy_options.streams.encoders.drop_probability = 0.5;
  lossy_options.streams.hands.drop_probability = 0.5;
  auto ideal = Make(kPickPlace, ideal_options), late = Make(kPickPlace, late_options);
  auto lossy = Make(kPickPlace, lossy_options), lossy2 = Make(kPickPlace, lossy_options);
  ASSERT_TRUE(ideal && late && lossy && lossy2);
  std::vector<robot::ArmState> history;  // the ideal world's samples, one per period
  std::vector<double> stamps, stamps2;
  int fresh = 0;
  for (int k = 0; k < 200; ++k) {
    // Same zero command everywhere: the worlds move identically.
    for (SimWorld* w : {ideal.get(), late.get(), lossy.get(), lossy2.get()}) {
      w->manipulator_arm().Command(robot::ControlMode::kTorque, Eigen::VectorXd::Zero(7));
      ASSERT_TRUE(w->Advance().ok());
    }
    history.push_back(ideal->manipulator_arm().Read());
    const robot::ArmState l = late->manipulator_arm().Read();
    if (k >= 5) {
      EXPECT_NEAR(l.stamp_s, late->time_s() - 0.010, 1e-9);
      EXPECT_TRUE(l.q.isApprox(history[k - 5].q, 1e-12)) << k;
    }
    const robot::ArmState d = lossy->manipulator_arm().Read();
    if (!stamps.empty()) {
      EXPECT_GE(d.stamp_s, stamps.back());
    }
    fresh += std::fabs(d.stamp_s - lossy->time_s()) < 1e-9;
    stamps.push_back(d.stamp_s);
    stamps2.push_back(lossy2->manipulator_arm().Read().stamp_s);
    // A lost sample leaves the previous one as the latest: q matches its stamp.
    const size_t at = static_cast<size_t>(std::lround(d.stamp_s / 0.002)) - 1;
    if (d.stamp_s > 0) {
      EXPECT_TRUE(d.q.isApprox(history[at].q, 1e-12)) << k;
    }
  }
  EXPECT_GT(fresh, 70);
  EXPECT_LT(fresh, 130);
  EXPECT_EQ(stamps, stamps2);  // same seed, same losses
  SimOptions bad = ideal_options;
  bad.streams.tactile.drop_probability = 1.0;
  bad.scene_path = kPickPlace;
  Result<std::unique_ptr<SimWorld>> refused = SimWorld::Create(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("SimOptions.streams.tactile.drop_probability"),
            std::string::npos);
}

/// The rig's lift, held by a PD about q_hold on top of gravity compensation,
/// with an extra downward push of push_N.
Status DriveRig(SimWorld& w, double q_hold, double push_N, bool hold) {
  const robot::ArmState s = w.manipulator_arm().Read();
  const double u = 1.6 * kG - push_N + (hold ? 2000.0 * (q_hold - s.q[0]) - 100.0 * s.qd[0] : 0.0);
  w.manipulator_arm().Command(robot::ControlMode::kTorque, Eigen::VectorXd::Constant(1, u));
  return w.Advance();
}

TEST(SimDevices, TheWristSensorWeighsTheToolHangingFromIt) {
  SimOptions o;
  o.instance_errors.enabled = false;
  auto w = Make(kRig, o);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->devices().ft_sensors, std::vector<std::string>{"wrist"});
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(DriveRig(*w, 0.0, 0.0, true).ok());
  const robot::Wrench f = w->ft_sensor("wrist").Read();
  EXPECT_NEAR(f.stamp_s, w->time_s(), 1e-12);
  // The carriage holds the 0.6 kg tool up: +0.6 g along the sensor's z (= W z).
  EXPECT_NEAR(f.force_N.z(), 0.6 * kG, 0.01 * 0.6 * kG) << f.force_N.transpose();
  EXPECT_LT(f.force_N.head<2>().norm(), 1e-3);
  EXPECT_LT(f.torque_Nm.norm(), 1e-3) << f.torque_Nm.transpose();  // its centre of mass is on z
  const robot::TactileFrame t = w->tactile("palm").Read();
  ASSERT_EQ(t.pressure_Pa.size(), 25u);
  for (float p : t.pressure_Pa) EXPECT_EQ(p, 0.0f);  // touching nothing
}

TEST(SimDevices, APushOntoTheBumpReadsInItsCellAndAtTheWrist) {
  SimOptions o;
  o.instance_errors.enabled = false;
  auto w = Make(kRig, o);
  ASSERT_TRUE(w);
  const double push_N = 20.0;
  for (int k = 0; k < 2000; ++k) ASSERT_TRUE(DriveRig(*w, 0.0, push_N, false).ok());
  EXPECT_NEAR(w->manipulator_arm().Read().q[0], -0.2, 0.003);  // resting on the bump
  const robot::TactileFrame t = w->tactile("palm").Read();
  ASSERT_EQ(t.rows, 5);
  ASSERT_EQ(t.cols, 5);
  const double cell_area = 0.02 * 0.02;
  double total_N = 0;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      const double p = t.pressure_Pa[static_cast<size_t>(r) * 5 + c];
      if (r != 3 || c != 3) {
        EXPECT_EQ(p, 0.0) << "cell " << r << "," << c;
      }
      total_N += p * cell_area;
    }
  }
  // The lift pushes 20 N beyond holding itself up: the bump carries it.
  EXPECT_NEAR(total_N, push_N, 0.03 * push_N);
  // The tool's statics: carriage force = m g - N (up), torque = -r x N ez with r the
  // bump's top from the sensor, (0.015, -0.025, -0.04) m in W = sensor axes.
  const robot::Wrench f = w->ft_sensor("wrist").Read();
  EXPECT_NEAR(f.force_N.z(), 0.6 * kG - push_N, 0.03 * push_N) << f.force_N.transpose();
  EXPECT_LT(f.force_N.head<2>().norm(), 0.05 * push_N);
  EXPECT_NEAR(f.torque_Nm.x(), 0.025 * push_N, 0.05 * 0.025 * push_N) << f.torque_Nm.transpose();
  EXPECT_NEAR(f.torque_Nm.y(), 0.015 * push_N, 0.05 * 0.015 * push_N) << f.torque_Nm.transpose();
  EXPECT_LT(std::fabs(f.torque_Nm.z()), 0.01);
}

// ---- the multi-finger hand -----------------------------------------------------

/// The three-finger scene with the package description edited: a copy of it
/// and of the scene file in a scratch folder, pointing at the original model
/// files.
std::string HandSceneVariant(const std::string& dir, const std::function<void(nlohmann::json&)>& edit) {
  namespace fs = std::filesystem;
  fs::create_directories(dir + "/pkg");
  nlohmann::json robot = nlohmann::json::parse(std::ifstream(kHandPackage + "/robot.json"));
  robot["model"] = kHandPackage + "/model.xml";
  edit(robot);
  std::ofstream(dir + "/pkg/robot.json") << robot.dump(2);
  nlohmann::json scene = nlohmann::json::parse(std::ifstream(kHandScene));
  scene["mjcf"] = fs::path(kHandScene).parent_path().string() + "/three_finger_scene.xml";
  scene["robot"] = dir + "/pkg";
  std::ofstream(dir + "/scene.json") << scene.dump(2);
  return dir + "/scene.json";
}

/// Closes every finger with `torque_Nm` for `periods`, the wrist held; returns
/// the largest |distal - proximal| seen while every proximal was below 0.25 rad.
double CloseFingers(SimWorld& w, double torque_Nm, int periods) {
  robot::HandDriver& hand = w.manipulator_hand();
  hand.CommandActuators(robot::ControlMode::kTorque, Eigen::Vector3d::Constant(torque_Nm));
  double coupled_error = 0;
  for (int k = 0; k < periods; ++k) {
    const robot::ArmState s = w.manipulator_arm().Read();
    w.manipulator_arm().Command(robot::ControlMode::kTorque, -5.0 * s.q - 0.5 * s.qd);
    if (!w.Advance().ok()) return NAN;
    const robot::HandState h = hand.Read();
    if (h.q[0] < 0.25 && h.q[2] < 0.25 && h.q[4] < 0.25) {
      for (int f = 0; f < 3; ++f) {
        coupled_error = std::max(coupled_error, std::fabs(h.q[2 * f + 1] - h.q[2 * f]));
      }
    }
  }
  return coupled_error;
}

constexpr double kProximalStop = 0.329;  // rad, three_finger_scene.xml

TEST(SimDevices, MultiFingerHandBreaksAwayAndWrapsItsDistalLinks) {
  auto w = Make(kHandScene);
  ASSERT_TRUE(w);
  robot::HandDriver& hand = w->manipulator_hand();
  EXPECT_EQ(hand.kind(), robot::HandKind::kMultiFinger);
  EXPECT_EQ(hand.control_mode(), robot::ControlMode::kTorque);
  EXPECT_EQ(hand.actuator_names(), (std::vector<std::string>{"f1_motor", "f2_motor", "f3_motor"}));
  ASSERT_EQ(hand.joint_names().size(), 6u);
  EXPECT_EQ(hand.joint_names()[1], "f1_distal_joint");
  EXPECT_THROW(hand.CommandActuators(robot::ControlMode::kTorque, Eigen::Vector2d::Zero()),
               UsageError);
  EXPECT_THROW(hand.CommandActuators(robot::ControlMode::kPosition, Eigen::Vector3d::Zero()),
               UsageError);
  const double torque = 0.3;
  const double coupled_error = CloseFingers(*w, torque, 1500);
  EXPECT_LT(coupled_error, 0.005);  // 1:1 until the proximal links stop
  const robot::HandState h = hand.Read();
  for (int f = 0; f < 3; ++f) {
    EXPECT_NEAR(h.q[2 * f], kProximalStop, 0.02) << "finger " << f;  // stopped by the disk
    EXPECT_NEAR(h.q[2 * f + 1], 1.0, 0.02) << "finger " << f;        // distal on at its limit
    EXPECT_EQ(h.finger_contact[f], 1) << "finger " << f;
    // The gauge reads the motor's torque on the distal joint (its stop is not the drive).
    EXPECT_NEAR(h.strain_Nm[f], torque, 0.01) << "finger " << f;
    EXPECT_NEAR(h.actuator_effort[f], torque, 1e-9);
  }
  // Opening couples the links again and brings both home.
  hand.CommandActuators(robot::ControlMode::kTorque, Eigen::Vector3d::Constant(-torque));
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(w->Advance().ok());
  const robot::HandState open = hand.Read();
  EXPECT_LT(open.q.cwiseAbs().maxCoeff(), 0.02) << open.q.transpose();
  EXPECT_EQ(open.finger_contact, (std::vector<uint8_t>{0, 0, 0}));
}

TEST(SimDevices, WithoutBreakawayTheCoupledFingerStallsWithTheProximal) {
  const testing::TempDir rigid_dir, mismatch_dir;
  auto w = Make(HandSceneVariant(rigid_dir.path().string(),
                                 [](nlohmann::json& j) { j["hands"][0]["breakaway"] = false; }));
  SimOptions o;
  o.scene_path = HandSceneVariant(mismatch_dir.path().string(), [](nlohmann::json& j) {
    j["hands"][0]["fingers"][1]["coupling"] = {1.0, 0.5};
  });
  Result<std::unique_ptr<SimWorld>> mismatch = SimWorld::Create(o);
  ASSERT_TRUE(w);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.status().message().find(
                "field 'hands[0].fingers[1].coupling': the model's coupling constraint f2_coupling "
                "has ratio 1.000000, the description 0.500000"),
            std::string::npos)
      << mismatch.status().message();
  const double torque = 0.3;
  EXPECT_LT(CloseFingers(*w, torque, 1500), 0.005);
  const robot::HandState h = w->manipulator_hand().Read();
  for (int f = 0; f < 3; ++f) {
    EXPECT_NEAR(h.q[2 * f], kProximalStop, 0.02) << "finger " << f;
    EXPECT_NEAR(h.q[2 * f + 1], h.q[2 * f], 0.005) << "finger " << f;  // still coupled
    // The coupling holds the distal link back: the drive's net torque on it is
    // only what holds its own weight.
    EXPECT_LT(std::fabs(h.strain_Nm[f]), 0.02) << "finger " << f;
  }
}

}  // namespace
}  // namespace autograsp::sim

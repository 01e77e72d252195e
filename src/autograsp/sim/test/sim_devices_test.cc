// Tests of the sim's drivers behind robot::Robot: device lookup and command
// checks, a position-servoed chain (the Baxter-like left arm) following its
// command, the streamed samples' lag and losses (seeded), and the F/T and
// tactile drivers of test_sensor_rig against known loads: the tool's weight
// hanging from the wrist sensor, and a known push onto a fixed bump under one
// tactile cell (force, torque about the sensor, the cell that reads it).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "autograsp/common/check.h"
#include "autograsp/sim/sim_world.h"

namespace autograsp::sim {
namespace {

const std::string kSourceDir = AUTOGRASP_SOURCE_DIR;
const std::string kPickPlace = kSourceDir + "/models/scenes/pick_place.json";
const std::string kRig = kSourceDir + "/src/autograsp/sim/test/data/sensor_rig_scene.json";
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

}  // namespace
}  // namespace autograsp::sim

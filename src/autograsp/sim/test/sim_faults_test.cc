// Faults beyond the robot instance (FaultOptions, for fault sweeps): each does
// what it says, leaves the scene and the other streams alone, and bad values
// are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "autograsp/sim/ground_truth.h"
#include "autograsp/sim/sim_world.h"

namespace autograsp::sim {
namespace {

const std::string kScene = std::string(AUTOGRASP_SOURCE_DIR) + "/models/scenes/pick_place.json";

std::unique_ptr<SimWorld> MakeWorld(const FaultOptions& faults) {
  SimOptions o;
  o.scene_path = kScene;
  o.seed = 21;
  o.faults = faults;
  auto w = SimWorld::Create(o);
  if (!w.ok()) ADD_FAILURE() << w.status().ToString();
  return w.ok() ? std::move(w).value() : nullptr;
}

TEST(Faults, ExtraMountErrorMovesEveryCameraByItsSize) {
  FaultOptions f;
  f.extra_mount_error_m = 0.005;
  auto plain = MakeWorld({}), moved = MakeWorld(f);
  ASSERT_TRUE(plain && moved);
  ASSERT_FALSE(plain->devices().cameras.empty());
  for (const std::string& c : plain->devices().cameras) {
    const CameraTruth a = plain->ReadCameraTruth(c), b = moved->ReadCameraTruth(c);
    EXPECT_NEAR((a.X_WC.translation() - b.X_WC.translation()).norm(), 0.005, 1e-9) << c;
    EXPECT_TRUE(a.X_WC.linear().isApprox(b.X_WC.linear(), 1e-12)) << c;
  }
  // The same scene and robot instance otherwise.
  const GroundTruth ta = plain->ReadGroundTruth(), tb = moved->ReadGroundTruth();
  ASSERT_EQ(ta.objects.size(), tb.objects.size());
  for (size_t i = 0; i < ta.objects.size(); ++i) {
    EXPECT_TRUE(ta.objects[i].box.X_WO.isApprox(tb.objects[i].box.X_WO, 1e-9));
  }
  EXPECT_TRUE(plain->ReadInstanceTruth().encoder_offset_rad.isApprox(
      moved->ReadInstanceTruth().encoder_offset_rad, 0));
}

TEST(Faults, EncoderNoiseHasItsSigma) {
  FaultOptions f;
  f.encoder_noise_rad = 0.002;
  auto plain = MakeWorld({}), noisy = MakeWorld(f);
  ASSERT_TRUE(plain && noisy);
  double sum2 = 0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    // Both hold still under the same (zero) command: their true states agree.
    ASSERT_TRUE(plain->Advance().ok());
    ASSERT_TRUE(noisy->Advance().ok());
    const Eigen::VectorXd d = noisy->manipulator_arm().Read().q - plain->manipulator_arm().Read().q;
    for (int i = 0; i < d.size(); ++i, ++n) sum2 += d[i] * d[i];
  }
  const double sigma = std::sqrt(sum2 / n);
  EXPECT_NEAR(sigma, 0.002, 0.0002) << n << " readings";
}

TEST(Faults, JointFrictionHoldsALimpArm) {
  FaultOptions f;
  f.joint_friction_Nm = 100;  // above the gravity torque at home
  auto plain = MakeWorld({}), stiff = MakeWorld(f);
  ASSERT_TRUE(plain && stiff);
  const Eigen::VectorXd q0 = plain->manipulator_arm().Read().q;
  for (int k = 0; k < 100; ++k) {
    ASSERT_TRUE(plain->Advance().ok());
    ASSERT_TRUE(stiff->Advance().ok());
  }
  const double sag = (plain->manipulator_arm().Read().q - q0).norm();
  const double held = (stiff->manipulator_arm().Read().q - q0).norm();
  EXPECT_GT(sag, 0.01);
  // MuJoCo's friction loss is a soft constraint: the arm creeps, far less.
  EXPECT_LT(held, 0.2 * sag) << "sag " << sag << " rad, with friction " << held << " rad";
}

TEST(Faults, ImageLatencyShowsThePast) {
  // A limp arm falls: with latency the hand camera's frame is the one a plain
  // world rendered 0.1 s earlier, and its stamp says so.
  FaultOptions f;
  f.image_latency_s = 0.1;
  auto plain = MakeWorld({}), late = MakeWorld(f);
  ASSERT_TRUE(plain && late);
  const std::string cam = plain->devices().cameras.back();
  Result<robot::CameraImage> earlier = robot::CameraImage{};
  for (int k = 0; k < 100; ++k) {  // 0.2 s
    if (k == 50) earlier = plain->camera(cam).Capture(false);
    ASSERT_TRUE(plain->Advance().ok());
    ASSERT_TRUE(late->Advance().ok());
  }
  ASSERT_TRUE(earlier.ok());
  auto now = plain->camera(cam).Capture(false);
  auto lagged = late->camera(cam).Capture(false);
  ASSERT_TRUE(now.ok() && lagged.ok());
  EXPECT_NEAR(lagged->stamp_s, now->stamp_s - 0.1, 1e-9);
  EXPECT_NEAR(lagged->stamp_s, earlier->stamp_s, 1e-9);
  EXPECT_EQ(lagged->rgb, earlier->rgb) << "the frame of 0.1 s ago";
  EXPECT_NE(lagged->rgb, now->rgb) << "the arm moved in between";
}

TEST(Faults, DeadHandMotorGivesNoForce) {
  FaultOptions f;
  f.dead_hand_actuator = 1;
  auto w = MakeWorld(f);
  ASSERT_TRUE(w);
  w->manipulator_hand().CommandActuators(robot::ControlMode::kForce, Eigen::Vector2d(10, 10));
  ASSERT_TRUE(w->Advance().ok());
  const robot::HandState s = w->manipulator_hand().Read();
  ASSERT_EQ(s.actuator_effort.size(), 2);
  EXPECT_NEAR(std::abs(s.actuator_effort[0]), 10, 1e-9);
  EXPECT_EQ(s.actuator_effort[1], 0);
}

TEST(Faults, BadValuesAreRefusedByName) {
  for (auto set : {+[](FaultOptions& f) { f.extra_mount_error_m = -0.001; },
                   +[](FaultOptions& f) { f.encoder_noise_rad = NAN; },
                   +[](FaultOptions& f) { f.joint_friction_Nm = 1000; },
                   +[](FaultOptions& f) { f.push_impulse_Ns = -1; },
                   +[](FaultOptions& f) { f.image_latency_s = 1; },
                   +[](FaultOptions& f) { f.dead_hand_actuator = -2; }}) {
    SimOptions o;
    o.scene_path = kScene;
    set(o.faults);
    const Status s = o.Check();
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find("SimOptions.faults."), std::string::npos) << s.message();
  }
}

}  // namespace
}  // namespace autograsp::sim

#include "autograsp/control/gripper_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/common/check.h"

namespace autograsp::control {
namespace {

constexpr double kPeriod = 0.002;

/// Synthetic gripper: the gap moves at `speed` toward where the commanded
/// force pushes it, stopping at `stop_width` (object or end stop); the
/// measured force is the command once the fingers press on something, and the
/// command minus a viscous loss while moving.
struct GripperPlant {
  double width = 0.10, rate = 0, t = 0;
  double object_width = 0;  ///< 0: nothing between the fingers
  double closed = 0.01, open = 0.10, speed = 0.08;
  double measured_force = 0;

  robot::GripperState State() const {
    robot::GripperState s;
    s.stamp_s = t;
    s.width_m = width;
    s.width_rate_mps = rate;
    s.force_N = measured_force;
    return s;
  }
  void Apply(double force_N) {
    const double lo = object_width > 0 ? object_width : closed;
    double w = width;
    if (force_N > 0.05) w = std::max(lo, width - speed * kPeriod);
    if (force_N < -0.05) w = std::min(open, width + speed * kPeriod);
    rate = (w - width) / kPeriod;
    width = w;
    const bool blocked = (force_N > 0 && width <= lo) || (force_N < 0 && width >= open);
    measured_force = blocked ? force_N : 0.3 * force_N;
    t += kPeriod;
  }
};

/// Runs `cycles` control cycles; returns the first cycle the state became `s` (-1: never).
int RunUntil(GripperController& g, GripperPlant& f, GraspState s, int cycles) {
  for (int k = 0; k < cycles; ++k) {
    const double cmd = g.Update(f.State());
    if (g.state() == s) return k;
    f.Apply(cmd);
  }
  return -1;
}

TEST(GripperControllerTest, ClosingOnAnObjectEndsHolding) {
  GripperController g = GripperController::Create().value();
  GripperPlant f;
  f.object_width = 0.035;
  g.Close(20);
  const int k = RunUntil(g, f, GraspState::kHolding, 2000);
  ASSERT_GE(k, 0) << "never holding; width " << f.width;
  EXPECT_NEAR(f.width, 0.035, 1e-9);
  EXPECT_GE(g.commanded_force_N(), 0.8 * 20);
  // Holding needs the force: the fingers touched long before the ramp got there.
  EXPECT_GT(k * kPeriod, 0.8 * 20 / g.options().force_ramp_Nps - 1e-9);
  // Further cycles keep holding with the full force.
  for (int i = 0; i < 200; ++i) f.Apply(g.Update(f.State()));
  EXPECT_EQ(g.state(), GraspState::kHolding);
  EXPECT_DOUBLE_EQ(g.commanded_force_N(), 20);
}

TEST(GripperControllerTest, ClosingOnNothingEndsEmpty) {
  GripperController g = GripperController::Create().value();
  GripperPlant f;
  g.Close(20);
  ASSERT_GE(RunUntil(g, f, GraspState::kEmpty, 2000), 0);
  EXPECT_NEAR(f.width, 0.01, 1e-9);
}

TEST(GripperControllerTest, MovingWhileTheFingersTravel) {
  GripperController g = GripperController::Create().value();
  GripperPlant f;
  f.object_width = 0.035;
  g.Close(20);
  for (int k = 0; k < 100; ++k) {  // 0.2 s: still travelling (0.08 m/s from 0.10 m)
    f.Apply(g.Update(f.State()));
    EXPECT_EQ(g.state(), GraspState::kMoving) << "cycle " << k;
  }
  EXPECT_GT(f.width, 0.06);
}

TEST(GripperControllerTest, ObjectSlippingOutEndsEmpty) {
  GripperController g = GripperController::Create().value();
  GripperPlant f;
  f.object_width = 0.035;
  g.Close(20);
  ASSERT_GE(RunUntil(g, f, GraspState::kHolding, 2000), 0);
  f.object_width = 0;  // the object is gone
  f.Apply(g.Update(f.State()));
  f.Apply(g.Update(f.State()));
  EXPECT_EQ(g.state(), GraspState::kMoving);
  ASSERT_GE(RunUntil(g, f, GraspState::kEmpty, 2000), 0);
}

TEST(GripperControllerTest, OpenDrivesToOpenThenHolds) {
  GripperController g = GripperController::Create().value();
  GripperPlant f;
  f.width = 0.035;
  g.Open();
  const double first = g.Update(f.State());
  EXPECT_DOUBLE_EQ(first, -10);
  f.Apply(first);
  EXPECT_EQ(g.state(), GraspState::kMoving);
  ASSERT_GE(RunUntil(g, f, GraspState::kOpen, 2000), 0);
  EXPECT_DOUBLE_EQ(g.Update(f.State()), -2);
}

TEST(GripperControllerTest, ForceRampsAndIsClipped) {
  GripperController g = GripperController::Create().value();
  GripperPlant f;
  f.object_width = 0.05;
  g.Close(100);  // above the 40 N actuator limit
  EXPECT_DOUBLE_EQ(g.target_force_N(), 40);
  double prev = 0;
  for (int k = 0; k < 500; ++k) {
    const double cmd = g.Update(f.State());
    EXPECT_LE(cmd - prev, 200 * kPeriod + 1e-9);
    EXPECT_LE(cmd, 40);
    prev = cmd;
    f.Apply(cmd);
  }
  EXPECT_DOUBLE_EQ(prev, 40);
  EXPECT_THROW(g.Close(0), UsageError);
  EXPECT_THROW(g.Close(std::nan("")), UsageError);
}

TEST(GripperControllerTest, RepeatedStampsAndRateSpikesDoNotLookLikeAStop) {
  GripperController g = GripperController::Create().value();
  g.Close(10);
  robot::GripperState s;
  s.width_m = 0.035;
  s.force_N = 10;
  s.stamp_s = 1.0;
  for (int k = 0; k < 20; ++k) g.Detect(s);  // the same sample 20 times counts once
  EXPECT_EQ(g.state(), GraspState::kMoving);
  for (int k = 1; k <= 4; ++k) {
    s.stamp_s = 1.0 + k * kPeriod;
    g.Detect(s);
  }
  EXPECT_EQ(g.state(), GraspState::kHolding);  // 5 distinct still samples
  s.stamp_s += kPeriod;
  s.width_rate_mps = -0.05;  // a slip spike resets the count
  EXPECT_EQ(g.Detect(s), GraspState::kMoving);
}

TEST(GripperControllerTest, BadOptions) {
  GripperControllerOptions o;
  o.open_width_m = 0.005;
  EXPECT_EQ(GripperController::Create(o).status().code(), StatusCode::kInvalidInput);
  o = GripperControllerOptions();
  o.holding_force_fraction = 1.5;
  const Status s = GripperController::Create(o).status();
  EXPECT_EQ(s.code(), StatusCode::kInvalidInput);
  EXPECT_NE(s.message().find("holding_force_fraction"), std::string::npos);
  EXPECT_STREQ(GraspStateName(GraspState::kHolding), "holding");
}

}  // namespace
}  // namespace autograsp::control

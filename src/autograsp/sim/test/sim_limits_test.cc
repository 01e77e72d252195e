// The sim's safety-limit monitor (LimitMonitorOptions): each kind of limit is
// caught when the robot is driven past it, with where and when, and a robot
// held still at home exceeds none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "autograsp/sim/ground_truth.h"
#include "autograsp/sim/sim_world.h"

namespace autograsp::sim {
namespace {

const std::string kScene = std::string(AUTOGRASP_SOURCE_DIR) + "/models/scenes/pick_place.json";

std::unique_ptr<SimWorld> MakeWorld(SimOptions o = {}) {
  o.scene_path = kScene;
  o.seed = 3;
  o.instance_errors.enabled = false;
  auto w = SimWorld::Create(o);
  if (!w.ok()) ADD_FAILURE() << w.status().ToString();
  return w.ok() ? std::move(w).value() : nullptr;
}

// The violation of `kind` (at `where` if not empty), or nullptr.
const LimitViolation* Find(const LimitReport& r, const std::string& kind,
                           const std::string& where = "") {
  for (const LimitViolation& v : r.violations) {
    if (v.kind == kind && (where.empty() || v.where == where)) return &v;
  }
  return nullptr;
}

std::string Describe(const LimitReport& r) {
  std::string s;
  for (const LimitViolation& v : r.violations) s += v.ToString() + "\n";
  for (const auto& [k, p] : r.peak_ratio) s += k + " peak " + std::to_string(p) + "\n";
  return s;
}

// A stiff PD at the start configuration for `steps` control periods.
void Hold(SimWorld& w, int steps) {
  const Eigen::VectorXd q0 = w.manipulator_arm().Read().q;
  for (int k = 0; k < steps; ++k) {
    const robot::ArmState s = w.manipulator_arm().Read();
    w.manipulator_arm().Command(robot::ControlMode::kTorque, 400.0 * (q0 - s.q) - 20.0 * s.qd);
    ASSERT_TRUE(w.Advance().ok());
  }
}

TEST(LimitMonitor, ArmHeldAtHomeExceedsNothing) {
  auto w = MakeWorld();
  ASSERT_TRUE(w);
  Hold(*w, 250);
  const LimitReport r = w->ReadGroundTruth().limits;
  EXPECT_TRUE(r.violations.empty()) << Describe(r);
  for (const char* kind : {"joint_position", "joint_velocity", "joint_torque"}) {
    ASSERT_TRUE(r.peak_ratio.count(kind)) << kind;
    EXPECT_LT(r.peak_ratio.at(kind), 1) << kind;
  }
}

TEST(LimitMonitor, TorqueCommandBeyondTheMotorsRange) {
  auto w = MakeWorld();
  ASSERT_TRUE(w);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(7);
  tau[1] = -80;  // r_s1's motor gives 50 N m
  w->manipulator_arm().Command(robot::ControlMode::kTorque, tau);
  ASSERT_TRUE(w->Advance().ok());
  const LimitReport r = w->ReadGroundTruth().limits;
  const LimitViolation* v = Find(r, "joint_torque");
  ASSERT_NE(v, nullptr) << Describe(r);
  EXPECT_EQ(v->where, "r_s1_motor");
  EXPECT_DOUBLE_EQ(v->value, 80);
  EXPECT_DOUBLE_EQ(v->limit, 50);
  EXPECT_EQ(r.violations.size(), 1u) << Describe(r);
}

TEST(LimitMonitor, JointSpeedAndRangeOfAWristDrivenAtFullTorque) {
  // The wrist roll at its motor's full torque (a legal command) spins past its
  // 4 rad/s limit, then runs into its range's end.
  SimOptions o;
  o.limits.position_tolerance_rad = 1e-4;
  auto w = MakeWorld(o);
  ASSERT_TRUE(w);
  const Eigen::VectorXd q0 = w->manipulator_arm().Read().q;
  for (int k = 0; k < 1500; ++k) {
    const robot::ArmState s = w->manipulator_arm().Read();
    Eigen::VectorXd tau = 400.0 * (q0 - s.q) - 20.0 * s.qd;
    tau = tau.cwiseMax(-14.0).cwiseMin(14.0);
    tau[6] = 15;
    w->manipulator_arm().Command(robot::ControlMode::kTorque, tau);
    ASSERT_TRUE(w->Advance().ok());
  }
  const LimitReport r = w->ReadGroundTruth().limits;
  const LimitViolation* v = Find(r, "joint_velocity");
  ASSERT_NE(v, nullptr) << Describe(r);
  EXPECT_EQ(v->where, "r_w2");
  EXPECT_NEAR(v->limit, 4 * 1.05, 1e-12);
  EXPECT_GT(v->value, v->limit);
  const LimitViolation* p = Find(r, "joint_position", "r_w2");
  ASSERT_NE(p, nullptr) << Describe(r);
  EXPECT_GT(p->time_s, v->time_s) << "first too fast, then at the range's end";
  EXPECT_EQ(Find(r, "joint_torque"), nullptr) << Describe(r);
}

TEST(LimitMonitor, LimpArmFallingOntoTheTable) {
  // With no torque the arm falls; it strikes the table fast and hard.
  SimOptions o;
  o.limits.max_contact_force_N = 20;
  auto w = MakeWorld(o);
  ASSERT_TRUE(w);
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(w->Advance().ok());
  const GroundTruth t = w->ReadGroundTruth();
  EXPECT_TRUE(t.contacts.robot_touched_table);
  const LimitViolation* speed = Find(t.limits, "table_speed");
  ASSERT_NE(speed, nullptr) << Describe(t.limits);
  EXPECT_GT(speed->value, 0.3);
  const LimitViolation* force = Find(t.limits, "contact_force");
  ASSERT_NE(force, nullptr) << Describe(t.limits);
  EXPECT_NE(force->where.find(" on "), std::string::npos) << force->where;
  EXPECT_GT(force->value, 20);
}

TEST(LimitMonitor, OffMeansNothingRecordedAndBadOptionsAreRefused) {
  SimOptions o;
  o.limits.enabled = false;
  auto w = MakeWorld(o);
  ASSERT_TRUE(w);
  w->manipulator_arm().Command(robot::ControlMode::kTorque, Eigen::VectorXd::Constant(7, 1000.0));
  ASSERT_TRUE(w->Advance().ok());
  EXPECT_TRUE(w->ReadGroundTruth().limits.violations.empty());
  for (auto set : {+[](LimitMonitorOptions& l) { l.max_contact_force_N = 0; },
                   +[](LimitMonitorOptions& l) { l.position_tolerance_rad = -1; },
                   +[](LimitMonitorOptions& l) { l.table_zone_speed_m_s = NAN; }}) {
    SimOptions bad;
    bad.scene_path = kScene;
    set(bad.limits);
    const Status s = bad.Check();
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find("SimOptions.limits."), std::string::npos) << s.message();
  }
}

}  // namespace
}  // namespace autograsp::sim

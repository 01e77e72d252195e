#include "autograsp/control/joint_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "autograsp/common/check.h"
#include "autograsp/control/joint_gains.h"
#include "autograsp/control/test/arm_plant.h"
#include "autograsp/robot/robot_model.h"

namespace autograsp::control {
namespace {

using testing::ArmPlant;

const robot::ArmKinematics& RightArm() {
  static const robot::RobotModel model =
      robot::RobotModel::LoadMjcf(std::string(AUTOGRASP_SOURCE_DIR) +
                                  "/models/robots/baxter_like/model.xml")
          .value();
  static const robot::ArmKinematics arm =
      robot::ArmKinematics::Create(model, "base", "r_grip").value();
  return arm;
}

/// A one-joint pendulum: 1 kg at 0.3 m, armature 0.05 kg m^2, 20 N m motor.
const robot::ArmKinematics& Pendulum() {
  static const robot::RobotModel model = robot::RobotModel::ParseMjcfString(R"(<mujoco>
    <compiler angle="radian" autolimits="true"/>
    <worldbody><body name="base">
      <body name="link">
        <joint name="swing" axis="0 1 0" range="-3 3" damping="0.5" armature="0.05"/>
        <inertial pos="0.3 0 0" mass="1" diaginertia="0.001 0.001 0.001"/>
        <site name="tip" pos="0.3 0 0"/>
      </body></body></worldbody>
    <actuator><motor joint="swing" ctrlrange="-20 20"/></actuator></mujoco>)")
                                             .value();
  static const robot::ArmKinematics arm =
      robot::ArmKinematics::Create(model, "base", "tip").value();
  return arm;
}

struct StepResult {
  double final_error = 0;  ///< max |q_d - q| at the end, rad
  double max_overshoot =
      0;  ///< max over joints of the overshoot past the target, fraction of the step
  double max_saturated = 0;  ///< largest number of joints clipped in one period
  bool finite = true;
};

/// Runs a step from q0 to q_goal for `seconds` at 500 Hz on the plant.
StepResult RunStep(const robot::ArmKinematics& arm, const JointTrackingController& c,
                   const Eigen::VectorXd& q0, const Eigen::VectorXd& q_goal, double seconds,
                   int substeps, double plant_payload_kg = 0) {
  ArmPlant plant(arm, q0, plant_payload_kg);
  const double period = 0.002;
  JointTarget target;
  target.q = q_goal;
  StepResult r;
  const Eigen::VectorXd step = q_goal - q0;
  for (int k = 0; k < static_cast<int>(seconds / period); ++k) {
    const Result<JointCommand> cmd = c.Compute(plant.State(), target);
    EXPECT_TRUE(cmd.ok()) << cmd.status().ToString();
    if (!cmd.ok()) break;
    r.max_saturated = std::max<double>(r.max_saturated, cmd->num_saturated);
    plant.Advance(cmd->tau_Nm, period, substeps);
    if (!plant.q().allFinite()) {
      r.finite = false;
      break;
    }
    for (int i = 0; i < q0.size(); ++i) {
      if (std::fabs(step[i]) < 1e-9) continue;
      const double past = (plant.q()[i] - q_goal[i]) / step[i];  // > 0 beyond the target
      r.max_overshoot = std::max(r.max_overshoot, past);
    }
  }
  r.final_error = (q_goal - plant.q()).cwiseAbs().maxCoeff();
  return r;
}

TEST(JointGainsTest, DefaultGainsRespectDiscreteStabilityCaps) {
  const robot::ArmKinematics& arm = RightArm();
  const Result<JointGains> g = DesignJointGains(arm);
  ASSERT_TRUE(g.ok()) << g.status().ToString();
  for (int i = 0; i < 7; ++i) {
    EXPECT_GT(g->kp[i], 0);
    EXPECT_GT(g->kd[i], 0);
    EXPECT_GE(g->inertia_min[i], arm.armature()[i]);
    EXPECT_LE(g->kd[i] * 0.002 / g->inertia_min[i], 0.5 + 1e-12);
    // Damping ratio at the largest inertia stays >= 0.7.
    EXPECT_GE(g->kd[i] / (2 * std::sqrt(g->kp[i] * g->inertia_max[i])), 0.7 - 1e-9);
  }
  JointGainDesign bad;
  bad.control_period_s = 0;
  EXPECT_EQ(DesignJointGains(arm, bad).status().code(), StatusCode::kInvalidInput);
}

TEST(JointControllerTest, PendulumStepConvergesAndGravityFeedforwardRemovesOffset) {
  const robot::ArmKinematics& arm = Pendulum();
  Result<JointControllerOptions> o = JointControllerOptions::ForArm(arm);
  ASSERT_TRUE(o.ok());
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(1), goal = Eigen::VectorXd::Constant(1, 0.6);

  const JointTrackingController with_g = JointTrackingController::Create(arm, *o).value();
  const StepResult a = RunStep(arm, with_g, q0, goal, 3.0, 1);
  ASSERT_TRUE(a.finite);
  EXPECT_LT(a.final_error, 1e-4);
  EXPECT_LT(a.max_overshoot, 0.1);

  JointControllerOptions no_g_opts = *o;
  no_g_opts.gravity_feedforward = false;
  const JointTrackingController no_g = JointTrackingController::Create(arm, no_g_opts).value();
  const StepResult b = RunStep(arm, no_g, q0, goal, 3.0, 1);
  ASSERT_TRUE(b.finite);
  // Without feedforward the joint sags by about G(q)/kp.
  const double sag = std::fabs(arm.GravityTorques(goal)[0]) / o->kp[0];
  EXPECT_GT(b.final_error, 0.5 * sag);
  EXPECT_GT(b.final_error, 100 * a.final_error);
}

TEST(JointControllerTest, BaxterStepResponseAt500HzIsStableAndConverges) {
  const robot::ArmKinematics& arm = RightArm();
  const JointControllerOptions o = JointControllerOptions::ForArm(arm).value();
  const JointTrackingController c = JointTrackingController::Create(arm, o).value();
  Eigen::VectorXd q0(7), step(7);
  q0 << 0.0, -0.55, 0.0, 1.1, 0.0, 0.5, 0.0;
  step << 0.25, -0.2, 0.3, 0.25, -0.3, 0.3, 0.4;
  // Plant integrated at the control period (2 ms), and at 0.5 ms with the torque held.
  for (int substeps : {1, 4}) {
    const StepResult r = RunStep(arm, c, q0, q0 + step, 4.0, substeps);
    ASSERT_TRUE(r.finite) << "substeps " << substeps;
    EXPECT_LT(r.final_error, 1e-4) << "substeps " << substeps;
    EXPECT_LT(r.max_overshoot, 0.25) << "substeps " << substeps;
  }
  JointControllerOptions no_g = o;
  no_g.gravity_feedforward = false;
  const StepResult sag =
      RunStep(arm, JointTrackingController::Create(arm, no_g).value(), q0, q0 + step, 4.0, 1);
  ASSERT_TRUE(sag.finite);
  EXPECT_GT(sag.final_error, 1e-2);
}

TEST(JointControllerTest, PayloadFeedforwardHoldsAHeldObject) {
  const robot::ArmKinematics& arm = RightArm();
  JointControllerOptions o = JointControllerOptions::ForArm(arm).value();
  Eigen::VectorXd q0(7);
  q0 << 0.1, -0.4, 0.2, 1.0, -0.1, 0.6, 0.0;
  JointTrackingController c = JointTrackingController::Create(arm, o).value();
  const StepResult unaware = RunStep(arm, c, q0, q0, 3.0, 1, /*plant payload*/ 1.0);
  c.set_payload_kg(1.0);
  const StepResult aware = RunStep(arm, c, q0, q0, 3.0, 1, 1.0);
  EXPECT_LT(aware.final_error, 1e-5);
  EXPECT_GT(unaware.final_error, 100 * aware.final_error);
  EXPECT_THROW(c.set_payload_kg(-1), UsageError);
}

TEST(JointControllerTest, InverseDynamicsFeedforwardTracksATrajectoryBetter) {
  const robot::ArmKinematics& arm = RightArm();
  JointControllerOptions o = JointControllerOptions::ForArm(arm).value();
  Eigen::VectorXd q_mid(7), amp(7);
  q_mid << 0.0, -0.5, 0.0, 1.2, 0.0, 0.6, 0.0;
  amp << 0.4, 0.3, 0.5, 0.4, 0.6, 0.5, 0.8;
  const double w = 2 * M_PI * 0.5;  // 0.5 Hz sinusoid on every joint
  auto track = [&](bool id_ff) {
    JointControllerOptions oo = o;
    oo.inverse_dynamics_feedforward = id_ff;
    const JointTrackingController c = JointTrackingController::Create(arm, oo).value();
    ArmPlant plant(arm, q_mid);
    double worst = 0;
    for (int k = 0; k < 2000; ++k) {
      const double t = k * 0.002;
      JointTarget d;
      d.q = q_mid + amp * std::sin(w * t);
      d.qd = amp * w * std::cos(w * t);
      d.qdd = -amp * w * w * std::sin(w * t);
      const JointCommand cmd = c.Compute(plant.State(), d).value();
      plant.Advance(cmd.tau_Nm, 0.002, 1);
      if (t > 1.0) worst = std::max(worst, (d.q - plant.q()).cwiseAbs().maxCoeff());
    }
    return worst;
  };
  const double pd_only = track(false);
  const double with_id = track(true);
  EXPECT_LT(with_id, 0.2 * pd_only) << "pd+g " << pd_only << " rad, +id " << with_id << " rad";
  EXPECT_LT(with_id, 0.01);
}

TEST(JointControllerTest, TorquesAreClippedToEffortLimits) {
  const robot::ArmKinematics& arm = RightArm();
  const JointTrackingController c =
      JointTrackingController::Create(arm, JointControllerOptions::ForArm(arm).value()).value();
  robot::ArmState s;
  s.q = Eigen::VectorXd::Zero(7);
  s.qd = Eigen::VectorXd::Zero(7);
  JointTarget d;
  d.q = Eigen::VectorXd::Constant(7, 1.5);
  const JointCommand cmd = c.Compute(s, d).value();
  EXPECT_EQ(cmd.num_saturated, 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(cmd.tau_Nm[i], arm.effort_limits()[i]) << i;
    EXPECT_GT(cmd.tau_unclipped_Nm[i], arm.effort_limits()[i]);
  }
  d.q = -d.q;
  const JointCommand neg = c.Compute(s, d).value();
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(neg.tau_Nm[i], -arm.effort_limits()[i]);
}

TEST(JointControllerTest, BadInputs) {
  const robot::ArmKinematics& arm = RightArm();
  JointControllerOptions o = JointControllerOptions::ForArm(arm).value();
  JointControllerOptions wrong = o;
  wrong.kp = Eigen::VectorXd::Ones(6);
  wrong.kd = Eigen::VectorXd::Ones(6);
  EXPECT_EQ(JointTrackingController::Create(arm, wrong).status().code(), StatusCode::kInvalidInput);
  JointControllerOptions negative = o;
  negative.kd[2] = -1;
  EXPECT_EQ(JointTrackingController::Create(arm, negative).status().code(),
            StatusCode::kInvalidInput);

  const JointTrackingController c = JointTrackingController::Create(arm, o).value();
  robot::ArmState s;
  s.q = Eigen::VectorXd::Zero(7);
  s.qd = Eigen::VectorXd::Zero(7);
  JointTarget d;
  d.q = Eigen::VectorXd::Zero(7);
  EXPECT_TRUE(c.Compute(s, d).ok());
  s.qd[3] = std::nan("");
  EXPECT_EQ(c.Compute(s, d).status().code(), StatusCode::kSensorFailure);
  s.qd[3] = 0;
  d.qd = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(c.Compute(s, d), UsageError);
}

}  // namespace
}  // namespace autograsp::control

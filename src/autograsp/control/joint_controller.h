#pragma once
/// JointTrackingController: joint-space PD tracking with model-based
/// feedforward from the robot's own kinematics/dynamics:
///   tau = kp (q_d - q) + kd (qd_d - qd) + ff,
///   ff  = G(q)                                            (gravity_feedforward), or
///   ff  = RNEA(q, qd_d, qdd_d) + damping * qd_d           (inverse_dynamics_feedforward;
///         includes G(q) when gravity_feedforward, and M(q) qdd_d + C(q, qd_d) qd_d),
/// clipped to the arm's effort limits. Stateless: one call per control period.
#include <Eigen/Core>
#include <utility>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/arm_kinematics.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::control {

/// Options of JointTrackingController.
struct JointControllerOptions {
  Eigen::VectorXd kp;               ///< per-joint stiffness, N m/rad, >= 0 (size = arm joints)
  Eigen::VectorXd kd;               ///< per-joint damping gain, N m s/rad, >= 0 (size = arm joints)
  bool gravity_feedforward = true;  ///< add G(q) (with payload)
  bool inverse_dynamics_feedforward = false;  ///< add M qdd_d + C qd_d + damping qd_d (RNEA)
  double payload_kg = 0;                      ///< point mass held at the tip frame, kg, >= 0
  Vec3 g_root = Vec3(0, 0, -9.81);            ///< gravity in the arm's root frame, m/s^2
  /// InvalidInput naming the first bad field (sizes are checked against the arm in Create).
  Status Check() const;
  /// Options with gains from DesignJointGains(arm) for a controller running
  /// every `control_period_s` (500 Hz by default); kInvalidInput for a bad period.
  static Result<JointControllerOptions> ForArm(const robot::ArmKinematics& arm,
                                               double control_period_s = 0.002);
};

/// Desired joint motion at one instant.
struct JointTarget {
  Eigen::VectorXd q;    ///< rad
  Eigen::VectorXd qd;   ///< rad/s; empty means zero
  Eigen::VectorXd qdd;  ///< rad/s^2; empty means zero
};

/// One control output.
struct JointCommand {
  Eigen::VectorXd tau_Nm;              ///< torques to send, clipped to the effort limits, N m
  Eigen::VectorXd tau_unclipped_Nm;    ///< the same before clipping, N m
  Eigen::VectorXd tau_feedforward_Nm;  ///< model feedforward part, N m
  int num_saturated = 0;               ///< joints whose torque was clipped
};

/// Joint PD + feedforward controller for one arm. Copyable; holds its own copy
/// of the arm's kinematics.
class JointTrackingController {
 public:
  /// kInvalidInput for bad options or gain vectors not sized to the arm.
  static Result<JointTrackingController> Create(const robot::ArmKinematics& arm,
                                                const JointControllerOptions& options);

  /// Torques for the measured `state` and the `desired` motion. Sizes that do
  /// not match the arm throw UsageError; non-finite encoder values are
  /// kSensorFailure, a non-finite target kInvalidInput.
  Result<JointCommand> Compute(const robot::ArmState& state, const JointTarget& desired) const;

  /// Changes the payload used by the feedforward (after a grasp or release), kg;
  /// a negative or non-finite mass throws UsageError.
  void set_payload_kg(double payload_kg);

  /// Current options (payload included).
  const JointControllerOptions& options() const { return options_; }
  /// The controller's copy of the arm model.
  const robot::ArmKinematics& arm() const { return arm_; }

 private:
  JointTrackingController(robot::ArmKinematics arm, JointControllerOptions options)
      : arm_(std::move(arm)), options_(std::move(options)) {}
  robot::ArmKinematics arm_;
  JointControllerOptions options_;
};

}  // namespace autograsp::control

#pragma once
/// RobotInterface: the only bridge between the autonomy stack and the world
/// (the MuJoCo sim, or a real arm). The stack sees encoders, efforts, gripper
/// state and camera images, and sends torques and finger forces. It never sees
/// simulator ground truth.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::robot {

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;

  /// Number of joints of the manipulating arm.
  virtual int num_arm_joints() const = 0;
  /// Control period, s (one Advance()).
  virtual double control_period_s() const = 0;
  /// Robot clock, s since start.
  virtual double time_s() const = 0;

  /// Latest encoder readings of the manipulating arm.
  virtual ArmState ReadArmState() const = 0;
  /// Latest gripper readings.
  virtual GripperState ReadGripperState() const = 0;

  /// Joint torques for the next control period, N m; clipped by the robot to
  /// its torque limits. Size must be num_arm_joints() (else UsageError).
  virtual void CommandArmTorques(const Eigen::VectorXd& tau_Nm) = 0;
  /// Closing force per finger for the next control period, N (negative opens);
  /// clipped by the robot to its force limit.
  virtual void CommandGripperForce(double force_N) = 0;

  /// Waits one control period (the sim steps physics; a real robot blocks on
  /// its control clock). A failure (e.g. the physics diverged) is a Status.
  virtual Status Advance() = 0;

  /// Names of the cameras this robot carries.
  virtual std::vector<std::string> camera_names() const = 0;
  /// Captures one frame now. A missing or failed frame is kSensorFailure.
  virtual Result<CameraImage> Capture(const std::string& camera, bool with_depth) = 0;
};

}  // namespace autograsp::robot

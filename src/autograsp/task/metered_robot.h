#pragma once
/// MeteredRobot: the task's handle on the robot's hardware (robot::Robot). It
/// binds the manipulator chain and its hand by the names the robot package
/// gives them, so that actions command "the arm" and "the gripper" without
/// names; applies the robot's calibrated encoder offsets (reading = true angle
/// + offset) to every manipulator state it reads; and measures the CPU time of
/// this thread spent inside the robot's own calls (physics stepping and
/// rendering in the sim, waiting on the control clock on hardware), so that
/// stage timings report the stack's compute alone. The other devices (F/T
/// sensors, tactile pads, a neck) are reached through hardware().
#include <string>

#include "autograsp/common/status.h"
#include "autograsp/common/timer.h"
#include "autograsp/robot/robot_interface.h"

namespace autograsp::task {

class MeteredRobot {
 public:
  explicit MeteredRobot(robot::Robot& hardware) : hw_(hardware) {}

  /// Binds the manipulator chain (torque control) and its parallel-jaw hand.
  /// kInvalidInput naming the device when the robot lacks it or it runs in
  /// another mode.
  Status Bind(const std::string& chain, const std::string& hand);

  /// Every device of the robot.
  robot::Robot& hardware() { return hw_; }
  /// CPU time of this thread spent inside the robot's calls so far, ms.
  double busy_ms() const { return busy_ms_; }

  /// Joints of the bound manipulator chain (0 before Bind()).
  int num_arm_joints() const { return arm_ ? arm_->num_joints() : 0; }
  double control_period_s() const { return hw_.control_period_s(); }
  double time_s() const { return hw_.time_s(); }
  /// Latest manipulator encoder sample, calibrated offsets removed.
  robot::ArmState ReadArmState() const;
  /// Offsets subtracted from every joint reading from now on, rad (empty: none).
  void set_encoder_offsets(const Eigen::VectorXd& offsets_rad) { encoder_offsets_rad_ = offsets_rad; }
  /// Latest gripper sample (the jaw's gap, rate and force).
  robot::GripperState ReadGripperState() const;
  /// Manipulator joint torques, N m (size num_arm_joints()).
  void CommandArmTorques(const Eigen::VectorXd& tau_Nm);
  /// Closing force per finger, N (negative opens).
  void CommandGripperForce(double force_N);
  /// One control period (metered).
  Status Advance();
  /// One frame of `camera` (metered). kSensorFailure when lost.
  Result<robot::CameraImage> Capture(const std::string& camera, bool with_depth);

 private:
  robot::ArmDriver& arm() const;
  robot::HandDriver& hand() const;

  robot::Robot& hw_;
  robot::ArmDriver* arm_ = nullptr;
  robot::HandDriver* hand_ = nullptr;
  double busy_ms_ = 0;
  Eigen::VectorXd encoder_offsets_rad_;
};

}  // namespace autograsp::task

#pragma once
/// The robot's hardware as its drivers offer it: the only bridge between the
/// autonomy stack and the world (the MuJoCo sim, or a real robot). A Robot is
/// a clock plus devices, each looked up by the name the robot package gives it
/// (robot_description.h):
///
///   ArmDriver          one kinematic chain (an arm, a neck, a torso): joint
///                      torque, position or velocity commands; encoder state
///   HandDriver         one hand: per-actuator commands; joint state, actuator
///                      efforts, strain gauges, contact per finger
///   ForceTorqueDriver  one wrist force/torque sensor: a wrench
///   TactileDriver      one tactile pad: pressure per cell
///   CameraDriver       one camera: RGB and depth frames (never intrinsics)
///
/// Streams and grabs. Encoders, hands, F/T sensors and tactile pads stream:
/// Read() returns the latest sample that has arrived, with the robot-clock
/// time it was measured at (stamp_s). A sample can arrive late (its stamp is
/// older than time_s()) or be lost (the previous sample stays the latest), as
/// on a real bus; callers that care compare stamps. Cameras are grabbed:
/// Capture() exposes a frame now, or fails with kSensorFailure when the frame
/// is lost.
///
/// Commands hold until the next command and act from the next Advance().
/// A command of the wrong size or mode, or with a non-finite entry, is a
/// programming error: it throws UsageError.
///
/// It never exposes simulator ground truth.
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/robot/robot_description.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::robot {

/// One kinematic chain's motors and encoders.
class ArmDriver {
 public:
  virtual ~ArmDriver() = default;
  /// The chain's name in the robot package (ChainDescription::name).
  virtual const std::string& name() const = 0;
  virtual int num_joints() const = 0;
  /// The mode its actuators run in (the package's `control`); Command() takes
  /// only this mode.
  virtual ControlMode control_mode() const = 0;
  /// Latest encoder sample: q (rad), qd (rad/s), tau (applied effort, N m),
  /// base to tip.
  virtual ArmState Read() const = 0;
  /// One value per joint, base to tip: N m (kTorque), rad (kPosition) or rad/s
  /// (kVelocity); clipped by the drive to its limits.
  virtual void Command(ControlMode mode, const Eigen::VectorXd& values) = 0;
};

/// One hand's actuators and sensors.
class HandDriver {
 public:
  virtual ~HandDriver() = default;
  /// The hand's name in the robot package (HandDescription::name).
  virtual const std::string& name() const = 0;
  virtual HandKind kind() const = 0;
  /// The mode its actuators run in; CommandActuators() takes only this mode.
  virtual ControlMode control_mode() const = 0;
  /// Actuator names, in command order: a parallel jaw's two finger motors; a
  /// multi-finger hand's finger motors (finger order), then the spread motor.
  virtual const std::vector<std::string>& actuator_names() const = 0;
  /// Joint names, in HandState::q order: every finger joint, proximal first,
  /// finger by finger, then the spread joint.
  virtual const std::vector<std::string>& joint_names() const = 0;
  /// Latest sample.
  virtual HandState Read() const = 0;
  /// One value per actuator in actuator_names() order, positive closes:
  /// kForce N, kTorque N m, kPosition the actuator's target (m or rad, in its
  /// joint's own sign), kVelocity its rate. Clipped to the actuators' limits.
  virtual void CommandActuators(ControlMode mode, const Eigen::VectorXd& values) = 0;
};

/// One force/torque sensor.
class ForceTorqueDriver {
 public:
  virtual ~ForceTorqueDriver() = default;
  virtual const std::string& name() const = 0;
  /// Latest sample: the wrench the tool side exerts on the sensor, in the
  /// sensor frame (ForceTorqueSensorDescription::frame).
  virtual Wrench Read() const = 0;
};

/// One tactile pad.
class TactileDriver {
 public:
  virtual ~TactileDriver() = default;
  virtual const std::string& name() const = 0;
  virtual int rows() const = 0;
  virtual int cols() const = 0;
  /// Latest sample: pressure per cell, Pa.
  virtual TactileFrame Read() const = 0;
};

/// One camera.
class CameraDriver {
 public:
  virtual ~CameraDriver() = default;
  virtual const std::string& name() const = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual bool has_depth() const = 0;
  /// Exposes one frame now (depth only if has_depth() or the driver can).
  /// kSensorFailure when the frame is lost or the camera fails.
  virtual Result<CameraImage> Capture(bool with_depth) = 0;
};

/// The names of a robot's devices, each list in the robot package's order.
struct DeviceNames {
  std::vector<std::string> arms;  ///< chains, the manipulator's among them
  std::vector<std::string> hands;
  std::vector<std::string> ft_sensors;
  std::vector<std::string> tactile_arrays;
  std::vector<std::string> cameras;  ///< the robot's, then any world cameras of the cell
};

/// A robot: its clock and its devices. Lookups of unknown names throw
/// UsageError naming the known ones.
class Robot {
 public:
  virtual ~Robot() = default;

  /// Control period, s (one Advance()).
  virtual double control_period_s() const = 0;
  /// Robot clock, s since start.
  virtual double time_s() const = 0;
  /// Waits one control period (the sim steps physics; a real robot blocks on
  /// its control clock); new samples arrive. A failure (e.g. the physics
  /// diverged) is a Status.
  virtual Status Advance() = 0;

  virtual const DeviceNames& devices() const = 0;
  virtual ArmDriver& arm(const std::string& chain) = 0;
  virtual HandDriver& hand(const std::string& hand) = 0;
  virtual ForceTorqueDriver& ft_sensor(const std::string& sensor) = 0;
  virtual TactileDriver& tactile(const std::string& pad) = 0;
  virtual CameraDriver& camera(const std::string& camera) = 0;
};

}  // namespace autograsp::robot

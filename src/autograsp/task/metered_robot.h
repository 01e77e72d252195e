#pragma once
/// A RobotInterface wrapper that measures the CPU time of this thread spent inside the
/// robot's own calls (physics stepping and rendering in the sim, waiting on the
/// control clock on hardware), so that stage timings report the stack's
/// compute alone. It also applies the robot's calibrated encoder offsets
/// (reading = true angle + offset) to every arm state it reads.
#include "autograsp/common/timer.h"
#include "autograsp/robot/robot_interface.h"

namespace autograsp::task {

class MeteredRobot : public robot::RobotInterface {
 public:
  explicit MeteredRobot(robot::RobotInterface& inner) : inner_(inner) {}

  /// CPU time of this thread spent inside the wrapped robot's calls so far, ms.
  double busy_ms() const { return busy_ms_; }
  robot::RobotInterface& inner() { return inner_; }

  int num_arm_joints() const override { return inner_.num_arm_joints(); }
  double control_period_s() const override { return inner_.control_period_s(); }
  double time_s() const override { return inner_.time_s(); }
  robot::ArmState ReadArmState() const override {
    robot::ArmState s = inner_.ReadArmState();
    if (encoder_offsets_rad_.size() == s.q.size()) s.q -= encoder_offsets_rad_;
    return s;
  }
  /// Offsets subtracted from every joint reading from now on, rad (empty: none).
  void set_encoder_offsets(const Eigen::VectorXd& offsets_rad) { encoder_offsets_rad_ = offsets_rad; }
  robot::GripperState ReadGripperState() const override { return inner_.ReadGripperState(); }
  void CommandArmTorques(const Eigen::VectorXd& tau_Nm) override {
    inner_.CommandArmTorques(tau_Nm);
  }
  void CommandGripperForce(double force_N) override { inner_.CommandGripperForce(force_N); }
  Status Advance() override {
    ThreadCpuTimer t;
    Status s = inner_.Advance();
    busy_ms_ += t.ElapsedMs();
    return s;
  }
  std::vector<std::string> camera_names() const override { return inner_.camera_names(); }
  Result<robot::CameraImage> Capture(const std::string& camera, bool with_depth) override {
    ThreadCpuTimer t;
    Result<robot::CameraImage> r = inner_.Capture(camera, with_depth);
    busy_ms_ += t.ElapsedMs();
    return r;
  }

 private:
  robot::RobotInterface& inner_;
  double busy_ms_ = 0;
  Eigen::VectorXd encoder_offsets_rad_;
};

}  // namespace autograsp::task

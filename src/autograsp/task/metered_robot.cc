#include "autograsp/task/metered_robot.h"

#include <algorithm>

#include "autograsp/common/check.h"

namespace autograsp::task {

Status MeteredRobot::Bind(const std::string& chain, const std::string& hand) {
  const robot::DeviceNames& names = hw_.devices();
  const auto has = [](const std::vector<std::string>& list, const std::string& n) {
    return std::find(list.begin(), list.end(), n) != list.end();
  };
  if (!has(names.arms, chain)) {
    return InvalidInput("the robot has no chain '" + chain + "' to manipulate with");
  }
  if (!has(names.hands, hand)) return InvalidInput("the robot has no hand '" + hand + "'");
  robot::ArmDriver& a = hw_.arm(chain);
  robot::HandDriver& h = hw_.hand(hand);
  if (a.control_mode() != robot::ControlMode::kTorque) {
    return InvalidInput(std::string("the task's joint controller commands torques; chain ") +
                        chain + " runs in " + robot::ControlModeName(a.control_mode()) + " mode");
  }
  if (h.kind() != robot::HandKind::kParallelJaw || h.control_mode() != robot::ControlMode::kForce) {
    return InvalidInput("the task's gripper control needs a force-controlled parallel jaw; hand " +
                        hand + " is " + robot::HandKindName(h.kind()) + " in " +
                        robot::ControlModeName(h.control_mode()) + " mode");
  }
  arm_ = &a;
  hand_ = &h;
  return Status::Ok();
}

robot::ArmDriver& MeteredRobot::arm() const {
  if (!arm_) throw UsageError("MeteredRobot: no manipulator bound; call Bind() first");
  return *arm_;
}

robot::HandDriver& MeteredRobot::hand() const {
  if (!hand_) throw UsageError("MeteredRobot: no hand bound; call Bind() first");
  return *hand_;
}

robot::ArmState MeteredRobot::ReadArmState() const {
  robot::ArmState s = arm().Read();
  if (encoder_offsets_rad_.size() == s.q.size()) s.q -= encoder_offsets_rad_;
  return s;
}

robot::GripperState MeteredRobot::ReadGripperState() const { return hand().Read().jaw; }

void MeteredRobot::CommandArmTorques(const Eigen::VectorXd& tau_Nm) {
  arm().Command(robot::ControlMode::kTorque, tau_Nm);
}

void MeteredRobot::CommandGripperForce(double force_N) {
  hand().CommandActuators(robot::ControlMode::kForce, Eigen::Vector2d(force_N, force_N));
}

Status MeteredRobot::Advance() {
  ThreadCpuTimer t;
  Status s = hw_.Advance();
  busy_ms_ += t.ElapsedMs();
  return s;
}

Result<robot::CameraImage> MeteredRobot::Capture(const std::string& camera, bool with_depth) {
  ThreadCpuTimer t;
  Result<robot::CameraImage> r = hw_.camera(camera).Capture(with_depth);
  busy_ms_ += t.ElapsedMs();
  return r;
}

}  // namespace autograsp::task

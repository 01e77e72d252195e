#include "autograsp/task/bt_sleep.h"

namespace autograsp::task {

NodeStatus SleepNode::OnStart() {
  Result<int> msec = GetInput<int>("msec");
  if (!msec.ok()) return Fail(msec.status());
  if (*msec < 0) {
    return Fail(InvalidInput(Where() + "port 'msec' must be >= 0, got " + std::to_string(*msec)));
  }
  if (*msec == 0) return NodeStatus::kSuccess;
  end_s_ = env().now_s() + *msec * 1e-3;
  return NodeStatus::kRunning;
}

NodeStatus SleepNode::OnRunning() {
  // 1 ns of slack: the robot clock is a sum of control periods.
  return env().now_s() >= end_s_ - 1e-9 ? NodeStatus::kSuccess : NodeStatus::kRunning;
}

}  // namespace autograsp::task

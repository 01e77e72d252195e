#include "autograsp/task/bt_actions.h"

#include <algorithm>

#include "autograsp/common/timer.h"

namespace autograsp::task {

NodeStatus ActionNode::Tick() {
  if (status() != NodeStatus::kRunning) {
    start_time_s_ = env().now_s();
    compute_ms_ = 0;
  }
  const double robot_ms_before = env().robot_busy_ms();
  ThreadCpuTimer cpu;
  const NodeStatus s = TickAction();
  compute_ms_ += std::max(0.0, cpu.ElapsedMs() - (env().robot_busy_ms() - robot_ms_before));
  return s;
}

NodeStatus SyncActionNode::TickAction() {
  const NodeStatus s = OnTick();
  if (s == NodeStatus::kRunning) throw UsageError(Where() + "a sync action returned RUNNING");
  return s;
}

NodeStatus StatefulActionNode::TickAction() {
  switch (status()) {
    case NodeStatus::kIdle:
      return OnStart();
    case NodeStatus::kRunning:
      return OnRunning();
    default:
      // As BT.CPP: a completed action not yet reset by its parent keeps its status.
      return status();
  }
}

NodeStatus BlockingActionNode::OnTick() {
  if (!env().task) return Fail(Internal(Where() + "no task context to run the action on"));
  const Status s = action_->Run(*env().task);
  return s.ok() ? NodeStatus::kSuccess : Fail(s);
}

}  // namespace autograsp::task

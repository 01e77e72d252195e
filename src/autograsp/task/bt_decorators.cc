#include "autograsp/task/bt_decorators.h"

namespace autograsp::task {
namespace {

/// A count port that is -1 (forever) or at least `min`.
Result<int> CountPort(const TreeNode& node, const std::string& port, int min) {
  Result<int> v = node.GetInput<int>(port);
  if (!v.ok()) return v;
  if (*v != -1 && *v < min) {
    return InvalidInput(node.Where() + "port '" + port + "' must be -1 or at least " +
                        std::to_string(min) + ", got " + std::to_string(*v));
  }
  return v;
}

}  // namespace

NodeStatus InverterNode::Tick() {
  const NodeStatus s = child().ExecuteTick();
  if (s == NodeStatus::kRunning) return s;
  HaltChild();
  return s == NodeStatus::kSuccess ? NodeStatus::kFailure : NodeStatus::kSuccess;
}

NodeStatus ForceStatusNode::Tick() {
  const NodeStatus s = child().ExecuteTick();
  if (s == NodeStatus::kRunning) return s;
  HaltChild();
  return forced_;
}

NodeStatus RepeatNode::Tick() {
  Result<int> cycles = CountPort(*this, "num_cycles", 0);
  if (!cycles.ok()) return Fail(cycles.status());
  while (*cycles == -1 || done_ < *cycles) {
    switch (child().ExecuteTick()) {
      case NodeStatus::kSuccess:
        ++done_;
        HaltChild();
        break;
      case NodeStatus::kFailure:
        done_ = 0;
        HaltChild();
        return NodeStatus::kFailure;
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kIdle:
        throw UsageError(Where() + "the child returned IDLE");
    }
  }
  done_ = 0;
  return NodeStatus::kSuccess;
}

void RepeatNode::Halt() {
  done_ = 0;
  DecoratorNode::Halt();
}

NodeStatus RetryNode::Tick() {
  Result<int> attempts = CountPort(*this, "num_attempts", 0);
  if (!attempts.ok()) return Fail(attempts.status());
  while (*attempts == -1 || failures_ < *attempts) {
    switch (child().ExecuteTick()) {
      case NodeStatus::kSuccess:
        failures_ = 0;
        HaltChild();
        return NodeStatus::kSuccess;
      case NodeStatus::kFailure:
        ++failures_;
        HaltChild();
        break;
      case NodeStatus::kRunning:
        return NodeStatus::kRunning;
      case NodeStatus::kIdle:
        throw UsageError(Where() + "the child returned IDLE");
    }
  }
  failures_ = 0;
  return NodeStatus::kFailure;
}

void RetryNode::Halt() {
  failures_ = 0;
  DecoratorNode::Halt();
}

NodeStatus TimeoutNode::Tick() {
  Result<int> msec = CountPort(*this, "msec", 0);
  if (!msec.ok()) return Fail(msec.status());
  const double now = env().now_s();
  if (!started_) {
    started_ = true;
    start_s_ = now;
  }
  // 1 ns of slack: the robot clock is a sum of control periods.
  if (*msec > 0 && child().status() == NodeStatus::kRunning &&
      now - start_s_ >= *msec * 1e-3 - 1e-9) {
    started_ = false;
    HaltChild();
    return Fail(Timeout(Where() + "child still running after " + std::to_string(*msec) +
                        " ms of robot time"));
  }
  const NodeStatus s = child().ExecuteTick();
  if (IsCompleted(s)) {
    started_ = false;
    HaltChild();
  }
  return s;
}

void TimeoutNode::Halt() {
  started_ = false;
  DecoratorNode::Halt();
}

NodeStatus SubTreeNode::Tick() {
  const NodeStatus s = child().ExecuteTick();
  if (IsCompleted(s)) HaltChild();
  return s;
}

}  // namespace autograsp::task

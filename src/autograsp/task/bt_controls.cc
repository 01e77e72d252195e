#include "autograsp/task/bt_controls.h"

#include <algorithm>

namespace autograsp::task {

NodeStatus SequenceNode::Tick() {
  return TickInOrder(NodeStatus::kFailure, with_memory_, &current_);
}

void SequenceNode::Halt() {
  // BT.CPP's SequenceWithMemory keeps its position across a halt.
  if (!with_memory_) current_ = 0;
  ControlNode::Halt();
}

NodeStatus FallbackNode::Tick() { return TickInOrder(NodeStatus::kSuccess, false, &current_); }

void FallbackNode::Halt() {
  current_ = 0;
  ControlNode::Halt();
}

NodeStatus ReactiveSequenceNode::Tick() { return TickReactively(NodeStatus::kFailure); }

NodeStatus ReactiveFallbackNode::Tick() { return TickReactively(NodeStatus::kSuccess); }

PortList ParallelNode::Ports() {
  return {InputPort<int>("success_count", "-1"), InputPort<int>("failure_count", "1")};
}

Result<size_t> ParallelNode::Threshold(const std::string& port) const {
  Result<int> v = GetInput<int>(port);
  if (!v.ok()) return v.status();
  const int n = static_cast<int>(child_count());
  const int count = *v < 0 ? std::max(n + *v + 1, 0) : *v;
  if (count > n) {
    return InvalidInput(Where() + "port '" + port + "' = " + std::to_string(*v) + " but only " +
                        std::to_string(n) + " children");
  }
  return static_cast<size_t>(count);
}

void ParallelNode::Clear() {
  completed_.assign(child_count(), false);
  success_count_ = 0;
  failure_count_ = 0;
}

NodeStatus ParallelNode::Tick() {
  Result<size_t> need_success = Threshold("success_count");
  if (!need_success.ok()) return Fail(need_success.status());
  Result<size_t> need_failure = Threshold("failure_count");
  if (!need_failure.ok()) return Fail(need_failure.status());
  if (completed_.size() != child_count()) Clear();
  const size_t n = child_count();
  for (size_t i = 0; i < n; ++i) {
    if (!completed_[i]) {
      switch (child(i).ExecuteTick()) {
        case NodeStatus::kSuccess:
          completed_[i] = true;
          ++success_count_;
          break;
        case NodeStatus::kFailure:
          completed_[i] = true;
          ++failure_count_;
          break;
        case NodeStatus::kRunning:
          break;
        case NodeStatus::kIdle:
          throw UsageError(Where() + "a child returned IDLE");
      }
    }
    // As BT.CPP, the thresholds are checked after each child.
    if (success_count_ >= *need_success) {
      Clear();
      HaltChildren();
      return NodeStatus::kSuccess;
    }
    if (n - failure_count_ < *need_success || failure_count_ >= *need_failure) {
      Clear();
      HaltChildren();
      return NodeStatus::kFailure;
    }
  }
  return NodeStatus::kRunning;
}

void ParallelNode::Halt() {
  Clear();
  ControlNode::Halt();
}

}  // namespace autograsp::task

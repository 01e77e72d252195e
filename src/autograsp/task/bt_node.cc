#include "autograsp/task/bt_node.h"

#include <exception>

namespace autograsp::task {

const char* NodeStatusName(NodeStatus s) {
  switch (s) {
    case NodeStatus::kIdle:
      return "IDLE";
    case NodeStatus::kRunning:
      return "RUNNING";
    case NodeStatus::kSuccess:
      return "SUCCESS";
    case NodeStatus::kFailure:
      return "FAILURE";
  }
  return "?";
}

TreeNode::TreeNode(NodeConfig config) : config_(std::move(config)) {
  if (!config_.env) throw UsageError("TreeNode " + config_.name + ": no environment");
  if (!config_.blackboard) throw UsageError("TreeNode " + config_.name + ": no blackboard");
}

NodeStatus TreeNode::ExecuteTick() {
  if (status_ != NodeStatus::kRunning) failure_reason_ = Status::Ok();
  // As in BT.CPP, control nodes and decorators are RUNNING while they tick
  // their children (so the log shows a parent start before its children).
  if (!IsAction()) SetStatus(NodeStatus::kRunning);
  NodeStatus s;
  try {
    s = Tick();
  } catch (const std::exception& e) {
    s = Fail(Internal(Where() + "exception: " + e.what()));
  }
  if (s == NodeStatus::kIdle) throw UsageError(Where() + "Tick() returned IDLE");
  SetStatus(s);
  return s;
}

void TreeNode::HaltNode() {
  if (status_ == NodeStatus::kRunning) Halt();
  SetStatus(NodeStatus::kIdle);
}

void TreeNode::SetStatus(NodeStatus s) {
  if (s == status_) return;
  const NodeStatus from = status_;
  status_ = s;
  if (config_.env->on_status_change) config_.env->on_status_change(*this, from, s);
}

NodeStatus TreeNode::Fail(Status reason) {
  if (reason.ok()) throw UsageError(Where() + "Fail() with an ok Status");
  failure_reason_ = std::move(reason);
  return NodeStatus::kFailure;
}

std::string TreeNode::Where() const {
  std::string w = config_.source + ":" + std::to_string(config_.line) + ": <" + config_.tag;
  if (config_.name != config_.tag) w += " name=\"" + config_.name + "\"";
  return w + ">: ";
}

void TreeNode::AdoptChild(std::unique_ptr<TreeNode> child) {
  if (!child) throw UsageError(Where() + "null child");
  child_ptrs_.push_back(child.get());
  children_.push_back(std::move(child));
}

const PortSpec& TreeNode::DeclaredPort(const std::string& port,
                                       const std::string& type_name) const {
  for (const PortSpec& p : config_.ports) {
    if (p.name != port) continue;
    if (p.type_name != type_name) {
      throw UsageError(Where() + "port '" + port + "' is declared " + p.type_name +
                       ", accessed as " + type_name);
    }
    return p;
  }
  throw UsageError(Where() + "port '" + port + "' is not declared");
}

const std::string* TreeNode::PortText(const PortSpec& spec) const {
  auto it = config_.attributes.find(spec.name);
  if (it != config_.attributes.end()) return &it->second;
  return spec.default_text ? &*spec.default_text : nullptr;
}

Status TreeNode::PortError(const std::string& port, const Status& cause) const {
  return Status(cause.code(), Where() + "port '" + port + "': " + cause.message());
}

void ControlNode::HaltChildren(size_t first) {
  for (size_t i = first; i < child_count(); ++i) HaltChild(i);
}

void DecoratorNode::SetChild(std::unique_ptr<TreeNode> child) {
  if (!children().empty()) throw UsageError(Where() + "a decorator has exactly one child");
  AdoptChild(std::move(child));
}

NodeStatus ControlNode::TickReactively(NodeStatus decisive) {
  const NodeStatus other =
      decisive == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
  for (size_t i = 0; i < child_count(); ++i) {
    const NodeStatus s = child(i).ExecuteTick();
    if (s == NodeStatus::kRunning) {
      for (size_t j = 0; j < child_count(); ++j) {
        if (j != i) HaltChild(j);
      }
      return NodeStatus::kRunning;
    }
    if (s == NodeStatus::kIdle) throw UsageError(Where() + "a child returned IDLE");
    if (s == decisive) {
      HaltChildren();
      return decisive;
    }
  }
  HaltChildren();
  return other;
}

NodeStatus ControlNode::TickInOrder(NodeStatus decisive, bool retry_decisive, size_t* current) {
  const NodeStatus other =
      decisive == NodeStatus::kFailure ? NodeStatus::kSuccess : NodeStatus::kFailure;
  while (*current < child_count()) {
    const NodeStatus s = child(*current).ExecuteTick();
    if (s == NodeStatus::kRunning) return NodeStatus::kRunning;
    if (s == NodeStatus::kIdle) throw UsageError(Where() + "a child returned IDLE");
    if (s == other) {
      ++*current;
      continue;
    }
    if (retry_decisive) {
      HaltChildren(*current);  // keep *current: the next tick retries it
    } else {
      HaltChildren();
      *current = 0;
    }
    return decisive;
  }
  HaltChildren();
  *current = 0;
  return other;
}

}  // namespace autograsp::task

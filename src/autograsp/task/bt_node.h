#pragma once
/// Behavior-tree nodes with BehaviorTree.CPP v4 semantics.
///
/// Every node has a status (IDLE, RUNNING, SUCCESS, FAILURE), is ticked by
/// its parent through ExecuteTick() and returns its new status; a node that
/// returns RUNNING is ticked again on the next tick of the tree. HaltNode()
/// stops a RUNNING node (a control node halts its running children, a
/// stateful action runs onHalted) and returns any node to IDLE. A parent
/// resets its children to IDLE when it completes.
///
/// Every status change is reported, with the robot clock, to the tree's
/// environment (the executor's log).
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/common/check.h"
#include "autograsp/common/status.h"
#include "autograsp/task/blackboard.h"
#include "autograsp/task/bt_ports.h"

namespace autograsp::task {

class TaskContext;
class TreeNode;

enum class NodeStatus { kIdle, kRunning, kSuccess, kFailure };

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE" (BehaviorTree.CPP's spelling).
const char* NodeStatusName(NodeStatus s);
/// SUCCESS or FAILURE.
inline bool IsCompleted(NodeStatus s) {
  return s == NodeStatus::kSuccess || s == NodeStatus::kFailure;
}

/// What nodes see of the world besides their blackboard; shared by all nodes
/// of one tree.
struct TreeEnvironment {
  /// The robot clock (sim time on the simulator), s. Timeout measures on it.
  std::function<double()> now_s = [] { return 0.0; };
  /// CPU time spent inside the robot's own calls so far, ms (0 without a robot).
  std::function<double()> robot_busy_ms = [] { return 0.0; };
  /// Called on every status change of every node.
  std::function<void(const TreeNode& node, NodeStatus from, NodeStatus to)> on_status_change;
  /// The task the tree runs (robot, world model); null when nodes need none.
  TaskContext* task = nullptr;
};

/// Everything the builder gives a node.
struct NodeConfig {
  std::string tag;     ///< element name / registration ID, e.g. "Sequence"
  std::string name;    ///< the `name` attribute, or the tag
  std::string path;    ///< names from the main tree's root, '/'-separated
  std::string source;  ///< task file, for messages
  int line = 0;        ///< line of the element in `source`
  int uid = 0;         ///< unique per tree, in depth-first order
  std::map<std::string, std::string> attributes;  ///< port -> XML text
  PortList ports;                                 ///< declared ports
  std::shared_ptr<Blackboard> blackboard;
  TreeEnvironment* env = nullptr;
};

class TreeNode {
 public:
  explicit TreeNode(NodeConfig config);
  virtual ~TreeNode() = default;
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  /// Ticks the node and records its new status. An exception from Tick() is
  /// a FAILURE whose reason names the node.
  NodeStatus ExecuteTick();
  /// Halts the node if it is RUNNING (Halt()), then sets it to IDLE.
  void HaltNode();

  NodeStatus status() const { return status_; }
  const std::string& name() const { return config_.name; }
  const std::string& tag() const { return config_.tag; }
  const std::string& path() const { return config_.path; }
  int uid() const { return config_.uid; }
  int line() const { return config_.line; }
  /// True for actions (leaves doing work), whose runs the executor records.
  virtual bool IsAction() const { return false; }
  /// Why this node itself last returned FAILURE (ok if it gave no reason).
  const Status& failure_reason() const { return failure_reason_; }
  /// "FILE:LINE: <Tag name="n">: " for messages.
  std::string Where() const;
  const std::shared_ptr<Blackboard>& blackboard() const { return config_.blackboard; }
  const std::vector<TreeNode*>& children() const { return child_ptrs_; }

  /// The value of input port `port` as T: its literal converted to T, or the
  /// blackboard entry its `{key}` names. Errors name file, line, node and
  /// port: "tasks/x.xml:12: <Grasp name="g">: port 'force_N': cannot convert
  /// 'abc' to double". Asking for an undeclared port or a type other than
  /// the declared one is a caller's bug (UsageError).
  template <typename T>
  Result<T> GetInput(const std::string& port) const;
  /// Writes `value` to the `{key}` of output port `port`.
  template <typename T>
  Status SetOutput(const std::string& port, T value);

 protected:
  /// The node's own step; returns its new status (never IDLE).
  virtual NodeStatus Tick() = 0;
  /// Stops a RUNNING node: halt running children, abort the work in progress.
  virtual void Halt() = 0;
  /// Records `reason` as this node's failure and returns FAILURE.
  NodeStatus Fail(Status reason);
  TreeEnvironment& env() const { return *config_.env; }
  const NodeConfig& config() const { return config_; }
  /// Takes ownership of a child (controls and decorators).
  void AdoptChild(std::unique_ptr<TreeNode> child);
  std::vector<std::unique_ptr<TreeNode>>& owned_children() { return children_; }

 private:
  void SetStatus(NodeStatus s);
  /// The declared port `port` of type `type_name`, or UsageError.
  const PortSpec& DeclaredPort(const std::string& port, const std::string& type_name) const;
  /// The text of a port: its attribute, else its default; nullptr if neither.
  const std::string* PortText(const PortSpec& spec) const;
  Status PortError(const std::string& port, const Status& cause) const;

  NodeConfig config_;
  NodeStatus status_ = NodeStatus::kIdle;
  Status failure_reason_;
  std::vector<std::unique_ptr<TreeNode>> children_;
  std::vector<TreeNode*> child_ptrs_;
};

/// A node with children; halting it halts every running child.
class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  void AddChild(std::unique_ptr<TreeNode> child) { AdoptChild(std::move(child)); }
  size_t child_count() const { return children().size(); }

 protected:
  TreeNode& child(size_t i) const { return *children()[i]; }
  /// Halts child i if RUNNING and resets it to IDLE (BT.CPP's haltChild).
  void HaltChild(size_t i) { child(i).HaltNode(); }
  /// HaltChild for children first..end.
  void HaltChildren(size_t first = 0);
  void Halt() override { HaltChildren(); }
  /// One tick of a reactive control node (BT.CPP's ReactiveSequence with
  /// `decisive` FAILURE, ReactiveFallback with SUCCESS): every child from the
  /// first each tick; a RUNNING child halts the others and the node runs; the
  /// first `decisive` child ends the node with it; else the other status.
  NodeStatus TickReactively(NodeStatus decisive);
  /// One tick of Sequence (`decisive` FAILURE) or Fallback (SUCCESS): the
  /// children in order from *current, which remembers a RUNNING child; the
  /// first `decisive` child ends the node with it (halting the others and
  /// restarting at the first child, or, with `retry_decisive`, halting only
  /// it and those after it and retrying it next tick: SequenceWithMemory);
  /// all children the other status: the node has it too.
  NodeStatus TickInOrder(NodeStatus decisive, bool retry_decisive, size_t* current);
};

/// A node with exactly one child.
class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  void SetChild(std::unique_ptr<TreeNode> child);

 protected:
  TreeNode& child() const { return *children().at(0); }
  void HaltChild() { child().HaltNode(); }
  void Halt() override { HaltChild(); }
};

template <typename T>
Result<T> TreeNode::GetInput(const std::string& port) const {
  const PortSpec& spec = DeclaredPort(port, TypeName<T>());
  const std::string* text = PortText(spec);
  if (!text) return InvalidInput(Where() + "port '" + port + "' is not set");
  std::string key;
  if (IsBlackboardReference(*text, &key)) {
    Result<T> v = config_.blackboard->template Get<T>(key);
    if (!v.ok()) return PortError(port, v.status());
    return v;
  }
  if constexpr (StringConversion<T>::kSupported) {
    Result<T> v = StringConversion<T>::Parse(*text);
    if (!v.ok()) return PortError(port, v.status());
    return v;
  } else {
    return InvalidInput(Where() + "port '" + port + "': " + spec.type_name +
                        " cannot be given as text ('" + *text + "'); use a {key}");
  }
}

template <typename T>
Status TreeNode::SetOutput(const std::string& port, T value) {
  const PortSpec& spec = DeclaredPort(port, TypeName<T>());
  const std::string* text = PortText(spec);
  std::string key;
  if (!text || !IsBlackboardReference(*text, &key)) {
    return InvalidInput(Where() + "output port '" + port + "' needs a {key}");
  }
  Status s = config_.blackboard->Set<T>(key, std::move(value));
  return s.ok() ? s : PortError(port, s);
}

}  // namespace autograsp::task

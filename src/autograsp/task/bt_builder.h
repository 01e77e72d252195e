#pragma once
/// Builds a runnable behavior tree from a parsed task file: the built-in
/// control nodes and decorators, SubTrees expanded on their own blackboard
/// scopes, ticked actions from a NodeRegistry and blocking actions (action.h)
/// from an ActionRegistry. Every node and port is checked before anything
/// runs; errors are kInvalidInput naming the file and line.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/task/action.h"
#include "autograsp/task/bt_node.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::task {

/// Builds a ticked action node from its configuration.
using NodeBuilder = std::function<std::unique_ptr<TreeNode>(NodeConfig config)>;

/// Tag -> ticked action (SyncActionNode / StatefulActionNode) and its ports.
class NodeRegistry {
 public:
  struct Entry {
    PortList ports;
    NodeBuilder build;
  };
  /// Registers `tag`; a duplicate or a built-in tag is a UsageError.
  void Register(const std::string& tag, PortList ports, NodeBuilder build);
  /// Registers a node class T with a static `PortList Ports()` and a
  /// constructor taking a NodeConfig.
  template <typename T>
  void Register(const std::string& tag) {
    Register(tag, T::Ports(),
             [](NodeConfig config) { return std::make_unique<T>(std::move(config)); });
  }
  const Entry* Find(const std::string& tag) const;
  std::string KnownTags() const;

 private:
  std::map<std::string, Entry> entries_;
};

/// A built tree: its nodes, its root blackboard and the environment its
/// nodes see. Not copyable or movable (nodes point into it); held by pointer.
class BehaviorTree {
 public:
  BehaviorTree(std::unique_ptr<TreeEnvironment> env, std::shared_ptr<Blackboard> blackboard)
      : env_(std::move(env)), blackboard_(std::move(blackboard)) {}
  BehaviorTree(const BehaviorTree&) = delete;
  BehaviorTree& operator=(const BehaviorTree&) = delete;

  /// Ticks the root once.
  NodeStatus TickOnce() { return root_->ExecuteTick(); }
  /// Halts every running node and resets the tree to IDLE.
  void Halt() { root_->HaltNode(); }

  TreeNode& root() const { return *root_; }
  Blackboard& blackboard() const { return *blackboard_; }
  TreeEnvironment& env() const { return *env_; }
  /// Every node, depth first (SubTrees expanded).
  std::vector<TreeNode*> Nodes() const;

 private:
  friend class TreeBuilder;
  std::unique_ptr<TreeEnvironment> env_;
  std::shared_ptr<Blackboard> blackboard_;
  std::unique_ptr<TreeNode> root_;
};

/// Builds the main tree of `tree`. `actions` may be null (ticked actions only).
/// The tree's environment starts with a clock reading 0; set env() fields
/// before ticking.
Result<std::unique_ptr<BehaviorTree>> BuildBehaviorTree(const TaskTree& tree,
                                                        const NodeRegistry& nodes,
                                                        const ActionRegistry* actions);

}  // namespace autograsp::task

#pragma once
/// Control nodes (BehaviorTree.CPP v4 semantics, without SKIPPED):
///
///  Sequence           ticks its children in order; RUNNING returns RUNNING
///                     and the next tick resumes at that child; FAILURE halts
///                     all and fails; all SUCCESS succeeds.
///  SequenceWithMemory like Sequence, but after a FAILURE the next tick
///                     resumes at the failed child instead of the first.
///  ReactiveSequence   ticks from the first child on every tick (conditions
///                     are re-checked while a later child runs); when a child
///                     returns RUNNING every other child is halted; FAILURE
///                     halts all and fails.
///  Fallback           the dual of Sequence: the first SUCCESS succeeds, all
///                     FAILURE fails.
///  ReactiveFallback   the dual of ReactiveSequence.
///  Parallel           ticks every child not yet completed on every tick;
///                     SUCCESS once `success_count` children succeeded, FAILURE
///                     once `failure_count` failed or success became
///                     impossible; the running rest is halted. -1 means all
///                     children (-2 all but one, ...). Defaults -1 and 1.
#include "autograsp/task/bt_node.h"

namespace autograsp::task {

class SequenceNode : public ControlNode {
 public:
  /// `with_memory`: SequenceWithMemory.
  SequenceNode(NodeConfig config, bool with_memory)
      : ControlNode(std::move(config)), with_memory_(with_memory) {}

 protected:
  NodeStatus Tick() override;
  void Halt() override;

 private:
  bool with_memory_;
  size_t current_ = 0;  ///< the child the next tick starts at
};

class FallbackNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus Tick() override;
  void Halt() override;

 private:
  size_t current_ = 0;
};

class ReactiveSequenceNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus Tick() override;
};

class ReactiveFallbackNode : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus Tick() override;
};

class ParallelNode : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortList Ports();

 protected:
  NodeStatus Tick() override;
  void Halt() override;

 private:
  /// A threshold port as a count of children (-1 = all, -2 = all but one ...).
  Result<size_t> Threshold(const std::string& port) const;
  void Clear();

  std::vector<bool> completed_;
  size_t success_count_ = 0;
  size_t failure_count_ = 0;
};

}  // namespace autograsp::task

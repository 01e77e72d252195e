#pragma once
/// Decorators (BehaviorTree.CPP v4 semantics); each has exactly one child.
///
///  Inverter              SUCCESS <-> FAILURE; RUNNING passes through.
///  ForceSuccess          a completed child is SUCCESS; RUNNING passes through.
///  ForceFailure          a completed child is FAILURE; RUNNING passes through.
///  Repeat                ticks the child until it succeeded `num_cycles`
///                        times (-1: forever) within one tick as long as it
///                        completes; a FAILURE fails at once.
///  RetryUntilSuccessful  re-ticks a failed child up to `num_attempts` times
///                        in all (-1: forever); a SUCCESS succeeds at once.
///  Timeout               FAILURE (and the child halted) if the child is still
///                        RUNNING `msec` ms of robot time after this node
///                        started; 0 disables. The check happens at the start
///                        of each tick, on the tree environment's clock.
///  SubTree               runs another <BehaviorTree> on its own blackboard
///                        scope (see blackboard.h for the remapping).
#include "autograsp/task/bt_node.h"

namespace autograsp::task {

class InverterNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus Tick() override;
};

class ForceStatusNode : public DecoratorNode {
 public:
  /// `forced`: SUCCESS for ForceSuccess, FAILURE for ForceFailure.
  ForceStatusNode(NodeConfig config, NodeStatus forced)
      : DecoratorNode(std::move(config)), forced_(forced) {}

 protected:
  NodeStatus Tick() override;

 private:
  NodeStatus forced_;
};

class RepeatNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList Ports() { return {InputPort<int>("num_cycles")}; }

 protected:
  NodeStatus Tick() override;
  void Halt() override;

 private:
  int done_ = 0;  ///< successful cycles so far
};

class RetryNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList Ports() { return {InputPort<int>("num_attempts")}; }

 protected:
  NodeStatus Tick() override;
  void Halt() override;

 private:
  int failures_ = 0;  ///< failed attempts so far
};

class TimeoutNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortList Ports() { return {InputPort<int>("msec")}; }

 protected:
  NodeStatus Tick() override;
  void Halt() override;

 private:
  bool started_ = false;
  double start_s_ = 0;  ///< robot clock when this run started, s
};

class SubTreeNode : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus Tick() override;
};

}  // namespace autograsp::task

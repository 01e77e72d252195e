#pragma once
/// Action nodes, the leaves that do the work (BehaviorTree.CPP v4):
///
///  SyncActionNode      OnTick() runs to completion within the tick and
///                      returns SUCCESS or FAILURE (RUNNING is a bug).
///  StatefulActionNode  OnStart() on the first tick, OnRunning() on the next
///                      ticks while it returns RUNNING, OnHalted() once when a
///                      parent halts it while RUNNING.
///  BlockingActionNode  adapts an Action (action.h), whose Run() advances the
///                      robot itself until done, as a sync action: the whole
///                      run happens within one tick.
///
/// Every action keeps the robot-clock time its run started and the CPU time
/// its ticks took (robot calls excluded), for the executor's records.
#include <memory>

#include "autograsp/task/action.h"
#include "autograsp/task/bt_node.h"

namespace autograsp::task {

class ActionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  bool IsAction() const final { return true; }
  /// Robot clock at the first tick of the current (or last) run, s.
  double start_time_s() const { return start_time_s_; }
  /// CPU time of this run's ticks, robot calls excluded, ms.
  double compute_ms() const { return compute_ms_; }

 protected:
  NodeStatus Tick() final;
  /// The action's step.
  virtual NodeStatus TickAction() = 0;

 private:
  double start_time_s_ = 0;
  double compute_ms_ = 0;
};

class SyncActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  /// Does the whole work: SUCCESS, or FAILURE (with Fail(reason)).
  virtual NodeStatus OnTick() = 0;

 private:
  NodeStatus TickAction() final;
  void Halt() final {}
};

class StatefulActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  /// First tick of a run.
  virtual NodeStatus OnStart() = 0;
  /// Later ticks while the action is RUNNING.
  virtual NodeStatus OnRunning() = 0;
  /// Called once when halted while RUNNING.
  virtual void OnHalted() = 0;

 private:
  NodeStatus TickAction() final;
  void Halt() final { OnHalted(); }
};

class BlockingActionNode : public SyncActionNode {
 public:
  BlockingActionNode(NodeConfig config, std::unique_ptr<Action> action)
      : SyncActionNode(std::move(config)), action_(std::move(action)) {}
  const Action& action() const { return *action_; }

 protected:
  /// Runs the action on the environment's TaskContext.
  NodeStatus OnTick() override;

 private:
  std::unique_ptr<Action> action_;
};

}  // namespace autograsp::task

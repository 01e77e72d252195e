#pragma once
/// <Sleep msec="500"/>: BehaviorTree.CPP's built-in SleepNode on the tree's
/// clock (the robot's): RUNNING until `msec` ms of robot time have passed
/// since its first tick, then SUCCESS; 0 succeeds at once. While it runs the
/// executor holds the arm at its last target, so it is also a settle time.
#include "autograsp/task/bt_actions.h"

namespace autograsp::task {

class SleepNode : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortList Ports() { return {InputPort<int>("msec")}; }

 protected:
  NodeStatus OnStart() override;
  NodeStatus OnRunning() override;
  void OnHalted() override {}

 private:
  double end_s_ = 0;  ///< robot clock at which the sleep ends, s
};

}  // namespace autograsp::task

#pragma once
/// Builds a task tree (checking every node and port before anything runs) and
/// executes it as a behavior tree with BehaviorTree.CPP v4 semantics, ticked
/// at the robot's control rate: each tick that leaves the tree RUNNING is
/// followed by one control period in which the arm holds its last target.
/// Blocking actions (action.h) run to completion within their tick. Every
/// node status change is logged with the robot clock.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "autograsp/task/action.h"
#include "autograsp/task/bt_builder.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::task {

/// What one action run did (a run ends in SUCCESS, FAILURE or a halt).
struct ActionRecord {
  std::string name;         ///< node name (tag unless `name` is set)
  std::string tag;          ///< action type
  Status status;            ///< ok, or the failure reason
  double start_time_s = 0;  ///< robot clock at start, s
  double end_time_s = 0;    ///< robot clock at end, s
  double compute_ms = 0;    ///< CPU time of the stack in this action, robot calls excluded
  bool halted = false;      ///< stopped by a parent while RUNNING (status is then kFailed)
};

/// One node status change, for replay.
struct NodeTransition {
  double time_s = 0;  ///< robot clock, s
  int uid = 0;        ///< the node's id in the tree (depth-first order)
  std::string path;   ///< node names from the root, '/'-separated
  std::string tag;    ///< node type
  NodeStatus from = NodeStatus::kIdle;
  NodeStatus to = NodeStatus::kIdle;
};

/// The outcome of a whole task.
struct TaskOutcome {
  Status status;              ///< ok, or the reason of the failure that ended it
  std::string failed_action;  ///< name of the node whose failure ended the task
  std::vector<ActionRecord> records;
  std::vector<NodeTransition> transitions;  ///< every node status change, in order
  long ticks = 0;                           ///< ticks of the root
};

/// Observer called after each action run (for progress lines).
using ActionObserver = std::function<void(const ActionRecord&)>;

/// Ticks `tree` until it is no longer RUNNING, calling `advance` (one control
/// period) after each RUNNING tick, and logs into the outcome. The tree's
/// environment supplies the clock. A failing `advance` halts the tree and
/// ends the task with its Status.
TaskOutcome RunBehaviorTree(BehaviorTree& tree, const std::function<Status()>& advance,
                            const ActionObserver& observer = {});

class ExecutableTree {
 public:
  /// Instantiates every node of `tree`: blocking actions from `registry`,
  /// ticked actions from `nodes`. Unknown tags and bad ports are
  /// kInvalidInput naming the file and line.
  static Result<ExecutableTree> Build(const TaskTree& tree, const ActionRegistry& registry,
                                      const NodeRegistry& nodes = NodeRegistry());
  /// Runs the tree against `ctx` on the robot's clock.
  TaskOutcome Run(TaskContext& ctx, const ActionObserver& observer = {});

  BehaviorTree& tree() { return *tree_; }

 private:
  std::unique_ptr<BehaviorTree> tree_;
};

}  // namespace autograsp::task

#pragma once
/// Builds a task tree's actions from a registry (checking every node and port
/// before anything runs) and executes it: Sequence and Fallback semantics as in
/// BehaviorTree.CPP, actions blocking until their end conditions.
#include <memory>
#include <string>
#include <vector>

#include "autograsp/task/action.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::task {

/// What one action did.
struct ActionRecord {
  std::string name;         ///< node name (tag unless `name` is set)
  std::string tag;          ///< action type
  Status status;            ///< ok, or the failure reason
  double start_time_s = 0;  ///< robot clock at start, s
  double end_time_s = 0;    ///< robot clock at end, s
  double compute_ms = 0;    ///< CPU time of the stack in this action, robot calls excluded
};

/// The outcome of a whole task.
struct TaskOutcome {
  Status status;               ///< ok, or the reason of the failure that ended it
  std::string failed_action;   ///< name of the action whose failure ended the task
  std::vector<ActionRecord> records;
};

/// Observer called after each action (for progress lines).
using ActionObserver = std::function<void(const ActionRecord&)>;

class ExecutableTree {
 public:
  /// Instantiates every action of `tree`. Unknown tags and bad ports are
  /// kInvalidInput naming the file and line.
  static Result<ExecutableTree> Build(const TaskTree& tree, const ActionRegistry& registry);
  /// Runs the tree against `ctx`.
  TaskOutcome Run(TaskContext& ctx, const ActionObserver& observer = {}) const;

  struct Node {
    TaskNode::Kind kind;
    std::string name, tag;
    std::unique_ptr<Action> action;
    std::vector<Node> children;
  };

 private:
  Node root_;
};

}  // namespace autograsp::task

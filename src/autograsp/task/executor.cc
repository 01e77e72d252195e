#include "autograsp/task/executor.h"

#include "autograsp/task/bt_actions.h"
#include "autograsp/task/motion.h"
#include "autograsp/task/task_context.h"

namespace autograsp::task {

void ActionRegistry::Register(const std::string& tag, ActionFactory factory) {
  if (factories_.count(tag))
    throw UsageError("ActionRegistry: action '" + tag + "' registered twice");
  factories_[tag] = std::move(factory);
}

const ActionFactory* ActionRegistry::Find(const std::string& tag) const {
  auto it = factories_.find(tag);
  return it == factories_.end() ? nullptr : &it->second;
}

std::string ActionRegistry::KnownTags() const {
  std::string s;
  for (const auto& [tag, f] : factories_) s += (s.empty() ? "" : ", ") + tag;
  return s;
}

TaskOutcome RunBehaviorTree(BehaviorTree& tree, const std::function<Status()>& advance,
                            const ActionObserver& observer) {
  TaskOutcome outcome;
  TreeEnvironment& env = tree.env();
  // The latest failure that carried a reason; an action's success clears it.
  Status last_failure;
  auto on_change = [&](const TreeNode& node, NodeStatus from, NodeStatus to) {
    const double now = env.now_s();
    outcome.transitions.push_back({now, node.uid(), node.path(), node.tag(), from, to});
    if (to == NodeStatus::kFailure && !node.failure_reason().ok()) {
      last_failure = node.failure_reason();
      outcome.failed_action = node.name();
    }
    if (!node.IsAction()) return;
    const bool halted = from == NodeStatus::kRunning && to == NodeStatus::kIdle;
    if (!IsCompleted(to) && !halted) return;
    const auto& action = static_cast<const ActionNode&>(node);
    ActionRecord rec;
    rec.name = node.name();
    rec.tag = node.tag();
    rec.start_time_s = action.start_time_s();
    rec.end_time_s = now;
    rec.compute_ms = action.compute_ms();
    rec.halted = halted;
    if (halted) {
      rec.status = Failed(node.name() + ": halted while running");
    } else if (to == NodeStatus::kFailure) {
      rec.status =
          node.failure_reason().ok() ? Failed(node.name() + " failed") : node.failure_reason();
      if (node.failure_reason().ok()) {
        last_failure = rec.status;
        outcome.failed_action = node.name();
      }
    } else {
      last_failure = Status::Ok();
      outcome.failed_action.clear();
    }
    outcome.records.push_back(rec);
    if (observer) observer(rec);
  };
  auto previous = std::move(env.on_status_change);
  env.on_status_change = on_change;

  NodeStatus s = NodeStatus::kRunning;
  while (true) {
    s = tree.TickOnce();
    ++outcome.ticks;
    if (s != NodeStatus::kRunning) break;
    Status advanced = advance();
    if (!advanced.ok()) {
      std::string running;
      for (const TreeNode* n : tree.Nodes()) {
        if (n->IsAction() && n->status() == NodeStatus::kRunning && running.empty()) {
          running = n->name();
        }
      }
      tree.Halt();
      env.on_status_change = std::move(previous);
      outcome.status = advanced;
      outcome.failed_action = running.empty() ? tree.root().name() : running;
      return outcome;
    }
  }
  env.on_status_change = std::move(previous);
  if (s == NodeStatus::kSuccess) {
    outcome.status = Status::Ok();
    outcome.failed_action.clear();
  } else {
    outcome.status = last_failure.ok()
                         ? Failed("the tree's root <" + tree.root().tag() + "> failed")
                         : last_failure;
    if (outcome.failed_action.empty()) outcome.failed_action = tree.root().name();
  }
  return outcome;
}

Result<ExecutableTree> ExecutableTree::Build(const TaskTree& tree, const ActionRegistry& registry,
                                             const NodeRegistry& nodes) {
  Result<std::unique_ptr<BehaviorTree>> built = BuildBehaviorTree(tree, nodes, &registry);
  if (!built.ok()) return built.status();
  ExecutableTree t;
  t.tree_ = std::move(built).value();
  return t;
}

TaskOutcome ExecutableTree::Run(TaskContext& ctx, const ActionObserver& observer) {
  TreeEnvironment& env = tree_->env();
  env.now_s = [&ctx] { return ctx.robot().time_s(); };
  env.robot_busy_ms = [&ctx] { return ctx.robot().busy_ms(); };
  env.task = &ctx;
  // Every action's check of the robot before anything moves.
  for (const TreeNode* n : tree_->Nodes()) {
    const auto* leaf = dynamic_cast<const BlockingActionNode*>(n);
    if (leaf == nullptr) continue;
    Status ready = leaf->action().CheckBeforeStart(ctx);
    if (!ready.ok()) {
      env.task = nullptr;
      TaskOutcome refused;
      refused.status =
          Status(ready.code(), n->name() + " (checked before the start): " + ready.message());
      refused.failed_action = n->name();
      return refused;
    }
  }
  TaskOutcome outcome = RunBehaviorTree(
      *tree_, [&ctx] { return HoldCycle(ctx); }, observer);
  env.task = nullptr;
  env.now_s = [] { return 0.0; };
  env.robot_busy_ms = [] { return 0.0; };
  return outcome;
}

}  // namespace autograsp::task

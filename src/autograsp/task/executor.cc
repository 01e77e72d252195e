#include "autograsp/task/executor.h"

#include "autograsp/common/check.h"
#include "autograsp/common/timer.h"
#include "autograsp/task/task_context.h"

namespace autograsp::task {

void ActionRegistry::Register(const std::string& tag, ActionFactory factory) {
  if (factories_.count(tag)) throw UsageError("ActionRegistry: action '" + tag + "' registered twice");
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

namespace {

Result<ExecutableTree::Node> BuildNode(const TaskNode& n, const std::string& source,
                                       const ActionRegistry& registry) {
  ExecutableTree::Node out;
  out.kind = n.kind;
  out.name = n.name;
  out.tag = n.tag;
  if (n.kind == TaskNode::Kind::kAction) {
    const ActionFactory* factory = registry.Find(n.tag);
    if (!factory) {
      return InvalidInput(source + ":" + std::to_string(n.line) + ": unknown action <" + n.tag +
                          "> (known: Sequence, Fallback, " + registry.KnownTags() + ")");
    }
    PortReader ports(n, source);
    Result<std::unique_ptr<Action>> action = (*factory)(ports);
    if (!action.ok()) return action.status();
    AG_RETURN_IF_ERROR(ports.CheckAllUsed());
    out.action = std::move(action).value();
  }
  for (const TaskNode& c : n.children) {
    Result<ExecutableTree::Node> child = BuildNode(c, source, registry);
    if (!child.ok()) return child.status();
    out.children.push_back(std::move(child).value());
  }
  return out;
}

Status RunNode(const ExecutableTree::Node& n, TaskContext& ctx, TaskOutcome& outcome,
               const ActionObserver& observer) {
  switch (n.kind) {
    case TaskNode::Kind::kSequence:
      for (const auto& c : n.children) AG_RETURN_IF_ERROR(RunNode(c, ctx, outcome, observer));
      return Status::Ok();
    case TaskNode::Kind::kFallback: {
      Status last = Failed("empty fallback");
      for (const auto& c : n.children) {
        last = RunNode(c, ctx, outcome, observer);
        if (last.ok()) return last;
      }
      return last;
    }
    case TaskNode::Kind::kAction: {
      ActionRecord rec;
      rec.name = n.name;
      rec.tag = n.tag;
      rec.start_time_s = ctx.robot().time_s();
      const double robot_ms_before = ctx.robot().busy_ms();
      ThreadCpuTimer cpu;
      try {
        rec.status = n.action->Run(ctx);
      } catch (const std::exception& e) {
        rec.status = Internal(std::string("exception in ") + n.name + ": " + e.what());
      }
      rec.compute_ms = std::max(0.0, cpu.ElapsedMs() - (ctx.robot().busy_ms() - robot_ms_before));
      rec.end_time_s = ctx.robot().time_s();
      outcome.records.push_back(rec);
      if (observer) observer(rec);
      if (!rec.status.ok() && outcome.failed_action.empty()) outcome.failed_action = n.name;
      if (rec.status.ok()) outcome.failed_action.clear();
      return rec.status;
    }
  }
  return Internal("unknown node kind");
}

}  // namespace

Result<ExecutableTree> ExecutableTree::Build(const TaskTree& tree, const ActionRegistry& registry) {
  Result<Node> root = BuildNode(tree.root, tree.source, registry);
  if (!root.ok()) return root.status();
  ExecutableTree t;
  t.root_ = std::move(root).value();
  return t;
}

TaskOutcome ExecutableTree::Run(TaskContext& ctx, const ActionObserver& observer) const {
  TaskOutcome outcome;
  outcome.status = RunNode(root_, ctx, outcome, observer);
  if (outcome.status.ok()) outcome.failed_action.clear();
  return outcome;
}

}  // namespace autograsp::task

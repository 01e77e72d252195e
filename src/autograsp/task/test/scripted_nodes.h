#pragma once
/// Test nodes with scripted outcomes that count their ticks, starts and
/// halts, and a harness that builds a tree from XML text with them.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "autograsp/task/bt_actions.h"
#include "autograsp/task/bt_builder.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::task {
/// gtest prints statuses by name.
inline void PrintTo(NodeStatus s, std::ostream* os) { *os << NodeStatusName(s); }
}  // namespace autograsp::task

namespace autograsp::task::testing {

/// Short names for the statuses the tests expect.
constexpr NodeStatus kIdle = NodeStatus::kIdle;
constexpr NodeStatus kRunning = NodeStatus::kRunning;
constexpr NodeStatus kSuccess = NodeStatus::kSuccess;
constexpr NodeStatus kFailure = NodeStatus::kFailure;

/// What a scripted node does on its n-th run (the last entry repeats).
struct Run {
  int running_ticks = 0;  ///< RUNNING this many ticks first
  NodeStatus result = NodeStatus::kSuccess;
};

/// The script and the counters of one node (by node name).
struct Script {
  std::vector<Run> runs = {Run{}};
  int ticks = 0;   ///< all ticks
  int starts = 0;  ///< runs begun
  int halts = 0;   ///< OnHalted calls
  const Run& run(int i) const { return runs[std::min<size_t>(i, runs.size() - 1)]; }
  /// Every run: RUNNING `running_ticks` times, then `result`.
  void Set(int running_ticks, NodeStatus result) { runs = {Run{running_ticks, result}}; }
};

/// <Action name="x"/>: a StatefulActionNode following its script.
class ScriptedAction : public StatefulActionNode {
 public:
  ScriptedAction(NodeConfig config, Script* script)
      : StatefulActionNode(std::move(config)), script_(script) {}
  static PortList Ports() { return {}; }

 protected:
  NodeStatus OnStart() override {
    ++script_->ticks;
    remaining_ = script_->run(script_->starts).running_ticks;
    result_ = script_->run(script_->starts).result;
    ++script_->starts;
    return Step();
  }
  NodeStatus OnRunning() override {
    ++script_->ticks;
    return Step();
  }
  void OnHalted() override { ++script_->halts; }

 private:
  NodeStatus Step() {
    if (remaining_ > 0) {
      --remaining_;
      return NodeStatus::kRunning;
    }
    return result_ == NodeStatus::kFailure ? Fail(Failed(name() + " scripted failure")) : result_;
  }
  Script* script_;
  int remaining_ = 0;
  NodeStatus result_ = NodeStatus::kSuccess;
};

/// <Check name="x"/>: a SyncActionNode (a condition) returning its script's
/// result of the current run; each tick is a run.
class ScriptedCheck : public SyncActionNode {
 public:
  ScriptedCheck(NodeConfig config, Script* script)
      : SyncActionNode(std::move(config)), script_(script) {}

 protected:
  NodeStatus OnTick() override {
    ++script_->ticks;
    const NodeStatus r = script_->run(script_->starts++).result;
    return r;
  }

 private:
  Script* script_;
};

/// Builds trees from XML with Action and Check nodes bound to `scripts`. The
/// trees' clock reads the member `now_s` (s), which a test sets by hand, so
/// Timeout and Sleep run without a robot.
class TreeHarness {
 public:
  TreeHarness() {
    registry.Register("Action", {}, [this](NodeConfig c) -> std::unique_ptr<TreeNode> {
      Script* s = &scripts[c.name];
      return std::make_unique<ScriptedAction>(std::move(c), s);
    });
    registry.Register("Check", {}, [this](NodeConfig c) -> std::unique_ptr<TreeNode> {
      Script* s = &scripts[c.name];
      return std::make_unique<ScriptedCheck>(std::move(c), s);
    });
  }

  /// Parses and builds `body` (the inside of one <BehaviorTree ID="Main">),
  /// or a whole file when it starts with "<root".
  Result<std::unique_ptr<BehaviorTree>> TryBuild(const std::string& body) {
    const std::string xml = body.rfind("<root", 0) == 0
                                ? body
                                : "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\">\n" + body +
                                      "\n</BehaviorTree>\n</root>";
    Result<TaskTree> parsed = ParseTaskString(xml, "test.xml");
    if (!parsed.ok()) return parsed.status();
    Result<std::unique_ptr<BehaviorTree>> tree = BuildBehaviorTree(*parsed, registry, nullptr);
    if (tree.ok()) (*tree)->env().now_s = [this] { return now_s; };
    return tree;
  }

  /// TryBuild that must succeed.
  std::unique_ptr<BehaviorTree> Build(const std::string& body) {
    Result<std::unique_ptr<BehaviorTree>> tree = TryBuild(body);
    if (!tree.ok()) {
      ADD_FAILURE() << tree.status().ToString();
      return nullptr;
    }
    return std::move(tree).value();
  }

  /// The status of the node named `name`.
  static NodeStatus StatusOf(const BehaviorTree& tree, const std::string& name) {
    for (const TreeNode* n : tree.Nodes()) {
      if (n->name() == name) return n->status();
    }
    ADD_FAILURE() << "no node " << name;
    return NodeStatus::kIdle;
  }

  NodeRegistry registry;
  std::map<std::string, Script> scripts;
  double now_s = 0;
};

}  // namespace autograsp::task::testing

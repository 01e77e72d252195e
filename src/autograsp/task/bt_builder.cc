#include "autograsp/task/bt_builder.h"

#include "autograsp/task/bt_actions.h"
#include "autograsp/task/bt_controls.h"
#include "autograsp/task/bt_decorators.h"
#include "autograsp/task/bt_sleep.h"

namespace autograsp::task {
namespace {

constexpr char kBuiltinTags[] =
    "Sequence, SequenceWithMemory, ReactiveSequence, Fallback, ReactiveFallback, Parallel, "
    "Inverter, ForceSuccess, ForceFailure, Repeat, RetryUntilSuccessful, Timeout, SubTree, Sleep";

/// The actions every tree has (BehaviorTree.CPP's built-in Sleep), or null.
const NodeRegistry::Entry* BuiltinAction(const std::string& tag) {
  static const NodeRegistry::Entry kSleep{
      SleepNode::Ports(), [](NodeConfig c) { return std::make_unique<SleepNode>(std::move(c)); }};
  return tag == "Sleep" ? &kSleep : nullptr;
}

/// Ports of the built-in control nodes and decorators.
PortList BuiltinPorts(const std::string& tag) {
  if (tag == "Parallel") return ParallelNode::Ports();
  if (tag == "Repeat") return RepeatNode::Ports();
  if (tag == "RetryUntilSuccessful") return RetryNode::Ports();
  if (tag == "Timeout") return TimeoutNode::Ports();
  return {};
}

std::unique_ptr<ControlNode> MakeControl(NodeConfig config) {
  const std::string tag = config.tag;
  if (tag == "Sequence") return std::make_unique<SequenceNode>(std::move(config), false);
  if (tag == "SequenceWithMemory") return std::make_unique<SequenceNode>(std::move(config), true);
  if (tag == "ReactiveSequence") return std::make_unique<ReactiveSequenceNode>(std::move(config));
  if (tag == "Fallback") return std::make_unique<FallbackNode>(std::move(config));
  if (tag == "ReactiveFallback") return std::make_unique<ReactiveFallbackNode>(std::move(config));
  if (tag == "Parallel") return std::make_unique<ParallelNode>(std::move(config));
  throw UsageError("no control node <" + tag + ">");
}

std::unique_ptr<DecoratorNode> MakeDecorator(NodeConfig config) {
  const std::string tag = config.tag;
  if (tag == "Inverter") return std::make_unique<InverterNode>(std::move(config));
  if (tag == "ForceSuccess") {
    return std::make_unique<ForceStatusNode>(std::move(config), NodeStatus::kSuccess);
  }
  if (tag == "ForceFailure") {
    return std::make_unique<ForceStatusNode>(std::move(config), NodeStatus::kFailure);
  }
  if (tag == "Repeat") return std::make_unique<RepeatNode>(std::move(config));
  if (tag == "RetryUntilSuccessful") return std::make_unique<RetryNode>(std::move(config));
  if (tag == "Timeout") return std::make_unique<TimeoutNode>(std::move(config));
  throw UsageError("no decorator <" + tag + ">");
}

}  // namespace

void NodeRegistry::Register(const std::string& tag, PortList ports, NodeBuilder build) {
  if (KindOfTag(tag) != TaskNode::Kind::kAction) {
    throw UsageError("NodeRegistry: <" + tag + "> is a built-in node");
  }
  if (entries_.count(tag)) throw UsageError("NodeRegistry: node '" + tag + "' registered twice");
  if (BuiltinAction(tag)) {
    throw UsageError("NodeRegistry: <" + tag + "> is a built-in node");
  }
  entries_[tag] = Entry{std::move(ports), std::move(build)};
}

const NodeRegistry::Entry* NodeRegistry::Find(const std::string& tag) const {
  auto it = entries_.find(tag);
  return it == entries_.end() ? nullptr : &it->second;
}

std::string NodeRegistry::KnownTags() const {
  std::string s;
  for (const auto& [tag, e] : entries_) s += (s.empty() ? "" : ", ") + tag;
  return s;
}

std::vector<TreeNode*> BehaviorTree::Nodes() const {
  std::vector<TreeNode*> out;
  std::vector<TreeNode*> stack = {root_.get()};
  while (!stack.empty()) {
    TreeNode* n = stack.back();
    stack.pop_back();
    out.push_back(n);
    for (auto it = n->children().rbegin(); it != n->children().rend(); ++it) stack.push_back(*it);
  }
  return out;
}

/// Depth-first construction with the SubTree expansion stack.
class TreeBuilder {
 public:
  /// Bounds a file whose SubTrees multiply (each used twice, 40 deep ...).
  static constexpr int kMaxNodes = 100000;
  /// Bounds SubTrees nested in SubTrees (each tree is at most 64 deep).
  static constexpr size_t kMaxSubTreeDepth = 32;

  TreeBuilder(const TaskTree& tree, const NodeRegistry& nodes, const ActionRegistry* actions,
              BehaviorTree& out)
      : tree_(tree), nodes_(nodes), actions_(actions), out_(out) {}

  Status BuildMain() {
    subtree_stack_.push_back(tree_.tree_id);
    Result<std::unique_ptr<TreeNode>> root = Build(tree_.root, "", out_.blackboard_);
    if (!root.ok()) return root.status();
    out_.root_ = std::move(root).value();
    return Status::Ok();
  }

 private:
  std::string Where(const TaskNode& n) const {
    return tree_.source + ":" + std::to_string(n.line) + ": ";
  }

  /// Checks the attributes of `n` against `ports`.
  Status CheckPorts(const TaskNode& n, const PortList& ports, const std::string& where) const {
    for (const auto& [key, text] : n.attributes) {
      const PortSpec* spec = nullptr;
      for (const PortSpec& p : ports) {
        if (p.name == key) spec = &p;
      }
      if (!spec) {
        std::string known;
        for (const PortSpec& p : ports) known += (known.empty() ? "" : ", ") + p.name;
        return InvalidInput(where + "unknown port '" + key +
                            "' (known: " + (known.empty() ? "none" : known) + ")");
      }
      const bool is_ref = IsBlackboardReference(text);
      if (spec->direction != PortDirection::kInput && !is_ref) {
        return InvalidInput(where + "port '" + key + "' is an output and needs a {key}, got '" +
                            text + "'");
      }
      if (!is_ref && spec->check_literal) {
        Status s = spec->check_literal(text);
        if (!s.ok()) return InvalidInput(where + "port '" + key + "': " + s.message());
      }
      if (!is_ref && !spec->check_literal) {
        return InvalidInput(where + "port '" + key + "': " + spec->type_name +
                            " cannot be given as text ('" + text + "'); use a {key}");
      }
    }
    return Status::Ok();
  }

  NodeConfig Config(const TaskNode& n, const std::string& parent_path,
                    const std::shared_ptr<Blackboard>& bb) {
    NodeConfig c;
    c.tag = n.tag;
    c.name = n.name;
    c.path = parent_path.empty() ? n.name : parent_path + "/" + n.name;
    c.source = tree_.source;
    c.line = n.line;
    c.uid = next_uid_++;
    c.attributes = n.attributes;
    c.blackboard = bb;
    c.env = &out_.env();
    return c;
  }

  /// "FILE:LINE: <Tag name="n">: " as TreeNode::Where() spells it.
  std::string NodeWhere(const TaskNode& n) const {
    std::string w = Where(n) + "<" + n.tag;
    if (n.name != n.tag) w += " name=\"" + n.name + "\"";
    return w + ">: ";
  }

  Result<std::unique_ptr<TreeNode>> Build(const TaskNode& n, const std::string& parent_path,
                                          const std::shared_ptr<Blackboard>& bb) {
    if (next_uid_ >= kMaxNodes) {
      return InvalidInput(Where(n) + "the tree expands to more than " + std::to_string(kMaxNodes) +
                          " nodes");
    }
    switch (n.kind) {
      case TaskNode::Kind::kControl:
      case TaskNode::Kind::kDecorator: {
        PortList ports = BuiltinPorts(n.tag);
        AG_RETURN_IF_ERROR(CheckPorts(n, ports, NodeWhere(n)));
        NodeConfig config = Config(n, parent_path, bb);
        config.ports = std::move(ports);
        const std::string path = config.path;
        // Children get their uids after the parent: depth-first order.
        if (n.kind == TaskNode::Kind::kControl) {
          std::unique_ptr<ControlNode> node = MakeControl(std::move(config));
          for (const TaskNode& c : n.children) {
            Result<std::unique_ptr<TreeNode>> child = Build(c, path, bb);
            if (!child.ok()) return child.status();
            node->AddChild(std::move(child).value());
          }
          return std::unique_ptr<TreeNode>(std::move(node));
        }
        std::unique_ptr<DecoratorNode> node = MakeDecorator(std::move(config));
        Result<std::unique_ptr<TreeNode>> child = Build(n.children.at(0), path, bb);
        if (!child.ok()) return child.status();
        node->SetChild(std::move(child).value());
        return std::unique_ptr<TreeNode>(std::move(node));
      }
      case TaskNode::Kind::kSubTree:
        return BuildSubTree(n, parent_path, bb);
      case TaskNode::Kind::kAction:
        return BuildAction(n, parent_path, bb);
    }
    return Internal("unknown node kind");
  }

  Result<std::unique_ptr<TreeNode>> BuildSubTree(const TaskNode& n, const std::string& parent_path,
                                                 const std::shared_ptr<Blackboard>& bb) {
    const std::string id = n.attributes.at("ID");
    auto found = tree_.trees.find(id);
    if (found == tree_.trees.end()) {
      return InvalidInput(Where(n) + "<SubTree ID=\"" + id + "\"> names no <BehaviorTree>");
    }
    for (const std::string& open : subtree_stack_) {
      if (open == id) {
        std::string chain;
        for (const std::string& s : subtree_stack_) chain += s + " -> ";
        return InvalidInput(Where(n) + "<SubTree ID=\"" + id + "\"> recurses: " + chain + id);
      }
    }
    if (subtree_stack_.size() > kMaxSubTreeDepth) {
      return InvalidInput(Where(n) + "SubTrees nested deeper than " +
                          std::to_string(kMaxSubTreeDepth));
    }
    // The subtree's scope: remapped ports, literals, optional auto-remapping.
    std::shared_ptr<Blackboard> scope = Blackboard::Create(bb);
    for (const auto& [key, text] : n.attributes) {
      if (key == "ID") continue;
      if (key == "_autoremap") {
        Result<bool> on = StringConversion<bool>::Parse(text);
        if (!on.ok()) return InvalidInput(NodeWhere(n) + "_autoremap: " + on.status().message());
        scope->EnableAutoRemapping(*on);
        continue;
      }
      if (!key.empty() && key[0] == '_') {
        return InvalidInput(NodeWhere(n) + "unknown attribute '" + key + "'");
      }
      std::string parent_key;
      if (IsBlackboardReference(text, &parent_key)) {
        scope->AddRemapping(key, parent_key == "=" ? key : parent_key);
      } else {
        AG_RETURN_IF_ERROR(scope->Set<std::string>(key, text));
      }
    }
    TaskNode named = n;
    if (named.name == named.tag) named.name = id;
    named.attributes.clear();
    NodeConfig config = Config(named, parent_path, bb);
    config.attributes.clear();
    const std::string path = config.path;
    auto node = std::make_unique<SubTreeNode>(std::move(config));
    subtree_stack_.push_back(id);
    Result<std::unique_ptr<TreeNode>> child = Build(found->second, path, scope);
    subtree_stack_.pop_back();
    if (!child.ok()) return child.status();
    node->SetChild(std::move(child).value());
    return std::unique_ptr<TreeNode>(std::move(node));
  }

  Result<std::unique_ptr<TreeNode>> BuildAction(const TaskNode& n, const std::string& parent_path,
                                                const std::shared_ptr<Blackboard>& bb) {
    const NodeRegistry::Entry* e = BuiltinAction(n.tag);
    if (!e) e = nodes_.Find(n.tag);
    if (e) {
      AG_RETURN_IF_ERROR(CheckPorts(n, e->ports, NodeWhere(n)));
      NodeConfig config = Config(n, parent_path, bb);
      config.ports = e->ports;
      return e->build(std::move(config));
    }
    const ActionFactory* factory = actions_ ? actions_->Find(n.tag) : nullptr;
    if (!factory) {
      std::string known = kBuiltinTags;
      if (!nodes_.KnownTags().empty()) known += ", " + nodes_.KnownTags();
      if (actions_ && !actions_->KnownTags().empty()) known += ", " + actions_->KnownTags();
      return InvalidInput(Where(n) + "unknown action <" + n.tag + "> (known: " + known + ")");
    }
    // Blocking actions read their (literal) ports once, here.
    PortReader ports(n, tree_.source);
    Result<std::unique_ptr<Action>> action = (*factory)(ports);
    if (!action.ok()) return action.status();
    AG_RETURN_IF_ERROR(ports.CheckAllUsed());
    NodeConfig config = Config(n, parent_path, bb);
    config.attributes.clear();
    return std::unique_ptr<TreeNode>(
        std::make_unique<BlockingActionNode>(std::move(config), std::move(action).value()));
  }

  const TaskTree& tree_;
  const NodeRegistry& nodes_;
  const ActionRegistry* actions_;
  BehaviorTree& out_;
  std::vector<std::string> subtree_stack_;
  int next_uid_ = 0;
};

Result<std::unique_ptr<BehaviorTree>> BuildBehaviorTree(const TaskTree& tree,
                                                        const NodeRegistry& nodes,
                                                        const ActionRegistry* actions) {
  auto out =
      std::make_unique<BehaviorTree>(std::make_unique<TreeEnvironment>(), Blackboard::Create());
  TreeBuilder builder(tree, nodes, actions, *out);
  AG_RETURN_IF_ERROR(builder.BuildMain());
  return out;
}

}  // namespace autograsp::task

// The blackboard, typed ports and SubTree remapping (after BehaviorTree.CPP's
// gtest_blackboard, gtest_ports and gtest_subtree).
#include <gtest/gtest.h>

#include "autograsp/math/pose.h"
#include "scripted_nodes.h"

namespace autograsp::task {
namespace {

using testing::TreeHarness;
constexpr NodeStatus kSuccess = NodeStatus::kSuccess;
constexpr NodeStatus kFailure = NodeStatus::kFailure;

TEST(BlackboardTest, TypedEntriesAndStringConversion) {
  auto bb = Blackboard::Create();
  ASSERT_TRUE(bb->Set<int>("n", 3).ok());
  EXPECT_EQ(*bb->Get<int>("n"), 3);
  Result<double> wrong = bb->Get<double>("n");
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.status().message(), "blackboard entry 'n' holds int, not double");
  Status overwrite = bb->Set<std::string>("n", "x");
  EXPECT_FALSE(overwrite.ok());
  EXPECT_EQ(overwrite.message(), "blackboard entry 'n' holds int, cannot store string");
  ASSERT_TRUE(bb->Set<std::string>("s", "2.5").ok());
  EXPECT_DOUBLE_EQ(*bb->Get<double>("s"), 2.5);
  EXPECT_FALSE(bb->Get<int>("s").ok());
  ASSERT_TRUE(bb->Set<double>("s", 4.0).ok());  // a typed value replaces a string
  EXPECT_DOUBLE_EQ(*bb->Get<double>("s"), 4.0);
  EXPECT_EQ(bb->Get<bool>("missing").status().code(), StatusCode::kNotFound);
}

TEST(BlackboardTest, ScopesRemappingAutoRemapAndRoot) {
  auto root = Blackboard::Create();
  auto sub = Blackboard::Create(root);
  sub->AddRemapping("target", "goal");
  ASSERT_TRUE(sub->Set<int>("target", 7).ok());
  EXPECT_EQ(*root->Get<int>("goal"), 7);
  ASSERT_TRUE(root->Set<int>("shared", 1).ok());
  EXPECT_EQ(sub->Find("shared"), nullptr);  // no auto-remapping: isolated
  ASSERT_TRUE(sub->Set<int>("local", 2).ok());
  EXPECT_EQ(root->Find("local"), nullptr);
  sub->EnableAutoRemapping(true);
  EXPECT_EQ(*sub->Get<int>("shared"), 1);
  EXPECT_EQ(*sub->Get<int>("local"), 2);  // local entries still win
  ASSERT_TRUE(sub->Set<int>("_private", 3).ok());
  EXPECT_EQ(root->Find("_private"), nullptr);
  auto subsub = Blackboard::Create(sub);
  ASSERT_TRUE(subsub->Set<int>("@top", 9).ok());
  EXPECT_EQ(*root->Get<int>("top"), 9);
  EXPECT_EQ(*subsub->Get<int>("@goal"), 7);
}

/// <Write value="..." out="{k}"/> copies a string to an output port.
class WriteNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortList Ports() {
    return {InputPort<std::string>("value"), OutputPort<std::string>("out")};
  }

 protected:
  NodeStatus OnTick() override {
    Result<std::string> v = GetInput<std::string>("value");
    if (!v.ok()) return Fail(v.status());
    Status s = SetOutput<std::string>("out", *v);
    return s.ok() ? NodeStatus::kSuccess : Fail(s);
  }
};

/// <ReadDouble x="..."/> reads a double (the test sees the value).
class ReadDoubleNode : public SyncActionNode {
 public:
  ReadDoubleNode(NodeConfig config, double* seen)
      : SyncActionNode(std::move(config)), seen_(seen) {}
  static PortList Ports() { return {InputPort<double>("x", "1.5")}; }

 protected:
  NodeStatus OnTick() override {
    Result<double> v = GetInput<double>("x");
    if (!v.ok()) return Fail(v.status());
    *seen_ = *v;
    return NodeStatus::kSuccess;
  }

 private:
  double* seen_;
};

/// <MakePose z="..." pose="{k}"/> and <UsePose pose="{k}"/>: an action's own
/// C++ type through the blackboard.
class MakePoseNode : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortList Ports() { return {InputPort<double>("z"), OutputPort<Pose>("pose")}; }

 protected:
  NodeStatus OnTick() override {
    Result<double> z = GetInput<double>("z");
    if (!z.ok()) return Fail(z.status());
    Pose p = Pose::Identity();
    p.translation() = Vec3(0.1, 0.2, *z);
    Status s = SetOutput<Pose>("pose", p);
    return s.ok() ? NodeStatus::kSuccess : Fail(s);
  }
};

class UsePoseNode : public SyncActionNode {
 public:
  UsePoseNode(NodeConfig config, double* seen_z)
      : SyncActionNode(std::move(config)), seen_z_(seen_z) {}
  static PortList Ports() { return {InputPort<Pose>("pose")}; }

 protected:
  NodeStatus OnTick() override {
    Result<Pose> p = GetInput<Pose>("pose");
    if (!p.ok()) return Fail(p.status());
    *seen_z_ = p->translation().z();
    return NodeStatus::kSuccess;
  }

 private:
  double* seen_z_;
};

class PortsTest : public ::testing::Test {
 protected:
  PortsTest() {
    h.registry.Register<WriteNode>("Write");
    h.registry.Register("ReadDouble", ReadDoubleNode::Ports(), [this](NodeConfig c) {
      return std::make_unique<ReadDoubleNode>(std::move(c), &seen);
    });
    h.registry.Register<MakePoseNode>("MakePose");
    h.registry.Register("UsePose", UsePoseNode::Ports(), [this](NodeConfig c) {
      return std::make_unique<UsePoseNode>(std::move(c), &seen);
    });
  }
  /// Builds, ticks once and returns the reason of the first failing node.
  Status TickAndReason(const std::string& body, NodeStatus expected) {
    auto tree = h.Build(body);
    if (!tree) return Internal("not built");
    EXPECT_EQ(tree->TickOnce(), expected);
    for (const TreeNode* n : tree->Nodes()) {
      if (!n->failure_reason().ok()) return n->failure_reason();
    }
    return Status::Ok();
  }
  TreeHarness h;
  double seen = 0;
};

TEST_F(PortsTest, LiteralDefaultAndBlackboardValues) {
  EXPECT_TRUE(TickAndReason(R"(<ReadDouble x="2.25"/>)", kSuccess).ok());
  EXPECT_DOUBLE_EQ(seen, 2.25);
  EXPECT_TRUE(TickAndReason(R"(<ReadDouble/>)", kSuccess).ok());
  EXPECT_DOUBLE_EQ(seen, 1.5);
  // A string written to the blackboard converts to the reader's double.
  EXPECT_TRUE(TickAndReason(R"(<Sequence><Write value="-4.5" out="{v}"/>
      <ReadDouble x="{v}"/></Sequence>)",
                            kSuccess)
                  .ok());
  EXPECT_DOUBLE_EQ(seen, -4.5);
}

TEST_F(PortsTest, OwnTypesPassThroughTheBlackboard) {
  EXPECT_TRUE(TickAndReason(R"(<Sequence><MakePose z="0.3" pose="{grasp}"/>
      <UsePose pose="{grasp}"/></Sequence>)",
                            kSuccess)
                  .ok());
  EXPECT_DOUBLE_EQ(seen, 0.3);
}

TEST_F(PortsTest, RuntimeTypeErrorsNameFileLineNodeAndPort) {
  Status s = TickAndReason(R"(<Sequence>
      <Write value="abc" out="{f}"/>
      <ReadDouble name="grip" x="{f}"/>
    </Sequence>)",
                           kFailure);
  EXPECT_EQ(s.message(),
            "test.xml:5: <ReadDouble name=\"grip\">: port 'x': cannot convert 'abc' to double");
  s = TickAndReason(R"(<Sequence>
      <MakePose z="1" pose="{p}"/>
      <ReadDouble x="{p}"/>
    </Sequence>)",
                    kFailure);
  EXPECT_NE(s.message().find("test.xml:5: <ReadDouble>: port 'x': blackboard entry 'p' holds "
                             "Eigen::Transform<double, 3, 1, 0>, not double"),
            std::string::npos)
      << s.message();
  s = TickAndReason(R"(<UsePose pose="{nothing}"/>)", kFailure);
  EXPECT_EQ(s.code(), StatusCode::kNotFound);
  EXPECT_EQ(s.message(),
            "test.xml:3: <UsePose>: port 'pose': blackboard entry 'nothing' is not set");
  // Writing a string where a pose is stored.
  s = TickAndReason(R"(<Sequence><MakePose z="1" pose="{p}"/><Write value="x" out="{p}"/>
      </Sequence>)",
                    kFailure);
  EXPECT_NE(s.message().find("<Write>: port 'out': blackboard entry 'p' holds"), std::string::npos)
      << s.message();
}

TEST_F(PortsTest, BuildTimeErrorsNameFileLineNodeAndPort) {
  auto error = [&](const std::string& body) {
    Result<std::unique_ptr<BehaviorTree>> t = h.TryBuild(body);
    EXPECT_FALSE(t.ok());
    return t.ok() ? std::string() : t.status().message();
  };
  EXPECT_EQ(error(R"(<ReadDouble name="g" x="abc"/>)"),
            "test.xml:3: <ReadDouble name=\"g\">: port 'x': cannot convert 'abc' to double");
  EXPECT_EQ(error(R"(<ReadDouble y="1"/>)"),
            "test.xml:3: <ReadDouble>: unknown port 'y' (known: x)");
  EXPECT_EQ(error(R"(<Write value="a" out="b"/>)"),
            "test.xml:3: <Write>: port 'out' is an output and needs a {key}, got 'b'");
  EXPECT_NE(error(R"(<UsePose pose="0 0 1"/>)").find("cannot be given as text ('0 0 1')"),
            std::string::npos);
}

TEST_F(PortsTest, SubTreeRemapsPortsAndKeepsItsOwnScope) {
  auto tree = h.Build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Write value="0.75" out="{goal}"/>
      <SubTree ID="Sub" target="{goal}" result="{answer}" gain="2.5"/>
      <ReadDouble x="{answer}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence>
      <Write value="{target}" out="{result}"/>
      <Write value="inner" out="{scratch}"/>
      <ReadDouble x="{gain}"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  ASSERT_TRUE(tree);
  ASSERT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_DOUBLE_EQ(seen, 0.75);
  EXPECT_EQ(*tree->blackboard().Get<std::string>("answer"), "0.75");
  EXPECT_EQ(tree->blackboard().Find("scratch"), nullptr);  // stays in the subtree's scope
  EXPECT_EQ(tree->blackboard().Find("target"), nullptr);
  // Node paths run through the subtree.
  bool found = false;
  for (const TreeNode* n : tree->Nodes()) found |= n->path() == "Sequence/Sub/Sequence/ReadDouble";
  EXPECT_TRUE(found);
}

TEST_F(PortsTest, SubTreeAutoRemapSharesTheParentsKeys) {
  auto tree = h.Build(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Write value="3" out="{speed}"/>
      <SubTree ID="Sub" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Sequence>
      <ReadDouble x="{speed}"/>
      <Write value="set inside" out="{report}"/>
    </Sequence>
  </BehaviorTree>
</root>)");
  ASSERT_TRUE(tree);
  ASSERT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_DOUBLE_EQ(seen, 3.0);
  EXPECT_EQ(*tree->blackboard().Get<std::string>("report"), "set inside");
}

TEST_F(PortsTest, SubTreeWithoutRemappingCannotSeeTheParent) {
  Status s = TickAndReason(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence><Write value="3" out="{speed}"/><SubTree ID="Sub"/></Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><ReadDouble x="{speed}"/></BehaviorTree>
</root>)",
                           kFailure);
  EXPECT_EQ(s.message(), "test.xml:5: <ReadDouble>: port 'x': blackboard entry 'speed' is not set");
}

}  // namespace
}  // namespace autograsp::task

#include <gtest/gtest.h>

#include "autograsp/task/executor.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::task {
namespace {

constexpr char kGood[] = R"(<root BTCPP_format="4" main_tree_to_execute="T">
  <BehaviorTree ID="T">
    <Sequence>
      <Perceive timeout_s="2"/>
      <Fallback>
        <Grasp name="firm" force_N="20"/>
        <Grasp name="gentle" force_N="8"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>)";

TEST(TaskTreeTest, ParsesSequenceFallbackAndPorts) {
  Result<TaskTree> t = ParseTaskString(kGood, "good.xml");
  ASSERT_TRUE(t.ok()) << t.status().ToString();
  EXPECT_EQ(t->tree_id, "T");
  const TaskNode& seq = t->root;
  EXPECT_EQ(seq.kind, TaskNode::Kind::kControl);
  EXPECT_EQ(seq.tag, "Sequence");
  ASSERT_EQ(seq.children.size(), 2u);
  EXPECT_EQ(seq.children[0].tag, "Perceive");
  EXPECT_EQ(seq.children[0].attributes.at("timeout_s"), "2");
  EXPECT_EQ(seq.children[0].line, 4);
  const TaskNode& fb = seq.children[1];
  EXPECT_EQ(fb.kind, TaskNode::Kind::kControl);
  EXPECT_EQ(fb.tag, "Fallback");
  EXPECT_EQ(fb.children[1].name, "gentle");
}

void ExpectError(const std::string& xml, const std::string& needle) {
  Result<TaskTree> t = ParseTaskString(xml, "bad.xml");
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.status().code(), StatusCode::kInvalidInput);
  EXPECT_NE(t.status().message().find(needle), std::string::npos) << t.status().message();
  EXPECT_NE(t.status().message().find("bad.xml:"), std::string::npos) << t.status().message();
}

TEST(TaskTreeTest, MalformedFilesNameFileLineAndProblem) {
  ExpectError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Sequence>\n<Perceive/>\n</root>",
              "XML parse error");
  ExpectError("<tree/>", "top element must be <root");
  ExpectError("<root BTCPP_format=\"3\"/>", "BTCPP_format=\"4\"");
  ExpectError("<root BTCPP_format=\"4\"><BehaviorTree/></root>", "needs an ID");
  ExpectError("<root BTCPP_format=\"4\" main_tree_to_execute=\"X\"><BehaviorTree ID=\"T\">"
              "<Perceive/></BehaviorTree></root>",
              "names no <BehaviorTree>");
  ExpectError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<Sequence/>\n</BehaviorTree></root>",
              "bad.xml:2: <Sequence> has no children");
  ExpectError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<Grasp>\n<Lift/></Grasp>"
              "</BehaviorTree></root>",
              "bad.xml:3: action <Grasp> cannot have children");
  ExpectError("<root BTCPP_format=\"4\" main_tree_to_execute=\"T\">\n<BehaviorTree ID=\"T\">"
              "<Perceive/></BehaviorTree>\n<BehaviorTree ID=\"T\"><Lift/></BehaviorTree></root>",
              "bad.xml:3: a second <BehaviorTree ID=\"T\">");
  ExpectError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<Timeout msec=\"5\"/>"
              "</BehaviorTree></root>",
              "bad.xml:2: <Timeout> needs exactly one child, has 0");
  ExpectError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<SubTree/></BehaviorTree></root>",
              "bad.xml:2: <SubTree> needs an ID attribute");
  ExpectError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><SubTree ID=\"T\">\n<Lift/>"
              "</SubTree></BehaviorTree></root>",
              "bad.xml:2: <SubTree> cannot have children");
}

TEST(TaskTreeTest, KeepsEveryTreeOfTheFile) {
  Result<TaskTree> t = ParseTaskString(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Grip"><Grasp/></BehaviorTree>
  <BehaviorTree ID="Main"><Sequence><SubTree ID="Grip"/><Lift/></Sequence></BehaviorTree>
</root>)",
                                       "two.xml");
  ASSERT_TRUE(t.ok()) << t.status().ToString();
  EXPECT_EQ(t->tree_id, "Main");
  EXPECT_EQ(t->root.tag, "Sequence");
  ASSERT_EQ(t->trees.size(), 2u);
  EXPECT_EQ(t->trees.at("Grip").tag, "Grasp");
  EXPECT_EQ(t->root.children[0].kind, TaskNode::Kind::kSubTree);
  EXPECT_EQ(t->root.children[0].attributes.at("ID"), "Grip");
}

TEST(TaskTreeTest, MissingFileIsAnError) {
  Result<TaskTree> t = ParseTaskFile("/nonexistent/task.xml");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("/nonexistent/task.xml"), std::string::npos);
}

class NoopAction : public Action {
 public:
  Status Run(TaskContext&) override { return Status::Ok(); }
};

TEST(ExecutorTest, UnknownActionAndUnknownPortAndBadNumberAreRejected) {
  ActionRegistry reg;
  reg.Register("Perceive", [](PortReader& p) -> Result<std::unique_ptr<Action>> {
    Result<double> t = p.Number("timeout_s", 1.0, 0.0, 60.0);
    if (!t.ok()) return t.status();
    return std::unique_ptr<Action>(new NoopAction);
  });
  Result<TaskTree> t = ParseTaskString(kGood, "good.xml");
  ASSERT_TRUE(t.ok());
  Result<ExecutableTree> e = ExecutableTree::Build(*t, reg);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("good.xml:6: unknown action <Grasp>"), std::string::npos)
      << e.status().message();

  auto one = [](const std::string& attrs) {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<Perceive " + attrs +
           "/></BehaviorTree></root>";
  };
  Result<TaskTree> typo = ParseTaskString(one("timout_s=\"2\""), "typo.xml");
  ASSERT_TRUE(typo.ok());
  e = ExecutableTree::Build(*typo, reg);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("typo.xml:2: <Perceive>: unknown port 'timout_s'"),
            std::string::npos)
      << e.status().message();

  Result<TaskTree> nan = ParseTaskString(one("timeout_s=\"nan\""), "nan.xml");
  ASSERT_TRUE(nan.ok());
  e = ExecutableTree::Build(*nan, reg);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("port 'timeout_s' must be a finite number"),
            std::string::npos)
      << e.status().message();

  Result<TaskTree> control_port = ParseTaskString(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\">\n<Sequence retries=\"2\"><Perceive/>"
      "</Sequence></BehaviorTree></root>",
      "ctl.xml");
  ASSERT_TRUE(control_port.ok());
  e = ExecutableTree::Build(*control_port, reg);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("ctl.xml:2: <Sequence>: unknown port 'retries' (known: none)"),
            std::string::npos)
      << e.status().message();

  Result<TaskTree> range = ParseTaskString(one("timeout_s=\"-3\""), "range.xml");
  ASSERT_TRUE(range.ok());
  e = ExecutableTree::Build(*range, reg);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.status().message().find("outside [0"), std::string::npos) << e.status().message();
}

}  // namespace
}  // namespace autograsp::task

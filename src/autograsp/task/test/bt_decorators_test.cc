// Decorators against known tick sequences (after BehaviorTree.CPP's
// gtest_decorator and gtest_subtree).
#include <gtest/gtest.h>

#include "scripted_nodes.h"

namespace autograsp::task {
namespace {

using testing::TreeHarness;
using testing::kFailure;
using testing::kIdle;
using testing::kRunning;
using testing::kSuccess;

TEST(InverterTest, SwapsCompletedStatusesAndPassesRunning) {
  TreeHarness h;
  h.scripts["a"].runs = {{1, kSuccess}, {0, kFailure}};
  auto tree = h.Build(R"(<Inverter><Action name="a"/></Inverter>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "a"), kIdle);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
}

TEST(ForceStatusTest, ForceSuccessAndForceFailure) {
  TreeHarness h;
  h.scripts["f"].Set(1, kFailure);
  h.scripts["s"].Set(0, kSuccess);
  auto tree = h.Build(R"(<Sequence>
      <ForceSuccess><Action name="f"/></ForceSuccess>
      <ForceFailure><Action name="s"/></ForceFailure>
    </Sequence>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);  // RUNNING passes through
  EXPECT_EQ(tree->TickOnce(), kFailure);  // f forced to SUCCESS, s forced to FAILURE
  EXPECT_EQ(h.scripts["f"].ticks, 2);
  EXPECT_EQ(h.scripts["s"].ticks, 1);
}

TEST(RepeatTest, RepeatsSyncSuccessesWithinOneTick) {
  TreeHarness h;
  auto tree = h.Build(R"(<Repeat num_cycles="3"><Action name="a"/></Repeat>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].starts, 3);
}

TEST(RepeatTest, FailureEndsTheRepetition) {
  TreeHarness h;
  h.scripts["a"].runs = {{0, kSuccess}, {0, kFailure}, {0, kSuccess}};
  auto tree = h.Build(R"(<Repeat num_cycles="3"><Action name="a"/></Repeat>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["a"].starts, 2);
  // The count restarts: three more successes are needed.
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].starts, 5);
}

TEST(RepeatTest, RunningChildSpreadsCyclesOverTicks) {
  TreeHarness h;
  h.scripts["a"].Set(1, kSuccess);
  auto tree = h.Build(R"(<Repeat num_cycles="2"><Action name="a"/></Repeat>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);  // cycle 1 running
  EXPECT_EQ(tree->TickOnce(), kRunning);  // cycle 1 done, cycle 2 started
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].ticks, 4);
  EXPECT_EQ(h.scripts["a"].starts, 2);
}

TEST(RetryTest, RetriesFailuresUntilSuccess) {
  TreeHarness h;
  h.scripts["a"].runs = {{0, kFailure}, {0, kFailure}, {0, kSuccess}};
  auto tree = h.Build(R"(<RetryUntilSuccessful num_attempts="3"><Action name="a"/>
      </RetryUntilSuccessful>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].starts, 3);
}

TEST(RetryTest, GivesUpAfterNumAttempts) {
  TreeHarness h;
  h.scripts["a"].Set(0, kFailure);
  auto tree = h.Build(R"(<RetryUntilSuccessful num_attempts="2"><Action name="a"/>
      </RetryUntilSuccessful>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["a"].starts, 2);
  EXPECT_EQ(tree->TickOnce(), kFailure);  // a fresh run has its attempts again
  EXPECT_EQ(h.scripts["a"].starts, 4);
}

TEST(RetryTest, RunningAttemptIsResumedAndHaltResetsTheCount) {
  TreeHarness h;
  h.scripts["a"].runs = {{0, kFailure}, {2, kFailure}, {0, kSuccess}};
  auto tree = h.Build(R"(<RetryUntilSuccessful num_attempts="2"><Action name="a"/>
      </RetryUntilSuccessful>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);  // attempt 1 failed, attempt 2 running
  tree->Halt();
  EXPECT_EQ(h.scripts["a"].halts, 1);
  EXPECT_EQ(tree->TickOnce(), kSuccess);  // run 3 succeeds: a new first attempt
  EXPECT_EQ(h.scripts["a"].starts, 3);
}

TEST(TimeoutTest, HaltsTheChildOnTheRobotClock) {
  TreeHarness h;
  h.scripts["a"].Set(1000, kSuccess);
  auto tree = h.Build(R"(<Timeout msec="100"><Action name="a"/></Timeout>)");
  ASSERT_TRUE(tree);
  for (double t : {0.0, 0.03, 0.06, 0.09}) {
    h.now_s = t;
    EXPECT_EQ(tree->TickOnce(), kRunning) << t;
  }
  h.now_s = 0.12;
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["a"].ticks, 4);
  EXPECT_EQ(h.scripts["a"].halts, 1);
  EXPECT_EQ(tree->root().failure_reason().code(), StatusCode::kTimeout);
  EXPECT_NE(tree->root().failure_reason().message().find("test.xml:3: <Timeout>: "),
            std::string::npos)
      << tree->root().failure_reason().message();
  // The next tick starts a new timer.
  h.now_s = 0.5;
  EXPECT_EQ(tree->TickOnce(), kRunning);
  h.now_s = 0.59;
  EXPECT_EQ(tree->TickOnce(), kRunning);
  h.now_s = 0.6;
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["a"].halts, 2);
}

TEST(TimeoutTest, ChildFinishingInTimeSucceeds) {
  TreeHarness h;
  h.scripts["a"].Set(2, kSuccess);
  auto tree = h.Build(R"(<Timeout msec="100"><Action name="a"/></Timeout>)");
  ASSERT_TRUE(tree);
  h.now_s = 0;
  EXPECT_EQ(tree->TickOnce(), kRunning);
  h.now_s = 0.05;
  EXPECT_EQ(tree->TickOnce(), kRunning);
  h.now_s = 0.099;
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].halts, 0);
}

TEST(TimeoutTest, ZeroNeverTimesOut) {
  TreeHarness h;
  h.scripts["a"].Set(2, kSuccess);
  auto tree = h.Build(R"(<Timeout msec="0"><Action name="a"/></Timeout>)");
  ASSERT_TRUE(tree);
  for (double t : {0.0, 100.0, 200.0}) {
    h.now_s = t;
    tree->TickOnce();
  }
  EXPECT_EQ(tree->root().status(), kSuccess);
}

TEST(DecoratorPortsTest, BadCountsAreErrors) {
  TreeHarness h;
  Result<std::unique_ptr<BehaviorTree>> t =
      h.TryBuild(R"(<Repeat num_cycles="three"><Action name="a"/></Repeat>)");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find(
                "test.xml:3: <Repeat>: port 'num_cycles': cannot convert 'three' to int"),
            std::string::npos)
      << t.status().message();
  t = h.TryBuild(R"(<RetryUntilSuccessful attempts="3"><Action name="a"/></RetryUntilSuccessful>)");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("unknown port 'attempts' (known: num_attempts)"),
            std::string::npos)
      << t.status().message();
  t = h.TryBuild(R"(<Timeout><Action name="a"/></Timeout>)");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ((*t)->TickOnce(), kFailure);  // required port missing
  EXPECT_NE((*t)->root().failure_reason().message().find("port 'msec' is not set"),
            std::string::npos);
  EXPECT_EQ(h.scripts["a"].ticks, 0);
  t = h.TryBuild(R"(<Repeat num_cycles="-2"><Action name="a"/></Repeat>)");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ((*t)->TickOnce(), kFailure);
  EXPECT_NE((*t)->root().failure_reason().message().find("must be -1 or at least 0"),
            std::string::npos);
}

TEST(ParseTest, DecoratorChildCountAndSubTreeErrors) {
  TreeHarness h;
  Result<std::unique_ptr<BehaviorTree>> t =
      h.TryBuild(R"(<Inverter><Action name="a"/><Action name="b"/></Inverter>)");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("test.xml:3: <Inverter> needs exactly one child, has 2"),
            std::string::npos)
      << t.status().message();
  t = h.TryBuild("<Sequence>\n<SubTree ID=\"Nope\"/></Sequence>");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("test.xml:4: <SubTree ID=\"Nope\"> names no <BehaviorTree>"),
            std::string::npos)
      << t.status().message();
  t = h.TryBuild(R"(<root BTCPP_format="4" main_tree_to_execute="A">
  <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
  <BehaviorTree ID="B"><Sequence><SubTree ID="A"/></Sequence></BehaviorTree>
</root>)");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("test.xml:3: <SubTree ID=\"A\"> recurses: A -> B -> A"),
            std::string::npos)
      << t.status().message();
  // A chain of 40 SubTrees, each calling the next.
  std::string chain = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int i = 0; i < 40; ++i) {
    chain += "<BehaviorTree ID=\"T" + std::to_string(i) + "\"><SubTree ID=\"T" +
             std::to_string(i + 1) + "\"/></BehaviorTree>\n";
  }
  chain += "<BehaviorTree ID=\"T40\"><Action name=\"a\"/></BehaviorTree>\n</root>";
  t = h.TryBuild(chain);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("SubTrees nested deeper than 32"), std::string::npos)
      << t.status().message();
  t = h.TryBuild(R"(<Sequence><Dance/></Sequence>)");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("test.xml:3: unknown action <Dance>"), std::string::npos)
      << t.status().message();
}

}  // namespace
}  // namespace autograsp::task

// Control nodes against known tick sequences (after BehaviorTree.CPP's
// gtest_sequence, gtest_fallback, gtest_reactive and gtest_parallel).
#include <gtest/gtest.h>

#include "scripted_nodes.h"

namespace autograsp::task {
namespace {

using testing::TreeHarness;
using testing::kFailure;
using testing::kIdle;
using testing::kRunning;
using testing::kSuccess;

TEST(SequenceTest, ConditionIsNotReTickedWhileTheActionRuns) {
  TreeHarness h;
  h.scripts["act"].Set(2, kSuccess);
  auto tree = h.Build(R"(<Sequence><Check name="cond"/><Action name="act"/></Sequence>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "cond"), kSuccess);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "act"), kRunning);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["cond"].ticks, 1);
  EXPECT_EQ(h.scripts["act"].ticks, 3);
  EXPECT_EQ(h.scripts["act"].halts, 0);
  // Completion resets every child to IDLE.
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "cond"), kIdle);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "act"), kIdle);
}

TEST(SequenceTest, FailureStopsAndTheNextTickStartsOver) {
  TreeHarness h;
  h.scripts["b"].Set(0, kFailure);
  auto tree =
      h.Build(R"(<Sequence><Action name="a"/><Action name="b"/><Action name="c"/></Sequence>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["a"].ticks, 2);
  EXPECT_EQ(h.scripts["b"].ticks, 2);
  EXPECT_EQ(h.scripts["c"].ticks, 0);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "a"), kIdle);
}

TEST(SequenceWithMemoryTest, ResumesAtTheFailedChild) {
  TreeHarness h;
  h.scripts["b"].runs = {{0, kFailure}, {0, kSuccess}};
  auto tree = h.Build(
      R"(<SequenceWithMemory><Check name="a"/><Action name="b"/><Action name="c"/>
         </SequenceWithMemory>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].ticks, 1);  // a sync check, not re-ticked after b failed
  EXPECT_EQ(h.scripts["b"].ticks, 2);
  EXPECT_EQ(h.scripts["c"].ticks, 1);
}

TEST(SequenceWithMemoryTest, KeepsItsPlaceWhenHalted) {
  TreeHarness h;
  h.scripts["b"].Set(1, kSuccess);
  auto tree =
      h.Build(R"(<SequenceWithMemory><Action name="a"/><Action name="b"/></SequenceWithMemory>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  tree->Halt();
  EXPECT_EQ(h.scripts["b"].halts, 1);
  EXPECT_EQ(tree->TickOnce(), kRunning);  // b starts over, a is not re-run
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].ticks, 1);
  EXPECT_EQ(h.scripts["b"].starts, 2);
}

TEST(ReactiveSequenceTest, ReTicksTheConditionEveryTick) {
  TreeHarness h;
  h.scripts["act"].Set(2, kSuccess);
  auto tree =
      h.Build(R"(<ReactiveSequence><Check name="cond"/><Action name="act"/></ReactiveSequence>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["cond"].ticks, 3);
  EXPECT_EQ(h.scripts["act"].ticks, 3);
  EXPECT_EQ(h.scripts["act"].starts, 1);
}

TEST(ReactiveSequenceTest, FailingConditionHaltsTheRunningAction) {
  TreeHarness h;
  h.scripts["cond"].runs = {{0, kSuccess}, {0, kSuccess}, {0, kFailure}};
  h.scripts["act"].Set(10, kSuccess);
  auto tree =
      h.Build(R"(<ReactiveSequence><Check name="cond"/><Action name="act"/></ReactiveSequence>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["act"].ticks, 2);
  EXPECT_EQ(h.scripts["act"].halts, 1);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "act"), kIdle);
}

TEST(ReactiveSequenceTest, AnEarlierRunningChildHaltsALaterOne) {
  // BT.CPP: when a child returns RUNNING every other child is halted.
  TreeHarness h;
  h.scripts["first"].runs = {{0, kSuccess}, {3, kSuccess}};
  h.scripts["second"].Set(10, kSuccess);
  auto tree = h.Build(
      R"(<ReactiveSequence><Action name="first"/><Action name="second"/></ReactiveSequence>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);  // first succeeds, second runs
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "second"), kRunning);
  EXPECT_EQ(tree->TickOnce(), kRunning);  // first (run 2) runs: second is halted
  EXPECT_EQ(h.scripts["second"].halts, 1);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "second"), kIdle);
}

TEST(FallbackTest, FirstSuccessWinsAndRunningIsResumed) {
  TreeHarness h;
  h.scripts["a"].Set(0, kFailure);
  h.scripts["b"].Set(1, kSuccess);
  auto tree =
      h.Build(R"(<Fallback><Action name="a"/><Action name="b"/><Action name="c"/></Fallback>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "a"), kFailure);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].ticks, 1);
  EXPECT_EQ(h.scripts["b"].ticks, 2);
  EXPECT_EQ(h.scripts["c"].ticks, 0);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "a"), kIdle);
}

TEST(FallbackTest, AllFailing) {
  TreeHarness h;
  h.scripts["a"].Set(0, kFailure);
  h.scripts["b"].Set(0, kFailure);
  auto tree = h.Build(R"(<Fallback><Action name="a"/><Action name="b"/></Fallback>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["a"].ticks, 1);
  EXPECT_EQ(h.scripts["b"].ticks, 1);
}

TEST(ReactiveFallbackTest, ConditionTurningTrueHaltsTheAction) {
  TreeHarness h;
  h.scripts["done"].runs = {{0, kFailure}, {0, kFailure}, {0, kSuccess}};
  h.scripts["act"].Set(10, kSuccess);
  auto tree =
      h.Build(R"(<ReactiveFallback><Check name="done"/><Action name="act"/></ReactiveFallback>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["done"].ticks, 3);
  EXPECT_EQ(h.scripts["act"].ticks, 2);
  EXPECT_EQ(h.scripts["act"].halts, 1);
}

TEST(ReactiveFallbackTest, ActionFinishesWhileConditionStaysFalse) {
  TreeHarness h;
  h.scripts["done"].Set(0, kFailure);
  h.scripts["act"].Set(1, kFailure);
  auto tree =
      h.Build(R"(<ReactiveFallback><Check name="done"/><Action name="act"/></ReactiveFallback>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["done"].ticks, 2);
  EXPECT_EQ(h.scripts["act"].halts, 0);
}

TEST(ParallelTest, DefaultNeedsAllChildren) {
  TreeHarness h;
  h.scripts["a"].Set(0, kSuccess);
  h.scripts["b"].Set(2, kSuccess);
  auto tree = h.Build(R"(<Parallel><Action name="a"/><Action name="b"/></Parallel>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["a"].ticks, 1);  // a completed child is not ticked again
  EXPECT_EQ(h.scripts["b"].ticks, 3);
}

TEST(ParallelTest, SuccessThresholdHaltsTheRest) {
  TreeHarness h;
  h.scripts["a"].Set(1, kSuccess);
  h.scripts["b"].Set(5, kSuccess);
  h.scripts["c"].Set(1, kSuccess);
  auto tree = h.Build(R"(<Parallel success_count="2">
      <Action name="a"/><Action name="b"/><Action name="c"/></Parallel>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kSuccess);
  EXPECT_EQ(h.scripts["b"].ticks, 2);
  EXPECT_EQ(h.scripts["b"].halts, 1);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "b"), kIdle);
  // A second run starts every child afresh.
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(h.scripts["a"].starts, 2);
}

TEST(ParallelTest, FailureThreshold) {
  TreeHarness h;
  h.scripts["a"].Set(1, kFailure);
  h.scripts["b"].Set(3, kFailure);
  h.scripts["c"].Set(5, kSuccess);
  auto tree = h.Build(R"(<Parallel success_count="1" failure_count="2">
      <Action name="a"/><Action name="b"/><Action name="c"/></Parallel>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kRunning);  // a failed: 1 of 2
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(tree->TickOnce(), kFailure);  // b failed: 2 of 2
  EXPECT_EQ(h.scripts["c"].halts, 1);
}

TEST(ParallelTest, FailsOnceSuccessIsImpossible) {
  TreeHarness h;
  h.scripts["a"].Set(0, kFailure);
  h.scripts["b"].Set(5, kSuccess);
  auto tree = h.Build(R"(<Parallel success_count="-1" failure_count="-1">
      <Action name="a"/><Action name="b"/></Parallel>)");
  ASSERT_TRUE(tree);
  // Not both can succeed any more: FAILURE before b is even ticked.
  EXPECT_EQ(tree->TickOnce(), kFailure);
  EXPECT_EQ(h.scripts["b"].ticks, 0);
}

TEST(ParallelTest, ThresholdAboveChildCountFailsWithItsPort) {
  TreeHarness h;
  auto tree = h.Build(R"(<Parallel success_count="3"><Action name="a"/></Parallel>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kFailure);
  const Status& why = tree->root().failure_reason();
  EXPECT_NE(why.message().find("test.xml:3: <Parallel>: port 'success_count' = 3 but only 1"),
            std::string::npos)
      << why.message();
}

TEST(HaltTest, HaltingARunningStatefulActionCallsOnHaltedOnce) {
  TreeHarness h;
  h.scripts["a"].Set(0, kSuccess);
  h.scripts["b"].Set(10, kSuccess);
  auto tree = h.Build(R"(<Sequence><Action name="a"/><Action name="b"/></Sequence>)");
  ASSERT_TRUE(tree);
  EXPECT_EQ(tree->TickOnce(), kRunning);
  tree->Halt();
  EXPECT_EQ(h.scripts["b"].halts, 1);
  EXPECT_EQ(h.scripts["a"].halts, 0);  // completed, not running: no OnHalted
  EXPECT_EQ(tree->root().status(), kIdle);
  EXPECT_EQ(TreeHarness::StatusOf(*tree, "b"), kIdle);
  tree->Halt();
  EXPECT_EQ(h.scripts["b"].halts, 1);
  // After the halt the sequence starts over from its first child.
  EXPECT_EQ(tree->TickOnce(), kRunning);
  EXPECT_EQ(h.scripts["a"].ticks, 2);
}

}  // namespace
}  // namespace autograsp::task

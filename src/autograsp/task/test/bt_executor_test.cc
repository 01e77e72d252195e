// The executor's tick loop, its status-change log and action records, and
// blocking actions run through the adapter.
#include <gtest/gtest.h>

#include "autograsp/common/check.h"
#include "autograsp/task/executor.h"
#include "autograsp/task/task_context.h"
#include "scripted_nodes.h"

namespace autograsp::task {
namespace {

using testing::TreeHarness;
using testing::kFailure;
using testing::kIdle;
using testing::kRunning;
using testing::kSuccess;

TEST(RunBehaviorTreeTest, TicksUntilDoneAndLogsEveryStatusChange) {
  TreeHarness h;
  h.scripts["a"].Set(2, kSuccess);
  h.scripts["b"].Set(0, kFailure);
  auto tree = h.Build(R"(<Sequence name="seq"><Action name="a"/><Action name="b"/></Sequence>)");
  ASSERT_TRUE(tree);
  int advances = 0;
  TaskOutcome out = RunBehaviorTree(*tree, [&] {
    ++advances;
    h.now_s += 0.01;
    return Status::Ok();
  });
  EXPECT_EQ(out.ticks, 3);
  EXPECT_EQ(advances, 2);
  EXPECT_EQ(out.status.code(), StatusCode::kFailed);
  EXPECT_EQ(out.status.message(), "b scripted failure");
  EXPECT_EQ(out.failed_action, "b");
  ASSERT_EQ(out.records.size(), 2u);
  EXPECT_EQ(out.records[0].name, "a");
  EXPECT_TRUE(out.records[0].status.ok());
  EXPECT_DOUBLE_EQ(out.records[0].start_time_s, 0.0);
  EXPECT_DOUBLE_EQ(out.records[0].end_time_s, 0.02);
  EXPECT_FALSE(out.records[1].status.ok());
  // seq IDLE->RUNNING, a IDLE->RUNNING at t=0; a RUNNING->SUCCESS and b
  // IDLE->FAILURE at 0.02; then the sequence resets its children and fails.
  struct Expected {
    double t;
    std::string path;
    NodeStatus from, to;
  };
  const std::vector<Expected> expected = {
      {0.0, "seq", kIdle, kRunning},       {0.0, "seq/a", kIdle, kRunning},
      {0.02, "seq/a", kRunning, kSuccess}, {0.02, "seq/b", kIdle, kFailure},
      {0.02, "seq/a", kSuccess, kIdle},    {0.02, "seq/b", kFailure, kIdle},
      {0.02, "seq", kRunning, kFailure},
  };
  ASSERT_EQ(out.transitions.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(out.transitions[i].time_s, expected[i].t, 1e-12) << i;
    EXPECT_EQ(out.transitions[i].path, expected[i].path) << i;
    EXPECT_EQ(out.transitions[i].from, expected[i].from) << i;
    EXPECT_EQ(out.transitions[i].to, expected[i].to) << i;
  }
  EXPECT_EQ(out.transitions[0].tag, "Sequence");
  EXPECT_EQ(out.transitions[1].uid, 1);
}

TEST(RunBehaviorTreeTest, FallbackRecoveryClearsTheFailureAndHaltsAreRecorded) {
  TreeHarness h;
  h.scripts["firm"].Set(0, kFailure);
  h.scripts["slow"].Set(50, kSuccess);
  auto tree = h.Build(R"(<Sequence>
      <Fallback><Action name="firm"/><Action name="gentle"/></Fallback>
      <Timeout msec="30"><Action name="slow"/></Timeout>
    </Sequence>)");
  ASSERT_TRUE(tree);
  TaskOutcome out = RunBehaviorTree(*tree, [&] {
    h.now_s += 0.01;
    return Status::Ok();
  });
  EXPECT_EQ(out.status.code(), StatusCode::kTimeout);
  EXPECT_EQ(out.failed_action, "Timeout");
  ASSERT_EQ(out.records.size(), 3u);
  EXPECT_EQ(out.records[2].name, "slow");
  EXPECT_TRUE(out.records[2].halted);
  EXPECT_EQ(h.scripts["slow"].halts, 1);
}

TEST(RunBehaviorTreeTest, AFailingAdvanceHaltsTheTree) {
  TreeHarness h;
  h.scripts["a"].Set(10, kSuccess);
  auto tree = h.Build(R"(<Action name="a"/>)");
  ASSERT_TRUE(tree);
  int advances = 0;
  TaskOutcome out = RunBehaviorTree(*tree, [&]() -> Status {
    if (++advances == 3) return SensorFailure("encoder lost");
    return Status::Ok();
  });
  EXPECT_EQ(out.status.code(), StatusCode::kSensorFailure);
  EXPECT_EQ(out.failed_action, "a");
  EXPECT_EQ(h.scripts["a"].halts, 1);
  EXPECT_EQ(tree->root().status(), kIdle);
}

TEST(SleepTest, RunsForItsTimeOnTheTreeClock) {
  TreeHarness h;
  auto tree = h.Build(R"(<Sequence>
      <Sleep msec="50"/>
      <ForceSuccess><Timeout msec="30"><Sleep name="long" msec="1000"/></Timeout></ForceSuccess>
      <Sleep name="none" msec="0"/>
    </Sequence>)");
  ASSERT_TRUE(tree);
  int advances = 0;
  TaskOutcome out = RunBehaviorTree(*tree, [&] {
    ++advances;
    h.now_s += 0.01;
    return Status::Ok();
  });
  EXPECT_TRUE(out.status.ok()) << out.status.ToString();
  // 50 ms asleep, then 30 ms until the Timeout halts the long sleep.
  EXPECT_EQ(advances, 8);
  EXPECT_EQ(out.ticks, 9);
  ASSERT_EQ(out.records.size(), 3u);
  EXPECT_NEAR(out.records[0].end_time_s, 0.05, 1e-9);
  EXPECT_EQ(out.records[1].name, "long");
  EXPECT_TRUE(out.records[1].halted);
  EXPECT_NEAR(out.records[1].end_time_s, 0.08, 1e-9);
  EXPECT_TRUE(out.records[2].status.ok());
  Result<std::unique_ptr<BehaviorTree>> bad = h.TryBuild(R"(<Sleep msec="0.5"/>)");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("port 'msec': cannot convert '0.5' to int"),
            std::string::npos);
}

/// A robot with no devices whose clock advances by its control period on Advance().
class ClockRobot : public robot::Robot {
 public:
  double control_period_s() const override { return 0.002; }
  double time_s() const override { return cycles_ * 0.002; }
  Status Advance() override {
    ++cycles_;
    return Status::Ok();
  }
  const robot::DeviceNames& devices() const override { return names_; }
  robot::ArmDriver& arm(const std::string& n) override { throw UsageError("no chain " + n); }
  robot::HandDriver& hand(const std::string& n) override { throw UsageError("no hand " + n); }
  robot::ForceTorqueDriver& ft_sensor(const std::string& n) override {
    throw UsageError("no sensor " + n);
  }
  robot::TactileDriver& tactile(const std::string& n) override { throw UsageError("no pad " + n); }
  robot::CameraDriver& camera(const std::string& n) override { throw UsageError("no camera " + n); }

 private:
  long cycles_ = 0;
  robot::DeviceNames names_;
};

/// A blocking action that advances the robot `cycles` times, then returns `result`.
class BlockingWait : public Action {
 public:
  BlockingWait(int cycles, Status result) : cycles_(cycles), result_(std::move(result)) {}
  Status Run(TaskContext& ctx) override {
    for (int i = 0; i < cycles_; ++i) AG_RETURN_IF_ERROR(ctx.robot().Advance());
    return result_;
  }

 private:
  int cycles_;
  Status result_;
};

ActionRegistry BlockingRegistry() {
  ActionRegistry reg;
  reg.Register("Wait", [](PortReader& p) -> Result<std::unique_ptr<Action>> {
    Result<double> cycles = p.Number("cycles", 1, 0, 1000);
    if (!cycles.ok()) return cycles.status();
    const bool fail = p.String("fail", "") == "yes";
    return std::unique_ptr<Action>(
        new BlockingWait(static_cast<int>(*cycles), fail ? Failed("wait failed") : Status::Ok()));
  });
  return reg;
}

TEST(ExecutableTreeTest, BlockingActionsRunWithinOneTick) {
  Result<TaskTree> parsed = ParseTaskString(R"(<root BTCPP_format="4">
  <BehaviorTree ID="T">
    <Sequence>
      <Wait name="w1" cycles="5"/>
      <Fallback><Wait name="w2" cycles="2" fail="yes"/><Wait name="w3" cycles="3"/></Fallback>
    </Sequence>
  </BehaviorTree>
</root>)",
                                            "blocking.xml");
  ASSERT_TRUE(parsed.ok()) << parsed.status().ToString();
  ActionRegistry reg = BlockingRegistry();
  Result<ExecutableTree> exe = ExecutableTree::Build(*parsed, reg);
  ASSERT_TRUE(exe.ok()) << exe.status().ToString();
  ClockRobot robot;
  TaskContext ctx(robot, TaskSettings{});
  std::vector<std::string> observed;
  TaskOutcome out = exe->Run(ctx, [&](const ActionRecord& r) { observed.push_back(r.name); });
  EXPECT_TRUE(out.status.ok()) << out.status.ToString();
  EXPECT_TRUE(out.failed_action.empty());
  EXPECT_EQ(out.ticks, 1);
  EXPECT_EQ(observed, (std::vector<std::string>{"w1", "w2", "w3"}));
  ASSERT_EQ(out.records.size(), 3u);
  EXPECT_NEAR(out.records[0].end_time_s, 0.010, 1e-12);
  EXPECT_NEAR(out.records[1].start_time_s, 0.010, 1e-12);
  EXPECT_EQ(out.records[1].status.message(), "wait failed");
  EXPECT_NEAR(out.records[2].end_time_s, 0.020, 1e-12);
  EXPECT_NEAR(robot.time_s(), 0.020, 1e-12);
}

TEST(ExecutableTreeTest, BlockingFailureEndsTheTaskWithItsReason) {
  Result<TaskTree> parsed = ParseTaskString(R"(<root BTCPP_format="4">
  <BehaviorTree ID="T">
    <Sequence><Wait name="ok"/><Wait name="bad" fail="yes"/><Wait name="never"/></Sequence>
  </BehaviorTree>
</root>)",
                                            "blocking.xml");
  ASSERT_TRUE(parsed.ok());
  ActionRegistry reg = BlockingRegistry();
  Result<ExecutableTree> exe = ExecutableTree::Build(*parsed, reg);
  ASSERT_TRUE(exe.ok());
  ClockRobot robot;
  TaskContext ctx(robot, TaskSettings{});
  TaskOutcome out = exe->Run(ctx);
  EXPECT_EQ(out.status.message(), "wait failed");
  EXPECT_EQ(out.failed_action, "bad");
  EXPECT_EQ(out.records.size(), 2u);
}

}  // namespace
}  // namespace autograsp::task

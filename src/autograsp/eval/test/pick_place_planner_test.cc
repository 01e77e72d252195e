// The pick-and-place with the carry planned among several obstacles (issue
// 11): the clutter scene end to end, the obstacle role it scores by, and a
// carry whose goal nothing reaches clear of collision.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "autograsp/eval/pick_place_trial.h"
#include "autograsp/eval/report.h"
#include "autograsp/eval/test/trial_events.h"
#include "autograsp/task/task_tree.h"

namespace autograsp::eval {
namespace {

const std::string kRoot = AUTOGRASP_SOURCE_DIR;

/// The ideal panda_like robot with its package's calibration file.
PickPlaceTrialOptions ClutterOptions() {
  PickPlaceTrialOptions o;
  o.root_dir = kRoot;
  o.scene = "models/scenes/pick_place_panda_like_clutter.json";
  o.task = "tasks/pick_place_planner.xml";
  o.calibration_file = "data/calibration/stereo_panda_like.yml";
  o.instance_errors.enabled = false;
  return o;
}

using testing::HasEvent;

TEST(PickPlacePlannerTest, TheTaskNamesItemAndTargetAndLeavesTheObstaclesToTheScene) {
  auto tree = task::ParseTaskFile(kRoot + "/tasks/pick_place_planner.xml");
  ASSERT_TRUE(tree.ok()) << tree.status().ToString();
  auto roles = ReadPickPlaceRoles(*tree);
  ASSERT_TRUE(roles.ok()) << roles.status().ToString();
  EXPECT_EQ(roles->item, "red_box");
  EXPECT_EQ(roles->target, "green_pad");
  EXPECT_TRUE(roles->obstacle.empty());
}

TEST(PickPlacePlannerTest, AClutterTrialCarriesTheItemAroundEveryBlock) {
  auto r = RunPickPlaceTrial(0, 30001, ClutterOptions());
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->record.success) << r->record.failure_reason;
  // Five objects perceived (item, pad and three blocks), each within 6 mm.
  const auto& pos = r->record.metrics.at("position_error_mm");
  ASSERT_EQ(pos.size(), 5u);
  for (double e : pos) EXPECT_LT(e, 6.0);
  EXPECT_TRUE(HasEvent(*r, "carry_planned: ")) << "no planned carry logged";
  EXPECT_TRUE(HasEvent(*r, "among 5 obstacles"));  // the table, the pad and three blocks
  EXPECT_EQ(r->record.metrics.at("limit_violations").at(0), 0.0);
  bool carried = false;
  for (const auto& rec : r->outcome.records) carried |= rec.name == "CarryPlanned";
  EXPECT_TRUE(carried);
}

// Seed 40008 lifts the item with the wrist within the full margins of the
// yellow block: the planner says so and plans at half the margins.
TEST(PickPlacePlannerTest, AStartInsideTheMarginsIsPlannedAtSmallerMargins) {
  auto r = RunPickPlaceTrial(0, 40008, ClutterOptions());
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_TRUE(r->record.success) << r->record.failure_reason;
  EXPECT_TRUE(HasEvent(*r,
                       "margins x0.50 (at x1.00: carry_planned: the start configuration is "
                       "not clear under the planning model"));
}

// The Baxter-like package gives no acceleration limits, which the planned
// carry's timing needs: the task is refused before the arm moves (not after
// it has picked the item up).
TEST(PickPlacePlannerTest, ARobotWithoutAccelerationLimitsIsRefusedBeforeItMoves) {
  PickPlaceTrialOptions o;
  o.root_dir = kRoot;
  o.task = "tasks/pick_place_planner.xml";
  o.instance_errors.enabled = false;
  auto r = RunPickPlaceTrial(0, 7, o);  // the default scene: baxter_like
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_FALSE(r->record.success);
  EXPECT_EQ(FailureClass(r->record.failure_reason), "CarryPlanned: invalid_input")
      << r->record.failure_reason;
  EXPECT_NE(r->record.failure_reason.find("max_acceleration_rad_s2"), std::string::npos);
  EXPECT_NE(r->record.failure_reason.find("checked before the start"), std::string::npos);
  EXPECT_TRUE(r->outcome.records.empty()) << "an action ran";
}

// A carry onto the top of the tall blue block, touching it: no configuration
// puts the padded item there clear of the block, so the planner refuses
// before anything moves, and says why.
TEST(PickPlacePlannerTest, AGoalInsideAnObstacleFailsBeforeMovingWithItsReason) {
  const std::string task = ::testing::TempDir() + "/carry_into_block.xml";
  std::ofstream(task) << R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <LoadCalibration/>
      <Perceive attempts="3"/>
      <InspectObject item="red_box" height_m="0.30"/>
      <ComputeGrasp item="red_box" grasp_height_m="0.038" pregrasp_height_m="0.12"/>
      <Approach speed_mps="0.25" descend_speed_mps="0.06"/>
      <Grasp force_N="15" timeout_s="2"/>
      <Lift height_m="0.06"/>
      <CarryPlanned item="red_box" target="blue_block" place_height_m="0.0"/>
      <Place item="red_box" target="blue_block"/>
    </Sequence>
  </BehaviorTree>
</root>)";
  PickPlaceTrialOptions o = ClutterOptions();
  o.task = task;
  auto r = RunPickPlaceTrial(0, 30001, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_FALSE(r->record.success);
  EXPECT_EQ(FailureClass(r->record.failure_reason), "CarryPlanned: no_solution")
      << r->record.failure_reason;
  EXPECT_NE(r->record.failure_reason.find("no configuration reaches the goal clear of collision"),
            std::string::npos)
      << r->record.failure_reason;
}

}  // namespace
}  // namespace autograsp::eval

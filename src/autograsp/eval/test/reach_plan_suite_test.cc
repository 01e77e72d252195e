// eval reach-plan on the shipped nao_like map: every trial of the schema's
// shape, the same seed giving the same trials, the planner's paths joining
// the hand to a grasp the rules matched, the figure written, bad options refused.
#include "autograsp/eval/reach_plan_suite.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "autograsp/robot/robot_package.h"

namespace autograsp::eval {
namespace {

TEST(ReachPlanEval, PlansEveryGraspWithTheFourSetsAndRepeats) {
  auto nao = robot::LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/nao_like");
  ASSERT_TRUE(nao.ok()) << nao.status().ToString();
  const auto& chain = nao->description.manipulator_chain();
  const auto arm = robot::ArmKinematics::Create(nao->model, chain.base, chain.tip).value();
  auto map = planning::LoadReachabilityMapFor(
      std::string(AUTOGRASP_SOURCE_DIR) + "/data/reach/nao_like_arm.reach", arm);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  const std::string dir =
      std::filesystem::temp_directory_path() / ("reach_plan_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ReachPlanEvalOptions o;
  o.grasps = 30;
  o.seed = 77;
  o.figure_dir = dir;
  auto r = RunReachPlanEval(*nao, *map, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_EQ(r->suite, "reach-plan");
  ASSERT_EQ(r->trials.size(), 30u);
  EXPECT_GE(CountSuccesses(r->trials), 25);  // 29 of 30 at this seed
  for (const TrialRecord& t : r->trials) {
    EXPECT_EQ(t.metrics.count("grasp_quality"), 1u) << t.trial;  // a grasp matched every time
    if (!t.success) {
      EXPECT_EQ(t.failure_reason.rfind("plan: set ", 0), 0u) << t.failure_reason;
      continue;
    }
    for (int s = 1; s <= 4; ++s) {
      const std::string k = std::to_string(s);
      ASSERT_EQ(t.timings_ms.count("plan_set" + k), 1u);
      EXPECT_GT(t.metrics.at("nodes_expanded_set" + k)[0], 0);
      EXPECT_GE(t.metrics.at("nodes_evaluated_set" + k)[0],
                t.metrics.at("nodes_expanded_set" + k)[0]);
      EXPECT_EQ(t.metrics.count("obstacle_solved_set" + k), 1u);
    }
    EXPECT_EQ(t.metrics.count("followed_set1"), 1u) << t.trial;
    // Set 2 is the admissible distance-only search: the shortest of the four.
    for (int s : {1, 3, 4})
      EXPECT_GE(t.metrics.at("path_length_set" + std::to_string(s) + "_m")[0] + 1e-9,
                t.metrics.at("path_length_set2_m")[0])
          << t.trial;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/reach_plan.png"));
  // The same seed, the same trials (but for the clock).
  o.figure_dir.clear();
  auto again = RunReachPlanEval(*nao, *map, o);
  ASSERT_TRUE(again.ok());
  for (size_t i = 0; i < r->trials.size(); ++i) {
    EXPECT_EQ(again->trials[i].success, r->trials[i].success);
    EXPECT_EQ(again->trials[i].metrics, r->trials[i].metrics) << i;
  }
  o.grasps = 0;
  EXPECT_FALSE(RunReachPlanEval(*nao, *map, o).ok());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autograsp::eval

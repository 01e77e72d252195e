#include "autograsp/eval/plan_bench.h"

#include <gtest/gtest.h>

#include "autograsp/collision/collision_checker.h"
#include "autograsp/eval/planning_problems.h"
#include "autograsp/planning/configuration_checker.h"

namespace autograsp::eval {
namespace {

const robot::RobotPackage& Panda() {
  static const robot::RobotPackage p =
      robot::LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/panda_like")
          .value();
  return p;
}

TEST(PlanningProblems, EveryFamilyGivesValidStartsAndGoals) {
  PlanningProblemOptions o;
  o.per_family = 2;
  o.seed = 77;
  auto problems = GeneratePlanningProblems(Panda(), o);
  ASSERT_TRUE(problems.ok()) << problems.status().ToString();
  ASSERT_EQ(problems->size(), 2 * PlanningProblemFamilies().size());
  // Valid with the clearance: spheres padded by 5 mm.
  collision::CollisionModelOptions padded;
  padded.padding_m = o.clearance_m;
  auto model = collision::ManipulatorCollisionModel(Panda(), padded).value();
  for (const planning::PlanningProblem& p : *problems) {
    auto checker = collision::CollisionChecker::Create(model, p.obstacles).value();
    auto valid = planning::ArmConfigurationChecker::Create(checker).value();
    EXPECT_TRUE(valid.StateValid(p.start)) << p.family << " " << p.index;
    EXPECT_TRUE(valid.StateValid(p.goal))
        << p.family << " " << p.index << ": " << valid.DescribeInvalid(p.goal);
    EXPECT_GE(p.obstacles.size(), 2u) << p.family;  // the table and the clutter
  }
  // Deterministic: the same seed gives the same file.
  auto again = GeneratePlanningProblems(Panda(), o);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(planning::FormatPlanningProblems(*again).value(),
            planning::FormatPlanningProblems(*problems).value());
  o.families = {"shelfie"};
  auto bad = GeneratePlanningProblems(Panda(), o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("unknown family 'shelfie'"), std::string::npos);
}

TEST(PlanBench, SolvesAndValidatesAndSetsInvalidProblemsApart) {
  PlanningProblemOptions o;
  o.per_family = 1;
  o.seed = 78;
  o.families = {"table_pick", "bookshelf_tall", "cage"};
  auto problems = GeneratePlanningProblems(Panda(), o).value();
  // A fourth problem whose start is inside an obstacle.
  planning::PlanningProblem bad = problems[0];
  bad.index = 9;
  bad.obstacles.push_back(collision::MakeSphere("blocker", Vec3(0, 0, 0.5), 0.3));
  problems.push_back(bad);
  std::vector<std::string> notes;
  PlanBenchOptions o2;
  o2.planners = {"rrtc", "ompl-rrtc", "ompl-rrtc-fcl"};
  auto r =
      RunPlanBench(Panda(), problems, o2, {}, [&](const std::string& n) { notes.push_back(n); });
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 3u);
  EXPECT_EQ((*r)[0].suite, "plan-bench-rrtc");
  EXPECT_EQ((*r)[2].suite, "plan-bench-ompl-rrtc-fcl");
  for (const SuiteReport& report : *r) {
    ASSERT_EQ(report.trials.size(), 3u) << report.suite;
    for (const TrialRecord& t : report.trials) {
      EXPECT_TRUE(t.success) << report.suite << ": " << t.failure_reason;
      EXPECT_EQ(t.timings_ms.count("plan"), 1u);
      EXPECT_GT(t.metrics.at("path_length_rad")[0], 0);
      EXPECT_EQ(t.metrics.at("limit_violations")[0], 0);
      EXPECT_GT(t.metrics.at("trajectory_duration_s")[0], 0);
      EXPECT_LE(t.metrics.at("peak_velocity_ratio")[0], 1 + 1e-9);
    }
    EXPECT_EQ(report.suite_metrics.at("timed").second, 1);
    EXPECT_EQ(report.suite_metrics.at("invalid_problems").second, 1);
  }
  ASSERT_EQ(notes.size(), 3u);  // one per planner
  EXPECT_NE(notes[0].find("start invalid"), std::string::npos) << notes[0];
  PlanBenchOptions unknown;
  unknown.planners = {"prm*"};
  EXPECT_FALSE(RunPlanBench(Panda(), problems, unknown).ok());
}

}  // namespace
}  // namespace autograsp::eval

#include "autograsp/eval/ik_suite.h"

#include <gtest/gtest.h>

namespace autograsp::eval {
namespace {

TEST(IkEval, SolvesReachableTargetsWithinTolerance) {
  auto panda =
      robot::LoadRobotPackage(std::string(AUTOGRASP_SOURCE_DIR) + "/models/robots/panda_like");
  ASSERT_TRUE(panda.ok()) << panda.status().ToString();
  IkEvalOptions o;
  o.samples = 50;
  o.seed = 9;
  auto r = RunIkEval(*panda, o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->trials.size(), 50u);
  EXPECT_GE(CountSuccesses(r->trials), 49);
  for (const TrialRecord& t : r->trials) {
    ASSERT_EQ(t.timings_ms.count("solve"), 1u);
    if (!t.success) continue;
    EXPECT_LE(t.metrics.at("position_error_mm")[0], 0.1);  // IkOptions: 1e-4 m
    EXPECT_LE(t.metrics.at("rotation_error_mrad")[0], 1.0);
  }
  o.samples = 0;
  EXPECT_FALSE(RunIkEval(*panda, o).ok());
}

}  // namespace
}  // namespace autograsp::eval

#include "autograsp/eval/report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace autograsp::eval {
namespace {

SuiteReport Sample() {
  SuiteReport r;
  r.suite = "pick-place";
  r.seed = 5;
  r.metric_units = {{"position_error_mm", "mm"}};
  r.suite_metrics["calibration_rms_px"] = {"px", 0.1};
  for (int i = 0; i < 4; ++i) {
    TrialRecord t;
    t.trial = i;
    t.seed = 6 + i;
    t.success = i != 2;
    t.failure_reason = i == 2 ? "Grasp: failed: grasp missed" : "";
    t.metrics["position_error_mm"] = {1.0 * i, 2.0 * i};
    t.timings_ms["perceive"] = {3.0};
    t.sim_time_s = 17;
    t.wall_time_s = 3;
    r.trials.push_back(t);
  }
  return r;
}

TEST(ReportTest, SummaryHasTheDesignSchema) {
  const auto j = nlohmann::json::parse(SummaryJson(Sample()));
  for (const char* k : {"suite", "seed", "trials", "successes", "success_rate", "wilson95",
                        "metrics", "timings_ms"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["trials"], 4);
  EXPECT_EQ(j["successes"], 3);
  EXPECT_DOUBLE_EQ(j["success_rate"].get<double>(), 0.75);
  EXPECT_LT(j["wilson95"][0].get<double>(), 0.75);
  EXPECT_GT(j["wilson95"][1].get<double>(), 0.75);
  const auto& m = j["metrics"]["position_error_mm"];
  EXPECT_EQ(m["unit"], "mm");
  EXPECT_EQ(m["n"], 8);  // every sample of every trial
  EXPECT_DOUBLE_EQ(m["max"].get<double>(), 6.0);
  for (const char* k : {"mean", "median", "p95", "max", "n"}) EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_EQ(j["metrics"]["calibration_rms_px"]["unit"], "px");
  EXPECT_EQ(j["timings_ms"]["perceive"]["n"], 4);
  EXPECT_FALSE(j["timings_ms"]["perceive"].contains("unit"));
}

TEST(ReportTest, TrialLineHasTheDesignSchema) {
  const auto j = nlohmann::json::parse(TrialToJsonLine(Sample().trials[2]));
  for (const char* k : {"trial", "seed", "success", "failure_reason", "metrics", "timings_ms",
                        "sim_time_s", "wall_time_s"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_EQ(j["failure_reason"], "Grasp: failed: grasp missed");
  EXPECT_EQ(j["metrics"]["position_error_mm"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["timings_ms"]["perceive"].get<double>(), 3.0);  // one sample: a number
}

TEST(ReportTest, WritesBothFilesAndNoTemporaries) {
  const std::string dir = ::testing::TempDir() + "/report_test_out";
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(WriteSuiteReport(dir, Sample()).ok());
  std::ifstream lines(dir + "/trials.jsonl");
  int n = 0;
  for (std::string l; std::getline(lines, l);) {
    EXPECT_NO_THROW(nlohmann::json::parse(l));
    ++n;
  }
  EXPECT_EQ(n, 4);
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json.tmp"));
  // A directory that cannot be created is an error, not a crash.
  const Status bad = WriteSuiteReport("/proc/no/such/dir", Sample());
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("/proc/no/such/dir"), std::string::npos);
}

}  // namespace
}  // namespace autograsp::eval

namespace autograsp::eval {
namespace {

TEST(FailureClass, GroupsReasonsByWhatFailed) {
  EXPECT_EQ(FailureClass(""), "");
  EXPECT_EQ(FailureClass("InspectObject: timeout: no view of the item in 4.0 s"),
            "InspectObject: timeout");
  EXPECT_EQ(FailureClass("MoveToPregrasp: limit_exceeded: joint r_e1 at 2.1"),
            "MoveToPregrasp: limit_exceeded");
  EXPECT_EQ(FailureClass("limits: joint_velocity at r_w2: 4.5 > 4.2 (first at t = 3.1 s)"),
            "limits: joint_velocity");
  EXPECT_EQ(FailureClass("scoring: the item box is not resting on the target pad (centre "
                         "12.5 mm from its centre)"),
            "scoring: the item box is not resting on the target pad");
  EXPECT_EQ(FailureClass("scoring: the robot touched the obstacle block (first with hand at t = "
                         "12.30 s, in CarryOver)"),
            "scoring: the robot touched the obstacle block");
  EXPECT_EQ(FailureClass("missed: best score 0.586 < 0.650 (at the mug)"), "missed");
  EXPECT_EQ(FailureClass("false detection 3.1 cm from the mug: score 0.70"),
            "false detection # cm from the mug");
  EXPECT_EQ(FailureClass("calibration: not_found: board seen in 3 of 24 views"),
            "calibration: not_found");
}

TEST(SummaryJson, CountsFailuresByReason) {
  SuiteReport r = Sample();
  TrialRecord t = r.trials[2];
  t.trial = 4;
  t.failure_reason = "Grasp: failed: slipped";
  r.trials.push_back(t);
  t.trial = 5;
  t.failure_reason = "limits: contact_force at r_gripper on table: 300 > 200 (first at t = 1 s)";
  r.trials.push_back(t);
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(r));
  ASSERT_TRUE(j.contains("failures_by_reason"));
  EXPECT_EQ(j["failures_by_reason"]["Grasp: failed"], 2);
  EXPECT_EQ(j["failures_by_reason"]["limits: contact_force"], 1);
  EXPECT_EQ(j["failures_by_reason"].size(), 2u);
}

}  // namespace
}  // namespace autograsp::eval

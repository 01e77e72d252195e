// Fault sweeps (`autograsp sweep pick-place`): options are checked by name,
// and a tiny sweep writes its JSON, plot and one report per value.
#include "autograsp/eval/fault_sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

namespace ev = autograsp::eval;

namespace {

ev::SweepOptions Base(const std::string& out) {
  ev::SweepOptions o;
  o.parameter = "noise";
  o.values = {0, 8};
  o.suite.trials = 1;
  o.suite.seed = 61;
  o.suite.out_dir = out;
  return o;
}

TEST(FaultSweep, OptionsAreCheckedByName) {
  ev::SweepOptions o = Base("/tmp/unused");
  EXPECT_TRUE(o.Check().ok()) << o.Check().ToString();
  o.parameter = "gremlins";
  autograsp::Status s = o.Check();
  EXPECT_NE(s.message().find("unknown fault 'gremlins'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("drop-frames"), std::string::npos) << "lists the known faults";
  o = Base("/tmp/unused");
  o.parameter = "drop-frames";
  o.values = {0, 1.5};
  s = o.Check();
  EXPECT_NE(s.message().find("1.5 is outside drop-frames's range"), std::string::npos)
      << s.message();
  o.values = {};
  EXPECT_FALSE(o.Check().ok());
  o = Base("/tmp/unused");
  o.parameter = "mass-scale";
  o.values = {1};
  o.suite.trial.instance_errors.enabled = false;
  EXPECT_NE(o.Check().message().find("--instance-errors on"), std::string::npos);
  // Every parameter's setter changes the suite's options.
  for (const ev::SweepParameter& p : ev::PickPlaceSweepParameters()) {
    ev::PickPlaceSuiteOptions a, b;
    p.apply(p.min, &a);
    p.apply(p.max, &b);
    EXPECT_NE(a.trial.pixel_noise_sigma + a.trial.frame_drop_probability +
                  a.trial.streams.encoders.lag_s + a.trial.streams.hands.drop_probability +
                  a.trial.faults.extra_mount_error_m + a.trial.faults.encoder_noise_rad +
                  a.trial.faults.joint_friction_Nm + a.trial.faults.push_impulse_Ns +
                  a.trial.faults.image_latency_s + a.trial.faults.dead_hand_actuator +
                  a.trial.instance_errors.mass_scale_max +
                  a.trial.instance_errors.friction_scale_max,
              b.trial.pixel_noise_sigma + b.trial.frame_drop_probability +
                  b.trial.streams.encoders.lag_s + b.trial.streams.hands.drop_probability +
                  b.trial.faults.extra_mount_error_m + b.trial.faults.encoder_noise_rad +
                  b.trial.faults.joint_friction_Nm + b.trial.faults.push_impulse_Ns +
                  b.trial.faults.image_latency_s + b.trial.faults.dead_hand_actuator +
                  b.trial.instance_errors.mass_scale_max +
                  b.trial.instance_errors.friction_scale_max)
        << p.name;
  }
}

TEST(FaultSweep, TinySweepWritesItsFiles) {
  const std::string out =
      ::testing::TempDir() + "/fault_sweep_test_" + std::to_string(::getpid());
  std::filesystem::remove_all(out);
  auto r = ev::RunSweep(Base(out));
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->size(), 2u);
  std::ifstream in(out + "/sweep.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["parameter"], "noise");
  ASSERT_EQ(j["points"].size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const nlohmann::json& p = j["points"][k];
    EXPECT_EQ(p["value"], (*r)[k].value);
    EXPECT_EQ(p["trials"], 1);
    EXPECT_EQ(p["successes"], (*r)[k].successes);
    EXPECT_TRUE(p.contains("failures_by_reason"));
  }
  EXPECT_TRUE(std::filesystem::exists(out + "/noise=0/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/noise=8/trials.jsonl"));
  const cv::Mat png = cv::imread(out + "/sweep.png");
  EXPECT_FALSE(png.empty());
  std::filesystem::remove_all(out);
}

}  // namespace

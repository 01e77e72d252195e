// The nao_like head pair calibrated by the robot itself (neck in its calibration pose,
// chessboard views) against the sim's cameras, and eval nao-detect's trials: the mug found
// from Nao's own cameras in B near its true place, then tracked while the head turns.
#include "autograsp/eval/nao_detect.h"

#include <gtest/gtest.h>

#include <cmath>

namespace autograsp::eval {
namespace {

const std::string kRoot = AUTOGRASP_SOURCE_DIR;

TEST(RobotHeadCalibration, NaoPairFromItsOwnViewsWithInstanceErrors) {
  RobotHeadCalibrationOptions o;
  o.root_dir = kRoot;
  o.seed = 5;
  o.num_views = 14;
  Result<HeadCalibrationResult> r = CalibrateRobotHead(o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  EXPECT_GE(r->calibration.num_views, 12);
  EXPECT_LT(r->calibration.rms_px, 0.3);
  // Each camera's mount error (3 mm, 0.5 deg per axis) changes X_LR; the
  // calibration measures the instance's, not the drawing's.
  EXPECT_LT(r->translation_error_mm, 0.5);
  EXPECT_LT(r->rotation_error_deg, 0.1);
  EXPECT_LT(r->focal_error_px, 2.0);
  EXPECT_NEAR(r->calibration.t_21_m.norm(), 0.06, 0.012);
}

TEST(RobotHeadCalibration, UnknownNeckPoseIsNamed) {
  RobotHeadCalibrationOptions o;
  o.root_dir = kRoot;
  o.neck_pose = "stargazing";
  o.num_views = 8;
  Result<HeadCalibrationResult> r = CalibrateRobotHead(o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("stargazing"), std::string::npos) << r.status().message();
}

TEST(NaoDetect, FindsTheMugInBaseFrameAndTracksIt) {
  NaoDetectOptions o;
  o.root_dir = kRoot;
  o.trials = 2;
  o.seed = 77;
  o.track_frames = 3;
  o.head_calibration.num_views = 14;
  Result<SuiteReport> r = RunNaoDetect(o);
  ASSERT_TRUE(r.ok()) << r.status().ToString();
  ASSERT_EQ(r->trials.size(), 2u);
  for (const TrialRecord& t : r->trials) {
    EXPECT_TRUE(t.success) << t.failure_reason;
    ASSERT_TRUE(t.metrics.count("position_error_mm")) << t.failure_reason;
    EXPECT_LT(t.metrics.at("position_error_mm")[0], 12.0);
    EXPECT_EQ(t.metrics.at("in_view")[0], 1.0);
    ASSERT_TRUE(t.metrics.count("tracked_frames"));
    EXPECT_EQ(t.metrics.at("tracked_frames")[0], 3.0);
    ASSERT_TRUE(t.metrics.count("track_position_error_mm"));
    EXPECT_LT(t.metrics.at("track_position_error_mm")[0], 15.0);
    EXPECT_TRUE(t.timings_ms.count("detection"));
  }
}

TEST(NaoDetect, OptionsAreChecked) {
  NaoDetectOptions o;
  EXPECT_TRUE(o.Check().ok());
  o.trials = 0;
  EXPECT_FALSE(o.Check().ok());
  o = NaoDetectOptions();
  o.track_yaw_step_rad = 0.5;
  EXPECT_FALSE(o.Check().ok());
  o = NaoDetectOptions();
  o.handle_hidden_within_deg = 200;
  EXPECT_FALSE(o.Check().ok());
  EXPECT_NEAR(AngleDistance(3.0, -3.0), 2 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(AngleDistance(0.1, 0.3), 0.2, 1e-12);
}

}  // namespace
}  // namespace autograsp::eval

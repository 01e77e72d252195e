// The mug-track suite (paper 000, Sec. III-C): a rendered sequence with a
// sliding, turning mug that is then taken away, scored against the truth.
#include "autograsp/eval/mug_track.h"

#include <gtest/gtest.h>

#include <string>

namespace ag = autograsp;
namespace ev = autograsp::eval;

namespace {

double Metric(const ev::TrialRecord& t, const std::string& name) {
  const auto it = t.metrics.find(name);
  if (it == t.metrics.end() || it->second.empty()) {
    ADD_FAILURE() << "no metric " << name;
    return -1;
  }
  return it->second.front();
}

TEST(MugTrack, LocksTracksAndGivesUpAsTheStateMachineSays) {
  ev::MugTrackOptions o;
  o.seed = 3;
  o.sequences = 1;
  o.frames = 10;
  o.absent_frames = 16;
  o.scene.occlusion_probability = 0;
  auto a = ev::RunMugTrack(o);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  ASSERT_EQ(a->trials.size(), 1u);
  const ev::TrialRecord& t = a->trials[0];
  EXPECT_TRUE(t.success) << t.failure_reason;
  // 100 patches at 25 a frame: the refinement runs in the 4th frame (index 3).
  EXPECT_EQ(Metric(t, "frames_to_lock"), 3);
  EXPECT_EQ(Metric(t, "on_target_fraction"), 1.0);
  EXPECT_EQ(Metric(t, "losses"), 0);
  // Without the mug every score is below 0.5: the 15th bad frame gives up.
  EXPECT_EQ(Metric(t, "give_up_frames"), 15);
  EXPECT_EQ(Metric(t, "false_locks_absent"), 0);
  ASSERT_EQ(t.metrics.at("track_error_mm").size(), 7u) << "frames 3-9 tracked";
  for (double e : t.metrics.at("track_error_mm")) EXPECT_LT(e, 10);
  for (const char* stage : {"cns_image", "detect_update", "track_update"}) {
    EXPECT_TRUE(t.timings_ms.count(stage)) << stage;
  }
  const std::string summary = ev::SummaryJson(*a);
  EXPECT_NE(summary.find("\"suite\": \"mug-track\""), std::string::npos) << summary;
}

TEST(MugTrack, RejectsBadOptionsNamingTheField) {
  ev::MugTrackOptions o;
  o.sequences = 0;
  auto r = ev::RunMugTrack(o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ag::StatusCode::kInvalidInput);
  EXPECT_NE(r.status().message().find("sequences"), std::string::npos);
  o = ev::MugTrackOptions();
  o.period_frames = 1;
  EXPECT_NE(ev::RunMugTrack(o).status().message().find("period_frames"), std::string::npos);
  o = ev::MugTrackOptions();
  o.tracker.lost_frames = 0;
  EXPECT_FALSE(ev::RunMugTrack(o).ok());
  o = ev::MugTrackOptions();
  o.peak_speed_mm_per_frame = std::nan("");
  EXPECT_FALSE(ev::RunMugTrack(o).ok());
}

}  // namespace

// The stereo contour detector on rendered cluttered tables (paper 000, Sec.
// III-C, V-A): global search, detect/track switching, the PR curve and the
// mug-detect report.
#include "autograsp/eval/mug_detect.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "autograsp/eval/head_calibration.h"
#include "autograsp/perception/contour/cns_image.h"
#include "autograsp/perception/contour/cns_tracker.h"
#include "autograsp/perception/contour/mesh_model.h"
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

namespace ag = autograsp;
namespace ev = autograsp::eval;
namespace pc = autograsp::perception;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const pc::CnsObjectModel& Model() {
  static const pc::CnsObjectModel m = [] {
    auto mesh = pc::LoadObjMesh(std::string(AUTOGRASP_SOURCE_DIR) + "/models/objects/mug.obj");
    if (!mesh.ok()) throw std::runtime_error(mesh.status().ToString());
    return pc::CnsObjectModel::Build(std::move(mesh).value(), "handle").value();
  }();
  return m;
}

std::unique_ptr<ag::sim::scenarios::MugClutterScene> World(double mug_probability) {
  ag::sim::scenarios::ClutterSceneOptions o;
  o.mug_probability = mug_probability;
  o.occlusion_probability = 0;
  auto w = ag::sim::scenarios::MugClutterScene::Create(o);
  if (!w.ok()) throw std::runtime_error(w.status().ToString());
  return std::move(w).value();
}

// The head's stereo rig as calibrated from rendered chessboards (the file the evals use).
const pc::StereoRig& Rig() {
  static const pc::StereoRig rig =
      ev::LoadHeadRig(AUTOGRASP_SOURCE_DIR, "data/calibration/stereo_mug_head.yml").value();
  return rig;
}

// Centre of the mug's symmetric part (on its axis), frame O, m.
const ag::Vec3 kCentre_O(0, 0, 0.0475);

TEST(PrecisionRecallCurve, KnownAnswer) {
  // Sorted by score: TP, FP (mug elsewhere), FP (no mug), TP; one mug never found.
  const std::vector<double> scores = {0.6, 0.9, 0.7, 0.8, -kInf};
  const std::vector<bool> has_mug = {true, true, false, true, true};
  const std::vector<bool> correct = {true, true, false, false, false};
  double ap = 0;
  auto curve = ev::PrecisionRecallCurve(scores, has_mug, correct, &ap);
  ASSERT_TRUE(curve.ok());
  ASSERT_EQ(curve->size(), 4u);
  EXPECT_DOUBLE_EQ((*curve)[0].precision, 1.0);
  EXPECT_DOUBLE_EQ((*curve)[0].recall, 0.25);
  EXPECT_DOUBLE_EQ((*curve)[1].precision, 0.5);
  EXPECT_DOUBLE_EQ((*curve)[2].precision, 1.0 / 3);
  EXPECT_DOUBLE_EQ((*curve)[3].precision, 0.5);
  EXPECT_DOUBLE_EQ((*curve)[3].recall, 0.5);
  // Interpolated: 0.25 * 1 + 0.25 * 0.5.
  EXPECT_DOUBLE_EQ(ap, 0.375);
  EXPECT_FALSE(ev::PrecisionRecallCurve({0.5}, {true, false}, {true}, &ap).ok());
}

TEST(GlobalSearch, FindsTheMugOnAClutteredTable) {
  auto world = World(1.0);
  int found = 0;
  for (uint64_t seed : {3u, 5u, 8u}) {
    auto pair = world->Render(seed);
    ASSERT_TRUE(pair.ok()) << pair.status().ToString();
    ASSERT_TRUE(pair->has_mug);
    const auto l = pc::ComputeCnsImageFromRgb(pair->left).value();
    const auto r = pc::ComputeCnsImageFromRgb(pair->right).value();
    auto result = pc::GlobalSearch(Model(), Rig(), l, r, world->nominal_up_L());
    ASSERT_TRUE(result.ok()) << result.status().ToString();
    const double err = (result->best.X_LO * kCentre_O - pair->X_LO * kCentre_O).norm();
    const double axis_deg =
        std::acos(std::clamp(result->best.X_LO.linear().col(2).dot(pair->X_LO.linear().col(2)),
                             -1.0, 1.0)) *
        180 / M_PI;
    if (err < 0.01 && axis_deg < 5 && result->best.score >= 0.65) ++found;
    EXPECT_GT(result->patches, 0);
    EXPECT_LE(result->candidates.size(), 2u);
  }
  EXPECT_GE(found, 2) << "the mug found (1 cm, 5 deg, score 0.65) in fewer than 2 of 3 scenes";
}

TEST(GlobalSearch, ScoresBelowTheThresholdWithoutAMug) {
  auto world = World(0.0);
  for (uint64_t seed : {4u, 9u}) {
    auto pair = world->Render(seed);
    ASSERT_TRUE(pair.ok()) << pair.status().ToString();
    ASSERT_FALSE(pair->has_mug);
    const auto l = pc::ComputeCnsImageFromRgb(pair->left).value();
    const auto r = pc::ComputeCnsImageFromRgb(pair->right).value();
    auto result = pc::GlobalSearch(Model(), Rig(), l, r, world->nominal_up_L());
    if (!result.ok()) {
      EXPECT_EQ(result.status().code(), ag::StatusCode::kNotFound);
      continue;
    }
    EXPECT_LT(result->best.score, 0.65) << "seed " << seed;
  }
}

TEST(CnsTracker, DetectsTracksAndGivesUpAfterFifteenBadFrames) {
  auto world = World(1.0);
  auto first = world->Render(5);
  ASSERT_TRUE(first.ok());
  pc::CnsTrackerOptions o;
  o.patches_per_frame = 40;  // the detection spread over 3 frames (100 patches)
  auto tracker = pc::CnsTracker::Create(&Model(), Rig(), o);
  ASSERT_TRUE(tracker.ok()) << tracker.status().ToString();
  const ag::Pose X_WO0 = first->X_WO;
  int frame = 0, tracked_from = -1;
  // The mug slides 2 mm a frame along the table's x axis.
  for (; frame < 12; ++frame) {
    const ag::Pose X_WO = ag::Translation(ag::Vec3(0.002 * frame, 0, 0)) * X_WO0;
    auto pair = world->RenderFrame(X_WO, 100 + frame);
    ASSERT_TRUE(pair.ok()) << pair.status().ToString();
    const auto l = pc::ComputeCnsImageFromRgb(pair->left).value();
    const auto r = pc::ComputeCnsImageFromRgb(pair->right).value();
    auto u = tracker->Update(l, r, world->nominal_up_L());
    ASSERT_TRUE(u.ok()) << u.status().ToString();
    if (frame < 2) {
      EXPECT_EQ(u->mode, pc::TrackerMode::kDetecting) << "frame " << frame;
      EXPECT_FALSE(u->has_pose);
    }
    if (u->mode == pc::TrackerMode::kTracking) {
      if (tracked_from < 0) {
        tracked_from = frame;
        EXPECT_TRUE(u->switched);
        EXPECT_GE(u->score, 0.65);
      }
      ASSERT_TRUE(u->has_pose);
      const double err = (u->X_LO * kCentre_O - pair->X_LO * kCentre_O).norm();
      EXPECT_LT(err, 0.006) << "frame " << frame;
    }
  }
  EXPECT_EQ(tracked_from, 2) << "the spread detection ends in its third frame";
  // The mug is taken away: 14 bad frames keep tracking, the 15th gives up.
  for (int k = 1; k <= 15; ++k, ++frame) {
    auto pair = world->RenderFrame(std::nullopt, 100 + frame);
    ASSERT_TRUE(pair.ok());
    const auto l = pc::ComputeCnsImageFromRgb(pair->left).value();
    const auto r = pc::ComputeCnsImageFromRgb(pair->right).value();
    auto u = tracker->Update(l, r, world->nominal_up_L());
    ASSERT_TRUE(u.ok()) << u.status().ToString();
    EXPECT_LT(u->score, 0.5) << "bad frame " << k;
    if (k < 15) {
      EXPECT_EQ(u->mode, pc::TrackerMode::kTracking) << "bad frame " << k;
      EXPECT_EQ(u->bad_frames, k);
    } else {
      EXPECT_EQ(u->mode, pc::TrackerMode::kDetecting);
      EXPECT_TRUE(u->switched);
      EXPECT_FALSE(u->has_pose);
    }
  }
}

TEST(MugDetect, WritesTheCurveAndTheSchemaAndRepeatsWithTheSeed) {
  ev::MugDetectOptions o;
  o.images = 3;
  o.seed = 21;
  auto a = ev::RunMugDetect(o);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  auto b = ev::RunMugDetect(o);
  ASSERT_TRUE(b.ok());
  // The same seed gives the same result (timings aside).
  const auto results = [](const ev::MugDetectResult& r) {
    const std::string s = ev::SummaryJson(r.report);
    return s.substr(0, s.find("\"timings_ms\""));
  };
  EXPECT_EQ(results(*a), results(*b));
  EXPECT_EQ(a->average_precision, b->average_precision);
  const std::string dir = ::testing::TempDir() + "/mug_detect_test_" + std::to_string(::getpid());
  ASSERT_TRUE(ev::WriteMugDetect(dir, *a).ok());
  for (const char* f : {"pr_curve.csv", "pr_curve.png", "summary.json", "trials.jsonl"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  }
  const std::string summary = ev::SummaryJson(a->report);
  for (const char* key : {"\"precision_at_0_62\"", "\"recall_at_0_62\"", "\"precision_at_0_65\"",
                          "\"recall_at_0_65\"", "\"average_precision\"", "\"cns_image\"",
                          "\"global_search\"", "\"rasterize_per_pose\"", "\"refine\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  }
  o.images = 0;
  EXPECT_FALSE(ev::RunMugDetect(o).ok());
  o.images = 1;
  o.scene.pixel_noise_sigma = -1;
  EXPECT_FALSE(ev::RunMugDetect(o).ok());
}

}  // namespace

// Paper 000 Sec. III-C: the detect/track state machine on rendered stereo sequences.
#include "autograsp/eval/mug_track.h"

#include <cmath>
#include <optional>

#include "autograsp/common/format.h"
#include "autograsp/common/rng.h"
#include "autograsp/common/timer.h"
#include "autograsp/eval/head_calibration.h"
#include "autograsp/eval/mug_detect.h"
#include "autograsp/perception/contour/cns_image.h"

namespace autograsp::eval {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The mug at frame f of a sequence: slid along d by A sin(2 pi f / period)
// (world frame, on the table) and turned about its own axis through c_O.
Pose MugAt(const Pose& X_WO0, const Vec3& d, double amplitude_m, int period, double turn_rad,
           const Vec3& c_O, int f) {
  const double s = amplitude_m * std::sin(2 * M_PI * f / period);
  return Translation(d * s) * X_WO0 * Translation(c_O) * Pose(RotZ(turn_rad * f)) *
         Translation(-c_O);
}

}  // namespace

perception::CnsTrackerOptions MugTrackOptions::DefaultTracker() {
  perception::CnsTrackerOptions o;
  o.patches_per_frame = 25;
  return o;
}

Status MugTrackOptions::Check() const {
  if (sequences < 1 || sequences > 10000) {
    return InvalidInput("MugTrackOptions.sequences must be in [1, 10000], got " +
                        std::to_string(sequences));
  }
  if (frames < 1 || frames > 100000) {
    return InvalidInput("MugTrackOptions.frames must be in [1, 100000], got " +
                        std::to_string(frames));
  }
  if (absent_frames < 0 || absent_frames > 100000) {
    return InvalidInput("MugTrackOptions.absent_frames must be in [0, 100000], got " +
                        std::to_string(absent_frames));
  }
  if (!(peak_speed_mm_per_frame >= 0 && peak_speed_mm_per_frame <= 50)) {
    return InvalidInput("MugTrackOptions.peak_speed_mm_per_frame must be in [0, 50] mm/frame");
  }
  if (period_frames < 2) {
    return InvalidInput("MugTrackOptions.period_frames must be >= 2, got " +
                        std::to_string(period_frames));
  }
  if (!(max_turn_deg_per_frame >= 0 && max_turn_deg_per_frame <= 30)) {
    return InvalidInput("MugTrackOptions.max_turn_deg_per_frame must be in [0, 30] deg/frame");
  }
  if (!(on_target_distance_m > 0) || !std::isfinite(on_target_distance_m)) {
    return InvalidInput("MugTrackOptions.on_target_distance_m must be a positive distance, m");
  }
  AG_RETURN_IF_ERROR(scene.Check());
  AG_RETURN_IF_ERROR(shard.Check("MugTrackOptions.shard"));
  return tracker.Check();
}

Result<SuiteReport> RunMugTrack(const MugTrackOptions& options, const MugTrackProgress& progress) {
  AG_RETURN_IF_ERROR(options.Check());
  auto model = LoadDetectorModel(options.root_dir, options.mesh, options.asymmetric_label);
  if (!model.ok()) return model.status();
  sim::scenarios::ClutterSceneOptions scene_options = options.scene;
  scene_options.root_dir = options.root_dir;
  scene_options.mug_probability = 1;
  auto created = sim::scenarios::MugClutterScene::Create(scene_options);
  if (!created.ok()) return created.status();
  sim::scenarios::MugClutterScene* world = created->get();
  Result<perception::StereoRig> rig = LoadHeadRig(options.root_dir, options.calibration);
  if (!rig.ok()) return rig.status();
  const Vec3 c_O(0, 0, 0.5 * options.scene.mug_height_m);
  const double amplitude_m =
      options.peak_speed_mm_per_frame / 1000 * options.period_frames / (2 * M_PI);
  const int lost_frames = options.tracker.lost_frames;

  SuiteReport report;
  report.suite = "mug-track";
  report.seed = options.seed;
  report.metric_units = {{"frames_to_lock", "frames"},
                         {"on_target_fraction", "fraction"},
                         {"track_error_mm", "mm"},
                         {"losses", "count"},
                         {"off_target_frames", "frames"},
                         {"give_up_frames", "frames"},
                         {"false_locks_absent", "count"},
                         {"track_score", "response"},
                         {"turn_deg_per_frame", "deg/frame"},
                         {"absent_track_score", "response"},
                         {"occluded", "bool"}};
  report.shard = options.shard;
  report.suite_trials = options.sequences;
  Rng suite_rng(options.seed);
  int done = 0;
  for (int i = 0; i < options.sequences; ++i) {
    WallTimer wall;
    const uint64_t seed = suite_rng.NextSeed();
    if (!options.shard.Contains(i)) continue;
    Rng rng(seed);
    auto first = world->Render(seed);
    if (!first.ok()) return first.status();
    if (!first->has_mug)
      return Internal("RunMugTrack: the scene of seed " + std::to_string(seed) +
                      " has no mug although mug_probability is 1");
    const Pose X_WO0 = first->X_WO;
    const double heading = rng.Uniform(0, 2 * M_PI);
    const Vec3 d(std::cos(heading), std::sin(heading), 0);
    const double turn_deg =
        rng.Uniform(-options.max_turn_deg_per_frame, options.max_turn_deg_per_frame);
    auto tracker = perception::CnsTracker::Create(&*model, *rig, options.tracker);
    if (!tracker.ok()) return tracker.status();
    TrialRecord t;
    t.trial = i;
    t.seed = seed;
    int lock = -1, on_target = 0, after_lock = 0, losses = 0, off_target = 0, give_up = -1,
        false_locks = 0;
    bool tracking_at_removal = false;
    for (int f = 0; f < options.frames + options.absent_frames; ++f) {
      const bool present = f < options.frames;
      std::optional<Pose> X_WO;
      if (present) {
        X_WO = MugAt(X_WO0, d, amplitude_m, options.period_frames, turn_deg * kDeg, c_O, f);
      }
      auto pair = world->RenderFrame(X_WO, rng.NextSeed());
      if (!pair.ok()) return pair.status();
      WallTimer cns_timer;
      auto cns_l = perception::ComputeCnsImageFromRgb(pair->left);
      if (!cns_l.ok()) return cns_l.status();
      auto cns_r = perception::ComputeCnsImageFromRgb(pair->right);
      if (!cns_r.ok()) return cns_r.status();
      t.timings_ms["cns_image"].push_back(0.5 * cns_timer.ElapsedMs());
      if (f == options.frames)
        tracking_at_removal = tracker->mode() == perception::TrackerMode::kTracking;
      const bool was_tracking = tracker->mode() == perception::TrackerMode::kTracking;
      auto u = tracker->Update(*cns_l, *cns_r, world->nominal_up_L());
      if (!u.ok()) return u.status();
      t.timings_ms[was_tracking ? "track_update" : "detect_update"].push_back(u->elapsed_ms);
      const bool tracking = u->mode == perception::TrackerMode::kTracking;
      // ---- Scoring (truth from here on).
      if (present) {
        if (tracking) {
          if (lock < 0) lock = f;
          const double err = (u->X_LO * c_O - pair->X_LO * c_O).norm();
          t.metrics["track_error_mm"].push_back(err * 1000);
          t.metrics["track_score"].push_back(u->score);
          on_target += err <= options.on_target_distance_m ? 1 : 0;
          off_target += err > 2 * options.on_target_distance_m ? 1 : 0;
        }
        after_lock += lock >= 0 ? 1 : 0;
        losses += (u->switched && !tracking) ? 1 : 0;
      } else {
        if (give_up < 0 && !tracking) give_up = f - options.frames + 1;
        if (tracking) {
          t.metrics["absent_track_score"].push_back(u->score);
        }
        false_locks += (u->switched && tracking) ? 1 : 0;
      }
    }
    const double on_target_fraction =
        after_lock > 0 ? static_cast<double>(on_target) / after_lock : 0;
    t.metrics["frames_to_lock"] = {static_cast<double>(lock >= 0 ? lock : options.frames)};
    // Tracking quality only where there was tracking (detection misses are
    // frames_to_lock == frames).
    if (lock >= 0) t.metrics["on_target_fraction"] = {on_target_fraction};
    t.metrics["losses"] = {static_cast<double>(losses)};
    t.metrics["off_target_frames"] = {static_cast<double>(off_target)};
    t.metrics["turn_deg_per_frame"] = {turn_deg};
    t.metrics["occluded"] = {first->occluded ? 1.0 : 0.0};
    if (options.absent_frames > 0) {
      t.metrics["false_locks_absent"] = {static_cast<double>(false_locks)};
      if (tracking_at_removal) {
        t.metrics["give_up_frames"] = {
            static_cast<double>(give_up > 0 ? give_up : options.absent_frames + 1)};
      }
    }
    const bool gave_up = !tracking_at_removal || give_up > 0 || options.absent_frames == 0;
    t.success = lock >= 0 && on_target_fraction >= 0.9 && gave_up && false_locks == 0;
    if (lock < 0) {
      t.failure_reason = "never locked in " + std::to_string(options.frames) + " frames";
    } else if (on_target_fraction < 0.9) {
      t.failure_reason = "on target in " + FormatFixed(on_target_fraction, 2) +
                         " of the frames after the lock (" + std::to_string(losses) + " losses, " +
                         std::to_string(off_target) + " frames off target)";
    } else if (!gave_up) {
      t.failure_reason = "still tracking " + std::to_string(options.absent_frames) +
                         " frames after the mug was taken away (lost_frames " +
                         std::to_string(lost_frames) + ")";
    } else if (false_locks > 0) {
      t.failure_reason =
          "locked on clutter " + std::to_string(false_locks) + " time(s) while the mug was away";
    }
    t.wall_time_s = wall.ElapsedMs() / 1000;
    report.trials.push_back(std::move(t));
    if (progress) progress(++done, options.shard.Size(options.sequences));
  }
  return report;
}

}  // namespace autograsp::eval

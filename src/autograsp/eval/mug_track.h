#pragma once
/// Tracking of the mug through rendered stereo sequences (paper 000, end of
/// Sec. III-C: detect with the global search, spread over frames; track with
/// the local search from a detection scoring 0.62 (the paper: 0.65); give up after 15 frames below
/// 0.5). The paper shows tracking in its video only; this suite measures it.
///
/// One trial is one sequence in one MugClutterScene (mug_clutter_scene.h,
/// always with the mug): for `frames` frames the mug slides back and forth
/// on the table along a random direction, A sin(2 pi t / period) with peak
/// speed peak_speed_mm_per_frame, while turning about its axis at a random
/// rate up to max_turn_deg_per_frame; then it is taken away for
/// absent_frames frames. Every frame has new pixel noise. The tracker
/// (perception/cns_tracker.h) gets the CNS images, the rig and "up" only;
/// the truth is used only to score.
///
/// Metrics per sequence: frames_to_lock (the first frame in tracking mode,
/// counted from 0; `frames` if never), on_target_fraction (sequences that
/// locked: of the frames with the mug from the lock on, those tracking with
/// the centre within on_target_distance_m), track_error_mm (centre error,
/// every tracking frame with the mug), track_score, losses (tracking ->
/// detection switches with the mug there), off_target_frames (tracking
/// frames more than 2 x on_target_distance_m off), give_up_frames
/// (sequences tracking when the mug is taken away: frames until the tracker
/// is back in detection; absent_frames + 1 if never), false_locks_absent
/// (switches to tracking while the mug is away: clutter locked),
/// absent_track_score (scores of tracking frames while the mug is away).
/// A sequence succeeds if it locks, is on target in >= 90 % of the frames
/// from the lock on, gives up while the mug is away and locks nothing then.
#include <cstdint>
#include <functional>
#include <string>

#include "autograsp/common/data_root.h"
#include "autograsp/common/status.h"
#include "autograsp/eval/report.h"
#include "autograsp/perception/contour/cns_tracker.h"
#include "autograsp/sim/scenarios/mug_clutter_scene.h"

namespace autograsp::eval {

/// Choices for RunMugTrack.
struct MugTrackOptions {
  uint64_t seed = 1;                            ///< all random choices
  int sequences = 10;                           ///< trials, in [1, 10000]
  int frames = 60;                              ///< frames with the mug, in [1, 100000]
  int absent_frames = 20;                       ///< frames after it is taken away, in [0, 100000]
  double peak_speed_mm_per_frame = 4;           ///< of the sliding motion, mm / frame, [0, 50]
  int period_frames = 40;                       ///< of the sliding motion, frames, >= 2
  double max_turn_deg_per_frame = 2;            ///< about the mug's axis, deg / frame, [0, 30]
  double on_target_distance_m = 0.01;           ///< m, > 0
  std::string root_dir = DataRoot();            ///< relative paths start here
  std::string mesh = "models/objects/mug.obj";  ///< the tracker's model
  /// The head's stereo calibration (intrinsics, X_LR), made from rendered
  /// chessboards by `autograsp calibrate stereo-head` (head_calibration.h).
  std::string calibration = "data/calibration/stereo_mug_head.yml";
  std::string asymmetric_label = "handle";  ///< removed for the symmetric model
  /// The scenes (mug_probability is forced to 1, root_dir replaced).
  sim::scenarios::ClutterSceneOptions scene;
  /// The tracker under test; the detection spread over 4 frames by default
  /// (the paper: one or two of the 100 patches a frame).
  perception::CnsTrackerOptions tracker = DefaultTracker();
  static perception::CnsTrackerOptions DefaultTracker();
  /// InvalidInput naming the field if one is out of range.
  /// The trials of this process (shard.h); every trial keeps its unsharded seed.
  Shard shard;
  Status Check() const;
};

/// Per-sequence progress: (done, total).
using MugTrackProgress = std::function<void(int, int)>;

/// Runs the suite ("mug-track": one trial per sequence). Errors: InvalidInput
/// for bad options; those of the scene and mesh loading; SensorFailure if
/// rendering fails.
Result<SuiteReport> RunMugTrack(const MugTrackOptions& options,
                                const MugTrackProgress& progress = {});

}  // namespace autograsp::eval

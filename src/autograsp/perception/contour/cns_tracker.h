#pragma once
/// Detection and tracking of one object in a stream of stereo pairs (paper
/// 000 "Grab a Mug", end of Sec. III-C): in detection mode the global search
/// (cns_global_search.h) runs, optionally spread over several frames; when
/// its best candidate's score reaches detect_threshold (0.62; the paper's
/// 0.65 is on its own response scale, ours was chosen on the detection
/// experiment's tuning seeds, docs/mug_detection.md) the tracker
/// switches to tracking mode, where each frame refines the previous pose by
/// the local search (cns_local_search.h) on the new pair. When the score
/// stays below lost_threshold (0.5) for lost_frames (15) frames in a row, it
/// switches back to detection. Scores are VerifiedStereoScore with the
/// search's verification options, in both modes. Not in the paper: a
/// tracking frame whose pose the global search would reject as implausible
/// (IsPlausiblePose: tilted beyond max_tilt_deg or out of range) is a bad
/// frame too, whatever its score (implausible_is_bad): without it, a local
/// search left on clutter after the object is taken away can keep a score
/// above 0.5 and never give up (eval mug-track).
///
/// Frames: L left camera, O object. Metres, radians, milliseconds.
#include <optional>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/contour/cns_global_search.h"

namespace autograsp::perception {

/// Choices for CnsTracker.
struct CnsTrackerOptions {
  double detect_threshold = 0.62;  ///< detection -> tracking at this score or above
  double lost_threshold = 0.5;     ///< a tracking frame below this score is a bad frame
  int lost_frames = 15;            ///< bad frames in a row before tracking -> detection, >= 1
  /// A tracking frame with an implausible pose (IsPlausiblePose with
  /// `search`'s options) counts as bad whatever its score.
  bool implausible_is_bad = true;
  /// Global-search patches scored per detection frame: 0 = all of them and
  /// the refinement in the same frame; k > 0 = k patches a frame, and the
  /// refinement in the frame that scores the last patch (the paper: one or two
  /// 64x48 patches a frame). In [0, 10000].
  int patches_per_frame = 0;
  GlobalSearchOptions search;                                           ///< detection
  LocalSearchOptions track = GlobalSearchOptions::DefaultFullRefine();  ///< tracking
  /// InvalidInput naming the field if one is out of range (thresholds must
  /// be finite with lost_threshold <= detect_threshold).
  Status Check() const;
};

/// The tracker's mode.
enum class TrackerMode { kDetecting, kTracking };

/// What one Update did.
struct TrackerUpdate {
  TrackerMode mode = TrackerMode::kDetecting;  ///< the mode after this frame
  bool switched = false;                       ///< the mode changed in this frame
  /// A pose is reported: in tracking mode (also during bad frames, until the
  /// tracker gives up).
  bool has_pose = false;
  Pose X_LO = Pose::Identity();  ///< the object's pose in the left camera (if has_pose)
  double score = 0;              ///< this frame's score (0 while a spread search is running)
  /// Tracking: the pose passed IsPlausiblePose (or implausible_is_bad is off).
  bool plausible = true;
  /// Consecutive bad tracking frames (below lost_threshold, or implausible).
  int bad_frames = 0;
  double elapsed_ms = 0;  ///< wall time of this Update, ms
};

/// The detect/track state machine. Keeps a pointer to `model` (must outlive it).
class CnsTracker {
 public:
  /// Errors: InvalidInput if options fail Check(), or as CnsGlobalSearch::Create.
  static Result<CnsTracker> Create(const CnsObjectModel* model, const StereoRig& rig,
                                   const CnsTrackerOptions& options);
  /// Processes the next pair, with the object's up direction in the left
  /// camera. Errors: InvalidInput if up_L is not finite or zero; as CnsGlobalSearch and
  /// RefinePose (the state is kept).
  Result<TrackerUpdate> Update(const CnsImage& cns_left, const CnsImage& cns_right,
                               const Vec3& up_L);
  TrackerMode mode() const { return mode_; }
  /// The left camera moved since the last frame (a head turned by its neck):
  /// X_LnewLold is the old left camera frame in the new one (from the robot's
  /// kinematics), m. While tracking, the tracked pose is carried into the new
  /// frame (X_LO := X_LnewLold X_LO) so that the next local search starts
  /// where the object now appears; while detecting, a spread search's peaks
  /// are forgotten (they were found in the old frame). Errors: InvalidInput if
  /// the pose is not finite.
  Status MoveCamera(const Pose& X_LnewLold);
  /// Back to detection from the first patch.
  void Reset();

 private:
  CnsTracker() = default;
  const CnsObjectModel* model_ = nullptr;
  StereoRig rig_;
  CnsTrackerOptions options_;
  std::optional<CnsGlobalSearch> search_;  // set by Create
  TrackerMode mode_ = TrackerMode::kDetecting;
  int next_patch_ = 0;
  int bad_frames_ = 0;
  Pose X_LO_ = Pose::Identity();
};

}  // namespace autograsp::perception

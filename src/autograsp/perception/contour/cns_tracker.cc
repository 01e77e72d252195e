// Detect/track switching (paper 000, Sec. III-C): global search until 0.62 (the paper: 0.65), local
// search each frame until 15 frames below 0.5.
#include "autograsp/perception/contour/cns_tracker.h"

#include <cmath>
#include <string>

#include "autograsp/common/timer.h"

namespace autograsp::perception {

Status CnsTrackerOptions::Check() const {
  if (!std::isfinite(detect_threshold) || !std::isfinite(lost_threshold) ||
      lost_threshold > detect_threshold) {
    return InvalidInput(
        "CnsTrackerOptions: thresholds must be finite with lost_threshold <= detect_threshold, "
        "got " +
        std::to_string(lost_threshold) + " and " + std::to_string(detect_threshold));
  }
  if (lost_frames < 1 || lost_frames > 1000000) {
    return InvalidInput("CnsTrackerOptions.lost_frames must be in [1, 10^6], got " +
                        std::to_string(lost_frames));
  }
  if (patches_per_frame < 0 || patches_per_frame > 10000) {
    return InvalidInput("CnsTrackerOptions.patches_per_frame must be in [0, 10000], got " +
                        std::to_string(patches_per_frame));
  }
  AG_RETURN_IF_ERROR(search.Check());
  return track.Check();
}

Result<CnsTracker> CnsTracker::Create(const CnsObjectModel* model, const StereoRig& rig,
                                      const CnsTrackerOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  auto search = CnsGlobalSearch::Create(model, rig, options.search);
  if (!search.ok()) return search.status();
  CnsTracker t;
  t.model_ = model;
  t.rig_ = rig;
  t.options_ = options;
  t.search_.emplace(std::move(search).value());
  return t;
}

void CnsTracker::Reset() {
  mode_ = TrackerMode::kDetecting;
  next_patch_ = 0;
  bad_frames_ = 0;
  search_->Reset();
}

Status CnsTracker::MoveCamera(const Pose& X_LnewLold) {
  if (!X_LnewLold.matrix().allFinite()) {
    return InvalidInput("CnsTracker::MoveCamera: X_LnewLold must be finite");
  }
  if (mode_ == TrackerMode::kTracking) {
    X_LO_ = X_LnewLold * X_LO_;
  } else {
    next_patch_ = 0;
    search_->Reset();
  }
  return Status::Ok();
}

Result<TrackerUpdate> CnsTracker::Update(const CnsImage& cns_left, const CnsImage& cns_right,
                                         const Vec3& up_L) {
  if (!up_L.allFinite() || up_L.norm() < 1e-9) {
    return InvalidInput("CnsTracker::Update: up_L must be a finite non-zero vector");
  }
  WallTimer timer;
  TrackerUpdate u;
  const TrackerMode before = mode_;
  if (mode_ == TrackerMode::kDetecting) {
    const int total = search_->num_patches();
    const int count = options_.patches_per_frame > 0 ? options_.patches_per_frame : total;
    AG_RETURN_IF_ERROR(search_->SearchPatches(cns_left, cns_right, up_L, next_patch_, count));
    next_patch_ += count;
    if (next_patch_ >= total) {
      auto found = search_->Refine(cns_left, cns_right);
      search_->Reset();
      next_patch_ = 0;
      if (!found.ok() && found.status().code() != StatusCode::kNotFound) return found.status();
      if (found.ok()) {
        u.score = found->best.score;
        if (found->best.score >= options_.detect_threshold) {
          mode_ = TrackerMode::kTracking;
          X_LO_ = found->best.X_LO;
          bad_frames_ = 0;
        }
      }
    }
  } else {
    auto refined = RefinePose(model_->full, model_->full_lut, rig_.left, rig_.right, rig_.X_LR,
                              cns_left, cns_right, X_LO_, options_.track);
    if (!refined.ok()) return refined.status();
    X_LO_ = refined->X_LO;
    const GlobalSearchOptions& s = options_.search;
    auto score = VerifiedStereoScore(*model_, rig_, cns_left, cns_right, X_LO_, s.verify_raster,
                                     s.verify_score);
    if (!score.ok()) return score.status();
    u.score = *score;
    u.plausible = !options_.implausible_is_bad || IsPlausiblePose(*model_, s, X_LO_, up_L);
    bad_frames_ = (*score < options_.lost_threshold || !u.plausible) ? bad_frames_ + 1 : 0;
    if (bad_frames_ >= options_.lost_frames) Reset();
  }
  u.mode = mode_;
  u.switched = mode_ != before;
  u.has_pose = mode_ == TrackerMode::kTracking;
  if (u.has_pose) u.X_LO = X_LO_;
  u.bad_frames = bad_frames_;
  u.elapsed_ms = timer.ElapsedMs();
  return u;
}

}  // namespace autograsp::perception

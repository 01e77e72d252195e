#pragma once
/// Model-based refinement of an upright box's centre from stereo blobs.
///
/// Paper 002 triangulates the centres of the two HSV masks (eq. 5). For a box
/// that point is not the box's centre: each camera sees different faces of
/// it, and perspective makes the near half of a face look larger, so the two
/// mask centroids are images of different 3D points (a few mm for the paper's
/// items here). autograsp knows each item's box (the object library), so it
/// solves for the centre p_C1 and yaw that make the predicted silhouettes
/// (convex hulls of the 8 projected corners, through each camera's calibrated
/// intrinsics and distortion) have the measured centroids and principal axes
/// in both images, by Levenberg-Marquardt from the triangulated guess.
#include <Eigen/Core>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"

namespace autograsp::perception {

/// What one camera measured of a blob.
struct BlobObservation {
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();
  /// Central second moments of the blob's outline (mu20, mu11, mu02) / area, px^2.
  Eigen::Vector3d normalized_moments_px2 = Eigen::Vector3d::Zero();
};

/// Second moments of a closed polygon (vertices in order), normalized by its
/// area: (mu20, mu11, mu02) / A, px^2; and its centroid. Area 0 gives zeros.
BlobObservation PolygonObservation(const std::vector<Eigen::Vector2d>& polygon);

struct BoxLocalizerOptions {
  int max_iterations = 15;
  double orientation_weight_px = 20;  ///< residual px per unit of anisotropy-weighted axis error
  double yaw_step_deg = 15;           ///< coarse yaw search step before refinement
  /// Weight of each camera's residuals in [0, 1]; 0 drops a camera whose blob
  /// is partly hidden by another item.
  double camera1_weight = 1, camera2_weight = 1;
  /// Residual px per metre of the centre's height above the table plane
  /// differing from half the box's height (the box rests on the table); 0 =
  /// off. Needed when a camera is dropped.
  double support_plane_weight_px_per_m = 0;
  Status Check() const;
};

/// The refined box.
struct BoxFit {
  Vec3 p_C1 = Vec3::Zero();  ///< box centre in camera 1, m
  double yaw_rad = 0;        ///< box x axis about the table normal, from the table's x axis, rad in [0, pi)
  double rms_px = 0;         ///< residual RMS over both cameras' centroids, px
  int iterations = 0;
};

/// Refines a box of full extents `size_m` resting upright on the table of
/// `calib` (its X_C1T gives the normal and the yaw reference), starting at
/// `p_C1_guess`. `obs1`, `obs2`: the blob in camera 1 and camera 2.
/// Errors: kInvalidInput (no table frame, bad sizes, non-finite input),
/// kFailed if the box projects behind a camera.
Result<BoxFit> RefineBoxCentre(const StereoCalibration& calib, const Vec3& size_m,
                               const Vec3& p_C1_guess, const BlobObservation& obs1,
                               const BlobObservation& obs2, const BoxLocalizerOptions& options = {});

}  // namespace autograsp::perception

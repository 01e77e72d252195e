#pragma once
/// Stereo triangulation through the rectified pair (paper 002, Sec. 3.2,
/// eq. 5) and the change to the table frame.
///
/// The paper rectifies whole images and finds centroids in them. Here the
/// centroids are found in the raw images and only those points are rectified
/// (cv::undistortPoints with R1/P1, R2/P2): the same map the image remap
/// applies, evaluated at one point instead of at every pixel, so the point
/// is exact and the cost is microseconds. (A blob's centroid moves through
/// the map like its centre point up to the map's second-order variation
/// across the blob, far below a pixel for lens distortion of this size.)
#include <Eigen/Core>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"

namespace autograsp::perception {

/// Tolerances of TriangulateRectified.
struct TriangulationOptions {
  /// Largest accepted rectified offset across the epipolar lines (|v1'-v2'|
  /// for a horizontal pair), px; more means the two points are not the
  /// same physical point.
  double max_epipolar_error_px = 3.0;
  /// Smallest accepted |disparity|, px; less is at (or past) infinity.
  double min_disparity_px = 0.5;
  /// Smallest accepted depth in front of camera 1, m.
  double min_depth_m = 0.01;
  /// InvalidInput if a tolerance is negative or not finite.
  Status Check() const;
};

/// A point rectified into one camera of the rectified pair.
/// `camera` is 1 or 2 (else UsageError). Pixel in, pixel out, px. No check
/// of the input: non-finite in gives non-finite out.
Eigen::Vector2d RectifyPixel(const StereoCalibration& calib, int camera, const Eigen::Vector2d& px);

/// Position p_C1 (m, camera-1 optical frame) of the point seen at raw pixel
/// px1 in camera 1 and px2 in camera 2: both are rectified, then eq. 5,
/// [x y z w]^T = Q [u1' v1' d 1]^T with disparity d = u1' - u2' (v1' - v2'
/// for a vertical pair), gives the point in the rectified camera-1 frame
/// (x/w, y/w, z/w), which R1^T turns back into C1.
/// Errors: InvalidInput for non-finite pixels or bad options; NoSolution
/// (no consistent 3D point) if the epipolar error is above the tolerance (a
/// mismatch), |disparity| is below min_disparity_px, or the point is behind
/// or closer than min_depth_m to camera 1.
Result<Eigen::Vector3d> TriangulateRectified(const StereoCalibration& calib,
                                             const Eigen::Vector2d& px1, const Eigen::Vector2d& px2,
                                             const TriangulationOptions& options = {});

/// p_T = X_C1T^-1 p_C1: a camera-1 point (m) in the table frame (m).
/// Throws UsageError if calib.has_table is false (call AddTableFrame first).
Vec3 TableFromCamera1(const StereoCalibration& calib, const Vec3& p_C1);

}  // namespace autograsp::perception

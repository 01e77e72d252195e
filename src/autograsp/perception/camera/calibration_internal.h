#pragma once
/// Private helpers of the calibration sources. Includes OpenCV.
#include <opencv2/core.hpp>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/perception/camera/calibration.h"

namespace autograsp::perception::internal {

/// Reorders a detected cols x rows grid (row-major, `cols` per row) into the
/// canonical order of FindChessboardCorners: right-handed in the image, then
/// the 180-degree turn whose first corner has the smaller u + v.
void CanonicalizeCornerOrder(int cols, int rows, std::vector<cv::Point2f>* corners);

/// Detects and refines the corners in canonical order (float, px). NotFound
/// if the grid is not detected. `image` must have been validated.
Result<std::vector<cv::Point2f>> DetectCorners(const robot::CameraImage& image,
                                               const ChessboardSpec& spec);

/// ChessboardObjectPoints as OpenCV points.
std::vector<cv::Point3f> ObjectPointsCv(const ChessboardSpec& spec);

/// K as a 3x3 CV_64F Mat and dist as a 1x5 CV_64F Mat.
cv::Mat KToCv(const CameraIntrinsics& in);
cv::Mat DistToCv(const CameraIntrinsics& in);

/// Distance between two rigid transforms for clustering: rotation angle
/// (rad) over 0.05 rad plus translation (m) over 0.03 m; < 1 means "same".
inline double PoseDistance(const Pose& a, const Pose& b) {
  return RotationAngle(a.linear(), b.linear()) / 0.05 +
         (a.translation() - b.translation()).norm() / 0.03;
}

/// A board pose with the RMS reprojection error of its corners.
struct BoardPose {
  Pose X_CP;
  double rms_px = 0;
};

/// EstimateBoardPose with the PnP RMS error.
Result<BoardPose> EstimateBoardPoseWithRms(const robot::CameraImage& image,
                                           const CameraIntrinsics& intrinsics,
                                           const ChessboardSpec& spec);

}  // namespace autograsp::perception::internal

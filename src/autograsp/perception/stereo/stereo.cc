#include "autograsp/perception/stereo/stereo.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "autograsp/common/check.h"
#include "autograsp/perception/camera/calibration_internal.h"
#include "autograsp/perception/camera/image_internal.h"

namespace autograsp::perception {
namespace {

bool Finite(double x) { return std::isfinite(x); }

}  // namespace

Status TriangulationOptions::Check() const {
  if (!(max_epipolar_error_px >= 0) || !Finite(max_epipolar_error_px) || !(min_disparity_px >= 0) ||
      !Finite(min_disparity_px) || !(min_depth_m >= 0) || !Finite(min_depth_m)) {
    std::ostringstream os;
    os << "TriangulationOptions: max_epipolar_error_px " << max_epipolar_error_px
       << ", min_disparity_px " << min_disparity_px << " and min_depth_m " << min_depth_m
       << " must be finite and >= 0";
    return InvalidInput(os.str());
  }
  return Status::Ok();
}

Eigen::Vector2d RectifyPixel(const StereoCalibration& calib, int camera,
                             const Eigen::Vector2d& px) {
  if (camera != 1 && camera != 2) {
    throw UsageError("RectifyPixel: expected camera 1 or 2, got " + std::to_string(camera));
  }
  const CameraIntrinsics& in = camera == 1 ? calib.cam1 : calib.cam2;
  const cv::Mat K = internal::KToCv(in), D = internal::DistToCv(in);
  const cv::Mat R = internal::ToCvMat(camera == 1 ? calib.R1 : calib.R2);
  const cv::Mat P = internal::ToCvMat(camera == 1 ? calib.P1 : calib.P2);
  cv::Mat src(1, 1, CV_64FC2), dst;
  src.at<cv::Vec2d>(0, 0) = cv::Vec2d(px.x(), px.y());
  // More iterations than the default 5, so strong distortion converges.
  cv::undistortPoints(src, dst, K, D, R, P,
                      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-10));
  const cv::Vec2d out = dst.at<cv::Vec2d>(0, 0);
  return {out[0], out[1]};
}

Result<Eigen::Vector3d> TriangulateRectified(const StereoCalibration& calib,
                                             const Eigen::Vector2d& px1, const Eigen::Vector2d& px2,
                                             const TriangulationOptions& options) {
  AG_RETURN_IF_ERROR(options.Check());
  if (!px1.allFinite() || !px2.allFinite()) {
    std::ostringstream os;
    os << "TriangulateRectified: pixels (" << px1.transpose() << ") and (" << px2.transpose()
       << ") must be finite";
    return InvalidInput(os.str());
  }
  const Eigen::Vector2d r1 = RectifyPixel(calib, 1, px1);
  const Eigen::Vector2d r2 = RectifyPixel(calib, 2, px2);
  // stereoRectify makes a pair vertical when the baseline is mostly along y;
  // then P2 carries f*Ty and the disparity is along v.
  const bool vertical = std::abs(calib.P2(1, 3)) > std::abs(calib.P2(0, 3));
  const double disparity_px = vertical ? r1.y() - r2.y() : r1.x() - r2.x();
  const double epipolar_px = vertical ? std::abs(r1.x() - r2.x()) : std::abs(r1.y() - r2.y());
  std::ostringstream os;
  if (!(epipolar_px <= options.max_epipolar_error_px)) {
    os << "TriangulateRectified: rectified points (" << r1.transpose() << ") and ("
       << r2.transpose() << ") are " << epipolar_px << " px off the same epipolar line (tolerance "
       << options.max_epipolar_error_px << " px): not the same point";
    return NoSolution(os.str());
  }
  if (!(std::abs(disparity_px) >= options.min_disparity_px)) {
    os << "TriangulateRectified: disparity " << disparity_px << " px is below "
       << options.min_disparity_px << " px (point at infinity)";
    return NoSolution(os.str());
  }
  const Eigen::Vector4d h = calib.Q * Eigen::Vector4d(r1.x(), r1.y(), disparity_px, 1.0);
  if (!(std::abs(h.w()) > 1e-12) || !h.allFinite()) {
    os << "TriangulateRectified: reprojection gave w = " << h.w() << " (bad Q?)";
    return NoSolution(os.str());
  }
  const Eigen::Vector3d p_R1 = h.head<3>() / h.w();
  const Eigen::Vector3d p_C1 = calib.R1.transpose() * p_R1;
  if (!(p_R1.z() >= options.min_depth_m) || !(p_C1.z() > 0)) {
    os << "TriangulateRectified: point (" << p_C1.transpose() << ") m is behind or closer than "
       << options.min_depth_m << " m to camera 1 (disparity " << disparity_px
       << " px has the wrong sign?)";
    return NoSolution(os.str());
  }
  return p_C1;
}

Vec3 TableFromCamera1(const StereoCalibration& calib, const Vec3& p_C1) {
  if (!calib.has_table) {
    throw UsageError(
        "TableFromCamera1: expected a calibration with has_table = true, got none; hint: call "
        "AddTableFrame with a view of the board on the table");
  }
  return calib.X_C1T.inverse() * p_C1;
}

}  // namespace autograsp::perception

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/camera/calibration_internal.h"
#include "autograsp/perception/camera/image_internal.h"

namespace autograsp::perception {
namespace internal {

Result<BoardPose> EstimateBoardPoseWithRms(const robot::CameraImage& image,
                                           const CameraIntrinsics& intrinsics,
                                           const ChessboardSpec& spec) {
  AG_RETURN_IF_ERROR(spec.Check());
  AG_RETURN_IF_ERROR(ValidateImage(image, "EstimateBoardPose"));
  if (image.width != intrinsics.width || image.height != intrinsics.height) {
    std::ostringstream os;
    os << "EstimateBoardPose: image of camera '" << image.camera << "' is " << image.width << "x"
       << image.height << " but the intrinsics are for " << intrinsics.width << "x"
       << intrinsics.height;
    return InvalidInput(os.str());
  }
  Result<std::vector<cv::Point2f>> corners = DetectCorners(image, spec);
  if (!corners.ok()) return corners.status();
  const std::vector<cv::Point3f> object = ObjectPointsCv(spec);
  const cv::Mat K = KToCv(intrinsics), D = DistToCv(intrinsics);
  cv::Mat rvec, tvec;
  try {
    // IPPE gives the planar solution in closed form; LM polishes it.
    if (!cv::solvePnP(object, *corners, K, D, rvec, tvec, false, cv::SOLVEPNP_IPPE))
      return NoSolution("EstimateBoardPose: cv::solvePnP found no pose");
    cv::solvePnPRefineLM(
        object, *corners, K, D, rvec, tvec,
        cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-12));
  } catch (const cv::Exception& e) {
    return Internal(std::string("EstimateBoardPose: OpenCV failed: ") + e.what());
  }
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, K, D, projected);
  double sq = 0;
  for (size_t i = 0; i < projected.size(); ++i) {
    const cv::Point2f d = projected[i] - (*corners)[i];
    sq += d.x * d.x + d.y * d.y;
  }
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  BoardPose out;
  out.X_CP = MakePose(FromCvMat<3, 3>(R), FromCvMat<3, 1>(tvec));
  out.rms_px = std::sqrt(sq / projected.size());
  if (!IsFinite(out.X_CP)) return Internal("EstimateBoardPose: non-finite pose");
  return out;
}

}  // namespace internal

Result<Pose> EstimateBoardPose(const robot::CameraImage& image, const CameraIntrinsics& intrinsics,
                               const ChessboardSpec& spec) {
  Result<internal::BoardPose> pose = internal::EstimateBoardPoseWithRms(image, intrinsics, spec);
  if (!pose.ok()) return pose.status();
  return pose->X_CP;
}

Status AddTableFrame(StereoCalibration* calib, const robot::CameraImage& table_view1,
                     const ChessboardSpec& spec) {
  Result<internal::BoardPose> pose =
      internal::EstimateBoardPoseWithRms(table_view1, calib->cam1, spec);
  if (!pose.ok()) return pose.status();
  Pose X_C1T = pose->X_CP;
  // z of the table frame must point towards camera 1: the camera origin, seen
  // from the board origin, is -p_C1B.
  const Vec3 z_C1 = X_C1T.linear().col(2);
  if (z_C1.dot(-X_C1T.translation()) < 0) X_C1T = X_C1T * MakePose(RotX(M_PI), Vec3::Zero());
  calib->X_C1T = X_C1T;
  calib->table_rms_px = pose->rms_px;
  calib->has_table = true;
  return Status::Ok();
}

}  // namespace autograsp::perception

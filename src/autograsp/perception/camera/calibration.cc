#include "autograsp/perception/camera/calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "autograsp/perception/camera/calibration_internal.h"
#include "autograsp/perception/camera/image_internal.h"

namespace autograsp::perception {
namespace {

bool AllFinite(const cv::Mat& m) { return cv::checkRange(m, /*quiet=*/true); }

/// Per-camera calibration flags from the options (k3 always fixed).
int IntrinsicFlags(const StereoCalibrationOptions& o) {
  int flags = cv::CALIB_FIX_K3;
  if (o.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (o.zero_tangent_dist) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (o.zero_radial_dist) flags |= cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2;
  if (o.fix_principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  return flags;
}

CameraIntrinsics IntrinsicsFromCv(const cv::Mat& K, const cv::Mat& dist, cv::Size size) {
  CameraIntrinsics out;
  out.K = internal::FromCvMat<3, 3>(K);
  cv::Mat d = cv::Mat::zeros(1, 5, CV_64F);
  cv::Mat flat = dist.reshape(1, 1);
  for (int i = 0; i < std::min(5, flat.cols); ++i) d.at<double>(0, i) = flat.at<double>(0, i);
  out.dist = internal::FromCvMat<5, 1>(d);
  out.width = size.width;
  out.height = size.height;
  return out;
}

Pose PoseFromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  return MakePose(internal::FromCvMat<3, 3>(R), internal::FromCvMat<3, 1>(tvec));
}

using internal::PoseDistance;

/// Makes camera 2's corner order name the same physical corners as camera
/// 1's in every view. The canonical order (FindChessboardCorners) can pick
/// opposite first corners in two cameras that see the board turned by very
/// different angles (e.g. lying on a table seen from two sides); then
/// camera 2's grid is camera 1's turned by 180 degrees about the board
/// centre, F. With per-camera board poses X_C1P_i, X_C2P_i, the true
/// X_C2C1 is the one transform that every view reproduces with one of
/// X_C2P_i X_C1P_i^-1 or X_C2P_i F X_C1P_i^-1; a wrong labelling gives a
/// transform that changes with the board pose. Returns the views reordered.
std::vector<int> AlignCamera2Order(const ChessboardSpec& spec, const std::vector<cv::Mat>& rvecs1,
                                   const std::vector<cv::Mat>& tvecs1,
                                   const std::vector<cv::Mat>& rvecs2,
                                   const std::vector<cv::Mat>& tvecs2,
                                   std::vector<std::vector<cv::Point2f>>* image_points2) {
  const size_t n = rvecs1.size();
  const Pose F = MakePose(
      RotZ(M_PI), Vec3((spec.cols - 1) * spec.square_m, (spec.rows - 1) * spec.square_m, 0));
  std::vector<std::array<Pose, 2>> cand(n);
  for (size_t i = 0; i < n; ++i) {
    const Pose X_PC1 = PoseFromRvecTvec(rvecs1[i], tvecs1[i]).inverse();
    const Pose X_C2P = PoseFromRvecTvec(rvecs2[i], tvecs2[i]);
    cand[i] = {X_C2P * X_PC1, X_C2P * F * X_PC1};
  }
  auto best_match = [&](const Pose& X, size_t j) {
    return PoseDistance(X, cand[j][0]) <= PoseDistance(X, cand[j][1]) ? 0 : 1;
  };
  // The candidate most views agree with (ties: the as-detected order, first view).
  int best_votes = -1;
  Pose best = Pose::Identity();
  for (int k = 0; k < 2; ++k) {
    for (size_t i = 0; i < n; ++i) {
      int votes = 0;
      for (size_t j = 0; j < n; ++j)
        votes += PoseDistance(cand[i][k], cand[j][best_match(cand[i][k], j)]) < 1;
      if (votes > best_votes) {
        best_votes = votes;
        best = cand[i][k];
      }
    }
  }
  std::vector<int> reordered;
  for (size_t j = 0; j < n; ++j) {
    if (best_match(best, j) == 1) {
      std::reverse((*image_points2)[j].begin(), (*image_points2)[j].end());
      reordered.push_back(static_cast<int>(j));
    }
  }
  return reordered;
}

}  // namespace

Status StereoCalibrationOptions::Check() const {
  if (min_views < 3) {
    std::ostringstream os;
    os << "StereoCalibrationOptions: min_views " << min_views
       << " must be >= 3 (a planar target needs several poses)";
    return InvalidInput(os.str());
  }
  return Status::Ok();
}

Status ComputeRectification(StereoCalibration* calib) {
  StereoCalibration& c = *calib;
  if (c.cam1.width <= 0 || c.cam1.height <= 0 || c.cam1.width != c.cam2.width ||
      c.cam1.height != c.cam2.height) {
    std::ostringstream os;
    os << "ComputeRectification: camera image sizes " << c.cam1.width << "x" << c.cam1.height
       << " and " << c.cam2.width << "x" << c.cam2.height << " must be equal and positive";
    return InvalidInput(os.str());
  }
  const cv::Mat K1 = internal::KToCv(c.cam1), D1 = internal::DistToCv(c.cam1);
  const cv::Mat K2 = internal::KToCv(c.cam2), D2 = internal::DistToCv(c.cam2);
  const cv::Mat R = internal::ToCvMat(c.R_21), T = internal::ToCvMat(c.t_21_m);
  if (!AllFinite(K1) || !AllFinite(D1) || !AllFinite(K2) || !AllFinite(D2) || !AllFinite(R) ||
      !AllFinite(T) || c.t_21_m.norm() <= 0) {
    return InvalidInput(
        "ComputeRectification: intrinsics, R_21 and t_21_m must be finite and the baseline "
        "non-zero");
  }
  const cv::Size size(c.cam1.width, c.cam1.height);
  cv::Mat R1, R2, P1, P2, Q;
  try {
    cv::stereoRectify(K1, D1, K2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY,
                      /*alpha=*/1, size);
  } catch (const cv::Exception& e) {
    return Internal(std::string("ComputeRectification: cv::stereoRectify failed: ") + e.what());
  }
  if (!AllFinite(R1) || !AllFinite(R2) || !AllFinite(P1) || !AllFinite(P2) || !AllFinite(Q))
    return Internal("ComputeRectification: cv::stereoRectify returned non-finite matrices");
  c.R1 = internal::FromCvMat<3, 3>(R1);
  c.R2 = internal::FromCvMat<3, 3>(R2);
  c.P1 = internal::FromCvMat<3, 4>(P1);
  c.P2 = internal::FromCvMat<3, 4>(P2);
  c.Q = internal::FromCvMat<4, 4>(Q);
  return Status::Ok();
}

Result<StereoCalibration> CalibrateStereo(const std::vector<robot::CameraImage>& views1,
                                          const std::vector<robot::CameraImage>& views2,
                                          const ChessboardSpec& spec,
                                          const StereoCalibrationOptions& options) {
  AG_RETURN_IF_ERROR(spec.Check());
  AG_RETURN_IF_ERROR(options.Check());
  if (views1.size() != views2.size() || views1.empty()) {
    std::ostringstream os;
    os << "CalibrateStereo: got " << views1.size() << " views from camera 1 and " << views2.size()
       << " from camera 2; expected the same positive number (one pair per board pose)";
    return InvalidInput(os.str());
  }
  const cv::Size size(views1[0].width, views1[0].height);
  for (size_t i = 0; i < views1.size(); ++i) {
    for (const robot::CameraImage* im : {&views1[i], &views2[i]}) {
      AG_RETURN_IF_ERROR(internal::ValidateImage(*im, "CalibrateStereo view " + std::to_string(i)));
      if (im->width != size.width || im->height != size.height) {
        std::ostringstream os;
        os << "CalibrateStereo: view " << i << " of camera '" << im->camera << "' is " << im->width
           << "x" << im->height << "; expected " << size.width << "x" << size.height
           << " like the first view";
        return InvalidInput(os.str());
      }
    }
  }

  StereoCalibration calib;
  calib.camera1 = views1[0].camera;
  calib.camera2 = views2[0].camera;
  const std::vector<cv::Point3f> board = internal::ObjectPointsCv(spec);
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points1, image_points2;
  std::vector<int> used_views;  // input index of each used view
  for (size_t i = 0; i < views1.size(); ++i) {
    Result<std::vector<cv::Point2f>> c1 = internal::DetectCorners(views1[i], spec);
    Result<std::vector<cv::Point2f>> c2 = c1.ok() ? internal::DetectCorners(views2[i], spec)
                                                  : Result<std::vector<cv::Point2f>>(c1.status());
    if (!c1.ok() || !c2.ok()) {
      calib.skipped_views.push_back(static_cast<int>(i));
      continue;
    }
    object_points.push_back(board);
    used_views.push_back(static_cast<int>(i));
    image_points1.push_back(std::move(c1).value());
    image_points2.push_back(std::move(c2).value());
  }
  calib.num_views = static_cast<int>(object_points.size());
  if (calib.num_views < options.min_views) {
    std::ostringstream os;
    os << "CalibrateStereo: the board was found in both images of only " << calib.num_views
       << " of " << views1.size() << " views; need min_views = " << options.min_views;
    return NotFound(os.str());
  }

  const int flags = IntrinsicFlags(options);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12);
  // Identity camera matrices: with CALIB_FIX_ASPECT_RATIO only their fx/fy
  // ratio (1, square pixels) is used.
  cv::Mat K1 = cv::Mat::eye(3, 3, CV_64F), K2 = cv::Mat::eye(3, 3, CV_64F);
  cv::Mat D1 = cv::Mat::zeros(1, 5, CV_64F), D2 = cv::Mat::zeros(1, 5, CV_64F);
  cv::Mat R, T, E, F;
  try {
    std::vector<cv::Mat> rvecs1, tvecs1, rvecs2, tvecs2;
    calib.rms1_px = cv::calibrateCamera(object_points, image_points1, size, K1, D1, rvecs1, tvecs1,
                                        flags, criteria);
    calib.rms2_px = cv::calibrateCamera(object_points, image_points2, size, K2, D2, rvecs2, tvecs2,
                                        flags, criteria);
    // Each camera's own calibration does not care which corner comes first;
    // the stereo step needs the same physical corner at the same index.
    const std::vector<int> reordered =
        AlignCamera2Order(spec, rvecs1, tvecs1, rvecs2, tvecs2, &image_points2);
    for (int k : reordered) calib.reordered_views.push_back(used_views[k]);
    calib.rms_px = cv::stereoCalibrate(object_points, image_points1, image_points2, K1, D1, K2, D2,
                                       size, R, T, E, F, cv::CALIB_FIX_INTRINSIC, criteria);
  } catch (const cv::Exception& e) {
    return Internal(std::string("CalibrateStereo: OpenCV calibration failed: ") + e.what());
  }
  if (!AllFinite(K1) || !AllFinite(K2) || !AllFinite(R) || !AllFinite(T))
    return Internal("CalibrateStereo: OpenCV returned a non-finite calibration");
  calib.cam1 = IntrinsicsFromCv(K1, D1, size);
  calib.cam2 = IntrinsicsFromCv(K2, D2, size);
  calib.R_21 = internal::FromCvMat<3, 3>(R);
  calib.t_21_m = internal::FromCvMat<3, 1>(T);
  AG_RETURN_IF_ERROR(ComputeRectification(&calib));
  return calib;
}

const CameraMount* StereoCalibration::FindMount(const std::string& camera) const {
  for (const CameraMount& m : mounts) {
    if (m.camera == camera) return &m;
  }
  return nullptr;
}

Eigen::Vector2d ProjectPoint(const CameraIntrinsics& cam, const Eigen::Vector3d& p_C) {
  const double x = p_C.x() / p_C.z(), y = p_C.y() / p_C.z();
  const double r2 = x * x + y * y;
  const auto& d = cam.dist;
  const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return {cam.K(0, 0) * xd + cam.K(0, 1) * yd + cam.K(0, 2), cam.K(1, 1) * yd + cam.K(1, 2)};
}

Pose Camera2InCamera1(const StereoCalibration& calib) {
  return MakePose(calib.R_21.transpose(), -calib.R_21.transpose() * calib.t_21_m);
}

}  // namespace autograsp::perception

#include "autograsp/perception/camera/hand_eye.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <sstream>

#include "autograsp/perception/camera/calibration_internal.h"
#include "autograsp/perception/camera/image_internal.h"

namespace autograsp::perception {
namespace {

Pose PoseFromRt(const cv::Mat& R, const cv::Mat& t) {
  return MakePose(internal::FromCvMat<3, 3>(R), internal::FromCvMat<3, 1>(t));
}

using internal::PoseDistance;

/// X * exp(delta) with delta = (rotation vector, translation) in X's frame.
Pose Perturb(const Pose& X, const Eigen::Matrix<double, 6, 1>& delta) {
  const Vec3 w = delta.head<3>();
  const Mat3 R = w.norm() > 0 ? Mat3(Eigen::AngleAxisd(w.norm(), w.normalized())) : Mat3::Identity();
  return X * MakePose(R, delta.tail<3>());
}

/// Stacked reprojection residuals of every view's corners, px, then (with
/// offsets) the offsets' prior in px-equivalent units.
Eigen::VectorXd Residuals(const std::vector<HandEyeView>& views, const std::vector<Vec3>& board,
                          const CameraIntrinsics& in, const Pose& X_GC, const Pose& X_BP,
                          const HandEyeOptions& o, const Eigen::VectorXd& offsets) {
  const Eigen::Index n_prior = o.fk ? offsets.size() : 0;
  Eigen::VectorXd r(static_cast<Eigen::Index>(2 * views.size() * board.size()) + n_prior);
  Eigen::Index k = 0;
  const Pose X_CG = X_GC.inverse();
  for (const HandEyeView& v : views) {
    const Pose X_BG = o.fk ? o.fk(v.q - offsets) : v.X_BG;
    const Pose X_CP = X_CG * X_BG.inverse() * X_BP;
    for (size_t j = 0; j < board.size(); ++j) {
      const Vec3 p_C = X_CP * board[j];
      const Eigen::Vector2d e =
          p_C.z() > 1e-6 ? Eigen::Vector2d(ProjectPoint(in, p_C) - v.corners[j]) : Eigen::Vector2d(1e3, 1e3);
      r[k++] = e.x();
      r[k++] = e.y();
    }
  }
  for (Eigen::Index j = 0; j < n_prior; ++j) {
    r[k++] = offsets[j] / o.encoder_prior_sigma_rad * o.pixel_sigma_px;
  }
  return r;
}

}  // namespace

Status HandEyeOptions::Check() const {
  if (min_views < 3) return InvalidInput("HandEyeOptions.min_views: expected >= 3");
  if (refine_iterations < 0) return InvalidInput("HandEyeOptions.refine_iterations: expected >= 0");
  if (!(encoder_prior_sigma_rad > 0) || !(pixel_sigma_px > 0)) {
    return InvalidInput("HandEyeOptions: encoder_prior_sigma_rad and pixel_sigma_px must be > 0");
  }
  return intrinsics.Check();
}

Pose TurnedBoardFrame(const ChessboardSpec& spec) {
  const Vec3 last((spec.cols - 1) * spec.square_m, (spec.rows - 1) * spec.square_m, 0);
  return MakePose(RotZ(M_PI), last);
}

Pose FixedCameraFromBoard(const Pose& X_BP, const Pose& X_CP, const ChessboardSpec& spec,
                          const Pose& X_BC_nominal) {
  const Pose a = X_BP * X_CP.inverse();
  const Pose b = X_BP * (X_CP * TurnedBoardFrame(spec)).inverse();
  return PoseDistance(a, X_BC_nominal) <= PoseDistance(b, X_BC_nominal) ? a : b;
}

Result<HandEyeResult> SolveHandEye(const std::vector<HandEyeView>& input, const ChessboardSpec& spec,
                                   int image_width, int image_height, const Pose& X_GC_nominal,
                                   const HandEyeOptions& options) {
  AG_RETURN_IF_ERROR(spec.Check());
  AG_RETURN_IF_ERROR(options.Check());
  if (image_width <= 0 || image_height <= 0) return InvalidInput("SolveHandEye: bad image size");
  const size_t n_corners = static_cast<size_t>(spec.cols * spec.rows);
  if (static_cast<int>(input.size()) < options.min_views) {
    std::ostringstream os;
    os << "SolveHandEye: " << input.size() << " views; need min_views = " << options.min_views;
    return NotFound(os.str());
  }
  for (size_t i = 0; i < input.size(); ++i) {
    if (options.fk && (input[i].q.size() != input[0].q.size() || input[i].q.size() == 0)) {
      return InvalidInput("SolveHandEye: view " + std::to_string(i) +
                          " needs its joint angles q (HandEyeOptions::fk is set)");
    }
    if (input[i].corners.size() != n_corners || !IsFinite(input[i].X_BG)) {
      return InvalidInput("SolveHandEye: view " + std::to_string(i) + " has " +
                          std::to_string(input[i].corners.size()) + " corners (expected " +
                          std::to_string(n_corners) + ") or a non-finite arm pose");
    }
  }
  std::vector<HandEyeView> views = input;
  const std::vector<Eigen::Vector3d> board_e = ChessboardObjectPoints(spec);
  std::vector<cv::Point3f> board;
  for (const auto& p : board_e) board.emplace_back(float(p.x()), float(p.y()), float(p.z()));

  // 1. The camera's intrinsics and each view's board pose.
  std::vector<std::vector<cv::Point3f>> object_points(views.size(), board);
  std::vector<std::vector<cv::Point2f>> image_points;
  for (const HandEyeView& v : views) {
    std::vector<cv::Point2f> pts;
    for (const auto& c : v.corners) pts.emplace_back(float(c.x()), float(c.y()));
    image_points.push_back(std::move(pts));
  }
  int flags = cv::CALIB_FIX_K3;
  if (options.intrinsics.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (options.intrinsics.zero_tangent_dist) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (options.intrinsics.zero_radial_dist) flags |= cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2;
  if (options.intrinsics.fix_principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  const cv::Size size(image_width, image_height);
  cv::Mat K = cv::Mat::eye(3, 3, CV_64F), D = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  HandEyeResult out;
  try {
    const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12);
    cv::calibrateCamera(object_points, image_points, size, K, D, rvecs, tvecs, flags, criteria);
  } catch (const cv::Exception& e) {
    return Internal(std::string("SolveHandEye: cv::calibrateCamera failed: ") + e.what());
  }
  if (!cv::checkRange(K, true) || !cv::checkRange(D, true)) {
    return Internal("SolveHandEye: cv::calibrateCamera returned non-finite intrinsics");
  }
  out.intrinsics.K = internal::FromCvMat<3, 3>(K);
  for (int k = 0; k < 5; ++k) out.intrinsics.dist[k] = k < D.cols ? D.at<double>(0, k) : 0.0;
  out.intrinsics.width = image_width;
  out.intrinsics.height = image_height;

  // 2. One physical corner order for all views: the first view's.
  std::vector<Pose> X_CP(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    cv::Mat R;
    cv::Rodrigues(rvecs[i], R);
    X_CP[i] = PoseFromRt(R, tvecs[i]);
  }
  const Pose X_BP_first = views[0].X_BG * X_GC_nominal * X_CP[0];
  const Pose turned = TurnedBoardFrame(spec);
  for (size_t i = 1; i < views.size(); ++i) {
    const Pose as_is = views[i].X_BG * X_GC_nominal * X_CP[i];
    const Pose flipped = views[i].X_BG * X_GC_nominal * X_CP[i] * turned;
    if (PoseDistance(flipped, X_BP_first) < PoseDistance(as_is, X_BP_first)) {
      X_CP[i] = X_CP[i] * turned;
      std::reverse(views[i].corners.begin(), views[i].corners.end());
      out.reordered_views.push_back(static_cast<int>(i));
    }
  }

  // 3. Closed form (Shah): X_PB and X_CG from X_CP_i and X_GB_i.
  std::vector<cv::Mat> R_world2cam, t_world2cam, R_base2gripper, t_base2gripper;
  for (size_t i = 0; i < views.size(); ++i) {
    const Pose X_GB = views[i].X_BG.inverse();
    R_world2cam.push_back(internal::ToCvMat(Eigen::Matrix3d(X_CP[i].linear())));
    t_world2cam.push_back(internal::ToCvMat(Eigen::Vector3d(X_CP[i].translation())));
    R_base2gripper.push_back(internal::ToCvMat(Eigen::Matrix3d(X_GB.linear())));
    t_base2gripper.push_back(internal::ToCvMat(Eigen::Vector3d(X_GB.translation())));
  }
  cv::Mat R_PB, t_PB, R_CG, t_CG;
  try {
    cv::calibrateRobotWorldHandEye(R_world2cam, t_world2cam, R_base2gripper, t_base2gripper, R_PB,
                                   t_PB, R_CG, t_CG, cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH);
  } catch (const cv::Exception& e) {
    return Internal(std::string("SolveHandEye: cv::calibrateRobotWorldHandEye failed: ") + e.what());
  }
  Pose X_BP = PoseFromRt(R_PB, t_PB).inverse();
  Pose X_GC = PoseFromRt(R_CG, t_CG).inverse();
  if (!IsFinite(X_BP) || !IsFinite(X_GC)) {
    return Internal("SolveHandEye: the closed-form hand-eye solution is not finite");
  }

  // 4. Gauss-Newton (Levenberg-Marquardt damping) on the corners' reprojection
  // error over both poses (and the encoder offsets), numeric Jacobian.
  const int n_off = options.fk ? static_cast<int>(views[0].q.size()) : 0;
  Eigen::VectorXd offsets = Eigen::VectorXd::Zero(n_off);
  const int n_par = 12 + n_off;
  Eigen::VectorXd r = Residuals(views, board_e, out.intrinsics, X_GC, X_BP, options, offsets);
  double cost = r.squaredNorm();
  double lambda = 1e-3;
  for (int it = 0; it < options.refine_iterations; ++it) {
    Eigen::MatrixXd J(r.size(), n_par);
    for (int k = 0; k < n_par; ++k) {
      Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
      Eigen::VectorXd off = offsets;
      double h = 1e-7;
      if (k < 12) {
        h = k % 6 < 3 ? 1e-7 : 1e-8;
        d[k % 6] = h;
      } else {
        off[k - 12] += h;
      }
      const Pose gc = k < 6 ? Perturb(X_GC, d) : X_GC;
      const Pose bp = k >= 6 && k < 12 ? Perturb(X_BP, d) : X_BP;
      J.col(k) = (Residuals(views, board_e, out.intrinsics, gc, bp, options, off) - r) / h;
    }
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd A = H;
      A.diagonal() *= 1 + lambda;
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      if (!step.allFinite()) break;
      const Pose gc = Perturb(X_GC, step.segment<6>(0));
      const Pose bp = Perturb(X_BP, step.segment<6>(6));
      const Eigen::VectorXd off = offsets + step.tail(n_off);
      const Eigen::VectorXd r_new = Residuals(views, board_e, out.intrinsics, gc, bp, options, off);
      if (r_new.squaredNorm() < cost) {
        X_GC = gc;
        X_BP = bp;
        offsets = off;
        r = r_new;
        cost = r_new.squaredNorm();
        lambda = std::max(1e-9, lambda * 0.3);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  out.X_GC = X_GC;
  out.X_BP = X_BP;
  out.encoder_offsets_rad = offsets;
  out.num_views = static_cast<int>(views.size());
  const Eigen::Index n_pix = r.size() - n_off;
  out.rms_px = std::sqrt(r.head(n_pix).squaredNorm() / (static_cast<double>(n_pix) / 2));
  return out;
}

}  // namespace autograsp::perception

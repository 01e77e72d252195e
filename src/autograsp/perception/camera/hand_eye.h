#pragma once
/// Hand-eye calibration: where a camera sits on the robot, measured by the
/// robot itself. A camera on the hand views a board lying still on the table
/// from several arm poses; each view gives the arm's pose X_BG_i (forward
/// kinematics of the encoders) and the board's pose in the camera X_CP_i (PnP).
/// One board pose in the base and one camera pose in the gripper explain all
/// views, X_BP = X_BG_i X_GC X_CP_i (robot-world-hand-eye calibration: OpenCV's
/// calibrateRobotWorldHandEye, Shah's method, then a Gauss-Newton refinement of
/// the corners' reprojection error over both poses).
///
/// Frames: B robot base, G gripper (tool frame), C camera optical frame, P the
/// chessboard frame (perception/calibration.h). Lengths m, angles rad.
#include <functional>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/perception/camera/calibration.h"

namespace autograsp::perception {

/// One view of the board by the hand camera.
struct HandEyeView {
  Pose X_BG;                            ///< gripper in base at the image, from the encoders
  std::vector<Eigen::Vector2d> corners; ///< the board's corners, canonical order, px
  Eigen::VectorXd q;                    ///< the encoder readings (with HandEyeOptions::fk), rad
};

/// The arm's forward kinematics X_BG(q), for estimating encoder offsets.
using ForwardKinematicsFn = std::function<Pose(const Eigen::VectorXd& q)>;

/// What the calibration found.
struct HandEyeResult {
  Pose X_GC = Pose::Identity();  ///< camera in the gripper
  Pose X_BP = Pose::Identity();  ///< board in the base
  CameraIntrinsics intrinsics;   ///< the hand camera's, from the same views
  double rms_px = 0;             ///< corner reprojection RMS after refinement, px
  int num_views = 0;
  /// Indices of views whose corner order was turned by 180 degrees to name the
  /// same physical corners as the first view (see SolveHandEye).
  std::vector<int> reordered_views;
  /// Estimated encoder offsets (reading = true angle + offset), rad; empty
  /// without HandEyeOptions::fk.
  Eigen::VectorXd encoder_offsets_rad;
};

/// Choices of SolveHandEye.
struct HandEyeOptions {
  int min_views = 6;                          ///< fewest usable views, >= 3
  StereoCalibrationOptions intrinsics;        ///< flags of the camera's own calibration
  int refine_iterations = 20;                 ///< Gauss-Newton steps, >= 0
  /// With the arm's kinematics, the refinement also estimates a constant
  /// offset per encoder (every view's q), with a Gaussian prior of
  /// `encoder_prior_sigma_rad` (offsets along directions the views cannot
  /// tell apart, such as the first joint's turn of the whole arm, stay near 0).
  ForwardKinematicsFn fk;
  double encoder_prior_sigma_rad = 0.002;
  double pixel_sigma_px = 0.2;                ///< corner noise that weighs the prior, px
  Status Check() const;
};

/// Calibrates the camera's intrinsics from the views (cv::calibrateCamera),
/// then X_GC and X_BP. `X_GC_nominal` (the drawing's mount) only decides, per
/// view, which of the two 180-degree-related corner orders names the same
/// physical corners as the first view. `image_width`/`height` in px.
/// Errors: InvalidInput for bad sizes or options; NotFound for too few views;
/// Internal if OpenCV fails.
Result<HandEyeResult> SolveHandEye(const std::vector<HandEyeView>& views, const ChessboardSpec& spec,
                                   int image_width, int image_height, const Pose& X_GC_nominal,
                                   const HandEyeOptions& options = {});

/// A fixed camera's pose in the base from its view of the same board:
/// X_BC = X_BP X_CP^-1, with the board's corner order chosen (of the two
/// 180-degree-related ones) as the one that puts the camera closer to
/// `X_BC_nominal`.
Pose FixedCameraFromBoard(const Pose& X_BP, const Pose& X_CP, const ChessboardSpec& spec,
                          const Pose& X_BC_nominal);

/// The board frame of the other corner order (the grid turned by 180 degrees
/// about its centre): X_PP' with P' = P translated to the last corner, turned
/// by pi about z.
Pose TurnedBoardFrame(const ChessboardSpec& spec);

}  // namespace autograsp::perception

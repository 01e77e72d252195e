#pragma once
/// Chessboard stereo calibration (paper 002, Sec. 3.2): corners, per-camera
/// intrinsics, the camera-2-from-camera-1 transform (eq. 3-4), rectification,
/// board poses by PnP (eq. 2) and the table frame; YAML save/load.
///
/// Frames: C1, C2 the two cameras' optical frames (z forward, x right,
/// y down); P a chessboard's (calibration pattern's) frame: origin at its
/// first canonical corner, x along a row of corners, y along a column,
/// z = x cross y, which points into the board, away from a camera that sees
/// its front; T the table frame (on the table, z up out of the table).
/// Lengths in metres, pixels px.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "autograsp/common/status.h"
#include "autograsp/math/pose.h"
#include "autograsp/robot/sensor_types.h"

namespace autograsp::perception {

/// A chessboard target: its inner-corner grid and square size.
struct ChessboardSpec {
  int cols = 9;            ///< inner corners along a row (board x), >= 3
  int rows = 6;            ///< inner corners along a column (board y), >= 3, != cols
  double square_m = 0.04;  ///< edge of one square, m, > 0
  /// InvalidInput if cols or rows < 3, cols == rows (a square grid has a
  /// 90-degree ambiguity that no corner ordering can resolve), or square_m
  /// is not a positive finite number.
  Status Check() const;
};

/// The board's inner corners in its own frame P, in canonical order (row
/// by row, `cols` corners per row): p_P = (c * square_m, r * square_m, 0), m.
std::vector<Eigen::Vector3d> ChessboardObjectPoints(const ChessboardSpec& spec);

/// Finds the inner corners of `spec`'s board in `image`, refined to sub-pixel
/// accuracy (cv::cornerSubPix), in canonical order: the grid is made
/// right-handed in the image (row direction cross column direction > 0 with
/// u right, v down; true for a board seen from its front) and, of the two
/// orderings related by a 180-degree turn, the one whose first corner has
/// the smaller u + v is kept (the top-left one for a roughly upright board).
/// Two cameras that see the board's front roughly upright therefore report
/// the same physical corner first. Pixels (u, v), px.
/// Errors: InvalidInput for a bad image or spec; NotFound if the full grid
/// is not detected.
Result<std::vector<Eigen::Vector2d>> FindChessboardCorners(const robot::CameraImage& image,
                                                           const ChessboardSpec& spec);

/// A pinhole camera with OpenCV's distortion model.
struct CameraIntrinsics {
  /// Camera matrix [fx 0 cx; 0 fy cy; 0 0 1], px.
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  /// Distortion (k1, k2, p1, p2, k3), OpenCV order, dimensionless.
  Eigen::Matrix<double, 5, 1> dist = Eigen::Matrix<double, 5, 1>::Zero();
  int width = 0;   ///< image width the calibration is valid for, px
  int height = 0;  ///< image height, px
};

/// Pixel (u, v) of a point p_C in front of the camera (z > 0, m) under
/// OpenCV's pinhole with (k1, k2, p1, p2, k3) distortion and K's skew, as
/// cv::projectPoints does, px.
Eigen::Vector2d ProjectPoint(const CameraIntrinsics& camera, const Eigen::Vector3d& p_C);

/// Choices for CalibrateStereo. k3 is always fixed at 0 (the sim is an ideal
/// pinhole and k3 over-fits with few views); the other defaults suit the sim
/// (square pixels, no decentring); turn them off for a real lens.
struct StereoCalibrationOptions {
  int min_views = 8;                 ///< fewest views with the board in both images
  bool fix_aspect_ratio = true;      ///< fx == fy (square pixels) (CALIB_FIX_ASPECT_RATIO)
  bool zero_tangent_dist = true;     ///< p1 = p2 = 0 (CALIB_ZERO_TANGENT_DIST)
  bool zero_radial_dist = false;     ///< also k1 = k2 = 0: an ideal pinhole (CALIB_FIX_K1|K2)
  bool fix_principal_point = false;  ///< keep (cx, cy) at the image centre
  /// InvalidInput if min_views < 3.
  Status Check() const;
};

/// A camera's mount on the robot as the robot's own hand-eye calibration
/// measured it: the optical frame C in the frame of the body M it is fixed to
/// (a body of the robot's model, "world" for a camera fixed in the world).
struct CameraMount {
  std::string camera;            ///< camera name (CameraImage::camera)
  std::string body;              ///< mount body M
  Pose X_MC = Pose::Identity();  ///< C in M, m
  CameraIntrinsics intrinsics;   ///< the camera's intrinsics (as calibrated with the mount)
  double rms_px = 0;             ///< reprojection RMS of the calibration that gave it, px
};

/// A calibrated, rectified stereo pair, optionally with the table frame.
struct StereoCalibration {
  std::string camera1, camera2;                        ///< camera names (CameraImage::camera)
  CameraIntrinsics cam1, cam2;                         ///< per-camera intrinsics (same image size)
  Eigen::Matrix3d R_21 = Eigen::Matrix3d::Identity();  ///< p_C2 = R_21 p_C1 + t_21
  Eigen::Vector3d t_21_m = Eigen::Vector3d::Zero();    ///< C1 origin in C2, m
  /// Rectifying rotations (cv::stereoRectify): p_R1 = R1 p_C1, p_R2 = R2 p_C2,
  /// where R1/R2 are the rectified camera frames.
  Eigen::Matrix3d R1 = Eigen::Matrix3d::Identity(), R2 = Eigen::Matrix3d::Identity();
  /// Rectified projections (px from points in the rectified camera-1 frame,
  /// m): P1 = [f 0 cx 0; 0 f cy 0; 0 0 1 0], P2 has the baseline term f*Tx
  /// (or f*Ty for a vertical pair).
  Eigen::Matrix<double, 3, 4> P1 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix<double, 3, 4> P2 = Eigen::Matrix<double, 3, 4>::Zero();
  /// Reprojection matrix (paper eq. 5): [x y z w] = Q [u1' v1' d 1], m*w.
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  double rms_px = 0;               ///< stereoCalibrate RMS reprojection error over both cameras, px
  double rms1_px = 0;              ///< calibrateCamera RMS of camera 1, px
  double rms2_px = 0;              ///< calibrateCamera RMS of camera 2, px
  int num_views = 0;               ///< views used (board found in both images)
  std::vector<int> skipped_views;  ///< indices of views skipped (board not found in both)
  /// Indices of views whose camera-2 corner order was turned by 180 degrees
  /// to match camera 1's physical corners (see CalibrateStereo).
  std::vector<int> reordered_views;
  bool has_table = false;         ///< X_C1T and table_rms_px are set
  Pose X_C1T = Pose::Identity();  ///< table frame in camera 1, from PnP
  double table_rms_px = 0;        ///< PnP RMS reprojection error of the table view, px
  /// Camera mounts from hand-eye calibration (empty: the robot uses its
  /// nominal mounts). Files without them load with none.
  std::vector<CameraMount> mounts;
  /// The manipulator's encoder offsets found with the mounts (reading = true
  /// angle + offset), rad, base to tip; empty: none measured.
  Eigen::VectorXd encoder_offsets_rad;
  /// The mount of `camera`, or nullptr.
  const CameraMount* FindMount(const std::string& camera) const;
};

/// Fills R1, R2, P1, P2 and Q of `calib` from cam1, cam2, R_21 and t_21_m
/// with cv::stereoRectify (CALIB_ZERO_DISPARITY, alpha 1: every source pixel stays in view, so the rectified focal length stays near the cameras' own and pixel tolerances keep their meaning; with alpha 0 the verged pair of the pick-and-place scene was zoomed 50x; same image size).
/// Errors: InvalidInput if the cameras' image sizes differ or are not
/// positive, or the inputs are not finite; Internal if OpenCV fails.
Status ComputeRectification(StereoCalibration* calib);

/// Calibrates a stereo pair from simultaneous views of one chessboard:
/// views1[i] and views2[i] are the same board pose. Per camera
/// cv::calibrateCamera (options as documented there), then
/// cv::stereoCalibrate with those intrinsics fixed (the transform between
/// the per-view PnP poses, eq. 3-4, refined over all views), then
/// ComputeRectification. Views where the board is not found in both images
/// are skipped and listed in skipped_views. The canonical corner order may
/// start at opposite corners in the two cameras when they see the board
/// turned very differently; such views are detected (the one camera-2 from
/// camera-1 transform that all views agree on, from the per-camera board
/// poses) and camera 2's order is reversed (listed in reordered_views).
/// Errors: InvalidInput if the view lists differ in length, an image is
/// malformed or of another size than the first, or spec/options are bad;
/// NotFound if fewer than options.min_views views are usable.
Result<StereoCalibration> CalibrateStereo(const std::vector<robot::CameraImage>& views1,
                                          const std::vector<robot::CameraImage>& views2,
                                          const ChessboardSpec& spec,
                                          const StereoCalibrationOptions& options = {});

/// Pose X_CP of the chessboard in the camera frame by PnP (paper eq. 2:
/// cv::solvePnP, IPPE for planar targets then Levenberg-Marquardt), m.
/// Errors: InvalidInput for a bad image/spec or an image whose size differs
/// from the intrinsics'; NotFound if the board is not detected.
Result<Pose> EstimateBoardPose(const robot::CameraImage& image, const CameraIntrinsics& intrinsics,
                               const ChessboardSpec& spec);

/// Sets calib->X_C1T (and has_table, table_rms_px) from camera 1's view of
/// a board lying flat on the table: the table frame is the board frame
/// (origin at the board's first canonical corner, x along its rows), turned
/// by pi about its x-axis when needed so that z points up out of the table,
/// towards camera 1's side. Errors as EstimateBoardPose.
Status AddTableFrame(StereoCalibration* calib, const robot::CameraImage& table_view1,
                     const ChessboardSpec& spec);

/// Pose X_C1C2 of camera 2 in camera 1 (the inverse of R_21, t_21_m).
Pose Camera2InCamera1(const StereoCalibration& calib);

/// Writes `calib` to `path` as OpenCV FileStorage YAML, atomically (a
/// temporary file beside it, then rename). Errors: InvalidInput if a value
/// is not finite; Internal if the file cannot be written.
Status SaveStereoCalibration(const std::string& path, const StereoCalibration& calib);

/// Reads a file written by SaveStereoCalibration. Errors: InvalidInput
/// naming the file and, where one is at fault, the field: missing or
/// unparsable file, missing field, wrong matrix size, non-finite entry,
/// non-rigid X_C1T.
Result<StereoCalibration> LoadStereoCalibration(const std::string& path);

}  // namespace autograsp::perception

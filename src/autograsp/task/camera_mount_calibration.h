#pragma once
/// The robot calibrates where its cameras sit, as a real robot does at
/// start-up: with a chessboard lying still on the table, it moves its hand
/// camera through several poses above the board (perception/hand_eye.h gives
/// the hand camera's mount and the board's pose in the base), and locates its
/// fixed stereo reference camera from that camera's own view of the same board.
/// Everything comes from the robot's sensors and its own description: the
/// nominal mounts only aim the views and pick the board's corner order.
#include <cstdint>

#include "autograsp/common/status.h"
#include "autograsp/perception/camera/calibration.h"
#include "autograsp/perception/camera/hand_eye.h"
#include "autograsp/task/motion.h"

namespace autograsp::task {

class TaskContext;

/// How the views are chosen. Units: m, rad, s.
struct CameraMountCalibrationOptions {
  int num_views = 20;             ///< arm poses tried
  /// Hand camera height above the board centre, m: the whole board must be in
  /// view (a 9x6 board of 4 cm squares fills a 60-degree camera at 0.35 m).
  double min_height_m = 0.50;
  double max_height_m = 0.62;
  double max_offset_m = 0.20;     ///< horizontal offset of the camera from the board centre, m
  double max_yaw_rad = 0.35;      ///< turn about the viewing axis, rad
  /// The camera is moved this far against its image x after aiming, so that
  /// the board sits right of the image centre: the fingers and palm of the
  /// hand fill the left edge of the hand camera's view, m.
  double board_shift_m = 0.08;
  double settle_s = 0.3;          ///< still time before each image, s
  double open_s = 0.6;            ///< time to open the hand before the first view, s
  uint64_t seed = 1;              ///< view sampling
  /// Speeds of the moves between views (slow: short moves that turn the hand
  /// reach the joint speed limits first); a move that would exceed a joint
  /// limit is tried once more at half these speeds.
  MotionLimits limits{0.12, 0.4, 1.0};
  perception::HandEyeOptions solver;
  /// Also estimate a constant offset per arm encoder (kinematic calibration
  /// of the joint zeros) in the same refinement.
  bool estimate_encoder_offsets = true;
  /// kInvalidInput naming the first bad field.
  Status Check() const;
};

/// What the calibration measured.
struct CameraMountCalibrationResult {
  perception::CameraMount hand_camera;   ///< the hand_eye camera, on its mount body
  perception::CameraMount fixed_camera;  ///< the stereo_reference camera, on its mount body
  perception::HandEyeResult hand_eye;    ///< the solver's output (X_GC, X_BP, intrinsics)
  int views_tried = 0;
  std::vector<std::string> events;       ///< skipped views and why
};

/// Runs the calibration on ctx's robot. ctx must be initialized and hold the
/// stereo calibration (ctx.calibration: camera 1's intrinsics); the board
/// (`spec`) must lie still on the table in view of camera 1. The arm ends above
/// the board. Errors: kNotFound if camera 1 does not see the board or too few
/// hand views do; motion and sensor failures as Status.
Result<CameraMountCalibrationResult> CalibrateCameraMounts(
    TaskContext& ctx, const perception::ChessboardSpec& spec,
    const CameraMountCalibrationOptions& options = {});

}  // namespace autograsp::task
